//! Agreement of two simulated time histories on the same grid (a candidate against a
//! reference), as reported in `summary.json` under `comparison`:
//!
//! - correlation: Pearson's `r = cov(x, y) / (sd(x) sd(y))`;
//! - max abs difference over peak: `max_k |y_k - x_k| / max_k |x_k|`;
//! - peak relative error: `(max_k |y_k| - max_k |x_k|) / max_k |x_k|`.
//!
//! A constant response is a valid result (a zero force, a record outside the simulated
//! window), but some measures are then undefined: the correlation when either series has
//! zero variance, both ratios when the reference's peak `max_k |x_k|` is zero.
//! [`response_agreement`] reports such a measure as `None` (serialised as `null`);
//! [`agreement`] is the strict form, for two responses expected to vary, and returns
//! [`MetricsError::Constant`] naming the constant series instead. Neither panics.

use serde::Serialize;

use super::error::MetricsError;

/// How well a candidate history matches a reference (both known to vary).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Agreement {
    /// Pearson correlation, dimensionless.
    pub correlation: f64,
    /// Largest absolute difference over the reference's peak |x|.
    pub max_abs_diff_over_peak: f64,
    /// Relative error of the peak |x|.
    pub peak_rel_error: f64,
}

/// How well a candidate history matches a reference; a measure the two series do not define
/// is `None` (`null` in JSON).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponseAgreement {
    /// Pearson correlation, dimensionless; `None` if either series is constant.
    pub correlation: Option<f64>,
    /// Largest absolute difference over the reference's peak |x|; `None` if that peak is 0.
    pub max_abs_diff_over_peak: Option<f64>,
    /// Relative error of the peak |x|; `None` if the reference's peak is 0.
    pub peak_rel_error: Option<f64>,
}

/// Compares `candidate` with `reference` (same grid); an undefined measure is `None`. The
/// only error is a length mismatch.
pub fn response_agreement(
    reference: &[f64],
    candidate: &[f64],
) -> Result<ResponseAgreement, MetricsError> {
    super::series::check_paired(reference, candidate, 0)?;
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let p = peak(reference);
    let diff = reference
        .iter()
        .zip(candidate)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let defined = p > 0.0;
    Ok(ResponseAgreement {
        correlation: super::pearson_correlation(candidate, reference).ok(),
        max_abs_diff_over_peak: defined.then(|| diff / p),
        peak_rel_error: defined.then(|| (peak(candidate) - p) / p),
    })
}

/// Compares `candidate` with `reference`, two responses of equal length expected to vary.
///
/// # Errors
/// [`MetricsError::LengthMismatch`] if the lengths differ; [`MetricsError::Constant`] if a
/// measure is undefined: the reference is constant, or all zero (`which = "reference"`), or
/// the candidate is constant (`which = "candidate"`). Use [`response_agreement`] to keep the
/// defined measures of such a pair.
pub fn agreement(reference: &[f64], candidate: &[f64]) -> Result<Agreement, MetricsError> {
    let a = response_agreement(reference, candidate)?;
    match (a.correlation, a.max_abs_diff_over_peak, a.peak_rel_error) {
        (Some(correlation), Some(max_abs_diff_over_peak), Some(peak_rel_error)) => Ok(Agreement {
            correlation,
            max_abs_diff_over_peak,
            peak_rel_error,
        }),
        (_, None, _) | (_, _, None) => Err(MetricsError::Constant { which: "reference" }),
        (None, ..) => {
            // both ratios are defined, so the reference has a non-zero peak
            let constant = |v: &[f64]| v.iter().all(|x| *x == v[0]);
            Err(MetricsError::Constant {
                which: if constant(reference) {
                    "reference"
                } else {
                    "candidate"
                },
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Scaling by 1.1 is exact up to rounding of a few operations per sample.
    const EXACT: f64 = 1e-12;

    #[test]
    fn identical_and_scaled_series() {
        let x: Vec<f64> = (0..100).map(|k| (k as f64 * 0.1).sin()).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.1 * v).collect();
        let c = agreement(&x, &y).unwrap();
        assert!((c.correlation - 1.0).abs() < EXACT);
        assert!((c.peak_rel_error - 0.1).abs() < EXACT);
        assert!((c.max_abs_diff_over_peak - 0.1).abs() < EXACT);
    }

    #[test]
    fn constant_series_leave_undefined_measures_out() {
        let zero = [0.0; 50];
        let a = response_agreement(&zero, &zero).unwrap();
        assert_eq!(
            a,
            ResponseAgreement {
                correlation: None,
                max_abs_diff_over_peak: None,
                peak_rel_error: None,
            }
        );
        // a constant, non-zero reference: the ratios are defined, the correlation is not
        let x: Vec<f64> = (0..50).map(|k| (k as f64 * 0.3).sin()).collect();
        let a = response_agreement(&[2.0; 50], &x).unwrap();
        assert_eq!(a.correlation, None);
        assert!(a.max_abs_diff_over_peak.is_some() && a.peak_rel_error.is_some());
        let json = serde_json::to_string(&response_agreement(&zero, &x).unwrap()).unwrap();
        assert!(json.contains("\"correlation\":null"), "{json}");
        assert!(response_agreement(&zero, &x[..10]).is_err());
    }

    #[test]
    fn strict_agreement_names_the_constant_series() {
        let x: Vec<f64> = (0..50).map(|k| (k as f64 * 0.3).sin()).collect();
        let reference = |which| Err(MetricsError::Constant { which });
        assert_eq!(agreement(&[0.0; 50], &x), reference("reference"));
        assert_eq!(agreement(&[2.0; 50], &x), reference("reference"));
        assert_eq!(agreement(&x, &[2.0; 50]), reference("candidate"));
        assert_eq!(
            agreement(&x, &x[..10]),
            Err(MetricsError::LengthMismatch {
                left: 50,
                right: 10
            })
        );
    }
}
