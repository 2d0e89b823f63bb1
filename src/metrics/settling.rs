//! Settling time: the first time after which |x| stays within a fraction (5 % by default) of
//! the peak |x|.

/// Fraction of the peak that defines settling.
pub const SETTLING_FRACTION: f64 = 0.05;

/// Settling time, s: the time of the first sample after which `|x| <= fraction * max|x|`
/// for good; `None` if the signal is still outside the band at the last sample.
pub fn settling_time(t: &[f64], x: &[f64], fraction: f64) -> Option<f64> {
    let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if peak == 0.0 {
        return Some(t[0]);
    }
    let band = fraction * peak;
    let last_out = x.iter().rposition(|v| v.abs() > band)?;
    if last_out + 1 >= x.len() {
        None
    } else {
        Some(t[last_out + 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settling_of_a_decay() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * 1e-3).collect();
        let x: Vec<f64> = t.iter().map(|&s| (-s).exp()).collect();
        let ts = settling_time(&t, &x, 0.05).unwrap();
        assert!((ts - 20f64.ln()).abs() < 2e-3, "{ts}");
    }
}
