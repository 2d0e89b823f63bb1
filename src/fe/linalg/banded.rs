//! Bordered band storage for the stepping loop: the beam's half-bandwidth-3 matrices
//! (optionally with a few dense trailing rows, the coupled model's `y2` and `y1`) in
//! contiguous, padded, diagonal-major arrays, and their `L D L^T` factor.
//!
//! Rows `0..band` have `A_ij = 0` for `|i - j| > 3` among themselves; rows `band..n` (the
//! border, at most [`MAX_BORDER`]) may couple with every row. Storage:
//!
//! - band: the diagonal and the upper triangle only, row by row, `rows[3 + i][k] = A(i, i + k)`,
//!   `k = 0..4`, with three leading zero rows (and zero outside the matrix), so that
//!   `(A x)_i = sum_k rows[3 + i][k] x_(i + k) + sum_(k >= 1) rows[3 + i - k][k] x_(i - k)`
//!   is a gather with fixed offsets over a padded `x` (three zeros either side): no branch, no
//!   bounds check left in the loop, and each symmetric entry is stored (and streamed) once;
//! - border row `t`: `A(band + t, 0..=band + t)`, dense.
//!
//! The factor `A = L D L^T` (unit lower `L`, the profile Cholesky's `L_ij / L_jj` and
//! `D_jj = L_jj^2`, computed by [`super::ProfileCholesky`]: the border rows are last, so
//! `L` has no fill outside this pattern) solves in three passes: forward (`y_i = b_i -
//! sum_(k=1..3) L_(i,i-k) y_(i-k)`), scale by `D^-1`, backward (`x_j = y_j - sum_(k=1..3)
//! L_(j+k,j) x_(j+k)`). `L` is stored once, row by row with `1 / D` alongside
//! (`[L(i,i-3), L(i,i-2), L(i,i-1), 1/D_ii]`): the forward pass reads row `i`, the backward
//! pass the rows `j+1..=j+3` it has just read. Each pass's critical path is one multiply-add
//! per DOF: about 25 flops per DOF in all. [`band_row_product`] fixes a row product's order
//! of summation, which the one-way step's kernel (`fe::integrate::band_step`) repeats lane
//! by lane from [`BandedBordered::padded_rows`].

use super::error::FactorError;
use super::profile::SymmetricProfile;

/// Half-bandwidth of the band part.
pub const HALF_BANDWIDTH: usize = 3;
const PAD: usize = HALF_BANDWIDTH;

/// Most dense border rows accepted (the coupled model has 2).
pub const MAX_BORDER: usize = 8;

/// A vector laid out for the band kernels: `[0; 3] band [0; 3] border`.
#[derive(Debug, Clone, PartialEq)]
pub struct BandVector {
    data: Vec<f64>,
    band: usize,
}

impl BandVector {
    /// Zeros, for `band` band rows and `border` border rows.
    pub fn zeros(band: usize, border: usize) -> Self {
        Self {
            data: vec![0.0; band + 2 * PAD + border],
            band,
        }
    }

    /// The band part.
    #[inline]
    pub fn band(&self) -> &[f64] {
        &self.data[PAD..PAD + self.band]
    }

    /// The band part, mutable.
    #[inline]
    pub fn band_mut(&mut self) -> &mut [f64] {
        &mut self.data[PAD..PAD + self.band]
    }

    /// The border part.
    #[inline]
    pub fn border(&self) -> &[f64] {
        &self.data[self.band + 2 * PAD..]
    }

    /// The border part, mutable.
    #[inline]
    pub fn border_mut(&mut self) -> &mut [f64] {
        let b = self.band + 2 * PAD;
        &mut self.data[b..]
    }

    /// Band with its padding: `padded()[i + 3] = band()[i]`.
    #[inline]
    fn padded(&self) -> &[f64] {
        &self.data[..self.band + 2 * PAD]
    }

    /// Copies from a plain vector (band then border).
    pub fn copy_from(&mut self, x: &[f64]) {
        let band = self.band;
        self.band_mut().copy_from_slice(&x[..band]);
        self.border_mut().copy_from_slice(&x[band..]);
    }

    /// Copies to a plain vector (band then border).
    pub fn copy_to(&self, x: &mut [f64]) {
        x[..self.band].copy_from_slice(self.band());
        x[self.band..].copy_from_slice(self.border());
    }
}

/// Splits a profile into band rows and border rows: the band is the longest leading run of
/// rows within [`HALF_BANDWIDTH`] of the diagonal. `None` if the border would exceed
/// [`MAX_BORDER`] rows.
fn split(a: &SymmetricProfile) -> Option<usize> {
    let n = a.order();
    let band = a
        .first_columns()
        .iter()
        .enumerate()
        .position(|(i, &f)| i - f > HALF_BANDWIDTH)
        .unwrap_or(n);
    (n - band <= MAX_BORDER).then_some(band)
}

/// A symmetric matrix in bordered band storage (see the module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct BandedBordered {
    band: usize,
    /// `rows[3 + i][k] = A(i, i + k)`, `k = 0..4` (three leading zero rows, zero past the
    /// band): one contiguous stream for the product.
    rows: Vec<[f64; HALF_BANDWIDTH + 1]>,
    border: Vec<Vec<f64>>,
}

impl BandedBordered {
    /// Converts a profile matrix; `None` if it is not a band of half-bandwidth 3 with at most
    /// `MAX_BORDER` dense trailing rows.
    pub fn from_profile(a: &SymmetricProfile) -> Option<Self> {
        let band = split(a)?;
        Some(Self::from_entries(a.order(), band, |i, j| a.get(i, j)))
    }

    fn from_entries(n: usize, band: usize, entry: impl Fn(usize, usize) -> f64) -> Self {
        let mut rows = vec![[0.0; HALF_BANDWIDTH + 1]; PAD];
        rows.extend(
            (0..band)
                .map(|i| std::array::from_fn(|k| if i + k < band { entry(i, i + k) } else { 0.0 })),
        );
        let border = (band..n)
            .map(|r| (0..=r).map(|j| entry(r, j)).collect())
            .collect();
        Self { band, rows, border }
    }

    /// The band rows with their padding: `padded_rows()[3 + i][k] = A(i, i + k)`, zero
    /// outside the band (for fused kernels).
    #[inline]
    pub fn padded_rows(&self) -> &[[f64; HALF_BANDWIDTH + 1]] {
        &self.rows
    }

    /// Number of band rows.
    pub fn band_rows(&self) -> usize {
        self.band
    }

    /// Number of border rows.
    pub fn border_rows(&self) -> usize {
        self.border.len()
    }

    /// Order of the matrix.
    pub fn order(&self) -> usize {
        self.band + self.border.len()
    }

    /// `out = c b - A x - B z` for two matrices of the same layout (`out` in the band layout
    /// of a [`BandVector`]); no allocation, one pass over the band.
    pub fn negated_pair_product(
        a: &Self,
        x: &BandVector,
        b: &Self,
        z: &BandVector,
        load: &[f64],
        c: f64,
        out: &mut BandVector,
    ) {
        let n = a.band;
        assert!(b.band == n && x.band == n && z.band == n && out.band == n);
        assert_eq!(a.border.len(), b.border.len());
        let nb = a.border.len();
        assert!(load.len() == n + nb && x.border().len() == nb && z.border().len() == nb);
        let (xp, zp) = (x.padded(), z.padded());
        let lb = &load[..n];
        let o = &mut out.data[PAD..PAD + n];
        let four = |w: &[[f64; HALF_BANDWIDTH + 1]]| -> [[f64; HALF_BANDWIDTH + 1]; 4] {
            w.try_into().expect("windows of 4")
        };
        let seven = |w: &[f64]| -> [f64; 2 * PAD + 1] { w.try_into().expect("windows of 7") };
        let rows = a.rows.windows(4).zip(b.rows.windows(4));
        let xs = xp.windows(2 * PAD + 1).zip(zp.windows(2 * PAD + 1));
        for ((o, l), ((ra, rb), (xw, zw))) in o.iter_mut().zip(lb).zip(rows.zip(xs)) {
            *o = c * l
                - band_row_product(&four(ra), &seven(xw))
                - band_row_product(&four(rb), &seven(zw));
        }
        if nb == 0 {
            return;
        }
        // border columns of the band rows
        for t in 0..nb {
            let (xa, zb) = (x.border()[t], z.border()[t]);
            let (ra, rb) = (&a.border[t][..n], &b.border[t][..n]);
            for ((o, p), q) in out.band_mut().iter_mut().zip(ra).zip(rb) {
                *o -= p * xa + q * zb;
            }
        }
        // border rows
        for t in 0..nb {
            let r = n + t;
            let (ra, rb) = (&a.border[t], &b.border[t]);
            let mut s: f64 = ra[..n]
                .iter()
                .zip(x.band())
                .chain(ra[n..=r].iter().zip(&x.border()[..=t]))
                .map(|(p, q)| p * q)
                .sum();
            s += rb[..n]
                .iter()
                .zip(z.band())
                .chain(rb[n..=r].iter().zip(&z.border()[..=t]))
                .map(|(p, q)| p * q)
                .sum::<f64>();
            for u in t + 1..nb {
                s += a.border[u][r] * x.border()[u] + b.border[u][r] * z.border()[u];
            }
            out.border_mut()[t] = c * load[r] - s;
        }
    }
}

/// `(A x)_i` over the band from the padded row storage's rows `3 + i - 3 ..= 3 + i`
/// (`rows[k][m] = A(i - 3 + k, i - 3 + k + m)`, as `padded_rows().windows(4)` yields them),
/// with `x = [x_(i-3), .., x_(i+3)]` (zero outside the band): the upper entries left to
/// right, then the lower ones.
#[inline(always)]
pub fn band_row_product(
    rows: &[[f64; HALF_BANDWIDTH + 1]; HALF_BANDWIDTH + 1],
    x: &[f64; 2 * HALF_BANDWIDTH + 1],
) -> f64 {
    let [m3, m2, m1, r] = rows;
    let s = r[0] * x[3] + r[1] * x[4] + r[2] * x[5] + r[3] * x[6];
    s + m1[1] * x[2] + m2[2] * x[1] + m3[3] * x[0]
}

/// `A = L D L^T` of a [`BandedBordered`]-shaped matrix, for allocation-free solves.
#[derive(Debug, Clone)]
pub struct BandedLdl {
    band: usize,
    /// `rows[i] = [L(i, i - 3), L(i, i - 2), L(i, i - 1), 1 / D_ii]` (zero before column 0),
    /// with three zero rows past the band: the forward pass reads row `i`, the backward pass
    /// `L(j + k, j) = rows[j + k][3 - k]`, each entry stored once.
    rows: Vec<[f64; HALF_BANDWIDTH + 1]>,
    /// `1 / D` of the border rows.
    border_inverse_d: Vec<f64>,
    /// Border rows of `L`: `border[t][j] = L(band + t, j)`, j < band + t.
    border: Vec<Vec<f64>>,
}

impl BandedLdl {
    /// Factorises `a` (a profile matrix of the bordered band shape); `None` if `a` has
    /// another shape, a [`FactorError`] with the failing pivot's index if it is not positive
    /// definite (`name` labels it).
    pub fn new(a: &SymmetricProfile, name: &str) -> Result<Option<Self>, FactorError> {
        let Some(band) = split(a) else {
            return Ok(None);
        };
        let n = a.order();
        let chol = a.cholesky(name)?;
        let l = |i: usize, j: usize| chol.factor_entry(i, j);
        let diag: Vec<f64> = (0..n).map(|i| l(i, i)).collect();
        let unit = |i: usize, j: usize| l(i, j) / diag[j];
        let inverse_d: Vec<f64> = diag.iter().map(|d| 1.0 / (d * d)).collect();
        let mut rows: Vec<[f64; HALF_BANDWIDTH + 1]> = (0..band)
            .map(|i| {
                std::array::from_fn(|k| {
                    if k == HALF_BANDWIDTH {
                        inverse_d[i]
                    } else {
                        (i + k)
                            .checked_sub(HALF_BANDWIDTH)
                            .map_or(0.0, |j| unit(i, j))
                    }
                })
            })
            .collect();
        rows.extend([[0.0; HALF_BANDWIDTH + 1]; PAD]);
        let border = (band..n)
            .map(|r| (0..r).map(|j| unit(r, j)).collect())
            .collect();
        Ok(Some(Self {
            band,
            rows,
            border_inverse_d: inverse_d[band..].to_vec(),
            border,
        }))
    }

    /// Number of border rows.
    pub fn border_rows(&self) -> usize {
        self.border.len()
    }

    /// Order of the factor.
    pub fn order(&self) -> usize {
        self.band + self.border.len()
    }

    /// Number of band rows.
    pub fn band_rows(&self) -> usize {
        self.band
    }

    /// Solves `A x = b` in place (`b` in, `x` out, in a [`BandVector`]); no allocation.
    pub fn solve_in_place(&self, x: &mut BandVector) {
        let n = self.band;
        let nb = self.border.len();
        assert!(x.band == n && x.border().len() == nb);
        let rows = &self.rows[..n + PAD];
        // forward, band: w[i + 3] = b_i - L(i,i-3) w[i] - L(i,i-2) w[i+1] - L(i,i-1) w[i+2]
        {
            let w = &mut x.data[PAD..PAD + n];
            let (mut y3, mut y2, mut y1) = (0.0, 0.0, 0.0);
            for (w, r) in w.iter_mut().zip(rows) {
                let y = *w - r[0] * y3 - r[1] * y2 - r[2] * y1;
                *w = y;
                (y3, y2, y1) = (y2, y1, y);
            }
        }
        // forward, border
        for t in 0..nb {
            let row = &self.border[t];
            let mut s: f64 = row[..n].iter().zip(x.band()).map(|(a, b)| a * b).sum();
            for u in 0..t {
                s += row[n + u] * x.border()[u];
            }
            x.border_mut()[t] -= s;
        }
        // scale
        for (v, r) in x.band_mut().iter_mut().zip(rows) {
            *v *= r[HALF_BANDWIDTH];
        }
        for (v, d) in x.border_mut().iter_mut().zip(&self.border_inverse_d) {
            *v *= d;
        }
        // backward, border
        for t in (0..nb).rev() {
            let mut s = x.border()[t];
            for u in t + 1..nb {
                s -= self.border[u][n + t] * x.border()[u];
            }
            x.border_mut()[t] = s;
        }
        for t in 0..nb {
            let xt = x.border()[t];
            for (v, l) in x.band_mut().iter_mut().zip(&self.border[t][..n]) {
                *v -= l * xt;
            }
        }
        // backward, band: x_j = y_j - L(j+1,j) x_(j+1) - L(j+2,j) x_(j+2) - L(j+3,j) x_(j+3)
        let w = &mut x.data[PAD..PAD + n];
        let (mut x1, mut x2, mut x3) = (0.0, 0.0, 0.0);
        for j in (0..n).rev() {
            let v = w[j] - rows[j + 3][0] * x3 - rows[j + 2][1] * x2 - rows[j + 1][2] * x1;
            w[j] = v;
            (x3, x2, x1) = (x2, x1, v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rounding of a solve or product with a well-conditioned matrix of order ~20.
    const TOLERANCE: f64 = 1e-12;

    fn bordered(band: usize, border: usize) -> SymmetricProfile {
        let n = band + border;
        let first = (0..n)
            .map(|i| if i < band { i.saturating_sub(3) } else { i % 2 })
            .collect();
        let mut a = SymmetricProfile::zeros(first);
        for i in 0..n {
            a.add(i, i, 8.0 + i as f64);
            for k in 1..=3 {
                if i >= k {
                    a.add(i, i - k, 0.3 * (i as f64 * 0.37 + k as f64).sin());
                }
            }
            if i >= band {
                for j in (i % 2)..i.saturating_sub(3) {
                    a.add(i, j, 0.05 * (j as f64 + 1.0).cos());
                }
            }
        }
        a
    }

    fn padded(x: &[f64], band: usize) -> BandVector {
        let mut v = BandVector::zeros(band, x.len() - band);
        v.copy_from(x);
        v
    }

    #[test]
    fn ldl_solve_and_pair_product_match_the_profile_kernels() {
        for (band, border) in [(17, 0), (16, 2), (5, 1)] {
            let a = bordered(band, border);
            let n = a.order();
            let b = BandedBordered::from_profile(&a).expect("bordered band");
            assert_eq!((b.band_rows(), b.border_rows()), (band, border));
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() + 0.2).collect();
            let z: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).cos()).collect();
            let load: Vec<f64> = (0..n).map(|i| i as f64 * 0.1).collect();
            // profile reference: 2 load - A x - A z
            let mut want: Vec<f64> = load.iter().map(|l| 2.0 * l).collect();
            a.mul_vec_add(-1.0, &x, &mut want);
            a.mul_vec_add(-1.0, &z, &mut want);
            let mut out = BandVector::zeros(band, border);
            BandedBordered::negated_pair_product(
                &b,
                &padded(&x, band),
                &b,
                &padded(&z, band),
                &load,
                2.0,
                &mut out,
            );
            let mut got = vec![0.0; n];
            out.copy_to(&mut got);
            for (g, w) in got.iter().zip(&want) {
                assert!((g - w).abs() < TOLERANCE, "product {g} vs {w}");
            }
            // solve
            let ldl = BandedLdl::new(&a, "A").unwrap().expect("bordered band");
            let mut rhs = vec![0.0; n];
            a.mul_vec(&x, &mut rhs);
            let mut v = padded(&rhs, band);
            ldl.solve_in_place(&mut v);
            v.copy_to(&mut got);
            for (g, w) in got.iter().zip(&x) {
                assert!((g - w).abs() < TOLERANCE, "solve {g} vs {w}");
            }
        }
    }

    #[test]
    fn an_indefinite_bordered_band_names_the_failing_pivot() {
        // (16, 2): a negative diagonal entry in the band, then one in the border
        for failing in [9, 17] {
            let mut a = bordered(16, 2);
            a.add(failing, failing, -40.0);
            let e = BandedLdl::new(&a, "S").unwrap_err();
            assert!(
                matches!(&e, FactorError::NonPositivePivot { matrix, index, pivot }
                    if matrix == "S" && *index == failing && *pivot < 0.0),
                "{e:?}"
            );
        }
    }

    #[test]
    fn a_dense_matrix_is_not_a_bordered_band() {
        let a = SymmetricProfile::zeros(vec![0; MAX_BORDER + 6]);
        assert!(BandedBordered::from_profile(&a).is_none());
    }
}
