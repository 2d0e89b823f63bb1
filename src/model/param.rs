//! A model-file number that may carry the reason it is an assumption.
//!
//! The seed paper leaves several quantities unreported (the boom's fixed-end mass, the wheel
//! geometry, ...). A model file must say so where the value stands:
//!
//! ```toml
//! fixed_end_mass_kg = { value = 100.0, assumed = "not reported by the paper; ..." }
//! ```
//!
//! A bare number is a value taken from a source (the paper's tables, a measurement).

use serde::{Deserialize, Serialize};

/// A number from a model file, plain or flagged as an assumption.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Param {
    /// A value taken from a source.
    Given(f64),
    /// A value assumed by the model author, with the reason.
    Assumed {
        /// The assumed value, in the unit the key names.
        value: f64,
        /// Why this value was chosen and why it had to be assumed.
        assumed: String,
    },
}

impl Param {
    /// The number, whether given or assumed.
    pub fn value(&self) -> f64 {
        match self {
            Param::Given(v) => *v,
            Param::Assumed { value, .. } => *value,
        }
    }

    /// The reason, when the value is an assumption.
    pub fn assumption(&self) -> Option<&str> {
        match self {
            Param::Given(_) => None,
            Param::Assumed { assumed, .. } => Some(assumed),
        }
    }
}

impl From<f64> for Param {
    fn from(v: f64) -> Self {
        Param::Given(v)
    }
}
