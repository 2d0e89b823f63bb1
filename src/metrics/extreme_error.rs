//! The paper's "maximum relative error" (sec. 3.1, 12.16 %): the relative error of the
//! extreme values of the simulated response against the measured one.
//!
//! Reading of the paper: sec. 3.1 reports the largest model-test gap at 8 km/h as an
//! upward error of 0.0618 m and a downward error of 0.0238 m, and the abstract a maximum
//! relative error of 12.16 %. The errors are differences of extreme values (the upward peak
//! and the downward peak), not of samples: 0.0618 m / 0.1216 = 0.508 m would be the measured
//! upward peak at 8 km/h, consistent with the 0.628 m at 4 km/h and the fall of amplitude
//! with speed, while 0.0238 m over the ~0.537 m downward peak is only 4.4 %. So
//!
//! - upward:   `e_up   = |max(sim) - max(meas)| / |max(meas)|`,
//! - downward: `e_down = |min(sim) - min(meas)| / |min(meas)|`,
//! - maximum relative error `= max(e_up, e_down)`.
//!
//! An extreme is used only if the measured record goes to that side of zero (a measured
//! maximum > 0 for upward, a minimum < 0 for downward), since the displacement is measured
//! from static equilibrium. Both series must be on the same time grid (see
//! [`super::align_onto_grid`]).

use serde::Serialize;

use super::error::MetricsError;

/// Errors of the extreme values of a simulated series against a measured one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ExtremeValueError {
    /// Largest simulated value (upward peak), in the series' unit (m for the tip).
    pub simulated_max: f64,
    /// Largest measured value.
    pub measured_max: f64,
    /// Smallest simulated value (downward peak).
    pub simulated_min: f64,
    /// Smallest measured value.
    pub measured_min: f64,
    /// `|max(sim) - max(meas)|`, the paper's "upward error" (m for the tip).
    pub error_up: f64,
    /// `|min(sim) - min(meas)|`, the paper's "downward error".
    pub error_down: f64,
    /// `error_up / |max(meas)|`; `None` if the measured maximum is not above zero.
    pub relative_error_up: Option<f64>,
    /// `error_down / |min(meas)|`; `None` if the measured minimum is not below zero.
    pub relative_error_down: Option<f64>,
    /// The larger of the two relative errors: the paper's maximum relative error.
    pub max_relative_error: f64,
}

/// Extreme-value errors of `simulated` against `measured` (same grid, non-empty).
pub fn extreme_value_error(
    simulated: &[f64],
    measured: &[f64],
) -> Result<ExtremeValueError, MetricsError> {
    super::series::check_paired(simulated, measured, 1)?;
    let max_of = |x: &[f64]| x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min_of = |x: &[f64]| x.iter().copied().fold(f64::INFINITY, f64::min);
    let (simulated_max, simulated_min) = (max_of(simulated), min_of(simulated));
    let (measured_max, measured_min) = (max_of(measured), min_of(measured));
    let error_up = (simulated_max - measured_max).abs();
    let error_down = (simulated_min - measured_min).abs();
    let relative_error_up = (measured_max > 0.0).then(|| error_up / measured_max);
    let relative_error_down = (measured_min < 0.0).then(|| error_down / -measured_min);
    let max_relative_error = match (relative_error_up, relative_error_down) {
        (Some(u), Some(d)) => u.max(d),
        (Some(u), None) => u,
        (None, Some(d)) => d,
        (None, None) => return Err(MetricsError::NoExtremeValue),
    };
    Ok(ExtremeValueError {
        simulated_max,
        measured_max,
        simulated_min,
        measured_min,
        error_up,
        error_down,
        relative_error_up,
        relative_error_down,
        max_relative_error,
    })
}

/// The paper's maximum relative error of `simulated` against `measured`: see the module doc.
pub fn max_relative_error(simulated: &[f64], measured: &[f64]) -> Result<f64, MetricsError> {
    extreme_value_error(simulated, measured).map(|e| e.max_relative_error)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand arithmetic on a few decimals; only rounding separates the two.
    const EXACT: f64 = 1e-12;

    #[test]
    fn matches_hand_computation() {
        // sim: max 0.638, min -0.550; meas: max 0.628, min -0.500
        // up: 0.010 / 0.628 = 0.0159236; down: 0.050 / 0.500 = 0.1 -> max 0.1
        let sim = [0.0, 0.638, -0.550, 0.2];
        let meas = [0.0, 0.600, -0.500, 0.628];
        let e = extreme_value_error(&sim, &meas).unwrap();
        assert!((e.error_up - 0.010).abs() < EXACT);
        assert!((e.error_down - 0.050).abs() < EXACT);
        assert!((e.relative_error_up.unwrap() - 0.010 / 0.628).abs() < EXACT);
        assert!((e.relative_error_down.unwrap() - 0.1).abs() < EXACT);
        assert!((e.max_relative_error - 0.1).abs() < EXACT);
    }

    #[test]
    fn paper_figures_read_as_extreme_value_errors() {
        // The paper's 8 km/h gap: 0.0618 m up over a measured up-peak u gives 12.16 % when
        // u = 0.0618 / 0.1216; the down error 0.0238 m over 0.537 m is the smaller one.
        let up = 0.0618 / 0.1216;
        let sim = [up + 0.0618, -0.537 + 0.0238];
        let meas = [up, -0.537];
        let r = max_relative_error(&sim, &meas).unwrap();
        assert!((r - 0.1216).abs() < EXACT, "{r}");
    }

    #[test]
    fn one_sided_record_uses_its_side_only() {
        let e = extreme_value_error(&[0.0, 1.1], &[0.0, 1.0]).unwrap();
        assert_eq!(e.relative_error_down, None);
        assert!((e.max_relative_error - 0.1).abs() < EXACT);
        assert_eq!(
            extreme_value_error(&[1.0, 2.0], &[0.0, 0.0]).unwrap_err(),
            MetricsError::NoExtremeValue
        );
    }
}
