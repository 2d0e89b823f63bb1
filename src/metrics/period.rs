//! Dominant period of an oscillating signal: the median interval between successive zero
//! crossings of the same direction (upward after upward, downward after downward, linearly
//! interpolated between samples), which for a decaying oscillation is its damped period.
//!
//! Both directions are pooled so that the period does not depend on the sign of the signal:
//! the downward crossings of `x` are exactly the upward crossings of `-x` (same test, same
//! interpolation, negation being exact in floating point), so `period(-x) == period(x)` bit
//! for bit. With upward crossings alone, a short pulse response gave 0.429 s for a +4800 N
//! pulse and 0.560 s for -4800 N (issue 11).

/// Times of upward zero crossings (`x[k-1] < 0 <= x[k]`), linearly interpolated.
pub fn upward_zero_crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    crossings(t, x, |a, b| a < 0.0 && b >= 0.0)
}

/// Times of downward zero crossings (`x[k-1] > 0 >= x[k]`), linearly interpolated: the
/// upward crossings of `-x`.
pub fn downward_zero_crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
    crossings(t, x, |a, b| a > 0.0 && b <= 0.0)
}

fn crossings(t: &[f64], x: &[f64], crosses: impl Fn(f64, f64) -> bool) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 1..x.len().min(t.len()) {
        if crosses(x[k - 1], x[k]) {
            let s = -x[k - 1] / (x[k] - x[k - 1]);
            out.push(t[k - 1] + s * (t[k] - t[k - 1]));
        }
    }
    out
}

/// Dominant period, s: median spacing of successive same-direction zero crossings (both
/// directions pooled); `None` with fewer than two crossings of either direction.
pub fn dominant_period(t: &[f64], x: &[f64]) -> Option<f64> {
    let up = upward_zero_crossings(t, x);
    let down = downward_zero_crossings(t, x);
    let mut d: Vec<f64> = up
        .windows(2)
        .chain(down.windows(2))
        .map(|w| w[1] - w[0])
        .collect();
    if d.is_empty() {
        return None;
    }
    d.sort_by(f64::total_cmp);
    let n = d.len();
    Some(if n % 2 == 1 {
        d[n / 2]
    } else {
        0.5 * (d[n / 2 - 1] + d[n / 2])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sampled sine's crossings are interpolated linearly: 1 ms samples of a 0.8 s sine
    /// leave an interpolation error far below this.
    const SINE_PERIOD_TOLERANCE_S: f64 = 1e-6;

    #[test]
    fn period_of_a_sine() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * 1e-3).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&s| (2.0 * std::f64::consts::PI * s / 0.8).sin())
            .collect();
        let p = dominant_period(&t, &x).unwrap();
        assert!((p - 0.8).abs() < SINE_PERIOD_TOLERANCE_S, "{p}");
    }

    #[test]
    fn downward_crossings_are_upward_crossings_of_the_negation() {
        let t: Vec<f64> = (0..500).map(|k| k as f64 * 0.01).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&s| (3.0 * s).sin() + 0.3 * (7.0 * s).cos())
            .collect();
        let neg: Vec<f64> = x.iter().map(|v| -v).collect();
        assert_eq!(
            downward_zero_crossings(&t, &x),
            upward_zero_crossings(&t, &neg)
        );
    }
}
