//! The road under the sprayer: a height per wheel track as a function of x (PHYSICS.md, "The
//! flexible multibody model", terrain).
//!
//! World x forward, x = 0 at the front axle at t = 0; the left track runs at y = +track/2 and
//! the right at y = -track/2. A [`Road`] answers `height(track, x)` (m, above the flat ground
//! z = 0) for the point-contact tyre and [`Road::enveloping_hub_height`] for the rigid-circle
//! tyre. A rear wheel reads the same profile at its own hub x, so it meets at x what the front
//! wheel met one wheelbase earlier: nothing here knows about wheels.
//!
//! Profiles:
//! - [`RoadFeature`]: the seed paper's 0.1 x 0.1 m block (sec. 2.3), or a half-sine bump, under
//!   the left, right or both tracks, flat elsewhere.
//! - [`iso8608`]: a random profile of an ISO 8608 class by the sum of harmonics with random
//!   phases, deterministic for a seed.
//! - [`read_profile_csv`]: a CSV `x_m,left_m,right_m`, linear between samples, ends held.

mod feature;
mod fft;
mod file;
pub mod iso8608;
mod road;
mod sampled;
mod track;

pub use feature::{FeatureShape, RoadFeature, BLOCK_HEIGHT_M, BLOCK_LENGTH_M};
pub use fft::fft_in_place;
pub use file::{parse_profile_csv, read_profile_csv};
pub use iso8608::{Iso8608Class, Iso8608Profile, N_MAX_CYCLES_PER_M};
pub use road::Road;
pub use sampled::SampledTracks;
pub use track::{Side, Track};
