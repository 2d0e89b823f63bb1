//! The numerical (FE) boom: Hermite Euler-Bernoulli elements, modal analysis, damping, and
//! time integration (Newmark/HHT, modal superposition, and diffsol as the adaptive
//! reference), one-way (the paper's cascade with the beam stage discretised) or coupled (one
//! linear system with the axle, the suspension and both booms).
//!
//! Data flow: [`element`] (k_e, m_e) -> [`mesh`] (banded K, M of the clamped beam, stored in
//! [`linalg`], whose factorisations fail with [`linalg::FactorError`], a
//! [`crate::NumericalError`] past this module) -> [`modal`] (frequencies, shapes,
//! participation, by [`eigen`]) and [`damping`] (Rayleigh / modal C) -> [`one_way`] or
//! [`coupled`] (a [`system::LinearDynamics`]) -> [`integrate`]: the fixed-step
//! [`newmark`] (Newmark/HHT) and [`modal_stepper`] implement one stepping trait
//! ([`integrate::FixedStepper`]) and run in one loop ([`integrate::drive()`]), the adaptive
//! [`adaptive`] (diffsol) in its own -> [`simulate`] (the response a run reports for a
//! [`request::FeRequest`]), with [`guards`] checking the step.
//!
//! `fe::newmark`, `fe::modal_stepper` and `fe::adaptive` are the modules of
//! [`integrate`], re-exported at their first paths.

pub mod boom;
pub mod coupled;
pub mod damping;
pub mod eigen;
pub mod element;
pub mod frequency_table;
pub mod guards;
pub mod integrate;
pub mod linalg;
pub mod mesh;
pub mod modal;
pub mod one_way;
pub mod request;
pub mod simulate;
pub mod system;

pub use integrate::{adaptive, modal_stepper, newmark};

pub use damping::{DampingModel, Rayleigh};
pub use eigen::{solve_modes, ModalBasis};
pub use element::MassKind;
pub use frequency_table::{frequency_table, FrequencyRow, FrequencyTable};
pub use linalg::{ProfileCholesky, SymmetricProfile};
pub use mesh::{BeamMesh, ClampedBeam};
pub use modal::{beam_modes, beam_modes_lowest, beam_modes_up_to, BeamMode, BeamModes};
pub use newmark::{NewmarkParameters, NewmarkStepper};
pub use request::{Coupling, FeRequest, Solver, DEFAULT_ELEMENTS};
pub use simulate::{FeReport, FeResponse};
pub use system::{LinearDynamics, SampledInput};
