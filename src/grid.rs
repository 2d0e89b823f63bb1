//! The output time grid `t_k = k dt`, k = 0..=steps: the one place that turns a duration into
//! a step count and caps the number of samples.
//!
//! `steps = max(1, ceil(duration / dt - 1e-9))`: the grid covers the duration; the `1e-9`
//! keeps a duration that is a whole number of steps (up to rounding of the division) from
//! getting one step more.

use crate::error::InputError;

/// Largest number of output samples accepted (keeps a mistyped dt from filling the disk).
pub const MAX_SAMPLES: usize = 50_000_000;

/// Memory a command-line run may take, bytes (2 GiB): requests whose histories would need
/// more are refused before they start, naming the memory they would need.
pub const MEMORY_BUDGET_BYTES: u64 = 2 << 30;

/// Fraction of a step by which `duration / dt` may exceed a whole number and still count as it.
const WHOLE_STEP_SLACK: f64 = 1e-9;

/// A uniform time grid `t_k = k dt`, k = 0..=steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeGrid {
    /// Step, s.
    pub dt: f64,
    /// Number of steps (the grid has `steps + 1` samples).
    pub steps: usize,
}

impl TimeGrid {
    /// The grid of step `dt` (s) covering `duration` (s).
    pub fn covering(dt: f64, duration: f64) -> Self {
        Self {
            dt,
            steps: (duration / dt - WHOLE_STEP_SLACK).ceil().max(1.0) as usize,
        }
    }

    /// Last sample time `steps dt`, s.
    pub fn end_time(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// Checks that `duration / dt` stays within [`MAX_SAMPLES`]; the error names `source` and
    /// the step's parameter `dt_name`.
    pub fn check_samples(
        source: &str,
        dt_name: &str,
        dt: f64,
        duration: f64,
    ) -> Result<(), InputError> {
        if duration / dt > MAX_SAMPLES as f64 {
            return Err(InputError::invalid(
                source,
                dt_name,
                dt,
                format!("duration / dt must not exceed {MAX_SAMPLES} samples"),
            ));
        }
        Ok(())
    }
}
