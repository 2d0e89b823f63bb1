//! Agreement of two time histories on the same grid (a candidate against a reference):
//!
//! - correlation: Pearson's `r = cov(x, y) / (sd(x) sd(y))`;
//! - max abs difference over peak: `max_k |y_k - x_k| / max_k |x_k|`;
//! - peak relative error: `(max_k |y_k| - max_k |x_k|) / max_k |x_k|`.

use serde::Serialize;

/// How well a candidate history matches a reference.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparison {
    /// Pearson correlation, dimensionless.
    pub correlation: f64,
    /// Largest absolute difference over the reference's peak |x|.
    pub max_abs_diff_over_peak: f64,
    /// Relative error of the peak |x|.
    pub peak_rel_error: f64,
}

/// Pearson correlation of two equally long, non-constant series.
pub fn correlation(x: &[f64], y: &[f64]) -> f64 {
    assert_eq!(x.len(), y.len());
    let n = x.len() as f64;
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        let (da, db) = (a - mx, b - my);
        sxy += da * db;
        sxx += da * da;
        syy += db * db;
    }
    sxy / (sxx * syy).sqrt()
}

/// Compares `candidate` with `reference`.
pub fn compare(reference: &[f64], candidate: &[f64]) -> Comparison {
    assert_eq!(reference.len(), candidate.len());
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let p = peak(reference);
    let diff = reference
        .iter()
        .zip(candidate)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    Comparison {
        correlation: correlation(reference, candidate),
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
        let c = compare(&x, &y);
        assert!((c.correlation - 1.0).abs() < 1e-12);
        assert!((c.peak_rel_error - 0.1).abs() < 1e-12);
        assert!((c.max_abs_diff_over_peak - 0.1).abs() < 1e-12);
    }
}
