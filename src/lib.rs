//! # boomdyn
//!
//! Dynamics of agricultural boom sprayers crossing an obstacle: how far the tip of the long,
//! flexible spray boom moves when the front wheels hit a bump.
//!
//! Data flow (each layer imports only the layers after it in this list): [`report`] (the
//! validation studies and plots, feature `report`) -> [`sweep`] (many cases, streamed and
//! sharded) -> [`run`] (one 1-D run: request -> closed form and FE -> summary) -> [`output`]
//! (every table, text, CSV, JSON and picture) -> [`deposit`] (nozzle heights -> the spray on
//! the ground and its CV) -> [`metrics`] (peaks, period, settling, errors, damping
//! identification, Welch PSD) -> [`multibody`] (`boomdyn drive`: the rapier chassis with
//! roll, the boom frame and both FE booms two-way coupled, and its exact linear reference) ->
//! [`chassis`] (the planar rapier crossing; returns a [`chassis::Crossing`]) -> [`terrain`]
//! (block, ISO 8608 field, measured profile) -> [`fe`] (the FE boom, with [`fe::eigen`],
//! [`fe::linalg`] and [`fe::integrate`]) -> [`closed_form`] (the seed paper's exact cascade)
//! -> [`lti`] (matrix exponential, first-order hold) -> [`excitation`], [`model`] (TOML file,
//! validated once, SI, e.g. [`model::ForwardSpeed`]), [`grid`] (the output
//! [`grid::TimeGrid`]), [`error`]. Each folder's files are private; its `mod.rs` re-exports
//! what a user needs. The binary's `cli.rs` and `commands/` sit on top; test fixtures
//! (`reference`) are behind the `testing` feature.
//!
//! One run of the library API: the paper's cascade (10 cantilever modes) and the FE boom
//! (20 elements, one-way, Newmark, the same damping ratio on every mode) on the embedded
//! model at 6 km/h, compared at the tip.
//!
//! ```
//! use boomdyn::{fe, metrics, model, run};
//! let model = model::load_model(None).unwrap(); // the embedded SWAN3WP-500, type A
//! let mut request = run::RunRequest::defaults(&model).unwrap();
//! request.speed = model::ForwardSpeed::from_km_h("example", "speed", 6.0).unwrap();
//! request.modes = 10;
//! request.method = run::Method::Both;
//! request.fe = fe::FeRequest {
//!     elements: 20,
//!     damping: fe::DampingModel::Modal,
//!     ..fe::FeRequest::default()
//! };
//! let result = run::run(&model, &request).unwrap();
//! let closed_form = &result.closed_form.tip_abs; // m, from static equilibrium
//! let fe_tip = &result.fe.as_ref().unwrap().tip_abs;
//! let gap = metrics::max_abs_diff_over_peak(fe_tip, closed_form).unwrap();
//! // measured 5.9e-4: the 20-element mesh and Newmark at 1 ms; 2e-3 leaves a factor 3
//! assert!(gap < 2e-3, "FE vs closed form: {gap}");
//! ```
//!
//! The physics, sign conventions and the seed paper's slips are fixed in `PHYSICS.md` (shared
//! with the project); each module's doc states the equation it solves and cites the paper
//! (Yan et al., Appl. Sci. 2021, 11, 10129) by equation number.
#![warn(missing_docs)]

pub mod bounded_read;
pub mod chassis;
pub mod closed_form;
pub mod deposit;
pub mod error;
pub mod excitation;
pub mod fe;
pub mod grid;
pub mod lti;
pub mod metrics;
pub mod model;
pub mod multibody;
pub mod output;
#[cfg(any(test, feature = "testing"))]
pub mod reference;
#[cfg(feature = "report")]
pub mod report;
pub mod run;
pub mod sweep;
pub mod terrain;

pub use error::{Error, InputError, NumericalError, Result};
