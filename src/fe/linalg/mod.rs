//! Sparse symmetric linear algebra for the FE matrices: `profile` (skyline storage and its
//! Cholesky factor `A = L L^T`), `banded` (constant-band `L D L^T` and the bordered band
//! of the coupled system, the kernels of the Newmark step) and `cantilever_flexibility`
//! (the clamped cantilever's `K^-1` by statics, exact at the nodes and free of the
//! `eps (L/h)^4` loss of a factorised `K`) and `twisted` (the band's `L D L^T` in the twisted
//! order: two substitution chains side by side) and `split_twisted` (two twisted halves and a
//! separator: four chains, the Newmark band step's). A failed factorisation is a [`FactorError`]
//! (`error`) carrying the matrix and the failing pivot index; it converts into
//! [`crate::NumericalError::NotPositiveDefinite`] at the fe boundary.

pub(crate) mod banded;
pub(crate) mod cantilever_flexibility;
pub(crate) mod error;
pub(crate) mod profile;
pub(crate) mod split_twisted;
pub(crate) mod twisted;

pub use banded::{BandVector, BandedBordered, BandedLdl};
pub use cantilever_flexibility::CantileverFlexibility;
pub use error::FactorError;
pub use profile::{ProfileCholesky, SymmetricProfile};
pub use split_twisted::{SplitTwisted, MAX_SEPARATOR, SPLIT_MIN_ORDER};
pub use twisted::{TwistedLdl, TWISTED_MIN_ORDER};

/// A diagonally dominant band of half-bandwidth 3 whose entries vary along it (`seed` sets
/// how): the test matrix of the band solvers and the stepping kernels.
#[cfg(test)]
pub(crate) fn test_band(n: usize, seed: f64) -> SymmetricProfile {
    let mut a = SymmetricProfile::banded(n, banded::HALF_BANDWIDTH);
    for i in 0..n {
        a.add(i, i, 6.0 + (i as f64 * seed).cos());
        for k in 1..=banded::HALF_BANDWIDTH {
            if i >= k {
                a.add(i, i - k, 0.4 * (i as f64 * 0.37 * seed + k as f64).sin());
            }
        }
    }
    a
}

/// Asserts that `solve` (in place) gives [`test_band`]`(n, 0.7)`'s `A^-1 b` as the profile
/// Cholesky does, to `bound` of the largest entry (`b` a fixed smooth vector; tests of the
/// band solvers, which differ from the Cholesky by their elimination order only).
#[cfg(test)]
pub(crate) fn assert_solves_like_cholesky(n: usize, bound: f64, solve: impl Fn(&mut [f64])) {
    let a = test_band(n, 0.7);
    let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.9).sin() - 0.3).collect();
    let mut x = b.clone();
    solve(&mut x);
    let mut y = b;
    a.cholesky("A").unwrap().solve_in_place(&mut y);
    let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    for (i, (p, q)) in x.iter().zip(&y).enumerate() {
        assert!(
            (p - q).abs() <= bound * scale,
            "n = {n}, row {i}: {p} vs {q}"
        );
    }
}
