//! Dominant period of an oscillating signal: the median interval between successive upward
//! zero crossings (linearly interpolated between samples), which for a decaying oscillation
//! is its damped period.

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
}
