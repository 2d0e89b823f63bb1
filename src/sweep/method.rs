//! How one case is solved: the per-case runner of a sweep, one variant per method.
//!
//! - [`SweepMethod::ClosedForm`]: the paper's cascade (Yan et al. 2021, eqs. 1-9: the tyre,
//!   the suspension and the cantilever modes) solved exactly on the grid `t = k dt`. When both
//!   pulse edges lie on the grid it runs the structured exact recursion
//!   ([`crate::closed_form::CascadeStepper`], `x_{k+1} = e^(A dt) x_k + ...`, constant input
//!   between edges) and keeps only the absolute tip history, in a buffer the worker reuses;
//!   otherwise it runs the general recursion ([`Cascade::respond`]). Both give the numbers of
//!   `boomdyn run` (`tests/it/sweep/`).
//! - [`SweepMethod::Fe`] / [`SweepMethod::FeModal`]: the FE boom driven one way by the
//!   cascade's root motion ([`crate::fe::simulate::simulate`]), stepped by the integrator of
//!   the request, or by modal superposition; a case's `elements` replaces the request's.
//! - [`SweepMethod::Drive`]: the flexible multibody sprayer ([`super::drive`]), its own row
//!   ([`crate::output::DRIVE_COLUMNS`]).
//!
//! The streaming, ordering, sharding and merging code is the same for every method.

use crate::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use crate::error::{Error, NumericalError};
use crate::excitation::{Excitation, RectangularPulse};
use crate::fe::{FeRequest, Solver};
use crate::metrics::{self, Extrema};

use super::drive::{solve_drive, DriveSweep};
use super::spec::{Case, MethodFamily};
use crate::output::{CaseMetrics, DriveMetrics};

/// How each case of a sweep is solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SweepMethod {
    /// The closed-form cascade.
    ClosedForm,
    /// The FE boom by modal superposition (`Solver::Modal`, one-way).
    FeModal(FeRequest),
    /// The FE boom by the request's time integrator.
    Fe(FeRequest),
    /// The flexible multibody drive (issue 13).
    Drive(DriveSweep),
}

/// What one case gives, by method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CaseOutcome {
    /// The closed form or an FE method, with the elements per boom it used (FE only).
    Boom(CaseMetrics, Option<usize>),
    /// The drive.
    Drive(DriveMetrics),
}

impl CaseOutcome {
    /// The largest and smallest absolute tip displacement of the case (either tip), m.
    pub fn tip_range(&self) -> (f64, f64) {
        match self {
            CaseOutcome::Boom(m, _) => (m.tip_abs.max, m.tip_abs.min),
            CaseOutcome::Drive(d) => (
                d.tip_left_m[0].max(d.tip_right_m[0]),
                d.tip_left_m[1].min(d.tip_right_m[1]),
            ),
        }
    }
}

/// Buffers one worker reuses from case to case.
#[derive(Debug, Default)]
pub struct Scratch {
    time: Vec<f64>,
    tip_abs: Vec<f64>,
}

impl SweepMethod {
    /// The method's name as the CLI spells it.
    pub fn name(&self) -> &'static str {
        match self {
            SweepMethod::ClosedForm => "closed-form",
            SweepMethod::FeModal(_) => "fe-modal",
            SweepMethod::Fe(_) => "fe",
            SweepMethod::Drive(_) => "drive",
        }
    }

    /// The lists the method sweeps.
    pub fn family(&self) -> MethodFamily {
        match self {
            SweepMethod::ClosedForm => MethodFamily::ClosedForm,
            SweepMethod::FeModal(_) | SweepMethod::Fe(_) => MethodFamily::Fe,
            SweepMethod::Drive(_) => MethodFamily::Drive,
        }
    }

    /// Solves one case on the grid `k dt`, `k = 0..=steps` (`modes` cantilever modes for the
    /// closed form and the FE methods; the drive's booms take theirs from the case).
    pub fn solve_case(
        &self,
        case: &Case,
        modes: usize,
        dt: f64,
        steps: usize,
        scratch: &mut Scratch,
    ) -> Result<CaseOutcome, Error> {
        match self {
            SweepMethod::Drive(d) => Ok(CaseOutcome::Drive(solve_drive(case, d, dt, steps)?)),
            SweepMethod::ClosedForm => Ok(CaseOutcome::Boom(
                self.solve(case, modes, dt, steps, scratch)?,
                None,
            )),
            SweepMethod::FeModal(fe) | SweepMethod::Fe(fe) => Ok(CaseOutcome::Boom(
                self.solve(case, modes, dt, steps, scratch)?,
                Some(case.elements.unwrap_or(fe.elements)),
            )),
        }
    }

    /// The method and its settings as `key = value` lines (part of a sweep's identity).
    pub fn describe(&self) -> String {
        match self {
            SweepMethod::ClosedForm => format!("method = {}\n", self.name()),
            SweepMethod::FeModal(fe) | SweepMethod::Fe(fe) => {
                format!("method = {}\nfe = {fe:?}\n", self.name())
            }
            SweepMethod::Drive(d) => {
                format!("method = {}\nsubsteps = {}\n", self.name(), d.substeps)
            }
        }
    }

    /// Solves one case of the closed form or an FE method on the grid `k dt`,
    /// `k = 0..=steps`, with `modes` cantilever modes (the drive's metrics are another kind:
    /// [`SweepMethod::solve_case`]).
    pub fn solve(
        &self,
        case: &Case,
        modes: usize,
        dt: f64,
        steps: usize,
        scratch: &mut Scratch,
    ) -> Result<CaseMetrics, Error> {
        let fe = match self {
            SweepMethod::Drive(_) => {
                return Err(crate::error::InputError::invalid(
                    "sweep",
                    "method",
                    "drive",
                    "the drive's metrics are not the boom's: use SweepMethod::solve_case",
                )
                .into())
            }
            SweepMethod::ClosedForm => None,
            SweepMethod::FeModal(fe) | SweepMethod::Fe(fe) => Some(*fe),
        };
        let cascade = Cascade::new(CascadeParameters::from_model(&case.model, modes)?);
        let pulse = RectangularPulse {
            amplitude: case.pulse_force,
            duration: case.model.pulse_duration_at(case.speed),
        };
        match fe {
            None => Ok(closed_form_stepped(&cascade, &pulse, dt, steps, scratch)?),
            Some(mut fe) => {
                if let Some(n) = case.elements {
                    fe.elements = n;
                }
                if let SweepMethod::FeModal(_) = self {
                    fe.solver = Solver::Modal;
                }
                let excitation = Excitation::Pulse(pulse);
                let cf = match cascade.pulse_response_on_grid(&pulse, dt, steps)? {
                    Some(r) => r,
                    None => cascade.respond(&excitation, dt, steps, PulseEvaluation::Recursion)?,
                };
                let f = crate::fe::simulate::simulate(
                    &case.model,
                    &fe,
                    &excitation,
                    &cf,
                    dt,
                    steps,
                    modes,
                )?;
                Ok(metrics_of(&f.time, &f.tip_abs, &f.tip_rel))
            }
        }
    }
}

fn metrics_of(time: &[f64], tip_abs: &[f64], tip_rel: &[f64]) -> CaseMetrics {
    CaseMetrics {
        tip_abs: metrics::extrema(time, tip_abs),
        tip_rel: metrics::extrema(time, tip_rel),
        period_s: metrics::dominant_period(time, tip_abs),
        settling_time_s: metrics::settling_time(time, tip_abs, metrics::SETTLING_FRACTION),
    }
}

/// The structured exact recursion of the pulse ([`Cascade::pulse_stepper`]: an edge on the
/// grid, or inside a step split exactly), keeping the absolute tip history only (reused
/// buffer) and the relative tip's extremes on the fly. On the grid the same operations as
/// [`Cascade::pulse_response_on_grid`], so the same numbers.
fn closed_form_stepped(
    cascade: &Cascade,
    pulse: &RectangularPulse,
    dt: f64,
    steps: usize,
    scratch: &mut Scratch,
) -> Result<CaseMetrics, NumericalError> {
    let n = steps + 1;
    if scratch.time.len() != n || scratch.time.get(1) != Some(&crate::grid::sample_time(dt, 1)) {
        scratch.time.clear();
        scratch
            .time
            .extend((0..n).map(|k| crate::grid::sample_time(dt, k)));
    }
    // the pulse's edge on the grid or inside a step (split exactly: one exponential a case)
    let mut pulse_stepper = cascade.pulse_stepper(pulse, dt);
    let tip_abs = &mut scratch.tip_abs;
    tip_abs.clear();
    tip_abs.reserve(n);
    let stepper = pulse_stepper.state();
    let w0 = stepper.tip_rel();
    tip_abs.push(stepper.root_displacement() + w0);
    let mut rel = Extrema {
        max: w0,
        t_max: 0.0,
        min: w0,
        t_min: 0.0,
    };
    for k in 0..steps {
        pulse_stepper.step();
        let stepper = pulse_stepper.state();
        let w = stepper.tip_rel();
        let a = stepper.root_displacement() + w;
        if !a.is_finite() {
            return Err(NumericalError::Diverged {
                time: crate::grid::sample_time(dt, k + 1),
                step: k + 1,
                detail: "non-finite tip displacement".into(),
            });
        }
        tip_abs.push(a);
        if w > rel.max {
            rel.max = w;
            rel.t_max = scratch.time[k + 1];
        }
        if w < rel.min {
            rel.min = w;
            rel.t_min = scratch.time[k + 1];
        }
    }
    let time = &scratch.time[..];
    Ok(CaseMetrics {
        tip_abs: metrics::extrema(time, tip_abs),
        tip_rel: rel,
        period_s: metrics::dominant_period(time, tip_abs),
        settling_time_s: metrics::settling_time(time, tip_abs, metrics::SETTLING_FRACTION),
    })
}
