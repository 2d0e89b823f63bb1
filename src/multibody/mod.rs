//! The flexible multibody sprayer (`boomdyn drive`, PHYSICS.md "The flexible multibody
//! model"): the chassis on four tyres, the boom frame on its suspension and both FE booms,
//! acting on each other.
//!
//! - `layout`: the resolved model (masses, centres of mass, inertias, hubs, springs, booms).

pub(crate) mod layout;
pub(crate) mod linear;

pub(crate) mod boom;
pub(crate) mod chain;
pub(crate) mod drive;
pub(crate) mod files;
pub(crate) mod guards;
pub(crate) mod road;
pub(crate) mod world;

pub use boom::*;
pub use chain::Chain;
pub use layout::*;
pub use linear::*;

pub use drive::*;
pub use files::*;
pub use guards::{step_warnings, GuardedSteps, RoadFeatureLength, MIN_STABLE_STEPS, MIN_STEPS};
pub use road::*;
pub use world::*;

// the drives the validation report runs in-process (report/drives.rs)
