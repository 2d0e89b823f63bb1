//! `A x = r` for a symmetric band of half-bandwidth 3 as two independent halves and a small
//! separator (one level of nested dissection), each half factorised twisted
//! ([`TwistedLdl`]): four substitution chains side by side instead of two.
//!
//! Rows: the left half `L = 0..c`, the separator `S = c..c+w` (`w = 3` or `4`, so that the
//! halves have the same order `c = (n - w) / 2`), the right half `R = c+w..n`. `L` and `R`
//! do not couple (the band is 3 wide). `A_LS` is nonzero in the last three rows of `L` only,
//! `A_LS = E_L C_L` (`E_L` those three unit columns, `C_L` their `3 x w` entries), so
//! `G_L = A_LL^-1 A_LS = H_L C_L` with `H_L = A_LL^-1 E_L` (three solves, once); the same
//! for `R` (its first three rows). With the Schur complement `Sigma = A_SS - A_SL G_L -
//! A_SR G_R` (`w x w`, Cholesky-factorised once), a solve is
//!
//! 1. `z_L = A_LL^-1 r_L`, `z_R = A_RR^-1 r_R` (the two twisted solves, independent);
//! 2. `x_S = Sigma^-1 (r_S - A_SL z_L - A_SR z_R)` (`A_SL` reaches three rows into `L`);
//! 3. `x_L = z_L - H_L (C_L x_S)`, `x_R = z_R - H_R (C_R x_S)`: three terms per row,
//!    whatever `w`.
//!
//! [`SplitTwisted::solve_in_place`] does these steps one after the other: it is the reference
//! of the stepping kernel (`fe::integrate::band_step`), which runs the two halves' chains in
//! four lanes and does the same operations in the same order.

use super::banded::HALF_BANDWIDTH;
use super::error::FactorError;
use super::profile::SymmetricProfile;
use super::twisted::{TwistedLdl, TWISTED_MIN_ORDER};

/// Most separator rows (three, or four to make the halves equal).
pub const MAX_SEPARATOR: usize = HALF_BANDWIDTH + 1;

/// Smallest order split (each half at least [`TWISTED_MIN_ORDER`]).
pub const SPLIT_MIN_ORDER: usize = 2 * TWISTED_MIN_ORDER + HALF_BANDWIDTH;

/// The split factor (see the module doc).
#[derive(Debug, Clone)]
pub struct SplitTwisted {
    n: usize,
    /// Order of each half.
    half: usize,
    /// Separator rows.
    width: usize,
    left: TwistedLdl,
    right: TwistedLdl,
    /// `coupling[k][t]`: `A(c + k, c - 3 + t)` for `t < 3` (the left half's last rows), then
    /// `A(c + k, c + w + t - 3)` for `t = 3..6` (the right half's first rows).
    coupling: [[f64; 2 * HALF_BANDWIDTH]; MAX_SEPARATOR],
    /// `Sigma = L L^T`: `schur[k][l] = L(k, l)` for `l < k`, `1 / L(k, k)` on the diagonal
    /// (a `w x w` solve in registers, without divisions).
    schur: [[f64; MAX_SEPARATOR]; MAX_SEPARATOR],
    /// `h[t][i]`: column `t` of `H_L` (rows `0..c`) and `H_R` (rows `c+w..n`) in row order,
    /// zero in the separator's rows.
    h: [Vec<f64>; HALF_BANDWIDTH],
}

/// The rows `first..first + order` of the band `a`, as a band of its own.
fn block(a: &SymmetricProfile, first: usize, order: usize) -> SymmetricProfile {
    let mut b = SymmetricProfile::banded(order, HALF_BANDWIDTH);
    for i in 0..order {
        for j in i.saturating_sub(HALF_BANDWIDTH)..=i {
            b.add(i, j, a.get(first + i, first + j));
        }
    }
    b
}

impl SplitTwisted {
    /// Factorises `a`; `None` if it is not a band of half-bandwidth 3 or is smaller than
    /// [`SPLIT_MIN_ORDER`]; a [`FactorError`] with the failing pivot's row if it is not
    /// positive definite (`name` labels it).
    pub fn new(a: &SymmetricProfile, name: &str) -> Result<Option<Self>, FactorError> {
        let n = a.order();
        let banded = a
            .first_columns()
            .iter()
            .enumerate()
            .all(|(i, &f)| i - f <= HALF_BANDWIDTH);
        if n < SPLIT_MIN_ORDER || !banded {
            return Ok(None);
        }
        let width = HALF_BANDWIDTH + (n - HALF_BANDWIDTH) % 2;
        let half = (n - width) / 2;
        let c = half;
        let offset = |e: FactorError, first: usize| match e {
            FactorError::NonPositivePivot {
                matrix,
                index,
                pivot,
            } => FactorError::NonPositivePivot {
                matrix,
                index: index + first,
                pivot,
            },
        };
        let (Some(left), Some(right)) = (
            TwistedLdl::new(&block(a, 0, half), name).map_err(|e| offset(e, 0))?,
            TwistedLdl::new(&block(a, c + width, half), name).map_err(|e| offset(e, c + width))?,
        ) else {
            return Ok(None);
        };
        let mut coupling = [[0.0; 2 * HALF_BANDWIDTH]; MAX_SEPARATOR];
        for (k, row) in coupling.iter_mut().enumerate().take(width) {
            for t in 0..HALF_BANDWIDTH {
                row[t] = a.get(c + k, c - HALF_BANDWIDTH + t);
                row[HALF_BANDWIDTH + t] = a.get(c + k, c + width + t);
            }
        }
        // H = A_half^-1 E_half, column by column
        let mut h: [Vec<f64>; HALF_BANDWIDTH] = std::array::from_fn(|_| vec![0.0; n]);
        for (t, ht) in h.iter_mut().enumerate() {
            let mut col_l = vec![0.0; half];
            col_l[half - HALF_BANDWIDTH + t] = 1.0;
            left.solve_in_place(&mut col_l);
            ht[..half].copy_from_slice(&col_l);
            let mut col_r = vec![0.0; half];
            col_r[t] = 1.0;
            right.solve_in_place(&mut col_r);
            ht[c + width..].copy_from_slice(&col_r);
        }
        // G_half(i, l) = sum_t H_half(i, t) C_half(t, l), at the rows next to the separator
        let g = |i: usize, l: usize| -> f64 {
            let side = if i < c { 0 } else { HALF_BANDWIDTH };
            (0..HALF_BANDWIDTH)
                .map(|t| h[t][i] * coupling[l][side + t])
                .sum()
        };
        // Sigma = A_SS - A_SL G_L - A_SR G_R (A_S,half reaches three rows into each half)
        let mut sigma = SymmetricProfile::zeros(vec![0; width]);
        #[allow(clippy::needless_range_loop)] // k indexes the coupling and Sigma alike
        for k in 0..width {
            for l in 0..=k {
                let mut s = a.get(c + k, c + l);
                for t in 0..HALF_BANDWIDTH {
                    s -= coupling[k][t] * g(c - HALF_BANDWIDTH + t, l);
                    s -= coupling[k][HALF_BANDWIDTH + t] * g(c + width + t, l);
                }
                sigma.add(k, l, s);
            }
        }
        let chol = sigma.cholesky(name).map_err(|e| offset(e, c))?;
        let schur = std::array::from_fn(|k| {
            std::array::from_fn(|l| {
                if k < width && l < k {
                    chol.factor_entry(k, l)
                } else if k < width && l == k {
                    1.0 / chol.factor_entry(k, k)
                } else {
                    0.0
                }
            })
        });
        Ok(Some(Self {
            n,
            half,
            width,
            left,
            right,
            coupling,
            schur,
            h,
        }))
    }

    /// Order.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Order of each half (`c`, the first separator row).
    pub fn half(&self) -> usize {
        self.half
    }

    /// Separator rows (3 or 4).
    pub fn width(&self) -> usize {
        self.width
    }

    /// The halves' twisted factors, left then right.
    pub fn halves(&self) -> [&TwistedLdl; 2] {
        [&self.left, &self.right]
    }

    /// The columns of `H_L` and `H_R`, each in row order over all `n` rows (zero in the
    /// separator's).
    pub fn h(&self) -> &[Vec<f64>; HALF_BANDWIDTH] {
        &self.h
    }

    /// Step 3's coefficients `C_L x_S` (for the left half's rows) and `C_R x_S` (the right
    /// half's).
    pub fn corrections(&self, xs: &[f64; MAX_SEPARATOR]) -> [[f64; HALF_BANDWIDTH]; 2] {
        std::array::from_fn(|side| {
            std::array::from_fn(|t| {
                let mut d = 0.0;
                for (k, x) in xs.iter().enumerate().take(self.width) {
                    d += self.coupling[k][side * HALF_BANDWIDTH + t] * x;
                }
                d
            })
        })
    }

    /// Step 2: `x_S` from the separator's right-hand side `r_S` and the halves' solutions
    /// `z` (in row order; only the three rows either side of the separator are read).
    pub fn separator(&self, r_s: &[f64], z: &[f64]) -> [f64; MAX_SEPARATOR] {
        let (c, w) = (self.half, self.width);
        let mut x = [0.0; MAX_SEPARATOR];
        for k in 0..w {
            let mut t = r_s[k];
            for j in 0..HALF_BANDWIDTH {
                t -= self.coupling[k][j] * z[c - HALF_BANDWIDTH + j];
                t -= self.coupling[k][HALF_BANDWIDTH + j] * z[c + w + j];
            }
            x[k] = t;
        }
        // Sigma x = t: L y = t, then L^T x = y
        let l = &self.schur;
        for k in 0..w {
            for j in 0..k {
                x[k] -= l[k][j] * x[j];
            }
            x[k] *= l[k][k];
        }
        for k in (0..w).rev() {
            for j in k + 1..w {
                x[k] -= l[j][k] * x[j];
            }
            x[k] *= l[k][k];
        }
        x
    }

    /// Solves `A x = r` in place, step by step (the reference of the stepping kernel).
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (n, c, w) = (self.n, self.half, self.width);
        assert_eq!(x.len(), n);
        let r_s: Vec<f64> = x[c..c + w].to_vec();
        self.left.solve_in_place(&mut x[..c]);
        self.right.solve_in_place(&mut x[c + w..]);
        let xs = self.separator(&r_s, x);
        x[c..c + w].copy_from_slice(&xs[..w]);
        let [dl, dr] = self.corrections(&xs);
        for (i, xi) in x.iter_mut().enumerate() {
            if i < c {
                *xi = back_substitute(*xi, &self.h, i, &dl);
            } else if i >= c + w {
                *xi = back_substitute(*xi, &self.h, i, &dr);
            }
        }
    }
}

/// Step 3 for row `i` of a half: `z_i - ((H(i,0) d_0 + H(i,1) d_1) + H(i,2) d_2)` with `d`
/// that half's [`SplitTwisted::corrections`] (the stepping kernel's expression).
#[inline(always)]
pub fn back_substitute(
    z: f64,
    h: &[Vec<f64>; HALF_BANDWIDTH],
    i: usize,
    d: &[f64; HALF_BANDWIDTH],
) -> f64 {
    z - (h[0][i] * d[0] + h[1][i] * d[1] + h[2][i] * d[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::fe::linalg::{assert_solves_like_cholesky, test_band as band};

    /// The split solve against the profile Cholesky's: the same `A^-1 b` by another
    /// elimination order, so equal to rounding. Bound 1e-13 of the largest entry, as for the
    /// twisted solve: a few hundred units of roundoff for these well-conditioned bands.
    #[test]
    fn the_split_solve_is_the_cholesky_solve() {
        const BOUND: f64 = 1e-13;
        for n in [27usize, 28, 29, 30, 61, 800, 801] {
            let t = SplitTwisted::new(&band(n, 0.7), "A").unwrap().unwrap();
            assert_eq!(2 * t.half() + t.width(), n);
            assert_solves_like_cholesky(n, BOUND, |x| t.solve_in_place(x));
        }
    }

    #[test]
    fn small_wide_or_indefinite_matrices_are_refused() {
        assert!(SplitTwisted::new(&band(26, 0.7), "A").unwrap().is_none());
        let wide = SymmetricProfile::banded(40, 4);
        assert!(SplitTwisted::new(&wide, "A").unwrap().is_none());
        let mut indefinite = band(40, 0.7);
        indefinite.add(30, 30, -100.0);
        assert!(matches!(
            SplitTwisted::new(&indefinite, "A"),
            Err(FactorError::NonPositivePivot { .. })
        ));
    }
}
