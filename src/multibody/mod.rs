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

// the drives the validation report runs in-process (report/drives.rs)
pub use drive::{
    build_road, run_layout, DriveOptions, DriveResult, TerrainChoice, BLOCK_LEADING_EDGE_M,
    ISO_FADE_IN_M, NOZZLE_SPACING_M,
};
pub use files::{nozzles_csv, summary_json};
pub use road::{BlockSide, ContactModel};
pub use world::{BoomCoupling, Sample};
