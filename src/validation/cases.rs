//! Running one validation case: a model at a speed, by each method that applies.

use crate::closed_form::{Cascade, CascadeParameters, CascadeResponse, PulseEvaluation};
use crate::error::Error;
use crate::excitation::{Excitation, RectangularPulse};
use crate::metrics;
use crate::model::Model;

/// Output step of the validation runs, s (the model default).
pub const DT: f64 = 1e-3;
/// Duration of the validation runs, s (the paper plots the first 5 s).
pub const DURATION: f64 = 5.0;
/// Steps on the grid.
pub const STEPS: usize = 5000;
/// Modes of the converged closed-form series (the paper keeps 1).
pub const MANY_MODES: usize = 10;

/// The paper's pulse for a model at a speed (m/s).
pub fn paper_pulse(model: &Model, speed: f64) -> Result<Excitation, Error> {
    Ok(Excitation::Pulse(RectangularPulse {
        amplitude: model.pulse_force_at(speed)?,
        duration: model.pulse_duration_at(speed),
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
