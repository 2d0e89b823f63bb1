//! One FE run: the response a `boomdyn run --method fe` reports, for either coupling and any
//! solver, on the output grid `t = k dt`.
//!
//! - one-way, Newmark/HHT: driven by the closed-form cascade's `y2''` on the grid (or the
//!   base-acceleration record), [`super::one_way`].
//! - one-way, diffsol: the axle and suspension stages are integrated with the boom (or the
//!   record drives it), [`super::adaptive`]: a reference independent of the closed form.
//! - coupled: the axle force drives [`super::coupled`]; a base-acceleration record prescribes
//!   the root and cannot drive it (an input error).

use serde::Serialize;

use super::adaptive::{integrate_adaptive, AdaptiveDrive, REFERENCE_RTOL};
use super::boom::{DampedBoom, ModeDamping};
use super::coupled::coupled_system;
use super::damping::{DampingModel, Rayleigh};
use super::element::MassKind;
use super::guards::step_warnings;
use super::mesh::BeamMesh;
use super::modal_stepper::{integrate_modal, retained_modes};
use super::newmark::{integrate, NewmarkParameters, DEFAULT_HHT_ALPHA};
use super::one_way::one_way_system;
use super::system::SampledInput;
use crate::closed_form::{CascadeParameters, CascadeResponse};
use crate::error::{Error, InputError};
use crate::excitation::{Excitation, PiecewiseLinear};
use crate::model::Model;

/// Default number of elements.
pub const DEFAULT_ELEMENTS: usize = 40;

/// Time integrator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Solver {
    /// Newmark average acceleration, fixed step = output step.
    Newmark,
    /// HHT-alpha, fixed step = output step.
    Hht {
        /// alpha in [-1/3, 0].
        alpha: f64,
    },
    /// diffsol ESDIRK34, adaptive.
    Diffsol {
        /// Relative tolerance.
        rtol: f64,
    },
    /// Modal superposition, exact per mode, modes by [`super::modal_stepper::retained_modes`]
    /// (one-way only: the fast path).
    Modal,
}

impl Solver {
    /// HHT with the default alpha.
    pub fn hht() -> Self {
        Solver::Hht {
            alpha: DEFAULT_HHT_ALPHA,
        }
    }

    /// diffsol at the reference tolerance.
    pub fn diffsol() -> Self {
        Solver::Diffsol {
            rtol: REFERENCE_RTOL,
        }
    }
}

/// How the boom is coupled to the sprayer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Coupling {
    /// The paper's cascade: prescribed root motion.
    OneWay,
    /// One system: axle, suspension and both booms.
    Coupled,
}

/// What an FE run is asked to do.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FeRequest {
    /// Number of elements per boom.
    pub elements: usize,
    /// Consistent or lumped mass.
    pub mass_kind: MassKind,
    /// Damping model.
    pub damping: DampingModel,
    /// Integrator.
    pub solver: Solver,
    /// Coupling.
    pub coupling: Coupling,
}

impl Default for FeRequest {
    fn default() -> Self {
        Self {
            elements: DEFAULT_ELEMENTS,
            mass_kind: MassKind::Consistent,
            damping: DampingModel::default(),
            solver: Solver::Newmark,
            coupling: Coupling::OneWay,
        }
    }
}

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
    let boom = DampedBoom::new(mesh, request.damping, model.boom.damping_ratio)?;
    let t_end = steps as f64 * dt;
    let force_record = |e: &Excitation| -> Option<PiecewiseLinear> {
        match e {
            Excitation::Pulse(p) => Some(p.to_record(t_end)),
            Excitation::Force(r) => Some(r.clone()),
            Excitation::BaseAcceleration(_) => None,
        }
    };
    let parameters = CascadeParameters::from_model(model, 1)?;
    let tip = mesh.tip_dof();
    let newmark_parameters = match request.solver {
        Solver::Newmark => Some(NewmarkParameters::average_acceleration()),
        Solver::Hht { alpha } => Some(NewmarkParameters::hht(alpha)?),
        Solver::Diffsol { .. } | Solver::Modal => None,
    };
    if request.solver == Solver::Modal && request.coupling == Coupling::Coupled {
        return Err(InputError::invalid(
            "command line",
            "--solver",
            "modal",
            "modal superposition runs the one-way boom only (use --coupling one-way)",
        )
        .into());
    }
    let (dofs, y1, y2, tip_rel) = match request.coupling {
        Coupling::OneWay => {
            let system = one_way_system(&boom);
            let dofs = system.dofs();
            match (newmark_parameters, request.solver) {
                (Some(p), _) => {
                    let input = match excitation {
                        Excitation::BaseAcceleration(r) => SampledInput::from_record(r, dt, steps),
                        _ => SampledInput::continuous(dt, closed_form.root_acceleration.clone()),
                    };
                    let mut tip_rel = Vec::with_capacity(steps + 1);
                    integrate(system, p, &input, tip, |_, s| {
                        tip_rel.push(s.displacement()[tip])
                    })?;
                    (
                        dofs,
                        closed_form.y1.clone(),
                        closed_form.y2.clone(),
                        tip_rel,
                    )
                }
                (None, Solver::Diffsol { rtol }) => {
                    let force = force_record(excitation);
                    let drive = match (excitation, &force) {
                        (Excitation::BaseAcceleration(r), _) => AdaptiveDrive::Input(r),
                        (_, Some(f)) => AdaptiveDrive::CascadeStages {
                            parameters: &parameters,
                            force: f,
                        },
                        _ => unreachable!("a force input has a record"),
                    };
                    let r = integrate_adaptive(&system, drive, dt, steps, rtol, &[tip])?;
                    let tip_rel = r.dofs.into_iter().next().expect("one watched DOF");
                    let y2 = r.y2.unwrap_or_else(|| closed_form.y2.clone());
                    (dofs, r.y1.or_else(|| closed_form.y1.clone()), y2, tip_rel)
                }
                (None, Solver::Modal) => {
                    let input = match excitation {
                        Excitation::BaseAcceleration(r) => SampledInput::from_record(r, dt, steps),
                        _ => SampledInput::continuous(dt, closed_form.root_acceleration.clone()),
                    };
                    let modes = retained_modes(&boom, dt);
                    let tip_rel = integrate_modal(&boom, modes, &input)?;
                    (
                        dofs,
                        closed_form.y1.clone(),
                        closed_form.y2.clone(),
                        tip_rel,
                    )
                }
                (None, _) => unreachable!("fixed-step solvers have parameters"),
            }
        }
        Coupling::Coupled => {
            let Some(force) = force_record(excitation) else {
                return Err(InputError::invalid(
                    "command line",
                    "--coupling",
                    "coupled",
                    "a base-motion record prescribes the root's motion: it drives the one-way \
                     model only (use --coupling one-way)",
                )
                .into());
            };
            let (system, layout) = coupled_system(&boom, &parameters)?;
            let dofs = system.dofs();
            let watch = [layout.tip, layout.root, layout.axle];
            let mut out = [
                Vec::with_capacity(steps + 1),
                Vec::with_capacity(steps + 1),
                Vec::with_capacity(steps + 1),
            ];
            match (newmark_parameters, request.solver) {
                (Some(p), _) => {
                    let input = SampledInput::from_record(&force, dt, steps);
                    integrate(system, p, &input, layout.tip, |_, s| {
                        for (o, &i) in out.iter_mut().zip(&watch) {
                            o.push(s.displacement()[i]);
                        }
                    })?;
                }
                (None, Solver::Diffsol { rtol }) => {
                    let r = integrate_adaptive(
                        &system,
                        AdaptiveDrive::Input(&force),
                        dt,
                        steps,
                        rtol,
                        &watch,
                    )?;
                    for (o, d) in out.iter_mut().zip(r.dofs) {
                        *o = d;
                    }
                }
                (None, _) => unreachable!("fixed-step solvers have parameters"),
            }
            let [tip_rel, y2, y1] = out;
            (dofs, Some(y1), y2, tip_rel)
        }
    };
    let tip_abs = y2.iter().zip(&tip_rel).map(|(a, b)| a + b).collect();
    let frequencies: Vec<f64> = boom.modes.modes.iter().map(|m| m.frequency_hz()).collect();
    let report = FeReport {
        request: *request,
        dofs,
        rayleigh: boom.rayleigh,
        modes: boom.mode_damping(modes_that_matter.max(REPORTED_MODES)),
        warnings: step_warnings(&frequencies, dt, modes_that_matter, request.solver),
    };
    Ok(FeResponse {
        time: closed_form.time.clone(),
        y1,
        y2,
        tip_rel,
        tip_abs,
        report,
    })
}
