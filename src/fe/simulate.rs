//! One FE run: the response a `boomdyn run --method fe` reports, for either coupling and any
//! solver, on the output grid `t = k dt`.
//!
//! - one-way, Newmark/HHT: driven by the closed-form cascade's `y2''` on the grid (or the
//!   base-acceleration record), [`super::one_way`].
//! - one-way, diffsol: the axle and suspension stages are integrated with the boom (or the
//!   record drives it), [`super::adaptive`]: a reference independent of the closed form.
//! - one-way, modal: the exact per-mode recursion of [`super::modal_stepper`].
//! - coupled: the axle force drives [`super::coupled`]; a base-acceleration record prescribes
//!   the root and cannot drive it (an input error).
//!
//! [`simulate`] builds the damped boom and checks the integrator against the coupling; the
//! two couplings are two functions (`one_way`, `coupled`), whose fixed-step integrators run
//! in the one loop [`super::integrate::drive()`]; the request and its defaults are
//! [`super::request`]. The integrator and the input are held in types that cannot hold an
//! impossible combination (modal superposition of the coupled system; a base-motion record
//! driving the axle), so that no match has an arm that cannot happen.

use std::borrow::Cow;

use serde::Serialize;

use super::adaptive::{integrate_adaptive, AdaptiveDrive};
use super::boom::{DampedBoom, ModeDamping};
use super::coupled::coupled_system;
use super::damping::Rayleigh;
use super::guards::{rounding_warning, step_warnings, MIN_STEPS_PER_PERIOD};
use super::integrate::drive;
use super::mesh::BeamMesh;
use super::modal_stepper::{retained_modes, ModalStepper};
use super::newmark::{NewmarkParameters, NewmarkStepper};
use super::one_way::one_way_system;
use super::request::{Coupling, FeRequest, Solver};
use super::system::{LinearDynamics, SampledInput};
use crate::closed_form::{CascadeParameters, CascadeResponse};
use crate::error::{Error, InputError};
use crate::excitation::{Excitation, PiecewiseLinear};
use crate::grid::TimeGrid;
use crate::model::Model;
/// What the FE run reports besides its histories.
#[derive(Debug, Clone, Serialize)]
pub struct FeReport {
    /// The request.
    pub request: FeRequest,
    /// DOFs of the integrated system.
    pub dofs: usize,
    /// Rayleigh coefficients, if Rayleigh.
    pub rayleigh: Option<Rayleigh>,
    /// The FE boom's retained modes (at least the run's) with their damping ratios.
    pub modes: Vec<ModeDamping>,
    /// Step guards and other warnings.
    pub warnings: Vec<String>,
}

/// The FE histories on the grid, SI.
#[derive(Debug, Clone)]
pub struct FeResponse {
    /// Time, s.
    pub time: Vec<f64>,
    /// Axle y1, m (absent for a base-acceleration input).
    pub y1: Option<Vec<f64>>,
    /// Root y2, m.
    pub y2: Vec<f64>,
    /// Tip relative to the root, m.
    pub tip_rel: Vec<f64>,
    /// Tip absolute, m.
    pub tip_abs: Vec<f64>,
    /// Report.
    pub report: FeReport,
}

/// Number of FE modes listed in the report at least.
pub const REPORTED_MODES: usize = 10;

/// Runs the FE model. `closed_form` is the cascade's response on the same grid (its `y2''`
/// drives the one-way Newmark run, its `y1`, `y2` are the prescribed upstream stages);
/// `modes_that_matter` is the run's retained mode count (for the step guard).
pub fn simulate(
    model: &Model,
    request: &FeRequest,
    excitation: &Excitation,
    closed_form: &CascadeResponse,
    dt: f64,
    steps: usize,
    modes_that_matter: usize,
) -> Result<FeResponse, Error> {
    let mesh = BeamMesh {
        length: model.boom.length,
        elements: request.elements,
        section: model.boom.section,
        mass_kind: request.mass_kind,
    };
    // the modes the report, the step guard and the modal path read: the first
    // max(modes_that_matter, REPORTED_MODES), and every one the step resolves
    let resolved_band = 2.0 * std::f64::consts::PI / (MIN_STEPS_PER_PERIOD * dt);
    let boom = DampedBoom::with_modes(
        mesh,
        request.damping,
        model.boom.damping_ratio,
        modes_that_matter.max(REPORTED_MODES),
        resolved_band,
    )?;
    let parameters = CascadeParameters::from_model(model, 1)?;
    let grid = TimeGrid { dt, steps };
    let forcing = Forcing::of(excitation, grid.end_time());
    let run = match request.coupling {
        Coupling::OneWay => one_way(
            &boom,
            &parameters,
            OneWayIntegrator::of(request.solver)?,
            &forcing,
            closed_form,
            grid,
        )?,
        Coupling::Coupled => coupled(
            &boom,
            &parameters,
            CoupledIntegrator::of(request.solver)?,
            &forcing,
            grid,
        )?,
    };
    let tip_abs = run
        .y2
        .iter()
        .zip(&run.tip_rel)
        .map(|(a, b)| a + b)
        .collect();
    let frequencies: Vec<f64> = boom.modes.modes.iter().map(|m| m.frequency_hz()).collect();
    let report = FeReport {
        request: *request,
        dofs: run.dofs,
        rayleigh: boom.rayleigh,
        modes: boom.mode_damping(modes_that_matter.max(REPORTED_MODES)),
        warnings: step_warnings(&frequencies, dt, modes_that_matter, request.solver)
            .into_iter()
            .chain(rounding_warning(request.elements, request.solver))
            .collect(),
    };
    Ok(FeResponse {
        time: closed_form.time.clone(),
        y1: run.y1,
        y2: run.y2,
        tip_rel: run.tip_rel,
        tip_abs,
        report,
    })
}

/// The integrator of a one-way run, its parameters checked.
#[derive(Debug, Clone, Copy)]
enum OneWayIntegrator {
    /// Newmark or HHT, fixed step = output step.
    Newmark(NewmarkParameters),
    /// Modal superposition, fixed step = output step.
    Modal,
    /// diffsol, adaptive, at relative tolerance `rtol`.
    Diffsol { rtol: f64 },
}

impl OneWayIntegrator {
    /// The integrator of `solver` (an error for an HHT alpha out of range).
    fn of(solver: Solver) -> Result<Self, InputError> {
        Ok(match solver {
            Solver::Newmark => Self::Newmark(NewmarkParameters::average_acceleration()),
            Solver::Hht { alpha } => Self::Newmark(NewmarkParameters::hht(alpha)?),
            Solver::Diffsol { rtol } => Self::Diffsol { rtol },
            Solver::Modal => Self::Modal,
        })
    }
}

/// The integrator of a coupled run, its parameters checked: modal superposition is not one
/// (its modes are the clamped boom's, not the coupled system's).
#[derive(Debug, Clone, Copy)]
enum CoupledIntegrator {
    /// Newmark or HHT, fixed step = output step.
    Newmark(NewmarkParameters),
    /// diffsol, adaptive, at relative tolerance `rtol`.
    Diffsol { rtol: f64 },
}

impl CoupledIntegrator {
    /// The integrator of `solver` (an error for modal superposition or an HHT alpha out of
    /// range).
    fn of(solver: Solver) -> Result<Self, InputError> {
        Ok(match solver {
            Solver::Newmark => Self::Newmark(NewmarkParameters::average_acceleration()),
            Solver::Hht { alpha } => Self::Newmark(NewmarkParameters::hht(alpha)?),
            Solver::Diffsol { rtol } => Self::Diffsol { rtol },
            Solver::Modal => {
                return Err(InputError::invalid(
                    crate::error::REQUEST,
                    "solver",
                    "modal",
                    "modal superposition runs the one-way boom only (coupling one-way)",
                ))
            }
        })
    }
}

/// What the excitation drives: a force on the axle (the pulse as a record up to the end of
/// the grid), or the root, by a measured acceleration record.
#[derive(Debug, Clone)]
enum Forcing<'a> {
    /// `F(t)` on the axle, N.
    AxleForce(Cow<'a, PiecewiseLinear>),
    /// `y2''(t)` of the root, m/s^2.
    RootAcceleration(&'a PiecewiseLinear),
}

impl<'a> Forcing<'a> {
    /// The forcing of `excitation` on a grid ending at `t_end` (s).
    fn of(excitation: &'a Excitation, t_end: f64) -> Self {
        match excitation {
            Excitation::Pulse(p) => Self::AxleForce(Cow::Owned(p.to_record(t_end))),
            Excitation::Force(r) => Self::AxleForce(Cow::Borrowed(r)),
            Excitation::BaseAcceleration(r) => Self::RootAcceleration(r),
        }
    }
}

/// The histories one coupling produces.
struct Histories {
    dofs: usize,
    y1: Option<Vec<f64>>,
    y2: Vec<f64>,
    tip_rel: Vec<f64>,
}

/// The Newmark/HHT stepper of `system` at the input's step, from rest with its first value.
fn newmark_stepper(
    system: LinearDynamics,
    parameters: NewmarkParameters,
    input: &SampledInput,
) -> Result<NewmarkStepper, Error> {
    Ok(NewmarkStepper::new(
        system,
        parameters,
        input.dt,
        input.right[0],
    )?)
}

/// One-way: the boom driven at its root by the cascade's `y2''` (or the base-acceleration
/// record); diffsol integrates the axle and suspension stages with the boom instead.
fn one_way(
    boom: &DampedBoom,
    parameters: &CascadeParameters,
    integrator: OneWayIntegrator,
    forcing: &Forcing<'_>,
    closed_form: &CascadeResponse,
    TimeGrid { dt, steps }: TimeGrid,
) -> Result<Histories, Error> {
    let system = one_way_system(boom);
    let dofs = system.dofs();
    let tip = boom.beam.mesh.tip_dof();
    let root_input = || match forcing {
        Forcing::RootAcceleration(r) => SampledInput::from_record(r, dt, steps),
        Forcing::AxleForce(_) => {
            SampledInput::continuous(dt, closed_form.root_acceleration.clone())
        }
    };
    let tip_rel = match integrator {
        OneWayIntegrator::Newmark(p) => {
            let input = root_input();
            let mut stepper = newmark_stepper(system, p, &input)?;
            let mut tip_rel = Vec::with_capacity(steps + 1);
            drive(&mut stepper, &input, tip, |_, s| {
                tip_rel.push(s.displacement()[tip])
            })?;
            tip_rel
        }
        OneWayIntegrator::Modal => {
            let input = root_input();
            let mut stepper = ModalStepper::new(boom, retained_modes(boom, dt), dt)?;
            let mut tip_rel = Vec::with_capacity(steps + 1);
            drive(&mut stepper, &input, (), |_, s| tip_rel.push(s.tip_rel()))?;
            tip_rel
        }
        OneWayIntegrator::Diffsol { rtol } => {
            let drive = match forcing {
                Forcing::RootAcceleration(r) => AdaptiveDrive::Input(r),
                Forcing::AxleForce(force) => AdaptiveDrive::CascadeStages {
                    parameters,
                    force: force.as_ref(),
                },
            };
            let r = integrate_adaptive(&system, drive, dt, steps, rtol, &[tip])?;
            let tip_rel = r.dofs.into_iter().next().expect("one watched DOF");
            return Ok(Histories {
                dofs,
                y1: r.y1.or_else(|| closed_form.y1.clone()),
                y2: r.y2.unwrap_or_else(|| closed_form.y2.clone()),
                tip_rel,
            });
        }
    };
    Ok(Histories {
        dofs,
        y1: closed_form.y1.clone(),
        y2: closed_form.y2.clone(),
        tip_rel,
    })
}

/// Coupled: the axle force drives one system of axle, suspension and both booms; a
/// base-acceleration record prescribes the root and cannot drive it.
fn coupled(
    boom: &DampedBoom,
    parameters: &CascadeParameters,
    integrator: CoupledIntegrator,
    forcing: &Forcing<'_>,
    TimeGrid { dt, steps }: TimeGrid,
) -> Result<Histories, Error> {
    let Forcing::AxleForce(force) = forcing else {
        return Err(InputError::invalid(
            crate::error::REQUEST,
            "coupling",
            "coupled",
            "a base-motion record prescribes the root's motion: it drives the one-way \
             model only (coupling one-way)",
        )
        .into());
    };
    let (system, layout) = coupled_system(boom, parameters)?;
    let dofs = system.dofs();
    let watch = [layout.tip, layout.root, layout.axle];
    let mut out = [
        Vec::with_capacity(steps + 1),
        Vec::with_capacity(steps + 1),
        Vec::with_capacity(steps + 1),
    ];
    match integrator {
        CoupledIntegrator::Newmark(p) => {
            let input = SampledInput::from_record(force, dt, steps);
            let mut stepper = newmark_stepper(system, p, &input)?;
            drive(&mut stepper, &input, layout.tip, |_, s| {
                for (o, &i) in out.iter_mut().zip(&watch) {
                    o.push(s.displacement()[i]);
                }
            })?;
        }
        CoupledIntegrator::Diffsol { rtol } => {
            let r = integrate_adaptive(
                &system,
                AdaptiveDrive::Input(force.as_ref()),
                dt,
                steps,
                rtol,
                &watch,
            )?;
            for (o, d) in out.iter_mut().zip(r.dofs) {
                *o = d;
            }
        }
    }
    let [tip_rel, y2, y1] = out;
    Ok(Histories {
        dofs,
        y1: Some(y1),
        y2,
        tip_rel,
    })
}
