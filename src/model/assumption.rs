//! A model value the paper does not report, with the reason the file gives for it.

use serde::Serialize;

/// An assumed value and its reason, as flagged in the model file.
#[derive(Debug, Clone, Serialize)]
pub struct Assumption {
    /// Dotted key, e.g. `suspension.fixed_end_mass_kg`.
    pub field: String,
    /// Value in the unit of the key.
    pub value: f64,
    /// Reason given in the file.
    pub reason: String,
}
