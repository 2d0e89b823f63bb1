//! Eigensolvers for the generalised symmetric problem `K phi = w^2 M phi`: [`dense`] (every
//! mode, O(n^3), the oracle) and [`subspace`] (the lowest modes by subspace iteration, linear
//! in the mesh). Both return a mass-normalised [`ModalBasis`].

pub mod dense;
pub mod subspace;

pub use dense::{solve_modes, ModalBasis};
pub use subspace::{lowest_modes, MAX_SUBSPACE_ITERATIONS, SUBSPACE_TOLERANCE};
