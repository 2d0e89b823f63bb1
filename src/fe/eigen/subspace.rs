//! The lowest modes of `K phi = w^2 M phi` by subspace iteration (Bathe's method), for
//! meshes too large for the dense eigensolver of [`super::solve_modes`].
//!
//! With `p` trial vectors `X` (columns), one iteration is
//!
//! `Y = K^-1 M X` (p banded solves with `K`'s Cholesky factor, computed once), then
//! M-orthonormalised,
//! `K_r = Y^T K Y = Y^T M X`, `M_r = Y^T M Y` (p x p),
//! `K_r Q = M_r Q W^2` (the dense solver on the small pencil, `Q^T M_r Q = I`), `X = Y Q`,
//!
//! so that `X^T M X = I` and the Ritz values converge to the lowest `w_i^2` at the rate
//! `(w_i / w_(p+1))^2` per iteration. `p = max(2 count, count + 8)`: for the cantilever
//! (`w_i` growing like `(2i - 1)^2`) mode `count` gains more than a decade per iteration.
//! Cost per iteration: `O(p n)` for the solves and `O(p^2 n)` for the projections: linear in
//! the mesh, where the dense solver is cubic.

use super::super::linalg::SymmetricProfile;
use super::dense::{solve_modes, ModalBasis};
use crate::error::NumericalError;

/// Relative change of each wanted `w_i^2` between iterations below which it counts as
/// converged (the Ritz value's error is then about its square, far below the rounding of
/// `K`; [`crate::fe::beam_modes_lowest`] refines it further by the Rayleigh quotient).
pub const SUBSPACE_TOLERANCE: f64 = 1e-12;

/// Iterations before giving up.
pub const MAX_SUBSPACE_ITERATIONS: usize = 200;

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The lowest `count` eigenpairs of `K phi = w^2 M phi`, ascending, mass-normalised
/// (`count <= order`; the whole problem goes to the dense solver when it is small).
pub fn lowest_modes(
    stiffness: &SymmetricProfile,
    mass: &SymmetricProfile,
    count: usize,
) -> Result<ModalBasis, NumericalError> {
    let n = stiffness.order();
    assert!(count >= 1 && count <= n, "1 <= count <= order");
    let p = (2 * count).max(count + 8);
    if p >= n {
        let mut all = solve_modes(stiffness, mass)?;
        all.angular_frequency.truncate(count);
        all.shapes.truncate(count);
        return Ok(all);
    }
    let chol = stiffness.cholesky("stiffness K")?;
    // deterministic, well-mixed start vectors (a fixed LCG): no start vector is M-orthogonal
    // to a low mode
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut x: Vec<Vec<f64>> = (0..p)
        .map(|_| {
            (0..n)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6_364_136_223_846_793_005)
                        .wrapping_add(1_442_695_040_888_963_407);
                    (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
                })
                .collect()
        })
        .collect();
    let mut mx = vec![vec![0.0; n]; p];
    let mut y = vec![vec![0.0; n]; p];
    let mut my = vec![vec![0.0; n]; p];
    let mut previous = vec![f64::INFINITY; count];
    for _ in 0..MAX_SUBSPACE_ITERATIONS {
        for j in 0..p {
            mass.mul_vec(&x[j], &mut mx[j]);
            y[j].copy_from_slice(&mx[j]);
            chol.solve_in_place(&mut y[j]);
        }
        // M-orthonormalise Y (Gram-Schmidt, twice), carrying K Y = M X along, so that the
        // small pencil stays well conditioned (the columns of K^-1 M X all lean towards
        // mode 1) and K is never applied to a smooth vector (it would cancel)
        for j in 0..p {
            for _ in 0..2 {
                for i in 0..j {
                    mass.mul_vec(&y[j], &mut my[j]);
                    let c = dot(&y[i], &my[j]);
                    let (yi, yj) = (y[i].clone(), &mut y[j]);
                    yj.iter_mut().zip(&yi).for_each(|(a, b)| *a -= c * b);
                    let fi = mx[i].clone();
                    mx[j].iter_mut().zip(&fi).for_each(|(a, b)| *a -= c * b);
                }
            }
            mass.mul_vec(&y[j], &mut my[j]);
            let norm = dot(&y[j], &my[j]).sqrt();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(NumericalError::NoConvergence {
                    what: "subspace iteration".into(),
                    detail: format!("trial vector {j} became dependent"),
                });
            }
            for v in [&mut y[j], &mut mx[j], &mut my[j]] {
                v.iter_mut().for_each(|a| *a /= norm);
            }
        }
        let full: Vec<usize> = vec![0; p];
        let mut k_r = SymmetricProfile::zeros(full.clone());
        let mut m_r = SymmetricProfile::zeros(full);
        for i in 0..p {
            for j in 0..=i {
                k_r.add(i, j, 0.5 * (dot(&y[i], &mx[j]) + dot(&y[j], &mx[i])));
                m_r.add(i, j, 0.5 * (dot(&my[i], &y[j]) + dot(&my[j], &y[i])));
            }
        }
        let small = solve_modes(&k_r, &m_r)?;
        for (xk, q) in x.iter_mut().zip(&small.shapes) {
            xk.fill(0.0);
            for (yj, &qj) in y.iter().zip(q) {
                for (a, b) in xk.iter_mut().zip(yj) {
                    *a += qj * b;
                }
            }
        }
        let w2: Vec<f64> = small.angular_frequency[..count]
            .iter()
            .map(|w| w * w)
            .collect();
        let converged = w2
            .iter()
            .zip(&previous)
            .all(|(a, b)| (a - b).abs() <= SUBSPACE_TOLERANCE * a);
        previous = w2;
        if converged {
            x.truncate(count);
            return Ok(ModalBasis {
                angular_frequency: previous.iter().map(|w2| w2.sqrt()).collect(),
                shapes: x,
            });
        }
    }
    Err(NumericalError::NoConvergence {
        what: "subspace iteration".into(),
        detail: format!(
            "the lowest {count} modes did not settle to {SUBSPACE_TOLERANCE} in \
             {MAX_SUBSPACE_ITERATIONS} iterations"
        ),
    })
}
