//! Largest pointwise difference relative to the measured peak, a sample-by-sample error that
//! the extreme-value error ([`super::max_relative_error`]) cannot see (a phase lag, a wrong
//! period):
//!
//! `max_k |a_k - b_k| / max_k |b_k|`, with `a` simulated and `b` measured on one time grid.

use super::error::MetricsError;

/// `max|a - b| / max|b|` for `a` simulated and `b` measured (same grid, `b` not all zero).
pub fn max_abs_diff_over_peak(simulated: &[f64], measured: &[f64]) -> Result<f64, MetricsError> {
    super::series::check_paired(simulated, measured, 1)?;
    let peak = measured.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if peak == 0.0 {
        return Err(MetricsError::Constant { which: "measured" });
    }
    let diff = simulated
        .iter()
        .zip(measured)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    Ok(diff / peak)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand arithmetic on a few decimals; only rounding separates the two.
    const EXACT: f64 = 1e-12;

    #[test]
    fn matches_hand_computation() {
        // |a - b| = 0.1, 0.3, 0.05 -> 0.3; max|b| = 0.6 -> 0.5
        let r = max_abs_diff_over_peak(&[0.1, 0.3, -0.55], &[0.0, 0.6, -0.5]).unwrap();
        assert!((r - 0.5).abs() < EXACT, "{r}");
    }

    #[test]
    fn zero_measured_is_an_error() {
        assert!(max_abs_diff_over_peak(&[1.0], &[0.0]).is_err());
    }
}
