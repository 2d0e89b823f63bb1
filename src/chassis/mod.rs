//! The rigid-body chassis in rapier: the sprayer on compliant tyres drives over the obstacle,
//! and the tyre force on the front axle replaces the paper's RecurDyn pulse (sec. 2.3).
//!
//! - `layout`: mass distribution (front load `m1 g`, pitch inertia `M1 a b`).
//! - `terrain`: ground and step block, contacts of the undeformed tyre circle.
//! - `tyre`: the radial spring-damper tyre law (paper's k1, c1 per wheel).
//! - `radial`: the distributed radial-spring tyre's geometry (equivalent deflection).
//! - `contact`: the tyre model (point, envelope, radial springs; damper onset) -> hub force.
//! - `world`: the rapier world and one step.
//! - `history`: one axle's sampled force and displacement histories.
//! - `crossing`: the driven crossing sampled into those histories (a [`Crossing`]; the run
//!   layer turns it into an excitation).
//! - `summary`: peak, impulse and duration per axle.

pub(crate) mod contact;
pub(crate) mod crossing;
pub(crate) mod history;
pub(crate) mod layout;
pub(crate) mod radial;
pub(crate) mod summary;
pub(crate) mod terrain;
pub(crate) mod tyre;
pub(crate) mod world;

pub use contact::{DamperOnset, TyreContact, TyreModel, WheelTyre};
pub use crossing::{
    bounce_guard, road_feature_guard, run_crossing, step_warnings, Crossing, CrossingConfig,
    CROSSING_BYTES_PER_SAMPLE, DEFAULT_DT, MIN_STABLE_STEPS_PER_BOUNCE, MIN_STEPS_PER_BOUNCE,
};
pub use history::AxleHistory;
pub use layout::MassLayout;
pub use radial::{
    contact_half_angle, flat_ground_sum, RadialContact, RadialSprings, DEFAULT_RADIAL_SPRINGS,
    MIN_RADIAL_SPRINGS, RATE_WINDOW_M,
};
pub use summary::{AxleSummary, CrossingSummary};
pub use terrain::{StepBlock, Terrain, TerrainContact};
pub use tyre::{check_static_deflections, TyreLaw};
pub use world::{AxleForces, ChassisWorld, WorldOptions};
