//! Pearson correlation coefficient of two series sampled at the same times, the paper's
//! agreement measure between model and test (sec. 3.1, "correlation coefficient" 0.917):
//!
//! `r = sum (a_k - mean a)(b_k - mean b) / sqrt(sum (a_k - mean a)^2 sum (b_k - mean b)^2)`,
//!
//! dimensionless, in [-1, 1]; 1 for `b = alpha a + beta` with `alpha > 0`.

use super::error::MetricsError;

/// Pearson correlation of `a` (simulated) and `b` (measured), equal lengths, at least two
/// samples, neither constant.
pub fn pearson_correlation(a: &[f64], b: &[f64]) -> Result<f64, MetricsError> {
    super::series::check_paired(a, b, 2)?;
    let n = a.len() as f64;
    let mean_a = a.iter().sum::<f64>() / n;
    let mean_b = b.iter().sum::<f64>() / n;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (&x, &y) in a.iter().zip(b) {
        let (da, db) = (x - mean_a, y - mean_b);
        sab += da * db;
        saa += da * da;
        sbb += db * db;
    }
    if saa == 0.0 {
        return Err(MetricsError::Constant { which: "simulated" });
    }
    if sbb == 0.0 {
        return Err(MetricsError::Constant { which: "measured" });
    }
    Ok((sab / (saa.sqrt() * sbb.sqrt())).clamp(-1.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand arithmetic on a few small numbers; only rounding separates the two.
    const EXACT: f64 = 1e-14;

    #[test]
    fn matches_hand_computation() {
        // a = 1,2,3,4 (mean 2.5), b = 2,1,4,3 (mean 2.5):
        // deviations a: -1.5,-0.5,0.5,1.5; b: -0.5,-1.5,1.5,0.5
        // sum ab = 0.75 + 0.75 + 0.75 + 0.75 = 3; sum a^2 = sum b^2 = 5 -> r = 0.6
        let r = pearson_correlation(&[1.0, 2.0, 3.0, 4.0], &[2.0, 1.0, 4.0, 3.0]).unwrap();
        assert!((r - 0.6).abs() < EXACT, "{r}");
    }

    #[test]
    fn affine_images_correlate_fully() {
        let a = [0.3, -1.2, 2.5, 0.0, 0.7];
        let b: Vec<f64> = a.iter().map(|v| 3.0 * v - 2.0).collect();
        let c: Vec<f64> = a.iter().map(|v| -0.5 * v + 1.0).collect();
        assert!((pearson_correlation(&a, &b).unwrap() - 1.0).abs() < EXACT);
        assert!((pearson_correlation(&a, &c).unwrap() + 1.0).abs() < EXACT);
    }

    #[test]
    fn constant_series_is_an_error() {
        let e = pearson_correlation(&[1.0, 2.0, 3.0], &[4.0, 4.0, 4.0]).unwrap_err();
        assert_eq!(e, MetricsError::Constant { which: "measured" });
        assert!(pearson_correlation(&[1.0], &[1.0]).is_err());
        assert!(pearson_correlation(&[1.0, 2.0], &[1.0]).is_err());
    }
}
