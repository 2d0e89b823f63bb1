//! The dense eigensolver (the oracle): the generalised eigenproblem `K phi = w^2 M phi` (the FE form of the
//! paper's frequency equation, eq. 20-25), mass-normalised shapes and participation factors.
//!
//! The pencil is reduced with the Cholesky factor of the stiffness, `K = L L^T`, to the
//! standard symmetric problem of the *inverted* pencil:
//!
//! `(L^-1 M L^-T) y = mu y`, `mu = 1 / w^2`, `phi = L^-T y / sqrt(mu)` (so `phi^T M phi = 1`).
//!
//! A symmetric eigensolver's rounding is a multiple of machine epsilon times the largest
//! eigenvalue. Reducing `K` by `M` would put `w_max^2` there (about 1e9 times `w_1^2` at 40
//! elements) and cost the low modes most of their digits; in the inverted pencil the largest
//! eigenvalue is `1 / w_1^2`, so the low modes, the ones that matter, are accurate to rounding.
//! `K` must be positive definite: the beam must be supported (it is clamped).
//!
//! Participation factor of mode i for a load shape `r` (here the rigid inertia `M_fa 1_a`):
//! `Gamma_i = phi_i^T r`, so that `q_i'' + 2 z_i w_i q_i' + w_i^2 q_i = -Gamma_i y2''`.

use faer::{Mat, Side};

use super::super::linalg::SymmetricProfile;
use super::error::EigenError;

/// Eigenpairs of `K phi = w^2 M phi`, ascending frequency, mass-normalised.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    /// Angular frequencies w_i, rad/s, ascending.
    pub angular_frequency: Vec<f64>,
    /// Mass-normalised shapes, `shapes[i]` is mode i (length = order of K).
    pub shapes: Vec<Vec<f64>>,
}

/// Solves `K phi = w^2 M phi` for all modes (dense symmetric eigensolver on the inverted
/// pencil; cost O(n^3), meant for n up to a few thousand).
pub fn solve_modes(
    stiffness: &SymmetricProfile,
    mass: &SymmetricProfile,
) -> Result<ModalBasis, EigenError> {
    let n = stiffness.order();
    assert_eq!(mass.order(), n);
    let chol = stiffness.cholesky("stiffness K")?;
    // X = L^-1 M, column by column (M symmetric: columns are rows)
    let dense_m = mass.to_dense();
    let mut x = vec![0.0; n * n]; // row-major n x n, column j stored as x[j*n..] (i.e. X^T rows)
    for j in 0..n {
        let col = &mut x[j * n..(j + 1) * n];
        col.copy_from_slice(&dense_m[j * n..(j + 1) * n]);
        chol.solve_lower_in_place(col);
    }
    // here x[j*n + i] = X_ij. A = L^-1 X^T: columns of X^T are the rows of X.
    let mut a = Mat::<f64>::zeros(n, n);
    let mut row = vec![0.0; n];
    for i in 0..n {
        for j in 0..n {
            row[j] = x[j * n + i];
        }
        chol.solve_lower_in_place(&mut row);
        for (k, v) in row.iter().enumerate() {
            a[(k, i)] = *v;
        }
    }
    // symmetrise the rounding
    for i in 0..n {
        for j in 0..i {
            let s = 0.5 * (a[(i, j)] + a[(j, i)]);
            a[(i, j)] = s;
            a[(j, i)] = s;
        }
    }
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| EigenError::NoConvergence {
            solver: "symmetric eigensolver",
            index: None,
            detail: format!("{e:?}"),
        })?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let mut angular_frequency = Vec::with_capacity(n);
    let mut shapes = Vec::with_capacity(n);
    // mu ascending -> frequencies descending: walk backwards
    for k in (0..n).rev() {
        let mu = s[k];
        if mu.is_nan() || mu <= 0.0 {
            return Err(EigenError::NotPositiveDefinite {
                matrix: "mass M (reduced pencil)".into(),
                index: k,
            });
        }
        let mut phi: Vec<f64> = (0..n).map(|i| u[(i, k)]).collect();
        chol.solve_upper_in_place(&mut phi);
        let scale = 1.0 / mu.sqrt();
        phi.iter_mut().for_each(|v| *v *= scale);
        angular_frequency.push(1.0 / mu.sqrt());
        shapes.push(phi);
    }
    Ok(ModalBasis {
        angular_frequency,
        shapes,
    })
}
