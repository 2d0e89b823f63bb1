//! The road the sprayer drives on: flat, one feature, or sampled tracks.

use super::feature::RoadFeature;
use super::iso8608::Iso8608Profile;
use super::sampled::SampledTracks;
use super::track::Track;
use crate::error::InputError;

/// Road heights under the left and right tracks as functions of x.
#[derive(Debug, Clone, PartialEq)]
pub enum Road {
    /// Flat ground, z = 0.
    Flat,
    /// One block or bump on flat ground.
    Feature(RoadFeature),
    /// Sampled heights, linear between samples, ends held (a file or a generated profile).
    Sampled(SampledTracks),
}

impl Road {
    /// An ISO 8608 profile covering `[0, profile.length_m]`, faded in from flat ground over
    /// `fade_in_m` from x = 0 by a raised cosine (`w = (1 - cos(pi x / fade_in_m)) / 2`, 0 for
    /// x <= 0), so the sprayer starts at static equilibrium on flat ground.
    pub fn iso8608(profile: &Iso8608Profile, fade_in_m: f64) -> Result<Self, InputError> {
        if !(fade_in_m.is_finite() && fade_in_m >= 0.0) {
            return Err(InputError::invalid(
                "terrain",
                "fade_in_m",
                fade_in_m,
                "must be finite and >= 0",
            ));
        }
        let tracks = profile.generate()?;
        let weight = |x: f64| {
            if x >= fade_in_m {
                1.0
            } else if x <= 0.0 {
                0.0
            } else {
                0.5 * (1.0 - (std::f64::consts::PI * x / fade_in_m).cos())
            }
        };
        let x = tracks.x().to_vec();
        let faded = |track| {
            tracks
                .heights(track)
                .iter()
                .zip(&x)
                .map(|(h, &xj)| h * weight(xj))
                .collect()
        };
        let (left, right) = (faded(Track::Left), faded(Track::Right));
        Ok(Road::Sampled(SampledTracks::new(x, left, right)?))
    }

    /// Road height under `track` at `x`, m.
    pub fn height(&self, track: Track, x: f64) -> f64 {
        match self {
            Road::Flat => 0.0,
            Road::Feature(f) => f.height(track, x),
            Road::Sampled(s) => s.height(track, x),
        }
    }

    /// Road slope dh/dx under `track` at `x` (a block's faces read 0).
    pub fn slope(&self, track: Track, x: f64) -> f64 {
        match self {
            Road::Flat => 0.0,
            Road::Feature(f) => f.slope(track, x),
            Road::Sampled(s) => s.slope(track, x),
        }
    }

    /// Hub height of a rigid circle of `radius` resting on the road under `track` at hub x
    /// `x`, m (the enveloping profile; `radius` on flat ground).
    pub fn enveloping_hub_height(&self, track: Track, x: f64, radius: f64) -> f64 {
        match self {
            Road::Flat => radius,
            Road::Feature(f) => f.enveloping_hub_height(track, x, radius),
            Road::Sampled(s) => s.enveloping_hub_height(track, x, radius),
        }
    }

    /// Highest road point under either track, m (to check a feature against the wheel).
    pub fn max_height(&self) -> f64 {
        match self {
            Road::Flat => 0.0,
            Road::Feature(f) => f.height_m,
            Road::Sampled(s) => [Track::Left, Track::Right]
                .iter()
                .flat_map(|&t| s.heights(t).iter().copied())
                .fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::{Iso8608Class, Side};

    #[test]
    fn iso_road_starts_flat_and_block_reads_through() {
        let p = Iso8608Profile {
            class: Iso8608Class::D,
            seed: 7,
            correlated: false,
            length_m: 50.0,
        };
        let road = Road::iso8608(&p, 5.0).unwrap();
        assert_eq!(road.height(Track::Left, -2.0), 0.0);
        assert_eq!(road.height(Track::Right, 0.0), 0.0);
        let raw = p.generate().unwrap();
        assert_eq!(
            road.height(Track::Left, 20.0),
            raw.height(Track::Left, 20.0)
        );
        let b = Road::Feature(RoadFeature::paper_block(1.0, Side::Right).unwrap());
        assert_eq!(b.height(Track::Right, 1.05), 0.1);
        assert_eq!(b.max_height(), 0.1);
    }
}
