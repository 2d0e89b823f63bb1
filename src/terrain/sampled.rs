//! A road given by samples: `(x_j, left_j, right_j)`, linear between samples, the end values
//! held outside `[x_0, x_last]`.
//!
//! Point contact reads `h(x) = h_j + (h_{j+1} - h_j) (x - x_j) / (x_{j+1} - x_j)`. The rigid
//! circle of radius `R` on this polyline rests, at hub x, on the highest of: a vertex,
//! `h_j + sqrt(R^2 - (x - x_j)^2)`, or a segment face, `h(x_t) + R / sqrt(1 + s^2)` with slope
//! `s` and tangent point `x_t = x + R s / sqrt(1 + s^2)` when `x_t` lies on the segment; both
//! exact for the polyline.

use super::track::Track;
use crate::error::InputError;

/// Left and right road heights sampled at common, non-decreasing x.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledTracks {
    x: Vec<f64>,
    left: Vec<f64>,
    right: Vec<f64>,
}

impl SampledTracks {
    /// Checks: at least one sample, equal lengths, every value finite, x non-decreasing (a
    /// repeated x is a vertical step: the later sample holds from that x on).
    pub fn new(x: Vec<f64>, left: Vec<f64>, right: Vec<f64>) -> Result<Self, InputError> {
        let bad = |field: &str, value: String, rule: &str| {
            InputError::invalid("road profile", field, value, rule)
        };
        if x.is_empty() {
            return Err(bad("x_m", "[]".into(), "needs at least one sample"));
        }
        if left.len() != x.len() || right.len() != x.len() {
            return Err(bad(
                "left_m/right_m",
                format!("{} / {} samples", left.len(), right.len()),
                "must have as many samples as x_m",
            ));
        }
        for (j, ((&xj, &l), &r)) in x.iter().zip(&left).zip(&right).enumerate() {
            for (name, v) in [("x_m", xj), ("left_m", l), ("right_m", r)] {
                if !v.is_finite() {
                    return Err(bad(
                        &format!("{name}[{j}]"),
                        v.to_string(),
                        "must be finite",
                    ));
                }
            }
            if j > 0 && xj < x[j - 1] {
                return Err(bad(
                    &format!("x_m[{j}]"),
                    xj.to_string(),
                    "x must not decrease",
                ));
            }
        }
        Ok(Self { x, left, right })
    }

    /// Sample positions, m.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// Heights under `track` at the sample positions, m.
    pub fn heights(&self, track: Track) -> &[f64] {
        match track {
            Track::Left => &self.left,
            Track::Right => &self.right,
        }
    }

    /// Index `j` of the segment `[x_j, x_{j+1}]` holding `x` (last sample at or before `x`),
    /// `None` before the first sample.
    fn segment(&self, x: f64) -> Option<usize> {
        let k = self.x.partition_point(|&s| s <= x);
        k.checked_sub(1)
    }

    /// Road height under `track` at `x`, m.
    pub fn height(&self, track: Track, x: f64) -> f64 {
        let h = self.heights(track);
        match self.segment(x) {
            None => h[0],
            Some(j) if j + 1 == h.len() => h[j],
            Some(j) => {
                let (x0, x1) = (self.x[j], self.x[j + 1]);
                h[j] + (h[j + 1] - h[j]) * (x - x0) / (x1 - x0)
            }
        }
    }

    /// Slope dh/dx under `track` at `x` (of the segment holding x; 0 outside the samples).
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        let h = self.heights(track);
        match self.segment(x) {
            Some(j) if j + 1 < h.len() => (h[j + 1] - h[j]) / (self.x[j + 1] - self.x[j]),
            _ => 0.0,
        }
    }

    /// Hub height of a rigid circle of `radius` resting on the polyline under `track` at hub
    /// x `x`, m (exact for the polyline, ends held as flat ground).
    pub fn enveloping_hub_height(&self, track: Track, x: f64, radius: f64) -> f64 {
        let h = self.heights(track);
        let n = self.x.len();
        let r2 = radius * radius;
        // flat continuations beyond the ends
        let mut y = f64::NEG_INFINITY;
        if x <= self.x[0] {
            y = y.max(h[0] + radius);
        }
        if x >= self.x[n - 1] {
            y = y.max(h[n - 1] + radius);
        }
        let lo = self.x.partition_point(|&s| s < x - radius);
        let hi = self.x.partition_point(|&s| s <= x + radius);
        // vertices within reach
        for (xj, hj) in self.x[lo..hi].iter().zip(&h[lo..hi]) {
            let dx = x - xj;
            y = y.max(hj + (r2 - dx * dx).max(0.0).sqrt());
        }
        // segment faces: those overlapping [x - R, x + R]
        let first = lo.saturating_sub(1);
        let last = hi.min(n - 1);
        for j in first..last {
            let (x0, x1) = (self.x[j], self.x[j + 1]);
            if x1 <= x0 {
                continue;
            }
            let s = (h[j + 1] - h[j]) / (x1 - x0);
            let root = (1.0 + s * s).sqrt();
            let xt = x + radius * s / root;
            if (x0..=x1).contains(&xt) {
                y = y.max(h[j] + s * (xt - x0) + radius / root);
            }
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Interpolation of two samples: exact up to rounding.
    const TOL: f64 = 1e-15;

    fn ramp() -> SampledTracks {
        SampledTracks::new(
            vec![0.0, 1.0, 2.0],
            vec![0.0, 0.1, 0.1],
            vec![0.0, 0.0, -0.2],
        )
        .unwrap()
    }

    #[test]
    fn linear_between_samples_ends_held() {
        let p = ramp();
        assert!((p.height(Track::Left, 0.5) - 0.05).abs() < TOL);
        assert_eq!(p.height(Track::Left, -3.0), 0.0);
        assert_eq!(p.height(Track::Left, 9.0), 0.1);
        assert!((p.height(Track::Right, 1.5) + 0.1).abs() < TOL);
        assert!((p.slope(Track::Left, 0.3) - 0.1).abs() < TOL);
        assert_eq!(p.slope(Track::Left, 5.0), 0.0);
    }

    #[test]
    fn envelope_of_a_flat_polyline_is_radius_above_it() {
        let p = SampledTracks::new(vec![0.0, 1.0], vec![0.2, 0.2], vec![0.0, 0.0]).unwrap();
        assert!((p.enveloping_hub_height(Track::Left, 0.5, 0.4) - 0.6).abs() < TOL);
        assert!((p.enveloping_hub_height(Track::Right, 3.0, 0.4) - 0.4).abs() < TOL);
    }

    #[test]
    fn envelope_on_a_slope_is_the_offset_line() {
        // a long 10 % slope: the circle touches the face, R / cos(atan s) above the line
        let p = SampledTracks::new(vec![-10.0, 10.0], vec![-1.0, 1.0], vec![0.0, 0.0]).unwrap();
        let r = 0.5;
        let expect = r * (1.0f64 + 0.01).sqrt();
        assert!((p.enveloping_hub_height(Track::Left, 0.0, r) - expect).abs() < 1e-12);
    }

    #[test]
    fn rejects_decreasing_and_non_finite() {
        assert!(SampledTracks::new(vec![0.0, -1.0], vec![0.0; 2], vec![0.0; 2]).is_err());
        assert!(SampledTracks::new(vec![0.0, 1.0], vec![0.0, f64::NAN], vec![0.0; 2]).is_err());
        assert!(SampledTracks::new(vec![], vec![], vec![]).is_err());
    }
}
