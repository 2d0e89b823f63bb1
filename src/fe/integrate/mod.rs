//! Time integration of `M u'' + C u' + K u = b s(t)` ([`super::LinearDynamics`]) on the
//! output grid `t_k = k dt`.
//!
//! The fixed-step integrators, `newmark` (Newmark average acceleration and HHT-alpha, on
//! the whole system) and `modal_stepper` (the exact per-mode recursion of the one-way
//! boom), implement one trait, [`FixedStepper`] (`stepper`), modelled on diffsol's
//! `OdeSolverMethod`: a step consumes the input's left limit at the next grid time, the
//! input's right limit is set after it (a jump of the input at a grid time), and the stepper
//! exposes its own state to the caller. One loop, [`drive()`] (`mod@drive`), walks a
//! [`super::SampledInput`] over its grid, stops a diverging run with the time and the step,
//! and hands the stepper to an observer at every grid time.
//!
//! The adaptive reference, `adaptive` (diffsol's ESDIRK34), chooses its own steps, stops at
//! every sample of the input record and interpolates onto the grid: it keeps its own loop and
//! does not implement the trait. It is given the first-order form with its sparse operators,
//! `first_order`.

pub(crate) mod adaptive;
pub(crate) mod band_step;
pub(crate) mod drive;
pub(crate) mod first_order;
pub(crate) mod modal_stepper;
pub(crate) mod newmark;
pub(crate) mod stepper;

pub use adaptive::{
    integrate_adaptive, integrate_adaptive_within, sparse_reference_bytes, state_atol,
    AdaptiveDrive, AdaptiveResponse, AdaptiveStatistics, ADAPTIVE_MEMORY_BUDGET_BYTES,
    BYTES_PER_STATE, BYTES_PER_STORED_ENTRY, MAX_ADAPTIVE_STEPS, MAX_ADAPTIVE_WORK,
    PROJECTION_CHECK_FRACTION, PROJECTION_STOP_FACTOR, REFERENCE_ATOL, REFERENCE_RTOL,
};
pub use drive::drive;
pub use first_order::FirstOrderEquations;
pub use modal_stepper::{integrate_modal, retained_modes, ModalStepper, MODAL_TIP_RESIDUAL};
pub use newmark::{
    integrate as integrate_newmark, NewmarkParameters, NewmarkStepper, DEFAULT_HHT_ALPHA,
    DIVERGENCE_LIMIT,
};
pub use stepper::FixedStepper;
