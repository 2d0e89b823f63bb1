//! # boomdyn
//!
//! Dynamics of agricultural boom sprayers crossing an obstacle: how far the tip of the long,
//! flexible spray boom moves when the front wheels hit a bump.
//!
//! Data flow (one folder per stage):
//!
//! [`model`] (TOML file, validated once, SI) -> [`excitation`] (pulse, sampled force or base
//! acceleration) -> [`closed_form`] (the seed paper's exact cascade) -> [`metrics`] (peaks,
//! period, settling) -> [`output`] (CSV time series, JSON summary). [`chassis`] drives a
//! rigid-body (rapier) sprayer on compliant tyres over the obstacle; its front-axle tyre force
//! can replace the paper's pulse.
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

pub mod chassis;
pub mod closed_form;
pub mod error;
pub mod excitation;
pub mod fe;
pub mod metrics;
pub mod model;
pub mod multibody;
pub mod output;
pub mod reference;
pub mod run;
pub mod sweep;
pub mod terrain;
pub mod validation;

pub use error::{Error, InputError, NumericalError, Result};
