//! Eigensolvers for the generalised symmetric problem `K phi = w^2 M phi`: `lanczos`
//! (shift-invert Lanczos for the lowest modes of any mesh, linear in the mesh, with its small
//! tridiagonal eigenproblem solved by `tridiagonal`'s implicit QL) and `dense`
//! (every mode, O(n^3), the oracle and modal damping's solver). Both return a mass-normalised
//! [`ModalBasis`]. A failure is an [`EigenError`] carrying the failing eigenpair's or step's
//! index.

pub(crate) mod dense;
pub(crate) mod error;
pub(crate) mod lanczos;
pub(crate) mod tridiagonal;

pub use dense::{solve_modes, ModalBasis};
pub use error::EigenError;
pub use lanczos::{lowest_modes, LANCZOS_EXTRA_STEPS, LANCZOS_RESIDUAL_TOLERANCE};
