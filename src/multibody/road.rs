//! The road under the two wheel tracks and the tyre's contact with it (PHYSICS.md, "The
//! flexible multibody model": tyres and terrain).
//!
//! A [`RoadProfile`] gives the road height per track at a world x. The tyre of radius `R`
//! reads it at its hub's current x (a rear wheel meets at x what the front wheel met one
//! wheelbase earlier) through a [`ContactModel`]:
//!
//! - `point`: the effective road is the height under the hub, `h(x)` (the classic point
//!   follower of the linear reference);
//! - `envelope`: the rigid circle on the terrain, `h_e(x) = max_|xi - x| <= R [h(xi) +
//!   sqrt(R^2 - (xi - x)^2)] - R`, the lowest hub height less R at which the circle touches
//!   the road (as `boomdyn obstacle` has it, but with a vertical force: PHYSICS.md).
//!
//! The tyre deflection is `delta = h_eff(x) - (z_hub - R)`; the force is vertical,
//! `F = max(0, k delta + c delta')`, pushing only (the tyre law of `crate::chassis::tyre`
//! with a vertical normal).

pub use crate::terrain::Track;

/// The terrain module's roads (block, half-sine, ISO 8608, CSV) as tyre inputs.
impl RoadProfile for crate::terrain::Road {
    fn height(&self, track: Track, x: f64) -> f64 {
        crate::terrain::Road::height(self, track, x)
    }
    fn slope(&self, track: Track, x: f64) -> f64 {
        crate::terrain::Road::slope(self, track, x)
    }
    fn envelope(&self, track: Track, x: f64, radius: f64) -> f64 {
        self.enveloping_hub_height(track, x, radius) - radius
    }
}

/// Road height per track, m, at world x (m).
pub trait RoadProfile: Send + Sync {
    /// Height of the road under `track` at `x`, m.
    fn height(&self, track: Track, x: f64) -> f64;

    /// Slope of the road `dh/dx` at `x` (a jump contributes no rate: the deflection jumps).
    /// The default is a central difference over [`SLOPE_STEP_M`].
    fn slope(&self, track: Track, x: f64) -> f64 {
        let e = SLOPE_STEP_M;
        (self.height(track, x + e) - self.height(track, x - e)) / (2.0 * e)
    }

    /// Rigid-circle envelope `h_e(x)` for a tyre of `radius` (see the module doc). The
    /// default samples the circle at [`ENVELOPE_SAMPLES`] points, which suits smooth profiles
    /// only (near a corner the sampling misses the corner by up to half a spacing, about
    /// 1e-3 m of envelope): profiles with corners override it with the exact contact.
    fn envelope(&self, track: Track, x: f64, radius: f64) -> f64 {
        let n = ENVELOPE_SAMPLES;
        let mut best = f64::NEG_INFINITY;
        for i in 0..=n {
            let u = -radius + 2.0 * radius * i as f64 / n as f64;
            let lift = (radius * radius - u * u).max(0.0).sqrt() - radius;
            best = best.max(self.height(track, x + u) + lift);
        }
        best
    }
}

/// Points per tyre diameter of the sampled envelope.
pub const ENVELOPE_SAMPLES: usize = 400;

/// How the tyre reads the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactModel {
    /// Height under the hub.
    Point,
    /// Rigid circle on the terrain.
    Envelope,
}

/// Step of the central difference giving the effective road's slope, m.
pub const SLOPE_STEP_M: f64 = 1e-5;

impl ContactModel {
    /// Effective road height under a hub at `x`, m.
    pub fn effective_height(
        &self,
        road: &dyn RoadProfile,
        track: Track,
        x: f64,
        radius: f64,
    ) -> f64 {
        match self {
            ContactModel::Point => road.height(track, x),
            ContactModel::Envelope => road.envelope(track, x, radius),
        }
    }

    /// Slope of the effective road at `x`, for the deflection rate: the road's own slope for
    /// point contact, a central difference of the (continuous) envelope otherwise.
    pub fn effective_slope(
        &self,
        road: &dyn RoadProfile,
        track: Track,
        x: f64,
        radius: f64,
    ) -> f64 {
        if *self == ContactModel::Point {
            return road.slope(track, x);
        }
        let e = SLOPE_STEP_M;
        (self.effective_height(road, track, x + e, radius)
            - self.effective_height(road, track, x - e, radius))
            / (2.0 * e)
    }
}

/// Which tracks a block lies under (the terrain module's [`crate::terrain::Side`]).
pub use crate::terrain::Side as BlockSide;

/// A rectangular block `x0 <= x <= x0 + length`, height `height`, on flat ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlockRoad {
    /// Leading face, m.
    pub leading_edge: f64,
    /// Length, m.
    pub length: f64,
    /// Height, m.
    pub height: f64,
    /// Tracks it lies under.
    pub side: BlockSide,
}

impl BlockRoad {
    fn under(&self, track: Track) -> bool {
        matches!(
            (self.side, track),
            (BlockSide::Both, _)
                | (BlockSide::Left, Track::Left)
                | (BlockSide::Right, Track::Right)
        )
    }
}

impl RoadProfile for BlockRoad {
    fn height(&self, track: Track, x: f64) -> f64 {
        if self.under(track) && x >= self.leading_edge && x <= self.leading_edge + self.length {
            self.height
        } else {
            0.0
        }
    }

    fn slope(&self, _track: Track, _x: f64) -> f64 {
        0.0
    }

    fn envelope(&self, track: Track, x: f64, radius: f64) -> f64 {
        if !self.under(track) {
            return 0.0;
        }
        let nearest = x.clamp(self.leading_edge, self.leading_edge + self.length);
        let u = x - nearest;
        if u.abs() >= radius {
            return 0.0;
        }
        (self.height + (radius * radius - u * u).sqrt() - radius).max(0.0)
    }
}

/// Flat ground.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlatRoad;

impl RoadProfile for FlatRoad {
    fn height(&self, _track: Track, _x: f64) -> f64 {
        0.0
    }
    fn envelope(&self, _track: Track, _x: f64, _radius: f64) -> f64 {
        0.0
    }
}

/// A half-sine bump `h sin(pi (x - x0) / length)` over `x0..x0 + length` (issue 13's small
/// input for the linear reference).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSineBump {
    /// Start, m.
    pub start: f64,
    /// Length, m.
    pub length: f64,
    /// Peak height, m.
    pub height: f64,
    /// Tracks it lies under.
    pub side: BlockSide,
}

impl RoadProfile for HalfSineBump {
    fn height(&self, track: Track, x: f64) -> f64 {
        let under = matches!(
            (self.side, track),
            (BlockSide::Both, _)
                | (BlockSide::Left, Track::Left)
                | (BlockSide::Right, Track::Right)
        );
        let u = (x - self.start) / self.length;
        if under && (0.0..=1.0).contains(&u) {
            self.height * (std::f64::consts::PI * u).sin()
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two closed forms of the same circle-on-corner geometry: rounding only.
    const ENVELOPE_TOL: f64 = 1e-12;

    #[test]
    fn block_envelope_matches_the_terrain_modules_independent_one() {
        let b = BlockRoad {
            leading_edge: 1.0,
            length: 0.1,
            height: 0.1,
            side: BlockSide::Left,
        };
        let feature = crate::terrain::RoadFeature::paper_block(1.0, BlockSide::Left).unwrap();
        let other = crate::terrain::Road::Feature(feature);
        for i in 0..200 {
            let x = 0.4 + i as f64 * 0.006;
            for track in [Track::Left, Track::Right] {
                let mine = b.envelope(track, x, 0.45);
                let theirs = RoadProfile::envelope(&other, track, x, 0.45);
                assert!((mine - theirs).abs() < ENVELOPE_TOL, "{x}: {mine} {theirs}");
                assert_eq!(b.height(track, x), other.height(track, x));
            }
        }
    }
}
