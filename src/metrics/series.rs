//! The sampling rules a time series must meet before it is analysed: equal lengths, finite
//! numbers, strictly increasing times, enough samples.

use super::error::MetricsError;

/// Checks `t` and `x` against the rules above (`required` samples at least).
pub fn check_series(t: &[f64], x: &[f64], required: usize) -> Result<(), MetricsError> {
    check_paired(t, x, required)?;
    for (index, (&ti, &xi)) in t.iter().zip(x).enumerate() {
        if !ti.is_finite() || !xi.is_finite() {
            return Err(MetricsError::NonFinite { index });
        }
        if index > 0 && ti <= t[index - 1] {
            return Err(MetricsError::NonIncreasingTime { index });
        }
    }
    Ok(())
}

/// Checks two series compared sample by sample: equal lengths, `required` samples at least.
pub fn check_paired(a: &[f64], b: &[f64], required: usize) -> Result<(), MetricsError> {
    if a.len() != b.len() {
        return Err(MetricsError::LengthMismatch {
            left: a.len(),
            right: b.len(),
        });
    }
    if a.len() < required {
        return Err(MetricsError::TooFewSamples {
            found: a.len(),
            required,
        });
    }
    Ok(())
}

/// Mean sampling interval of strictly increasing times (at least two), s.
pub fn mean_interval(t: &[f64]) -> f64 {
    (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_are_enforced() {
        assert!(check_series(&[0.0, 1.0], &[0.0, 1.0], 2).is_ok());
        assert_eq!(
            check_series(&[0.0, 1.0, 1.0], &[0.0; 3], 2),
            Err(MetricsError::NonIncreasingTime { index: 2 })
        );
        assert_eq!(
            check_series(&[0.0, 1.0], &[0.0, f64::NAN], 2),
            Err(MetricsError::NonFinite { index: 1 })
        );
        assert!(check_series(&[0.0], &[0.0], 2).is_err());
    }
}
