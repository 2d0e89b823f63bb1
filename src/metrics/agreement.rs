//! Agreement of two simulated time histories on the same grid (a candidate against a
//! reference), as reported in `summary.json` under `comparison`:
//!
//! - correlation: Pearson's `r = cov(x, y) / (sd(x) sd(y))`;
//! - max abs difference over peak: `max_k |y_k - x_k| / max_k |x_k|`;
//! - peak relative error: `(max_k |y_k| - max_k |x_k|) / max_k |x_k|`.

use serde::Serialize;

/// How well a candidate history matches a reference.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Agreement {
    /// Pearson correlation, dimensionless.
    pub correlation: f64,
    /// Largest absolute difference over the reference's peak |x|.
    pub max_abs_diff_over_peak: f64,
    /// Relative error of the peak |x|.
    pub peak_rel_error: f64,
}

/// Compares `candidate` with `reference`.
pub fn agreement(reference: &[f64], candidate: &[f64]) -> Agreement {
    assert_eq!(reference.len(), candidate.len());
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let p = peak(reference);
    let diff = reference
        .iter()
        .zip(candidate)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    Agreement {
        // two simulated responses: neither is constant, so the metric cannot fail
        correlation: super::pearson_correlation(candidate, reference)
            .expect("responses of equal length, not constant"),
        max_abs_diff_over_peak: diff / p,
        peak_rel_error: (peak(candidate) - p) / p,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_and_scaled_series() {
        let x: Vec<f64> = (0..100).map(|k| (k as f64 * 0.1).sin()).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.1 * v).collect();
        let c = agreement(&x, &y);
        assert!((c.correlation - 1.0).abs() < 1e-12);
        assert!((c.peak_rel_error - 0.1).abs() < 1e-12);
        assert!((c.max_abs_diff_over_peak - 0.1).abs() < 1e-12);
    }
}
