//! The closed-form ("analytical") model: the seed paper's cascade, solved exactly.
//!
//! Data flow: [`cantilever`] (roots, shapes, participation) and [`sdof`] (stage responses)
//! feed [`cascade`], which assembles the chain as a [`linear_system::LinearSystem`].

pub mod cantilever;
pub mod cascade;
pub mod linear_system;
pub mod sdof;
pub mod stepper;

pub use cantilever::{cantilever_modes, cantilever_root, mode_shape, CantileverMode};
pub use cascade::{Cascade, CascadeParameters, CascadeResponse, ModalResponse, PulseEvaluation};
pub use linear_system::LinearSystem;
pub use sdof::Sdof;
pub use stepper::CascadeStepper;
