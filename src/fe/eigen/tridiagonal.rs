//! Eigenpairs of a symmetric tridiagonal matrix `T` (diagonal `alpha`, off-diagonal `beta`)
//! by the implicit QL algorithm with Wilkinson shifts (Bowdler, Martin, Reinsch and Wilkinson
//! 1968, EISPACK `tql2`; the form of Press et al., *Numerical Recipes*, `tqli`): Lanczos's
//! small eigenproblem. `T` is already tridiagonal, so the dense solver's Householder
//! reduction (and its matrix-multiply machinery, whose first use reads the cache sizes from
//! the system) has nothing to do: `O(m^2)` per eigenvalue sweep, `O(m^3)` with the vectors,
//! backward stable like every orthogonal-rotation method (the eigenvalues to about
//! `eps |T|`, tested against the dense solver).

use super::error::EigenError;

/// QL sweeps allowed per eigenvalue (LAPACK allows 30 per eigenvalue in `dsteqr`; the
/// cubic convergence of the shifted QL needs two or three).
const MAX_SWEEPS_PER_EIGENVALUE: usize = 30;

/// The eigenvalues of `T`, descending, and the last `rows` rows of the eigenvector matrix
/// (row-major, `rows x m`: `vectors[r * m + k]` = component `m - rows + r` of vector `k`):
/// `rows = m` gives every vector, `rows = 1` only their last components (what Lanczos's
/// convergence test reads), at `O(m^2)` instead of `O(m^3)`.
pub fn tridiagonal_eigen(
    alpha: &[f64],
    beta: &[f64],
    rows: usize,
) -> Result<(Vec<f64>, Vec<f64>), EigenError> {
    let m = alpha.len();
    assert!(beta.len() + 1 == m || (m == 0 && beta.is_empty()));
    assert!(rows <= m);
    let mut d = alpha.to_vec();
    // e[i] couples i and i + 1; e[m - 1] = 0
    let mut e: Vec<f64> = beta.iter().copied().chain(std::iter::once(0.0)).collect();
    // the last `rows` rows of the accumulated rotations, starting from the identity's
    let mut z = vec![0.0; rows * m];
    for r in 0..rows {
        z[r * m + m - rows + r] = 1.0;
    }
    for l in 0..m {
        let mut sweeps = 0;
        loop {
            // the first negligible off-diagonal entry at or after l
            let mut mm = l;
            while mm + 1 < m {
                let scale = d[mm].abs() + d[mm + 1].abs();
                if e[mm].abs() <= f64::EPSILON * scale {
                    break;
                }
                mm += 1;
            }
            if mm == l {
                break;
            }
            sweeps += 1;
            if sweeps > MAX_SWEEPS_PER_EIGENVALUE {
                return Err(EigenError::NoConvergence {
                    solver: "Lanczos tridiagonal eigensolver (implicit QL)",
                    index: Some(l),
                    detail: format!(
                        "eigenvalue {l} not isolated after {MAX_SWEEPS_PER_EIGENVALUE} sweeps"
                    ),
                });
            }
            // Wilkinson shift from the leading 2 x 2 block
            let mut g = (d[l + 1] - d[l]) / (2.0 * e[l]);
            let mut r = g.hypot(1.0);
            g = d[mm] - d[l] + e[l] / (g + r.copysign(g));
            let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
            let mut underflow = false;
            for i in (l..mm).rev() {
                let f = s * e[i];
                let b = c * e[i];
                r = f.hypot(g);
                e[i + 1] = r;
                if r == 0.0 {
                    // the rotation is the identity: split the matrix here and sweep again
                    d[i + 1] -= p;
                    e[mm] = 0.0;
                    underflow = true;
                    break;
                }
                s = f / r;
                c = g / r;
                g = d[i + 1] - p;
                r = (d[i] - g) * s + 2.0 * c * b;
                p = s * r;
                d[i + 1] = g + p;
                g = c * r - b;
                for k in 0..rows {
                    let (zi, zi1) = (z[k * m + i], z[k * m + i + 1]);
                    z[k * m + i + 1] = s * zi + c * zi1;
                    z[k * m + i] = c * zi - s * zi1;
                }
            }
            if underflow {
                continue;
            }
            d[l] -= p;
            e[l] = g;
            e[mm] = 0.0;
        }
    }
    if let Some(k) = d.iter().position(|x| !x.is_finite()) {
        return Err(EigenError::NoConvergence {
            solver: "Lanczos tridiagonal eigensolver (implicit QL)",
            index: Some(k),
            detail: format!("eigenvalue {k} is not finite"),
        });
    }
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| d[b].total_cmp(&d[a]));
    let theta = order.iter().map(|&k| d[k]).collect();
    let mut vectors = vec![0.0; rows * m];
    for (c, &k) in order.iter().enumerate() {
        for r in 0..rows {
            vectors[r * m + c] = z[r * m + k];
        }
    }
    Ok((theta, vectors))
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::{Mat, Side};

    /// A non-finite entry is an error naming the eigenvalue where the QL stopped, never a NaN
    /// eigenvalue; at the crate's boundary it keeps its text.
    #[test]
    fn a_non_finite_entry_is_an_error_with_its_index() {
        let alpha = [1.0, f64::NAN, 2.0, 3.0];
        let beta = [0.5, 0.5, 0.5];
        let e = tridiagonal_eigen(&alpha, &beta, 1).unwrap_err();
        match &e {
            EigenError::NoConvergence { index: Some(k), .. } => assert!(*k < alpha.len(), "{e}"),
            other => panic!("{other:?}"),
        }
        let text = e.to_string();
        assert_eq!(crate::error::NumericalError::from(e).to_string(), text);
    }

    /// Eigenvalues against faer's dense self-adjoint solver, and each pair's residual
    /// `|T v - theta v|` and the vectors' orthonormality: all to a few hundred units of
    /// roundoff of `|T|` (`2e-13`, for orders up to 130 and entries of order 1).
    #[test]
    fn ql_matches_the_dense_solver() {
        const TOLERANCE: f64 = 2e-13;
        for m in [1usize, 2, 3, 7, 44, 130] {
            let alpha: Vec<f64> = (0..m).map(|i| 1.0 + (i as f64 * 0.7).sin()).collect();
            let mut beta: Vec<f64> = (1..m).map(|i| 0.3 + 0.2 * (i as f64 * 1.3).cos()).collect();
            if m > 6 {
                beta[3] = 0.0; // a split
            }
            let (theta, v) = tridiagonal_eigen(&alpha, &beta, m).unwrap();
            let (theta_last, last) = tridiagonal_eigen(&alpha, &beta, 1).unwrap();
            assert_eq!(theta, theta_last, "the same rotations with fewer rows");
            assert_eq!(last, v[(m - 1) * m..], "the last row alone");
            let mut t = Mat::<f64>::zeros(m, m);
            for i in 0..m {
                t[(i, i)] = alpha[i];
                if i + 1 < m {
                    t[(i + 1, i)] = beta[i];
                    t[(i, i + 1)] = beta[i];
                }
            }
            let dense = t.self_adjoint_eigen(Side::Lower).unwrap();
            let s = dense.S().column_vector();
            for k in 0..m {
                assert!(
                    (theta[k] - s[m - 1 - k]).abs() <= TOLERANCE,
                    "m {m}, eigenvalue {k}: {} vs {}",
                    theta[k],
                    s[m - 1 - k]
                );
                for i in 0..m {
                    let mut tv = alpha[i] * v[i * m + k];
                    if i > 0 {
                        tv += beta[i - 1] * v[(i - 1) * m + k];
                    }
                    if i + 1 < m {
                        tv += beta[i] * v[(i + 1) * m + k];
                    }
                    assert!((tv - theta[k] * v[i * m + k]).abs() <= TOLERANCE, "m {m}");
                }
                for l in 0..m {
                    let dot: f64 = (0..m).map(|i| v[i * m + k] * v[i * m + l]).sum();
                    let want = if k == l { 1.0 } else { 0.0 };
                    assert!((dot - want).abs() <= TOLERANCE, "m {m}, vectors {k}, {l}");
                }
            }
            assert!(theta.windows(2).all(|w| w[0] >= w[1]));
        }
    }
}
