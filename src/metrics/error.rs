//! Why a metric could not be computed from the series it was given.
//!
//! The metrics work on plain slices and do not know where the data came from; a caller that
//! read the data from a file turns a [`MetricsError`] into a crate [`Error`] naming that file
//! and column with [`MetricsError::into_error`]. Everything except a fit that fails to
//! converge is a property of the data (bad input, exit code 2 in the binary).

use std::path::Path;

use crate::error::{Error, InputError, NumericalError};

/// A metric that cannot be computed from its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MetricsError {
    /// Two series that must be sampled together have different lengths.
    #[error("series lengths differ ({left} and {right} samples)")]
    LengthMismatch {
        /// Length of the first series.
        left: usize,
        /// Length of the second series.
        right: usize,
    },
    /// Not enough samples.
    #[error("{found} samples, at least {required} are needed")]
    TooFewSamples {
        /// Samples given.
        found: usize,
        /// Samples needed.
        required: usize,
    },
    /// A series does not vary, so a correlation or a normalisation is undefined.
    #[error("the {which} series is constant (zero variance or zero peak)")]
    Constant {
        /// Which series (`simulated` or `measured`; `reference` or `candidate`).
        which: &'static str,
    },
    /// The measured record never goes above (or below) zero, so the relative error of that
    /// extreme is undefined, and neither extreme is usable.
    #[error("the measured series has no non-zero extreme value to relate the error to")]
    NoExtremeValue,
    /// The time windows of two records do not overlap in at least two grid samples.
    #[error(
        "the records do not overlap: simulated {sim_start} .. {sim_end} s, measured \
         {measured_start} .. {measured_end} s (at least 2 common grid samples are needed)"
    )]
    NoOverlap {
        /// Start of the simulated grid, s.
        sim_start: f64,
        /// End of the simulated grid, s.
        sim_end: f64,
        /// First measured time, s.
        measured_start: f64,
        /// Last measured time, s.
        measured_end: f64,
    },
    /// A non-finite sample.
    #[error("sample {index} is not a finite number")]
    NonFinite {
        /// Sample index (0-based).
        index: usize,
    },
    /// Time does not strictly increase.
    #[error("sample {index}: time does not increase (times must be strictly increasing)")]
    NonIncreasingTime {
        /// Sample index (0-based).
        index: usize,
    },
    /// Too few clear oscillations to identify damping.
    #[error(
        "{found} alternating peaks/valleys above the prominence threshold {min_prominence:.4e} \
         (noise std {noise_std:.2e}); damping identification needs at least {required} \
         ({cycles} oscillations)",
        cycles = (*required as f64 - 1.0) / 2.0
    )]
    TooFewOscillations {
        /// Usable extrema found.
        found: usize,
        /// Extrema needed.
        required: usize,
        /// Prominence threshold used, in the record's unit.
        min_prominence: f64,
        /// Estimated noise standard deviation, in the record's unit.
        noise_std: f64,
    },
    /// The record's oscillation grows instead of decaying.
    #[error("the oscillation does not decay (identified decay rate {decay_rate:.4e} 1/s <= 0)")]
    NotDecaying {
        /// Identified decay rate z w, 1/s.
        decay_rate: f64,
    },
    /// The least-squares fit did not converge.
    #[error("damped-sinusoid fit did not converge after {iterations} iterations: {detail}")]
    FitNoConvergence {
        /// Iterations run.
        iterations: usize,
        /// What went wrong.
        detail: String,
    },
}

impl MetricsError {
    /// Whether this is a property of the input data (as opposed to a solver failure).
    pub fn is_input(&self) -> bool {
        !matches!(self, MetricsError::FitNoConvergence { .. })
    }

    /// The crate error for data read from `file`, column `column`: an [`InputError`] naming
    /// the file, the column and the rule, or a [`NumericalError`] for a failed fit.
    pub fn into_error(self, file: &Path, column: &str) -> Error {
        match self {
            MetricsError::FitNoConvergence { iterations, detail } => {
                Error::Numerical(NumericalError::NoConvergence {
                    what: format!(
                        "damped-sinusoid fit of {} (column `{column}`)",
                        file.display()
                    ),
                    detail: format!("after {iterations} iterations: {detail}"),
                })
            }
            other => Error::Input(InputError::Invalid {
                source_name: file.display().to_string(),
                field: column.to_string(),
                value: "(whole record)".to_string(),
                rule: other.to_string(),
            }),
        }
    }
}
