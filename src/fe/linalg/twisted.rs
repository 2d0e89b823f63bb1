//! `A = P^T L D L^T P` of a symmetric band of half-bandwidth 3 in the twisted order: the
//! top half eliminated downwards and the bottom half upwards at once, so that each
//! substitution is two independent dependency chains instead of one (a "burn at both ends"
//! or twisted factorisation; Parlett and Dhillon 1997 for the tridiagonal case).
//!
//! Positions `p` of the permuted matrix: `p = i` for the top rows `i < m`, `p = n - 1 + m - i`
//! for the bottom rows `i >= m` (the last row first), `m = (n - 3) / 2`. In this order the
//! top rows (positions `0..m`) and the bottom body (positions `m..n-3`, rows `n-1` down to
//! `m+3`) each couple only with their own three predecessors, like a band; the last three
//! positions (the rows `m+2, m+1, m` at the junction) also couple with the top's last three
//! rows. Elimination in this order fills nothing outside that pattern, so `L` is stored as
//! a band in positions (`rows[p] = [L(p,p-3), L(p,p-2), L(p,p-1), 1/D_p]`, zero where a
//! predecessor is not a neighbour) plus the 3 x 3 `spike[f][t] = L(n-3+f, m-3+t)`.
//!
//! A solve: forward over the top chain (`0..m`) and the bottom body (`m..n-3`) side by side,
//! then the three junction rows; scale by `1/D`; backward over the junction rows, then the
//! top chain (`m-1..0`, reading the junction through the spike) and the bottom body
//! (`n-4..m`) side by side. Each pass's loop-carried latency is one multiply-add per two
//! rows. [`TwistedLdl::solve_in_place`] is the plain sequential solve, the reference of the
//! stepping kernel (`fe::integrate::band_step`), which does the same operations in the same
//! order.

use super::banded::HALF_BANDWIDTH;
use super::error::FactorError;
use super::profile::SymmetricProfile;

/// Smallest order factorised twisted (both chains at least three rows).
pub const TWISTED_MIN_ORDER: usize = 12;

/// The twisted `L D L^T` factor (see the module doc).
#[derive(Debug, Clone)]
pub struct TwistedLdl {
    n: usize,
    m: usize,
    /// `rows[p] = [L(p,p-3), L(p,p-2), L(p,p-1), 1/D_p]` in positions, then three zero rows.
    rows: Vec<[f64; HALF_BANDWIDTH + 1]>,
    /// `spike[f][t] = L(n-3+f, m-3+t)`: the junction rows' coupling with the top's end.
    spike: [[f64; HALF_BANDWIDTH]; HALF_BANDWIDTH],
}

impl TwistedLdl {
    /// Factorises `a`; `None` if `a` is not a band of half-bandwidth 3 (or is smaller than
    /// [`TWISTED_MIN_ORDER`]), a [`FactorError`] with the failing pivot's position if it is
    /// not positive definite (`name` labels it).
    pub fn new(a: &SymmetricProfile, name: &str) -> Result<Option<Self>, FactorError> {
        let n = a.order();
        let banded = a
            .first_columns()
            .iter()
            .enumerate()
            .all(|(i, &f)| i - f <= HALF_BANDWIDTH);
        if n < TWISTED_MIN_ORDER || !banded {
            return Ok(None);
        }
        let m = (n - HALF_BANDWIDTH) / 2;
        let pos = |i: usize| if i < m { i } else { n - 1 + m - i };
        let orig = |p: usize| if p < m { p } else { n - 1 + m - p };
        let neighbours =
            |i: usize| i.saturating_sub(HALF_BANDWIDTH)..(i + HALF_BANDWIDTH + 1).min(n);
        let first: Vec<usize> = (0..n)
            .map(|p| {
                neighbours(orig(p))
                    .map(pos)
                    .filter(|&q| q <= p)
                    .min()
                    .unwrap_or(p)
            })
            .collect();
        let mut permuted = SymmetricProfile::zeros(first);
        for p in 0..n {
            let i = orig(p);
            for j in neighbours(i) {
                let q = pos(j);
                if q <= p {
                    permuted.add(p, q, a.get(i, j));
                }
            }
        }
        let chol = permuted.cholesky(name)?;
        let l = |p: usize, q: usize| chol.factor_entry(p, q);
        let unit = |p: usize, q: usize| l(p, q) / l(q, q);
        let mut rows: Vec<[f64; HALF_BANDWIDTH + 1]> = (0..n)
            .map(|p| {
                std::array::from_fn(|k| {
                    if k == HALF_BANDWIDTH {
                        1.0 / (l(p, p) * l(p, p))
                    } else {
                        // a bottom row does not reach back into the top chain
                        (p + k)
                            .checked_sub(HALF_BANDWIDTH)
                            .filter(|&q| p < m || q >= m)
                            .map_or(0.0, |q| unit(p, q))
                    }
                })
            })
            .collect();
        rows.extend([[0.0; HALF_BANDWIDTH + 1]; HALF_BANDWIDTH]);
        let spike = std::array::from_fn(|f| {
            std::array::from_fn(|t| unit(n - HALF_BANDWIDTH + f, m - HALF_BANDWIDTH + t))
        });
        Ok(Some(Self { n, m, rows, spike }))
    }

    /// Order.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Length of the top chain (`m`).
    pub fn top_rows(&self) -> usize {
        self.m
    }

    /// Row of the matrix at position `p`.
    #[inline(always)]
    pub fn row_at(&self, p: usize) -> usize {
        if p < self.m {
            p
        } else {
            self.n - 1 + self.m - p
        }
    }

    /// The factor's rows in positions, then three zero rows.
    pub fn padded_rows(&self) -> &[[f64; HALF_BANDWIDTH + 1]] {
        &self.rows
    }

    /// `spike[f][t] = L(n-3+f, m-3+t)`.
    pub fn spike(&self) -> &[[f64; HALF_BANDWIDTH]; HALF_BANDWIDTH] {
        &self.spike
    }

    /// Solves `A x = b` in place, row by row (the reference of the stepping kernel).
    // positions index the factor, the spike and the work vector together
    #[allow(clippy::needless_range_loop)]
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (n, m) = (self.n, self.m);
        assert_eq!(x.len(), n);
        let h = HALF_BANDWIDTH;
        let mut w: Vec<f64> = (0..n).map(|p| x[self.row_at(p)]).collect();
        for p in 0..n {
            let r = &self.rows[p];
            let mut y = w[p];
            for k in 0..h {
                if let Some(q) = (p + k).checked_sub(h) {
                    y -= r[k] * w[q];
                }
            }
            if p >= n - h {
                for t in 0..h {
                    y -= self.spike[p - (n - h)][t] * w[m - h + t];
                }
            }
            w[p] = y;
        }
        for p in 0..n {
            w[p] *= self.rows[p][h];
        }
        for p in (0..n).rev() {
            let mut s = w[p];
            // the farthest row first, the nearest (the chain's last result) last
            for k in (1..=h).rev() {
                if p + k < n {
                    s -= self.rows[p + k][h - k] * w[p + k];
                }
            }
            if (m - h..m).contains(&p) {
                for f in 0..h {
                    s -= self.spike[f][p - (m - h)] * w[n - h + f];
                }
            }
            w[p] = s;
        }
        for (p, v) in w.into_iter().enumerate() {
            x[self.row_at(p)] = v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::fe::linalg::{assert_solves_like_cholesky, test_band as band};

    /// The twisted solve against the profile Cholesky's: the same `A^-1 b` by another
    /// elimination order, so equal to rounding. Bound 1e-13 of the largest entry: a few
    /// hundred units of roundoff for these well-conditioned (diagonally dominant) bands.
    #[test]
    fn the_twisted_solve_is_the_cholesky_solve() {
        const BOUND: f64 = 1e-13;
        for n in [12usize, 13, 14, 15, 40, 41, 801] {
            let t = TwistedLdl::new(&band(n, 0.7), "A").unwrap().unwrap();
            assert_solves_like_cholesky(n, BOUND, |x| t.solve_in_place(x));
        }
    }

    #[test]
    fn small_or_wide_matrices_are_not_factorised_twisted() {
        assert!(TwistedLdl::new(&band(11, 0.7), "A").unwrap().is_none());
        let wide = SymmetricProfile::banded(20, 4);
        assert!(TwistedLdl::new(&wide, "A").unwrap().is_none());
    }
}
