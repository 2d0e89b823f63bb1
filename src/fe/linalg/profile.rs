//! Symmetric matrices in profile (skyline) storage, and their Cholesky factor `A = L L^T`.
//!
//! Row `i` stores its entries from its first non-zero column `first[i]` to the diagonal,
//! contiguously. A banded matrix (the clamped beam: half-bandwidth 3) is the special case
//! `first[i] = i - 3`; a bordered band (the coupled model, whose suspension row couples with
//! every boom DOF) keeps its dense rows last so that the factor has no fill outside the
//! profile. The Cholesky factor has the same profile as the matrix (fill stays inside the
//! envelope), so it is computed in place of a copy, once; solving with it is allocation-free.

use super::error::FactorError;

/// A symmetric matrix in row-profile storage (lower triangle, diagonal included).
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricProfile {
    first: Vec<usize>,
    start: Vec<usize>,
    data: Vec<f64>,
}

impl SymmetricProfile {
    /// A zero matrix where row `i` holds columns `first[i]..=i` (`first[i] <= i`).
    pub fn zeros(first: Vec<usize>) -> Self {
        let mut start = Vec::with_capacity(first.len() + 1);
        let mut total = 0;
        start.push(0);
        for (i, &f) in first.iter().enumerate() {
            assert!(f <= i, "row {i}: first column {f} is right of the diagonal");
            total += i - f + 1;
            start.push(total);
        }
        Self {
            first,
            start,
            data: vec![0.0; total],
        }
    }

    /// A zero banded matrix of order `n` and half-bandwidth `bandwidth`.
    pub fn banded(n: usize, bandwidth: usize) -> Self {
        Self::zeros((0..n).map(|i| i.saturating_sub(bandwidth)).collect())
    }

    /// A zero matrix with the same profile.
    pub fn zeros_like(&self) -> Self {
        Self {
            first: self.first.clone(),
            start: self.start.clone(),
            data: vec![0.0; self.data.len()],
        }
    }

    /// Order of the matrix.
    pub fn order(&self) -> usize {
        self.first.len()
    }

    /// First stored column of each row.
    pub fn first_columns(&self) -> &[usize] {
        &self.first
    }

    /// Number of stored entries (lower triangle).
    pub fn stored_entries(&self) -> usize {
        self.data.len()
    }

    fn index(&self, i: usize, j: usize) -> Option<usize> {
        let (i, j) = if j > i { (j, i) } else { (i, j) };
        (j >= self.first[i]).then(|| self.start[i] + j - self.first[i])
    }

    /// Entry `(i, j)` (zero outside the profile).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.index(i, j).map_or(0.0, |k| self.data[k])
    }

    /// Adds `value` to entries `(i, j)` and `(j, i)` (stored once). Panics outside the
    /// profile: the profile is fixed by the assembly before any value is added.
    pub fn add(&mut self, i: usize, j: usize, value: f64) {
        let k = self
            .index(i, j)
            .unwrap_or_else(|| panic!("entry ({i}, {j}) is outside the profile"));
        self.data[k] += value;
    }

    /// `self = a self + b other`, for matrices of the same profile.
    pub fn scale_add(&mut self, a: f64, b: f64, other: &Self) {
        assert_eq!(self.first, other.first, "profiles differ");
        for (x, y) in self.data.iter_mut().zip(&other.data) {
            *x = a * *x + b * y;
        }
    }

    /// `a self + b other` as a new matrix on the union of the two profiles.
    pub fn combine(a: f64, x: &Self, b: f64, y: &Self) -> Self {
        assert_eq!(x.order(), y.order(), "orders differ");
        let first = x
            .first
            .iter()
            .zip(&y.first)
            .map(|(&p, &q)| p.min(q))
            .collect();
        let mut out = Self::zeros(first);
        for m in [(a, x), (b, y)] {
            for i in 0..m.1.order() {
                for j in m.1.first[i]..=i {
                    out.add(i, j, m.0 * m.1.get(i, j));
                }
            }
        }
        out
    }

    /// Row `i`'s stored entries, columns `first[i]..=i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[self.start[i]..self.start[i + 1]]
    }

    /// `y = A x` (overwrites `y`); no allocation.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let n = self.order();
        assert!(x.len() == n && y.len() == n);
        y.fill(0.0);
        self.mul_vec_add(1.0, x, y);
    }

    /// `y += c A x`; no allocation.
    pub fn mul_vec_add(&self, c: f64, x: &[f64], y: &mut [f64]) {
        let n = self.order();
        assert!(x.len() == n && y.len() == n);
        for i in 0..n {
            let f = self.first[i];
            let row = &self.data[self.start[i]..self.start[i + 1]];
            let (off, diag) = row.split_at(row.len() - 1);
            let xi = c * x[i];
            let mut acc = diag[0] * xi;
            for ((a, xj), yj) in off.iter().zip(&x[f..i]).zip(&mut y[f..i]) {
                acc += a * c * xj;
                *yj += a * xi;
            }
            y[i] += acc;
        }
    }

    /// The full dense matrix, row-major `n x n` (for small systems and tests).
    pub fn to_dense(&self) -> Vec<f64> {
        let n = self.order();
        let mut d = vec![0.0; n * n];
        for i in 0..n {
            for j in self.first[i]..=i {
                let v = self.get(i, j);
                d[i * n + j] = v;
                d[j * n + i] = v;
            }
        }
        d
    }

    /// Cholesky factor `A = L L^T`, computed once. `name` labels the matrix in the error.
    pub fn cholesky(&self, name: &str) -> Result<ProfileCholesky, FactorError> {
        ProfileCholesky::new(self, name)
    }
}

/// The Cholesky factor `L` of a [`SymmetricProfile`] matrix, in the same profile.
#[derive(Debug, Clone)]
pub struct ProfileCholesky {
    l: SymmetricProfile,
    inverse_diagonal: Vec<f64>,
}

impl ProfileCholesky {
    /// Factorises `a` (row-oriented, Jennings' profile Cholesky):
    /// `L_ij = (A_ij - sum_k L_ik L_jk) / L_jj`, `L_ii = sqrt(A_ii - sum_k L_ik^2)`, the sums over
    /// the columns both rows store. A pivot `<= 0` (or not finite) means `a` is not positive
    /// definite: [`FactorError::NonPositivePivot`] with its index and value.
    pub fn new(a: &SymmetricProfile, name: &str) -> Result<Self, FactorError> {
        let mut l = a.clone();
        let n = l.order();
        let mut inverse_diagonal = vec![0.0; n];
        for i in 0..n {
            let fi = l.first[i];
            #[allow(clippy::needless_range_loop)] // j indexes rows of L, not one slice
            for j in fi..i {
                let fj = l.first[j];
                let k0 = fi.max(fj);
                let (ri, rj) = (l.start[i], l.start[j]);
                let mut s = l.data[ri + j - fi];
                for k in k0..j {
                    s -= l.data[ri + k - fi] * l.data[rj + k - fj];
                }
                l.data[ri + j - fi] = s * inverse_diagonal[j];
            }
            let ri = l.start[i];
            let mut d = l.data[ri + i - fi];
            for k in fi..i {
                let v = l.data[ri + k - fi];
                d -= v * v;
            }
            if !(d > 0.0 && d.is_finite()) {
                return Err(FactorError::NonPositivePivot {
                    matrix: name.to_string(),
                    index: i,
                    pivot: d,
                });
            }
            let lii = d.sqrt();
            l.data[ri + i - fi] = lii;
            inverse_diagonal[i] = 1.0 / lii;
        }
        Ok(Self {
            l,
            inverse_diagonal,
        })
    }

    /// Order of the factor.
    pub fn order(&self) -> usize {
        self.l.order()
    }

    /// Entry `L_ij` of the factor (`j <= i`; zero outside the profile).
    pub fn factor_entry(&self, i: usize, j: usize) -> f64 {
        if j > i {
            0.0
        } else {
            self.l.get(i, j)
        }
    }

    /// Solves `L y = b` in place.
    pub fn solve_lower_in_place(&self, x: &mut [f64]) {
        let l = &self.l;
        assert_eq!(x.len(), l.order());
        for i in 0..l.order() {
            let f = l.first[i];
            let row = &l.data[l.start[i]..l.start[i + 1] - 1];
            let mut s = x[i];
            for (a, xj) in row.iter().zip(&x[f..i]) {
                s -= a * xj;
            }
            x[i] = s * self.inverse_diagonal[i];
        }
    }

    /// Solves `L^T y = b` in place.
    pub fn solve_upper_in_place(&self, x: &mut [f64]) {
        let l = &self.l;
        assert_eq!(x.len(), l.order());
        for i in (0..l.order()).rev() {
            let f = l.first[i];
            let xi = x[i] * self.inverse_diagonal[i];
            x[i] = xi;
            let row = &l.data[l.start[i]..l.start[i + 1] - 1];
            for (a, xj) in row.iter().zip(&mut x[f..i]) {
                *xj -= a * xi;
            }
        }
    }

    /// Solves `A x = b` in place (`b` in, `x` out); no allocation.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        self.solve_lower_in_place(x);
        self.solve_upper_in_place(x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rounding of a solve with a well-conditioned matrix of order ~10.
    const SOLVE_TOLERANCE: f64 = 1e-12;

    fn test_matrix() -> SymmetricProfile {
        // bordered band: band 2 plus a dense last row
        let n = 9;
        let mut first: Vec<usize> = (0..n).map(|i: usize| i.saturating_sub(2)).collect();
        first[n - 1] = 0;
        let mut a = SymmetricProfile::zeros(first);
        for i in 0..n {
            a.add(i, i, 6.0 + i as f64);
            if i >= 1 {
                a.add(i, i - 1, -1.0);
            }
            if i >= 2 {
                a.add(i, i - 2, 0.5);
            }
        }
        for j in 0..n - 3 {
            a.add(n - 1, j, 0.1 * (j as f64 + 1.0));
        }
        a
    }

    #[test]
    fn solve_reproduces_the_right_hand_side() {
        let a = test_matrix();
        let n = a.order();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() + 0.2).collect();
        let mut b = vec![0.0; n];
        a.mul_vec(&x, &mut b);
        // dense check of mul_vec
        let d = a.to_dense();
        for i in 0..n {
            let bi: f64 = (0..n).map(|j| d[i * n + j] * x[j]).sum();
            assert!((bi - b[i]).abs() < SOLVE_TOLERANCE);
        }
        let c = a.cholesky("A").unwrap();
        c.solve_in_place(&mut b);
        for (xi, bi) in x.iter().zip(&b) {
            assert!((xi - bi).abs() < SOLVE_TOLERANCE, "{xi} vs {bi}");
        }
    }

    #[test]
    fn indefinite_matrix_names_the_pivot() {
        let mut a = SymmetricProfile::banded(3, 1);
        a.add(0, 0, 1.0);
        a.add(1, 0, 2.0);
        a.add(1, 1, 1.0);
        a.add(2, 2, 1.0);
        // second pivot: 1 - 2^2 = -3
        let e = a.cholesky("K").unwrap_err();
        assert_eq!(
            e,
            FactorError::NonPositivePivot {
                matrix: "K".into(),
                index: 1,
                pivot: -3.0
            }
        );
        assert_eq!(e.to_string(), "K is not positive definite (pivot 1 = -3)");
        // at the fe boundary: the crate's error, same matrix and index
        let n = crate::error::NumericalError::from(e);
        assert!(matches!(
            &n,
            crate::error::NumericalError::NotPositiveDefinite { matrix, index: 1 } if matrix == "K"
        ));
        assert_eq!(n.to_string(), "K is not positive definite (pivot 1)");
    }

    #[test]
    fn non_finite_pivot_is_named() {
        let mut a = SymmetricProfile::banded(3, 1);
        a.add(0, 0, 1.0);
        a.add(1, 1, 1.0);
        a.add(2, 2, f64::NAN);
        let e = a.cholesky("M").unwrap_err();
        assert!(
            matches!(e, FactorError::NonPositivePivot { index: 2, pivot, .. } if pivot.is_nan()),
            "{e:?}"
        );
    }
}
