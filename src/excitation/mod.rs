//! Excitations: what drives the cascade.
//!
//! Either a force on the front axle (the paper's pulse, a sampled record, or the rigid-body
//! chassis' tyre force) driving all three stages, or a measured vertical acceleration of the
//! boom root driving the boom stage alone.

mod pulse;
mod record;

pub use pulse::RectangularPulse;
pub use record::{
    PiecewiseLinear, RecordCursor, RecordError, RecordStart, RECORD_FILE_LIMIT_BYTES,
};

use serde::Serialize;

/// What drives the model.
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Excitation {
    /// The paper's rectangular pulse on the front axle, N.
    Pulse(RectangularPulse),
    /// A sampled front-axle force, N, linear between samples.
    Force(PiecewiseLinear),
    /// A sampled vertical acceleration of the boom root, m/s^2, linear between samples.
    BaseAcceleration(PiecewiseLinear),
}

impl Excitation {
    /// The input value at `t` (N for forces, m/s^2 for base acceleration).
    pub fn value(&self, t: f64) -> f64 {
        match self {
            Excitation::Pulse(p) => p.value(t),
            Excitation::Force(r) | Excitation::BaseAcceleration(r) => r.value(t),
        }
    }

    /// True when the input is the root acceleration (boom stage only).
    pub fn is_base_motion(&self) -> bool {
        matches!(self, Excitation::BaseAcceleration(_))
    }
}
