//! The error of a failed factorisation in [`super::profile`] or [`super::banded`], carrying
//! the failing pivot's index (faer's `NonPositivePivot { index }` is the model). At the fe
//! boundary it becomes the crate's [`NumericalError::NotPositiveDefinite`] (the `From`
//! below), so that `?` in a function returning [`NumericalError`] converts it.

use crate::error::NumericalError;

/// A factorisation that failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FactorError {
    /// Pivot `index` of the Cholesky factor was not positive (or not finite): the matrix is
    /// not positive definite (its leading minor of order `index + 1` is not positive).
    #[error("{matrix} is not positive definite (pivot {index} = {pivot})")]
    NonPositivePivot {
        /// Which matrix (the caller's label).
        matrix: String,
        /// Index of the failing pivot (row and column, from 0).
        index: usize,
        /// The pivot's value `A_ii - sum_k L_ik^2` (`<= 0`, or not finite).
        pivot: f64,
    },
}

impl From<FactorError> for NumericalError {
    fn from(e: FactorError) -> Self {
        match e {
            FactorError::NonPositivePivot { matrix, index, .. } => {
                NumericalError::NotPositiveDefinite { matrix, index }
            }
        }
    }
}
