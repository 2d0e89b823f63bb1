//! One bump on flat ground: the seed paper's rectangular block (sec. 2.3: 0.1 m high, 0.1 m
//! long) or a half-sine bump, under the left, right or both tracks.
//!
//! Heights (m) at x, with `x0` the leading (first met) edge, `l` the length, `h` the height:
//! - block: `h` on `x0 <= x <= x0 + l`, 0 elsewhere (its faces are vertical);
//! - half-sine: `h sin(pi (x - x0) / l)` on `x0 <= x <= x0 + l`, 0 elsewhere.

use super::track::{Side, Track};
use crate::error::InputError;

/// The paper's block height, m (sec. 2.3).
pub const BLOCK_HEIGHT_M: f64 = 0.1;
/// The paper's block length, m (sec. 2.3).
pub const BLOCK_LENGTH_M: f64 = 0.1;

/// Samples per radius for the half-sine's rigid-circle envelope (a search, not a closed form):
/// at 0.45 m radius a 0.9 mm spacing, a height error below `h (pi ds / l)^2 / 8`.
const ENVELOPE_SAMPLES_PER_RADIUS: usize = 500;

/// The shape of a [`RoadFeature`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FeatureShape {
    /// Rectangle: vertical faces, flat top.
    Block,
    /// `h sin(pi s / l)`, s from the leading edge.
    HalfSine,
}

/// One bump on flat ground under some of the tracks.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct RoadFeature {
    /// Its shape.
    pub shape: FeatureShape,
    /// x of the leading (first met) edge, m.
    pub leading_edge_m: f64,
    /// Length along x, m (> 0).
    pub length_m: f64,
    /// Height, m (> 0).
    pub height_m: f64,
    /// The tracks it lies under.
    pub side: Side,
}

impl RoadFeature {
    /// A feature, checked: finite leading edge, positive finite length and height.
    pub fn new(
        shape: FeatureShape,
        leading_edge_m: f64,
        length_m: f64,
        height_m: f64,
        side: Side,
    ) -> Result<Self, InputError> {
        let check = |field: &str, v: f64, positive: bool| {
            if !v.is_finite() {
                Err(InputError::invalid("terrain", field, v, "must be finite"))
            } else if positive && v <= 0.0 {
                Err(InputError::invalid("terrain", field, v, "must be > 0"))
            } else {
                Ok(())
            }
        };
        check("leading_edge_m", leading_edge_m, false)?;
        check("length_m", length_m, true)?;
        check("height_m", height_m, true)?;
        Ok(Self {
            shape,
            leading_edge_m,
            length_m,
            height_m,
            side,
        })
    }

    /// The paper's 0.1 x 0.1 m block with its leading edge at `leading_edge_m`.
    pub fn paper_block(leading_edge_m: f64, side: Side) -> Result<Self, InputError> {
        Self::new(
            FeatureShape::Block,
            leading_edge_m,
            BLOCK_LENGTH_M,
            BLOCK_HEIGHT_M,
            side,
        )
    }

    /// Road height under `track` at `x`, m.
    pub fn height(&self, track: Track, x: f64) -> f64 {
        if !self.side.covers(track) {
            return 0.0;
        }
        let s = x - self.leading_edge_m;
        if !(0.0..=self.length_m).contains(&s) {
            return 0.0;
        }
        match self.shape {
            FeatureShape::Block => self.height_m,
            FeatureShape::HalfSine => {
                self.height_m * (std::f64::consts::PI * s / self.length_m).sin()
            }
        }
    }

    /// Slope of the road under `track` at `x` (dh/dx; 0 on the block's flat parts and away
    /// from the feature; the block's faces have no slope and read 0).
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        if !self.side.covers(track) || self.shape == FeatureShape::Block {
            return 0.0;
        }
        let s = x - self.leading_edge_m;
        if !(0.0..=self.length_m).contains(&s) {
            return 0.0;
        }
        let k = std::f64::consts::PI / self.length_m;
        self.height_m * k * (k * s).cos()
    }

    /// Hub height of a rigid circle of `radius` resting on the road under `track` at `x`, m.
    pub fn enveloping_hub_height(&self, track: Track, x: f64, radius: f64) -> f64 {
        let mut y = radius;
        if !self.side.covers(track) {
            return y;
        }
        match self.shape {
            FeatureShape::Block => {
                let px = x.clamp(self.leading_edge_m, self.leading_edge_m + self.length_m);
                let dx = x - px;
                if dx.abs() < radius {
                    y = y.max(self.height_m + (radius * radius - dx * dx).sqrt());
                }
            }
            FeatureShape::HalfSine => {
                let n = 2 * ENVELOPE_SAMPLES_PER_RADIUS;
                for j in 0..=n {
                    let s = x - radius + 2.0 * radius * j as f64 / n as f64;
                    let dx = x - s;
                    y = y.max(self.height(track, s) + (radius * radius - dx * dx).max(0.0).sqrt());
                }
            }
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn block_height_is_the_papers_under_its_side_only() {
        let b = RoadFeature::paper_block(2.0, Side::Left).unwrap();
        assert_eq!(b.height(Track::Left, 1.999), 0.0);
        assert_eq!(b.height(Track::Left, 2.0), BLOCK_HEIGHT_M);
        assert_eq!(b.height(Track::Left, 2.05), BLOCK_HEIGHT_M);
        assert_eq!(b.height(Track::Left, 2.0999), BLOCK_HEIGHT_M);
        assert_eq!(b.height(Track::Left, 2.1001), 0.0);
        assert_eq!(b.height(Track::Right, 2.05), 0.0);
        let both = RoadFeature::paper_block(2.0, Side::Both).unwrap();
        assert_eq!(both.height(Track::Right, 2.05), BLOCK_HEIGHT_M);
    }

    #[test]
    fn half_sine_peaks_mid_length() {
        let b = RoadFeature::new(FeatureShape::HalfSine, 1.0, 1.0, 1e-3, Side::Right).unwrap();
        assert!((b.height(Track::Right, 1.5) - 1e-3).abs() < 1e-15);
        assert_eq!(b.height(Track::Left, 1.5), 0.0);
        assert!(b.slope(Track::Right, 1.5).abs() < 1e-15);
        assert!(b.slope(Track::Right, 1.0) > 0.0);
    }

    #[test]
    fn envelope_rises_before_the_block() {
        let b = RoadFeature::paper_block(2.0, Side::Both).unwrap();
        let r = 0.45;
        let lead = (r * r - (r - b.height_m).powi(2)).sqrt();
        assert_eq!(
            b.enveloping_hub_height(Track::Left, 2.0 - lead - 1e-9, r),
            r
        );
        assert!(b.enveloping_hub_height(Track::Left, 2.0 - 0.5 * lead, r) > r);
        assert_eq!(
            b.enveloping_hub_height(Track::Left, 2.05, r),
            r + b.height_m
        );
    }

    #[test]
    fn rejects_bad_geometry() {
        assert!(RoadFeature::new(FeatureShape::Block, 0.0, 0.0, 0.1, Side::Both).is_err());
        assert!(RoadFeature::new(FeatureShape::Block, 0.0, 0.1, -0.1, Side::Both).is_err());
        assert!(RoadFeature::new(FeatureShape::Block, f64::NAN, 0.1, 0.1, Side::Both).is_err());
    }
}
