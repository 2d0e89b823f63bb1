//! The closed-form ("analytical") model: the seed paper's cascade, solved exactly.
//!
//! Data flow: `cantilever` (roots, shapes, participation) and `sdof` (stage responses)
//! feed `cascade`, which assembles the chain as a [`crate::lti::LinearSystem`] (the matrix
//! exponential lives in [`crate::lti`], shared with the FE modal path).

pub(crate) mod cantilever;
pub(crate) mod cascade;
pub(crate) mod pulse_stepper;
pub(crate) mod sdof;
pub(crate) mod stepper;

pub use crate::lti::LinearSystem;
pub use cantilever::{cantilever_modes, cantilever_root, mode_shape, CantileverMode};
pub use cascade::{Cascade, CascadeParameters, CascadeResponse, ModalResponse, PulseEvaluation};
pub use pulse_stepper::{EdgePlacement, PulseStepper};
pub use sdof::Sdof;
pub use stepper::{CascadeStepper, EdgeGains};
