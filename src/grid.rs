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

    /// Time of sample `k`, s: `k dt`, rounded to the grid's decimal step when `dt` is the
    /// reciprocal of a whole number `n` (0.001, 0.0005, 0.02): then `k / n`, the correctly
    /// rounded quotient, so that sample 469 at 1 ms is written `0.469`, not the
    /// `0.46900000000000003` of `469 * 0.001`.
    pub fn time(&self, k: usize) -> f64 {
        sample_time(self.dt, k)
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

/// How close `n dt` must be to 1 for `dt` to count as `1 / n` (a few roundings of a decimal).
const RECIPROCAL_SLACK: f64 = 1e-12;

/// [`TimeGrid::time`] for a step `dt` (s) and sample index `k`.
pub fn sample_time(dt: f64, k: usize) -> f64 {
    let n = (1.0 / dt).round();
    if n >= 1.0 && (n * dt - 1.0).abs() < RECIPROCAL_SLACK {
        k as f64 / n
    } else {
        k as f64 * dt
    }
}
