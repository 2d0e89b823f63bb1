//! The flexible multibody sprayer (`boomdyn drive`, PHYSICS.md "The flexible multibody
//! model"): the chassis on four tyres, the boom frame on its suspension and both FE booms,
//! acting on each other.
//!
//! - [`layout`]: the resolved model (masses, centres of mass, inertias, hubs, springs, booms).

pub mod layout;
pub mod linear;

pub use layout::{BodyLayout, BoomsLayout, FrameLayout, Layout, LayoutOptions, WheelLayout};
pub mod boom;
pub mod chain;
pub mod drive;
pub mod files;
pub mod road;
pub mod world;
