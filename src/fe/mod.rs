//! The numerical (FE) boom: Hermite Euler-Bernoulli elements, modal analysis, damping, and
//! time integration (Newmark/HHT, modal superposition, and diffsol as the adaptive
//! reference), one-way (the paper's cascade with the beam stage discretised) or coupled (one
//! linear system with the axle, the suspension and both booms).
//!
//! Data flow: `element` (k_e, m_e) -> `mesh` (banded K, M of the clamped beam, stored in
//! [`linalg`], whose factorisations fail with [`linalg::FactorError`], a
//! [`crate::NumericalError`] past this module) -> `modal` (frequencies, shapes,
//! participation, by [`eigen`]) and `damping` (Rayleigh / modal C) -> `one_way` or
//! `coupled` (a [`system::LinearDynamics`]) -> [`integrate`]: the fixed-step
//! `newmark` (Newmark/HHT) and `modal_stepper` implement one stepping trait
//! ([`integrate::FixedStepper`]) and run in one loop ([`integrate::drive()`]), the adaptive
//! `adaptive` (diffsol) in its own -> [`simulate`] (the response a run reports for a
//! [`request::FeRequest`]), with `guards` checking the step.
//!
//! `fe::newmark`, `fe::modal_stepper` and `fe::adaptive` are the modules of
//! [`integrate`], re-exported at their first paths.

pub(crate) mod boom;
pub(crate) mod coupled;
pub(crate) mod damping;
pub mod eigen;
pub(crate) mod element;
pub(crate) mod frequency_table;
pub(crate) mod guards;
pub mod integrate;
pub mod linalg;
pub(crate) mod mesh;
pub(crate) mod modal;
pub(crate) mod one_way;
pub(crate) mod request;
pub(crate) mod simulate;
pub(crate) mod system;

pub(crate) use integrate::{adaptive, modal_stepper, newmark};

pub use boom::{check_elements, DampedBoom, ModeDamping, LARGE_MESH_MODES, MAX_ELEMENTS};
pub use coupled::{coupled_axle_mass, coupled_system, CoupledLayout};
pub use damping::{DampingModel, Rayleigh};
pub use eigen::{solve_modes, ModalBasis};
pub use element::{
    element_mass, element_stiffness, element_uniform_load, ElementMatrix, ElementVector, MassKind,
};
pub use frequency_table::{frequency_table, FrequencyRow, FrequencyTable};
pub use guards::{FULL_FE_ACCURATE_ELEMENTS, MIN_STEPS_PER_PERIOD};
pub use integrate::{
    integrate_adaptive, integrate_modal, integrate_newmark, retained_modes, AdaptiveDrive,
    ModalStepper, NewmarkParameters, NewmarkStepper, DEFAULT_HHT_ALPHA,
};
pub use linalg::{ProfileCholesky, SymmetricProfile};
pub use mesh::{BeamMesh, ClampedBeam};
pub use modal::{beam_modes, beam_modes_lowest, beam_modes_up_to, BeamMode, BeamModes};
pub use one_way::one_way_system;
pub use request::{Coupling, FeRequest, Solver, DEFAULT_ELEMENTS};
pub use simulate::{simulate, FeReport, FeResponse, REPORTED_MODES};
pub use system::{LinearDynamics, SampledInput};
