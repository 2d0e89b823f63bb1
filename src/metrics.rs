//! Metrics of a response time history: extrema, dominant period, settling time.
//!
//! - Extrema: largest and smallest sample with their times.
//! - Dominant period: the median interval between successive upward zero crossings (linearly
//!   interpolated) of the signal, which for a decaying oscillation is its damped period.
//! - Settling time: the first time after which |x| stays within a fraction (5 %) of the peak
//!   |x|.

use serde::Serialize;

/// Fraction of the peak that defines settling.
pub const SETTLING_FRACTION: f64 = 0.05;

/// Largest and smallest value of a signal, with their times.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extrema {
    /// Largest value.
    pub max: f64,
    /// Time of the largest value, s.
    pub t_max: f64,
    /// Smallest value.
    pub min: f64,
    /// Time of the smallest value, s.
    pub t_min: f64,
}

/// Extrema of `x` sampled at `t` (same length, non-empty).
pub fn extrema(t: &[f64], x: &[f64]) -> Extrema {
    assert!(!x.is_empty() && t.len() == x.len());
    let mut e = Extrema {
        max: x[0],
        t_max: t[0],
        min: x[0],
        t_min: t[0],
    };
    for (&ti, &xi) in t.iter().zip(x) {
        if xi > e.max {
            e.max = xi;
            e.t_max = ti;
        }
        if xi < e.min {
            e.min = xi;
            e.t_min = ti;
        }
    }
    e
}

/// Times of upward zero crossings, linearly interpolated.
pub fn upward_zero_crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 1..x.len() {
        if x[k - 1] < 0.0 && x[k] >= 0.0 {
            let s = -x[k - 1] / (x[k] - x[k - 1]);
            out.push(t[k - 1] + s * (t[k] - t[k - 1]));
        }
    }
    out
}

/// Dominant period, s: median spacing of upward zero crossings; `None` with fewer than two.
pub fn dominant_period(t: &[f64], x: &[f64]) -> Option<f64> {
    let z = upward_zero_crossings(t, x);
    if z.len() < 2 {
        return None;
    }
    let mut d: Vec<f64> = z.windows(2).map(|w| w[1] - w[0]).collect();
    d.sort_by(f64::total_cmp);
    let n = d.len();
    Some(if n % 2 == 1 {
        d[n / 2]
    } else {
        0.5 * (d[n / 2 - 1] + d[n / 2])
    })
}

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
    fn period_of_a_sine() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * 1e-3).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&s| (2.0 * std::f64::consts::PI * s / 0.8).sin())
            .collect();
        let p = dominant_period(&t, &x).unwrap();
        assert!((p - 0.8).abs() < 1e-6, "{p}");
    }

    #[test]
    fn settling_of_a_decay() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * 1e-3).collect();
        let x: Vec<f64> = t.iter().map(|&s| (-s).exp()).collect();
        let ts = settling_time(&t, &x, 0.05).unwrap();
        assert!((ts - 20f64.ln()).abs() < 2e-3, "{ts}");
    }
}
