//! The error of a failed eigen-solve in [`super::dense`], [`super::lanczos`] or
//! [`super::tridiagonal`], carrying the failing eigenpair's or step's index. At the fe
//! boundary it becomes the crate's [`NumericalError`] (the `From` below, with the same text),
//! so that `?` in a function returning [`NumericalError`] converts it.

use crate::error::NumericalError;
use crate::fe::linalg::FactorError;

/// An eigen-solve that failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EigenError {
    /// A factorisation the solve needs (the Cholesky factor of K) failed.
    #[error(transparent)]
    Factor(#[from] FactorError),
    /// Eigenvalue `index` of the reduced pencil (ascending modes, from 0) is not positive and
    /// finite: the mass matrix is not positive definite.
    #[error("{matrix} is not positive definite (pivot {index})")]
    NotPositiveDefinite {
        /// Which matrix (and through which reduction).
        matrix: String,
        /// The failing eigenvalue's index, from 0.
        index: usize,
    },
    /// The iteration did not converge.
    #[error("{solver} did not converge: {detail}")]
    NoConvergence {
        /// Which solver.
        solver: &'static str,
        /// Where it failed: the Lanczos step or the QL eigenvalue, from 0 (`None` when the
        /// solver does not say, as faer's dense eigensolver).
        index: Option<usize>,
        /// What was seen.
        detail: String,
    },
}

impl From<EigenError> for crate::error::Error {
    fn from(e: EigenError) -> Self {
        NumericalError::from(e).into()
    }
}

impl From<EigenError> for NumericalError {
    fn from(e: EigenError) -> Self {
        match e {
            EigenError::Factor(f) => f.into(),
            EigenError::NotPositiveDefinite { matrix, index } => {
                NumericalError::NotPositiveDefinite { matrix, index }
            }
            EigenError::NoConvergence { solver, detail, .. } => NumericalError::NoConvergence {
                what: solver.into(),
                detail,
            },
        }
    }
}
