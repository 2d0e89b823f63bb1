//! # boomdyn
//!
//! Dynamics of agricultural boom sprayers crossing an obstacle: how far the tip of the long,
//! flexible spray boom moves when the front wheels hit a bump.
//!
//! Data flow (each layer imports only the layers after it in this list): [`report`] (the
//! validation studies and plots, feature `report`) -> [`sweep`] (many cases) -> [`run`] (one
//! run: request -> closed form and FE -> summary) -> [`output`] (tables, texts, CSV, JSON) ->
//! [`metrics`] (peaks, period, settling, errors, damping identification) -> [`chassis`] (the
//! rapier sprayer crossing the obstacle; returns a [`chassis::Crossing`]) -> [`fe`] (the FE
//! boom, with `eigen` and `linalg`) -> [`closed_form`] (the seed paper's exact cascade) ->
//! [`lti`] (matrix exponential, first-order hold) -> [`excitation`], [`model`] (TOML file,
//! validated once, SI), [`grid`] (the output [`grid::TimeGrid`]), [`error`]. The binary's
//! `cli.rs` and `commands/` sit on top; test fixtures (`reference`) are behind the `testing`
//! feature.
//!
//! ```
//! use boomdyn::{model, run};
//! let model = model::load_model(None).unwrap(); // the embedded SWAN3WP-500, type A
//! let request = run::RunRequest::defaults(&model).unwrap();
//! let result = run::run(&model, &request).unwrap();
//! let tip = &result.summary.methods.closed_form.tip_abs;
//! assert!(tip.max > 0.0 && tip.min < 0.0);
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
