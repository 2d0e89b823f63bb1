//! Sparse symmetric linear algebra for the FE matrices: [`profile`] (skyline storage and its
//! Cholesky factor `A = L L^T`) and [`banded`] (constant-band `L D L^T` and the bordered band
//! of the coupled system, the kernels of the Newmark step). A failed factorisation is a
//! [`crate::NumericalError::NotPositiveDefinite`] carrying the matrix and the failing pivot
//! index.

pub mod banded;
pub mod profile;

pub use banded::{BandVector, BandedBordered, BandedLdl};
pub use profile::{ProfileCholesky, SymmetricProfile};
