//! Sparse symmetric linear algebra for the FE matrices: [`profile`] (skyline storage and its
//! Cholesky factor `A = L L^T`) and [`banded`] (constant-band `L D L^T` and the bordered band
//! of the coupled system, the kernels of the Newmark step). A failed factorisation is a
//! [`FactorError`] ([`error`]) carrying the matrix and the failing pivot index; it converts
//! into [`crate::NumericalError::NotPositiveDefinite`] at the fe boundary.

pub mod banded;
pub mod error;
pub mod profile;

pub use banded::{BandVector, BandedBordered, BandedLdl};
pub use error::FactorError;
pub use profile::{ProfileCholesky, SymmetricProfile};
