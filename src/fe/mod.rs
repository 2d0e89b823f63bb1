//! The numerical (FE) boom: Hermite Euler-Bernoulli elements, modal analysis, damping, and
//! time integration (Newmark/HHT, and diffsol as the adaptive reference), one-way (the
//! paper's cascade with the beam stage discretised) or coupled (one linear system with the
//! axle, the suspension and both booms).
//!
//! Data flow: [`element`] (k_e, m_e) -> [`mesh`] (banded K, M of the clamped beam) ->
//! [`modal`] (frequencies, shapes, participation) and [`damping`] (Rayleigh / modal C) ->
//! [`one_way`] or [`coupled`] (a [`system::LinearDynamics`]) -> [`newmark`] or [`adaptive`]
//! -> [`simulate`] (the response a run reports), with [`guards`] checking the step.

pub mod adaptive;
pub mod banded;
pub mod boom;
pub mod coupled;
pub mod damping;
pub mod eigen;
pub mod element;
pub mod frequency_table;
pub mod guards;
pub mod linalg;
pub mod mesh;
pub mod modal;
pub mod modal_stepper;
pub mod newmark;
pub mod one_way;
pub mod profile;
pub mod simulate;
pub mod system;

pub use damping::{DampingModel, Rayleigh};
pub use element::MassKind;
pub use frequency_table::{frequency_table, FrequencyRow, FrequencyTable};
pub use mesh::{BeamMesh, ClampedBeam};
pub use modal::{
    beam_modes, beam_modes_lowest, beam_modes_up_to, solve_modes, BeamMode, BeamModes, ModalBasis,
};
pub use newmark::{NewmarkParameters, NewmarkStepper};
pub use profile::{ProfileCholesky, SymmetricProfile};
pub use simulate::{Coupling, FeRequest, FeResponse, Solver};
pub use system::{LinearDynamics, SampledInput};
