//! Time integration of `M u'' + C u' + K u = b s(t)` ([`super::LinearDynamics`]) on the
//! output grid `t_k = k dt`.
//!
//! The fixed-step integrators, [`newmark`] (Newmark average acceleration and HHT-alpha, on
//! the whole system) and [`modal_stepper`] (the exact per-mode recursion of the one-way
//! boom), implement one trait, [`FixedStepper`] ([`stepper`]), modelled on diffsol's
//! `OdeSolverMethod`: a step consumes the input's left limit at the next grid time, the
//! input's right limit is set after it (a jump of the input at a grid time), and the stepper
//! exposes its own state to the caller. One loop, [`drive()`] ([`mod@drive`]), walks a
//! [`super::SampledInput`] over its grid, stops a diverging run with the time and the step,
//! and hands the stepper to an observer at every grid time.
//!
//! The adaptive reference, [`adaptive`] (diffsol's ESDIRK34), chooses its own steps, stops at
//! every sample of the input record and interpolates onto the grid: it keeps its own loop and
//! does not implement the trait. It is given the first-order form with its sparse operators,
//! [`first_order`].

pub mod adaptive;
pub mod drive;
pub mod first_order;
pub mod modal_stepper;
pub mod newmark;
pub mod stepper;

pub use drive::drive;
pub use first_order::FirstOrderEquations;
pub use stepper::FixedStepper;
