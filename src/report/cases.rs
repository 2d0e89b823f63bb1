//! Running one validation case: a model at a speed, by each method that applies, through the
//! same library call as `boomdyn run`.

use crate::closed_form::{Cascade, CascadeParameters, CascadeResponse, PulseEvaluation};
use crate::error::{Error, InputError};
use crate::excitation::{Excitation, RectangularPulse};
use crate::fe::{Coupling, DampingModel, FeRequest, FeResponse, Solver};
use crate::metrics;
use crate::model::{ForwardSpeed, Model};
use crate::run::{self, ExcitationRequest, Method, RapierInput, RunRequest, RunResult};

/// Output step of the validation runs, s (the model default).
pub const DT: f64 = 1e-3;
/// Duration of the validation runs, s (the paper plots the first 5 s).
pub const DURATION: f64 = 5.0;
/// Steps on the grid.
pub const STEPS: usize = 5000;
/// Modes of the converged closed-form series (the paper keeps 1).
pub const MANY_MODES: usize = 10;

/// What drives a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drive {
    /// The paper's pulse.
    Pulse,
    /// The rapier chassis crossing the obstacle (road-equivalent axle force).
    Rapier,
    /// The paper's eq. (6) reading: the pulse plus the block's height on the axle for
    /// `0 <= t < t0` (closed form only).
    PaperY0,
}

impl Drive {
    /// The run request's excitation for this drive.
    pub fn excitation(self) -> ExcitationRequest {
        match self {
            Drive::Pulse => ExcitationRequest::Pulse { force: None },
            Drive::Rapier => ExcitationRequest::Rapier {
                input: RapierInput::RoadEquivalent,
            },
            Drive::PaperY0 => ExcitationRequest::PaperY0,
        }
    }
}

/// The closed-form response of one case with `modes` modes, as `boomdyn run`, on the
/// report's grid.
pub fn closed_form_case(
    model: &Model,
    speed: f64,
    drive: Drive,
    modes: usize,
) -> Result<CascadeResponse, Error> {
    let mut request = RunRequest::defaults(model)?;
    request.speed = forward(speed)?;
    request.modes = modes;
    request.dt = DT;
    request.duration = DURATION;
    request.excitation = drive.excitation();
    Ok(run::run(model, &request)?.closed_form)
}

/// A report speed (m/s) as the library's validated [`ForwardSpeed`].
pub fn forward(speed_m_s: f64) -> Result<ForwardSpeed, InputError> {
    ForwardSpeed::from_m_per_s("report", "speed", speed_m_s)
}

/// The paper's pulse for a model at a speed (m/s).
pub fn paper_pulse(model: &Model, speed: f64) -> Result<Excitation, Error> {
    Ok(Excitation::Pulse(RectangularPulse {
        amplitude: model.pulse_force_at(forward(speed)?)?,
        duration: model.pulse_duration_at(forward(speed)?),
    }))
}

/// The closed-form response with `modes` modes (exact recursion on the pulse).
pub fn closed_form(
    model: &Model,
    excitation: &Excitation,
    modes: usize,
) -> Result<CascadeResponse, Error> {
    let cascade = Cascade::new(CascadeParameters::from_model(model, modes)?);
    Ok(cascade.respond(excitation, DT, STEPS, PulseEvaluation::Recursion)?)
}

/// The FE set-up of the report: 40 consistent elements, Newmark, one-way, Rayleigh at modes 1
/// and 2 (the `boomdyn run` defaults), with the given overrides.
pub fn fe_request(solver: Solver, coupling: Coupling, damping: DampingModel) -> FeRequest {
    FeRequest {
        solver,
        coupling,
        damping,
        ..FeRequest::default()
    }
}

/// Runs closed form (`modes`) and FE (`fe`) on one case, as `boomdyn run --method both`, on
/// the report's grid.
pub fn run_both(
    model: &Model,
    speed: f64,
    drive: Drive,
    modes: usize,
    fe: FeRequest,
) -> Result<(CascadeResponse, FeResponse), Error> {
    run_both_at(model, speed, drive, modes, fe, DT)
}

/// [`run_both`] with output (and Newmark) step `dt` (s), over [`DURATION`].
pub fn run_both_at(
    model: &Model,
    speed: f64,
    drive: Drive,
    modes: usize,
    fe: FeRequest,
    dt: f64,
) -> Result<(CascadeResponse, FeResponse), Error> {
    let mut request = RunRequest::defaults(model)?;
    request.speed = forward(speed)?;
    request.modes = modes;
    request.dt = dt;
    request.duration = DURATION;
    request.method = Method::Both;
    request.fe = fe;
    request.excitation = drive.excitation();
    let RunResult {
        closed_form, fe, ..
    } = run::run(model, &request)?;
    Ok((closed_form, fe.expect("Method::Both solves the FE model")))
}

/// Peaks and timing of a tip history, as the report tabulates them.
#[derive(Debug, Clone, Copy)]
pub struct TipMetrics {
    /// Largest upward displacement, m, and its time, s.
    pub up: (f64, f64),
    /// Largest downward displacement, m (negative), and its time, s.
    pub down: (f64, f64),
    /// Dominant period, s.
    pub period: Option<f64>,
    /// Settling time to 5 % of the peak, s.
    pub settling: Option<f64>,
}

impl TipMetrics {
    /// Metrics of `x(t)`.
    pub fn of(t: &[f64], x: &[f64]) -> Self {
        let e = metrics::extrema(t, x);
        Self {
            up: (e.max, e.t_max),
            down: (e.min, e.t_min),
            period: metrics::dominant_period(t, x),
            settling: metrics::settling_time(t, x, metrics::SETTLING_FRACTION),
        }
    }
}

/// A model with one field changed: `edit` receives the validated model.
pub fn variant(base: &Model, edit: impl FnOnce(&mut Model)) -> Model {
    let mut m = base.clone();
    edit(&mut m);
    m
}
