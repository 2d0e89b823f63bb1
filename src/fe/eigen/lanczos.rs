//! The lowest modes of `K phi = w^2 M phi` by shift-invert Lanczos (shift 0) with full
//! reorthogonalisation: linear in the mesh, where the dense solver of
//! [`super::dense::solve_modes`] (kept as the test oracle) is cubic.
//!
//! The operator `A = K^-1 M` is self-adjoint in the `M` inner product `<x, y> = x^T M y`, and
//! its eigenvalues `mu_i = 1 / w_i^2` are largest for the lowest modes, which a Krylov space
//! of `A` finds first. With `q_0` M-normalised, one step is
//!
//! `r = K^-1 (M q_j)`, `alpha_j = (M q_j)^T r`, `r -= alpha_j q_j + beta_(j-1) q_(j-1)`, then
//! `r -= sum_(i <= j) ((M q_i)^T r) q_i` (twice: full reorthogonalisation),
//! `beta_j = sqrt(r^T M r)`, `q_(j+1) = r / beta_j`,
//!
//! so that `A Q_m = Q_m T_m + beta_(m-1) q_m e_m^T` with `T_m` tridiagonal (`alpha` on the
//! diagonal, `beta` beside it). The Ritz pairs `T_m s = theta s`, `x = Q_m s` are
//! M-orthonormal, and the M-norm of the residual `A x - theta x` is `|beta_(m-1) s_m|`: a
//! wanted pair counts as converged when it is below [`LANCZOS_RESIDUAL_TOLERANCE`]` theta`.
//! The start vector is `K^-1 M` of a fixed pseudo-random vector, so that every Krylov vector
//! lies in the range of `A`, where the stiff modes are damped by `mu_j` (their share of the
//! strain energy, which the Rayleigh quotient refinement reads, stays small).
//!
//! Cost: one `K^-1` solve and one `M` product per step, `O(m n)` for the reorthogonalisation,
//! `O(m^2)` for each convergence test of the small eigenproblem (`O(m^3)` once, for the
//! Ritz vectors); memory `2 m n` (the vectors `q_i` and `M q_i`),
//! with `m` about `count + 20` for the cantilever, whose `mu_i` fall like `(2 i - 1)^-4`.

use super::dense::ModalBasis;
use super::error::EigenError;
use super::tridiagonal::tridiagonal_eigen;
use crate::fe::linalg::SymmetricProfile;

/// Relative M-norm residual `|beta s_m| / theta` below which a Ritz pair is converged. The
/// shapes' error is then about this over the relative gap to the next mode (at least 6 % for
/// the first 24 cantilever modes), and the Rayleigh quotient's error its square.
pub const LANCZOS_RESIDUAL_TOLERANCE: f64 = 1e-11;

/// Lanczos steps allowed beyond the wanted count before giving up.
pub const LANCZOS_EXTRA_STEPS: usize = 100;

/// How often (in steps, at least) the small eigenproblem is solved to test convergence;
/// the interval grows with the Krylov dimension `m` as `m / 8`, keeping the checks' `O(m^2)`
/// each (eigenvalues and the vectors' last components) below the reorthogonalisation's
/// `O(m n)` per step.
const CONVERGENCE_CHECK_INTERVAL: usize = 4;

/// `a . b` in eight interleaved partial sums (then summed pairwise): the dot products of
/// the reorthogonalisation are most of a run's `O(m^2 n)` work, and one running sum would
/// wait on its own additions (four cycles each) instead of the memory.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut s = [0.0f64; 8];
    for (x, y) in ca.zip(cb) {
        for l in 0..8 {
            s[l] += x[l] * y[l];
        }
    }
    ((s[0] + s[4]) + (s[2] + s[6])) + ((s[1] + s[5]) + (s[3] + s[7])) + tail
}

fn axpy(c: f64, x: &[f64], y: &mut [f64]) {
    y.iter_mut().zip(x).for_each(|(a, b)| *a += c * b);
}

/// The lowest `count` eigenpairs of `K phi = w^2 M phi`, ascending, mass-normalised, given
/// `solve_stiffness` (`b -> K^-1 b` in place) and `M` (see the module doc).
pub fn lowest_modes(
    solve_stiffness: &dyn Fn(&mut [f64]),
    mass: &SymmetricProfile,
    count: usize,
) -> Result<ModalBasis, EigenError> {
    let n = mass.order();
    assert!(count >= 1 && count <= n, "1 <= count <= order");
    let max_steps = n.min(count + LANCZOS_EXTRA_STEPS);
    // start: K^-1 M of a fixed LCG vector (no low mode is missing from it)
    let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut start: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect();
    let mut r = vec![0.0; n];
    mass.mul_vec(&start, &mut r);
    solve_stiffness(&mut r);
    mass.mul_vec(&r, &mut start);
    let mut q: Vec<Vec<f64>> = Vec::with_capacity(max_steps + 1);
    let mut mq: Vec<Vec<f64>> = Vec::with_capacity(max_steps + 1);
    let norm = dot(&r, &start).sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        return Err(EigenError::NoConvergence {
            solver: "Lanczos",
            index: Some(0),
            detail: format!("start vector has M-norm {norm}"),
        });
    }
    q.push(r.iter().map(|v| v / norm).collect());
    mq.push(start.iter().map(|v| v / norm).collect());
    let mut alpha: Vec<f64> = Vec::with_capacity(max_steps);
    let mut beta: Vec<f64> = Vec::with_capacity(max_steps);
    let mut m_r = vec![0.0; n];
    for j in 0..max_steps {
        r.copy_from_slice(&mq[j]);
        solve_stiffness(&mut r);
        let a = dot(&mq[j], &r);
        axpy(-a, &q[j], &mut r);
        if j > 0 {
            axpy(-beta[j - 1], &q[j - 1], &mut r);
        }
        for _ in 0..2 {
            for i in 0..=j {
                let c = dot(&mq[i], &r);
                axpy(-c, &q[i], &mut r);
            }
        }
        mass.mul_vec(&r, &mut m_r);
        let b = dot(&r, &m_r).max(0.0).sqrt();
        if !(a.is_finite() && b.is_finite()) {
            return Err(EigenError::NoConvergence {
                solver: "Lanczos",
                index: Some(j),
                detail: format!("step {j}: alpha = {a}, beta = {b}"),
            });
        }
        alpha.push(a);
        beta.push(b);
        let m = j + 1;
        // an invariant subspace (b ~ 0) or the whole space: every Ritz pair is exact
        let exhausted = m == n || b <= f64::EPSILON * a.abs();
        let check = m >= count
            && (exhausted || m % CONVERGENCE_CHECK_INTERVAL.max(m / 8) == 0 || m == max_steps);
        if check {
            // the residuals need only the vectors' last components
            let (theta, last) = tridiagonal_eigen(&alpha, &beta[..m - 1], 1)?;
            let converged = (0..count.min(m)).all(|i| {
                theta[i] > 0.0 && (b * last[i]).abs() <= LANCZOS_RESIDUAL_TOLERANCE * theta[i]
            });
            if exhausted && m < count {
                return Err(EigenError::NoConvergence {
                    solver: "Lanczos",
                    index: Some(m),
                    detail: format!(
                        "the Krylov space closed after {m} steps, fewer than the {count} modes \
                         wanted"
                    ),
                });
            }
            if converged || exhausted {
                let (theta, s) = tridiagonal_eigen(&alpha, &beta[..m - 1], m)?;
                return ritz_pairs(&q[..m], &theta, &s, count);
            }
        }
        if m < max_steps {
            q.push(r.iter().map(|v| v / b).collect());
            mq.push(m_r.iter().map(|v| v / b).collect());
        }
    }
    Err(EigenError::NoConvergence {
        solver: "Lanczos",
        index: Some(max_steps),
        detail: format!(
            "the lowest {count} modes did not reach a relative residual of \
             {LANCZOS_RESIDUAL_TOLERANCE} in {max_steps} steps"
        ),
    })
}

/// The Ritz pairs `x_k = Q s_k` of the first `count` Ritz values (`s` row-major, `m x m`).
fn ritz_pairs(
    q: &[Vec<f64>],
    theta: &[f64],
    s: &[f64],
    count: usize,
) -> Result<ModalBasis, EigenError> {
    let n = q[0].len();
    let m = q.len();
    let mut angular_frequency = Vec::with_capacity(count);
    let mut shapes = Vec::with_capacity(count);
    for (k, &mu) in theta.iter().enumerate().take(count) {
        if !(mu > 0.0 && mu.is_finite()) {
            return Err(EigenError::NotPositiveDefinite {
                matrix: "mass M (Lanczos Ritz value)".into(),
                index: k,
            });
        }
        let mut x = vec![0.0; n];
        for (i, qi) in q.iter().enumerate() {
            axpy(s[i * m + k], qi, &mut x);
        }
        angular_frequency.push(1.0 / mu.sqrt());
        shapes.push(x);
    }
    Ok(ModalBasis {
        angular_frequency,
        shapes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rounding of a Lanczos run of order ~30 on a well-conditioned pencil.
    const EIGEN_TOLERANCE: f64 = 1e-10;

    /// `K = diag(k_i)`, `M` tridiagonal (SPD): the oracle is the dense solver.
    fn pencil(n: usize) -> (Vec<f64>, SymmetricProfile) {
        let k: Vec<f64> = (0..n).map(|i| 1.0 + (i * i) as f64).collect();
        let mut m = SymmetricProfile::banded(n, 1);
        for i in 0..n {
            m.add(i, i, 4.0);
            if i > 0 {
                m.add(i, i - 1, 1.0);
            }
        }
        (k, m)
    }

    #[test]
    fn lowest_modes_match_the_dense_solver_and_are_mass_orthonormal() {
        for (n, count) in [(30, 4), (12, 12)] {
            let (k, m) = pencil(n);
            let solve = |b: &mut [f64]| b.iter_mut().zip(&k).for_each(|(x, d)| *x /= d);
            let got = lowest_modes(&solve, &m, count).unwrap();
            let mut dense_k = SymmetricProfile::banded(n, 0);
            k.iter()
                .enumerate()
                .for_each(|(i, d)| dense_k.add(i, i, *d));
            let want = super::super::dense::solve_modes(&dense_k, &m).unwrap();
            let mut mx = vec![0.0; n];
            for i in 0..count {
                let (a, b) = (got.angular_frequency[i], want.angular_frequency[i]);
                assert!(
                    (a - b).abs() <= EIGEN_TOLERANCE * b,
                    "n {n}, mode {i}: {a} vs {b}"
                );
                m.mul_vec(&got.shapes[i], &mut mx);
                for j in 0..count {
                    let g = dot(&got.shapes[j], &mx);
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!(
                        (g - want).abs() <= EIGEN_TOLERANCE,
                        "n {n}: x_{j}^T M x_{i} = {g}"
                    );
                }
            }
        }
    }
}
