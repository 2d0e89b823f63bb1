//! The Newmark/HHT step on a band of half-bandwidth 3 without border rows (the one-way boom
//! under Rayleigh damping, the peer problem): the unfused sequence of [`super::newmark`]
//! (predict, `r = c b - C v~ - K u~`, solve `S a+ = r`, correct) with `S` split into two
//! halves and a separator, each half factorised in the twisted order ([`SplitTwisted`]), in
//! four passes over the DOFs:
//!
//! 1. predict `u~ = u + c_u1 v + c_u2 a`, `v~ = v + c_v a` (AVX-512: kept in registers);
//! 2. `r_i = c b_i - (C v~)_i - (K u~)_i` in blocks of [`BLOCK`] rows, each row's products
//!    summed as [`band_row_product`] sums them; a block whose coefficients repeat the
//!    matrix's periodic pattern bit for bit (every block of a uniform mesh but the first and
//!    the last: the element matrices are the same) takes them from registers instead of
//!    memory;
//! 3. the split solve: forward and backward substitution over the two halves' four chains
//!    (each half's top rows downwards and bottom rows upwards) side by side in one AVX
//!    register, the junction rows one by one, then the separator's `w x w` Schur system;
//! 4. the split solve's correction `a+ = z - H (C x_S)` and the corrector `u += dt v + b1 a +
//!    b2 a+`, `v += g1 a + g a+`, `a = a+`.
//!
//! Passes 1, 2 and 4 have no dependence between rows: one code, compiled for AVX-512, AVX2
//! and the portable lanes, chosen at run time ([`SimdLevel::detect`]); none uses a fused
//! multiply-add, so every level gives the same bits (tested). Pass 3's substitutions are the
//! solve's dependency chains, one multiply and one subtraction per row on each chain's
//! critical path: four at once instead of one quarters the latency that bounds the step. The
//! result is [`SplitTwisted::solve_in_place`]'s bit for bit (tested); against the row-by-row
//! `L D L^T` of [`crate::fe::linalg::BandedLdl`] it differs by rounding only.
//!
//! [`band_row_product`]: crate::fe::linalg::banded::band_row_product

use crate::fe::linalg::banded::HALF_BANDWIDTH;
use crate::fe::linalg::split_twisted::back_substitute;
use crate::fe::linalg::{BandedBordered, SplitTwisted, TwistedLdl, MAX_SEPARATOR};

const PAD: usize = HALF_BANDWIDTH;
type Row = [f64; HALF_BANDWIDTH + 1];

/// The instruction set the vectorisable passes are compiled for, detected once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // the x86 levels
pub enum SimdLevel {
    /// x86-64 with AVX-512F.
    Avx512,
    /// x86-64 with AVX2.
    Avx2,
    /// The portable lanes (what the target's baseline makes of them).
    Portable,
}

impl SimdLevel {
    /// The widest level this processor runs.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                return Self::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Self::Avx2;
            }
        }
        Self::Portable
    }

    /// Every level this processor runs, widest first (tests: they give the same bits).
    #[cfg(test)]
    pub fn available() -> Vec<Self> {
        let widest = Self::detect();
        [Self::Avx512, Self::Avx2, Self::Portable]
            .into_iter()
            .skip_while(|l| *l != widest)
            .collect()
    }
}

/// Rows per block: one AVX-512 register of doubles.
const BLOCK: usize = 8;

/// Terms of a row's product `(A x)_i` in [`band_row_product`]'s order, each with the offset
/// `m` of its `x_(i-3+m)`: the upper entries `A(i, i..=i+3)` left to right, then the lower
/// ones `A(i-1, i)`, `A(i-2, i)`, `A(i-3, i)`.
///
/// [`band_row_product`]: crate::fe::linalg::banded::band_row_product
const TERM_OFFSETS: [usize; 2 * HALF_BANDWIDTH + 1] = [3, 4, 5, 6, 2, 1, 0];

/// Terms per matrix.
const TERMS: usize = TERM_OFFSETS.len();

/// Coefficient planes of a block: `C`'s seven terms, then `K`'s.
const PLANES: usize = 2 * TERMS;

/// A block of rows' coefficients, plane-major (`block[p][lane]`).
type CoefficientBlock = [[f64; BLOCK]; PLANES];

/// The band step: the matrices by blocks of rows, the twisted factor of `S` and the work
/// vectors (allocated once).
#[derive(Debug, Clone)]
pub struct BandStep {
    n: usize,
    /// `S`, split and factorised twisted.
    split: SplitTwisted,
    /// Its halves by quads of positions.
    quads: QuadFactor,
    /// `C` and `K` by blocks of rows; rows past `n` are zero.
    coefficients: Vec<CoefficientBlock>,
    /// The periodic pattern (block 1's coefficients) and which blocks repeat it bit for bit.
    pattern: CoefficientBlock,
    regular: Vec<bool>,
    /// `b`, padded with zeros to whole blocks.
    load: Vec<f64>,
    /// Predicted displacement and velocity: three zeros, the rows, zeros to three past the
    /// last block.
    u_predicted: Vec<f64>,
    v_predicted: Vec<f64>,
    /// The right-hand side in rows (whole blocks).
    rhs: Vec<f64>,
    /// The forward result by quads of positions.
    work: Vec<[f64; 4]>,
    /// `a+` in rows.
    accel: Vec<f64>,
    level: SimdLevel,
}

/// Row `i`'s terms of `A` in [`TERM_OFFSETS`]' order (zero outside the matrix).
fn row_terms(a: &BandedBordered, i: usize) -> [f64; TERMS] {
    // padded_rows()[PAD + j][k] = A(j, j + k), three leading zero rows, zero past the band
    let rows = a.padded_rows();
    if i >= a.band_rows() {
        return [0.0; TERMS];
    }
    let upper = |k: usize| rows[PAD + i][k];
    let lower = |k: usize| rows[PAD + i - k][k];
    [
        upper(0),
        upper(1),
        upper(2),
        upper(3),
        lower(1),
        lower(2),
        lower(3),
    ]
}

fn same_bits(a: &CoefficientBlock, b: &CoefficientBlock) -> bool {
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .all(|(x, y)| x.to_bits() == y.to_bits())
}

impl BandStep {
    /// For `C`, `K` on a band of `n` rows without border rows, the load `b` and the twisted
    /// factor of `S`; `None` if the shapes disagree.
    pub fn new(
        damping: &BandedBordered,
        stiffness: &BandedBordered,
        load: &[f64],
        split: SplitTwisted,
    ) -> Option<Self> {
        let n = damping.band_rows();
        if damping.border_rows() != 0
            || stiffness.border_rows() != 0
            || stiffness.band_rows() != n
            || load.len() != n
            || split.order() != n
        {
            return None;
        }
        let blocks = n.div_ceil(BLOCK);
        let coefficients: Vec<CoefficientBlock> = (0..blocks)
            .map(|b| {
                let rows: [_; BLOCK] = std::array::from_fn(|lane| {
                    let i = b * BLOCK + lane;
                    (row_terms(damping, i), row_terms(stiffness, i))
                });
                std::array::from_fn(|p| {
                    std::array::from_fn(|lane| {
                        let (c, k) = &rows[lane];
                        if p < TERMS {
                            c[p]
                        } else {
                            k[p - TERMS]
                        }
                    })
                })
            })
            .collect();
        let pattern = coefficients
            .get(1)
            .copied()
            .unwrap_or([[0.0; BLOCK]; PLANES]);
        let regular = coefficients
            .iter()
            .enumerate()
            .map(|(b, c)| blocks > 2 && b > 0 && same_bits(c, &pattern))
            .collect();
        let mut padded_load = vec![0.0; blocks * BLOCK];
        padded_load[..n].copy_from_slice(load);
        Some(Self {
            n,
            quads: QuadFactor::new(&split),
            work: vec![[0.0; 4]; split.halves()[0].top_rows()],
            split,
            coefficients,
            pattern,
            regular,
            load: padded_load,
            u_predicted: vec![0.0; blocks * BLOCK + 2 * PAD],
            v_predicted: vec![0.0; blocks * BLOCK + 2 * PAD],
            rhs: vec![0.0; blocks * BLOCK],
            accel: vec![0.0; n],
            level: SimdLevel::detect(),
        })
    }

    /// The same kernels compiled for `level` (which the processor must run: tests).
    #[cfg(test)]
    pub fn with_level(mut self, level: SimdLevel) -> Self {
        assert!(
            SimdLevel::available().contains(&level),
            "{level:?} is not available"
        );
        self.level = level;
        self
    }

    /// Blocks whose coefficients come from registers (tests).
    #[cfg(test)]
    pub fn regular_blocks(&self) -> usize {
        self.regular.iter().filter(|r| **r).count()
    }

    /// One step with `load_scale` `c` on the load given to [`BandStep::new`];
    /// `predictor = [c_u1, c_u2, c_v]`, `corrector = [dt, b1, b2, g1, g]`.
    pub fn step(
        &mut self,
        load_scale: f64,
        state: (&mut [f64], &mut [f64], &mut [f64]),
        predictor: [f64; 3],
        corrector: [f64; 5],
    ) {
        let n = self.n;
        let (u, v, a) = state;
        assert!(u.len() == n && v.len() == n && a.len() == n);
        match self.level {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the level was detected on this processor (`detect`, `with_level`).
            SimdLevel::Avx512 => unsafe {
                independent_avx512(self, load_scale, (&*u, &*v, &*a), predictor)
            },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above.
            SimdLevel::Avx2 => unsafe {
                independent_avx2(self, load_scale, (&*u, &*v, &*a), predictor)
            },
            // SAFETY: the portable lanes run everywhere.
            _ => unsafe {
                independent::<[f64; BLOCK]>(self, load_scale, (&*u, &*v, &*a), predictor)
            },
        }
        let (split, quads, rhs) = (&self.split, &self.quads, &self.rhs[..n]);
        let (work, z) = (&mut self.work, &mut self.accel);
        let xs = match self.level {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above (AVX-512F includes AVX2).
            SimdLevel::Avx512 | SimdLevel::Avx2 => unsafe {
                solve_avx2(split, quads, rhs, work, z)
            },
            _ => solve::<[f64; 4]>(split, quads, rhs, work, z),
        };
        let z = &self.accel[..];
        match self.level {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above.
            SimdLevel::Avx512 => unsafe { correct_avx512(z, split, &xs, (u, v, a), corrector) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above.
            SimdLevel::Avx2 => unsafe { correct_avx2(z, split, &xs, (u, v, a), corrector) },
            // SAFETY: as above.
            _ => unsafe { correct::<[f64; BLOCK]>(z, split, &xs, (u, v, a), corrector) },
        }
    }
}

/// Eight doubles, added and multiplied lane by lane with the IEEE operations of `f64` (no
/// fused multiply-add: the lanes round exactly as the scalar code).
trait Lanes: Copy {
    /// Loads `p[0..8]` (unaligned).
    ///
    /// # Safety
    /// `p` must be valid for reading 8 doubles, and the processor must run the type's
    /// instructions.
    unsafe fn load(p: *const f64) -> Self;
    /// Stores into `p[0..8]` (unaligned).
    ///
    /// # Safety
    /// `p` must be valid for writing 8 doubles, as for [`Lanes::load`].
    unsafe fn store(self, p: *mut f64);
    fn splat(x: f64) -> Self;
    fn add(self, other: Self) -> Self;
    fn sub(self, other: Self) -> Self;
    fn mul(self, other: Self) -> Self;
}

/// The portable lanes.
impl Lanes for [f64; BLOCK] {
    #[inline(always)]
    unsafe fn load(p: *const f64) -> Self {
        // SAFETY: the caller's contract.
        unsafe { std::ptr::read_unaligned(p as *const [f64; BLOCK]) }
    }
    #[inline(always)]
    unsafe fn store(self, p: *mut f64) {
        // SAFETY: the caller's contract.
        unsafe { std::ptr::write_unaligned(p as *mut [f64; BLOCK], self) }
    }
    #[inline(always)]
    fn splat(x: f64) -> Self {
        [x; BLOCK]
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] + o[l])
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] - o[l])
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] * o[l])
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Lanes;
    use std::arch::x86_64::*;

    /// One AVX-512 register.
    #[derive(Clone, Copy)]
    pub(super) struct Avx512(__m512d);

    /// Two AVX registers.
    #[derive(Clone, Copy)]
    pub(super) struct Avx2([__m256d; 2]);

    // SAFETY (every block below): the types are only used inside functions compiled with
    // their target feature, reached only after `SimdLevel::detect` found it.
    impl Lanes for Avx512 {
        #[inline(always)]
        unsafe fn load(p: *const f64) -> Self {
            unsafe { Self(_mm512_loadu_pd(p)) }
        }
        #[inline(always)]
        unsafe fn store(self, p: *mut f64) {
            unsafe { _mm512_storeu_pd(p, self.0) }
        }
        #[inline(always)]
        fn splat(x: f64) -> Self {
            unsafe { Self(_mm512_set1_pd(x)) }
        }
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            unsafe { Self(_mm512_add_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            unsafe { Self(_mm512_sub_pd(self.0, o.0)) }
        }
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            unsafe { Self(_mm512_mul_pd(self.0, o.0)) }
        }
    }

    impl Lanes for Avx2 {
        #[inline(always)]
        unsafe fn load(p: *const f64) -> Self {
            unsafe { Self([_mm256_loadu_pd(p), _mm256_loadu_pd(p.add(4))]) }
        }
        #[inline(always)]
        unsafe fn store(self, p: *mut f64) {
            unsafe {
                _mm256_storeu_pd(p, self.0[0]);
                _mm256_storeu_pd(p.add(4), self.0[1]);
            }
        }
        #[inline(always)]
        fn splat(x: f64) -> Self {
            unsafe { Self([_mm256_set1_pd(x); 2]) }
        }
        #[inline(always)]
        fn add(self, o: Self) -> Self {
            unsafe {
                Self([
                    _mm256_add_pd(self.0[0], o.0[0]),
                    _mm256_add_pd(self.0[1], o.0[1]),
                ])
            }
        }
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            unsafe {
                Self([
                    _mm256_sub_pd(self.0[0], o.0[0]),
                    _mm256_sub_pd(self.0[1], o.0[1]),
                ])
            }
        }
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            unsafe {
                Self([
                    _mm256_mul_pd(self.0[0], o.0[0]),
                    _mm256_mul_pd(self.0[1], o.0[1]),
                ])
            }
        }
    }
}

/// Pass 1: `u~ = u + c_u1 v + c_u2 a`, `v~ = v + c_v a` (whole blocks in lanes, the last
/// rows one by one).
///
/// # Safety
/// The processor must run `V`'s instructions.
#[inline(always)]
unsafe fn predict<V: Lanes>(
    s: &mut BandStep,
    state: (&[f64], &[f64], &[f64]),
    predictor: [f64; 3],
) {
    let n = s.n;
    let [cu1, cu2, cv] = predictor;
    let (u, v, a) = state;
    let (u, v, a) = (&u[..n], &v[..n], &a[..n]);
    let up = &mut s.u_predicted[PAD..PAD + n];
    let vp = &mut s.v_predicted[PAD..PAD + n];
    let whole = n / BLOCK * BLOCK;
    let (c1, c2, c3) = (V::splat(cu1), V::splat(cu2), V::splat(cv));
    for lo in (0..whole).step_by(BLOCK) {
        // SAFETY: rows lo..lo + 8 lie below n in every slice; the caller's contract.
        unsafe {
            let (ui, vi, ai) = (
                V::load(u.as_ptr().add(lo)),
                V::load(v.as_ptr().add(lo)),
                V::load(a.as_ptr().add(lo)),
            );
            ui.add(c1.mul(vi))
                .add(c2.mul(ai))
                .store(up.as_mut_ptr().add(lo));
            vi.add(c3.mul(ai)).store(vp.as_mut_ptr().add(lo));
        }
    }
    for i in whole..n {
        up[i] = u[i] + cu1 * v[i] + cu2 * a[i];
        vp[i] = v[i] + cv * a[i];
    }
}

/// Passes 1 and 2: predict, then `r_i = c b_i - (C v~)_i - (K u~)_i` block by block, each
/// product summed term by term in [`TERM_OFFSETS`]' order (lane by lane the order of
/// `band_row_product`), the coefficients of a regular block from registers.
///
/// # Safety
/// The processor must run `V`'s instructions.
#[inline(always)]
unsafe fn independent<V: Lanes>(
    s: &mut BandStep,
    load_scale: f64,
    state: (&[f64], &[f64], &[f64]),
    predictor: [f64; 3],
) {
    let blocks = s.coefficients.len();
    assert!(
        s.load.len() == blocks * BLOCK
            && s.rhs.len() == blocks * BLOCK
            && s.u_predicted.len() == blocks * BLOCK + 2 * PAD
            && s.v_predicted.len() == blocks * BLOCK + 2 * PAD
            && s.regular.len() == blocks
    );
    // SAFETY: the caller's contract.
    unsafe { predict::<V>(s, state, predictor) };
    let scale = V::splat(load_scale);
    // SAFETY: each plane holds 8 doubles; the caller's contract.
    let pattern: [V; PLANES] = std::array::from_fn(|t| unsafe { V::load(s.pattern[t].as_ptr()) });
    let (vp, up) = (s.v_predicted.as_ptr(), s.u_predicted.as_ptr());
    for b in 0..blocks {
        let lo = b * BLOCK;
        let planes: [V; PLANES] = if s.regular[b] {
            pattern
        } else {
            // SAFETY: as above.
            std::array::from_fn(|t| unsafe { V::load(s.coefficients[b][t].as_ptr()) })
        };
        // SAFETY: `lo + m + 8 <= blocks * 8 + 6` for the term offsets m <= 6, within the
        // padded vectors (asserted above); `load` and `rhs` hold whole blocks.
        unsafe {
            let term = |t: usize, x: *const f64| {
                planes[t].mul(V::load(x.add(lo + TERM_OFFSETS[t % TERMS])))
            };
            let (mut pc, mut pk) = (term(0, vp), term(TERMS, up));
            for t in 1..TERMS {
                pc = pc.add(term(t, vp));
                pk = pk.add(term(TERMS + t, up));
            }
            let r = scale.mul(V::load(s.load.as_ptr().add(lo))).sub(pc).sub(pk);
            r.store(s.rhs.as_mut_ptr().add(lo));
        }
    }
}

/// Four doubles, the chains of the split factor's two halves (each half's top and bottom
/// chain), with `f64`'s IEEE operations lane by lane.
trait Quad: Copy {
    fn new(x: [f64; 4]) -> Self;
    fn lanes(self) -> [f64; 4];
    fn sub(self, other: Self) -> Self;
    fn mul(self, other: Self) -> Self;
}

/// The portable quad.
impl Quad for [f64; 4] {
    #[inline(always)]
    fn new(x: [f64; 4]) -> Self {
        x
    }
    #[inline(always)]
    fn lanes(self) -> [f64; 4] {
        self
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] - o[l])
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] * o[l])
    }
}

/// One AVX register (used only in functions compiled for AVX2, reached only after
/// [`SimdLevel::detect`] found it).
#[cfg(target_arch = "x86_64")]
impl Quad for std::arch::x86_64::__m256d {
    #[inline(always)]
    fn new(x: [f64; 4]) -> Self {
        // SAFETY: see the impl's doc.
        unsafe { std::arch::x86_64::_mm256_loadu_pd(x.as_ptr()) }
    }
    #[inline(always)]
    fn lanes(self) -> [f64; 4] {
        let mut x = [0.0; 4];
        // SAFETY: as above.
        unsafe { std::arch::x86_64::_mm256_storeu_pd(x.as_mut_ptr(), self) };
        x
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        // SAFETY: as above.
        unsafe { std::arch::x86_64::_mm256_sub_pd(self, o) }
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        // SAFETY: as above.
        unsafe { std::arch::x86_64::_mm256_mul_pd(self, o) }
    }
}

/// The split factor's halves by quads of positions: lanes `[left s, left m + s, right s,
/// right m + s]` (each half's top chain's row beside its bottom chain's), for the
/// substitutions' four-lane loops.
#[derive(Debug, Clone)]
struct QuadFactor {
    /// `rows[s][k]`: entry `k` of the four positions' factor rows, `s = 0..m + 3` (the
    /// bottom lanes read three quads past the top chains' end; the top lanes' entries there
    /// are zero where the top chains read them).
    rows: Vec<[[f64; 4]; HALF_BANDWIDTH + 1]>,
}

impl QuadFactor {
    fn new(split: &SplitTwisted) -> Self {
        let [l, r] = split.halves();
        let (fl, fr) = (l.padded_rows(), r.padded_rows());
        let m = l.top_rows();
        let rows = (0..m + HALF_BANDWIDTH)
            .map(|s| std::array::from_fn(|k| [fl[s][k], fl[m + s][k], fr[s][k], fr[m + s][k]]))
            .collect();
        Self { rows }
    }
}

/// `r - f0 y3 - f1 y2 - f2 y1`: a forward row (the last term on the chain's critical path).
#[inline(always)]
fn forward_row(f: &Row, y: [f64; 3], r: f64) -> f64 {
    r - f[0] * y[0] - f[1] * y[1] - f[2] * y[2]
}

/// `w - L(p+3,p) x3 - L(p+2,p) x2 - L(p+1,p) x1` from the factor rows `p..p+4`.
#[inline(always)]
fn backward_row(fw: &[Row], x: [f64; 3], w: f64) -> f64 {
    w - fw[3][0] * x[0] - fw[2][1] * x[1] - fw[1][2] * x[2]
}

/// One half's rows past the four-lane loops, forward: the bottom body's last row when it is
/// one longer, then the junction (positions `nh-3..`, rows `m+2, m+1, m`); `ty`, `by` the
/// chains' last three results, `tail` the scaled results from position `2m` on.
#[inline(always)]
fn forward_tail(t: &TwistedLdl, rhs: &[f64], ty: [f64; 3], mut by: [f64; 3], tail: &mut [f64]) {
    let nh = t.order();
    let h = HALF_BANDWIDTH;
    let f = t.padded_rows();
    let m = t.top_rows();
    let body = nh - h - m;
    for s in m..body {
        let p = m + s;
        let y = forward_row(&f[p], by, rhs[nh - 1 - s]);
        by = [by[1], by[2], y];
        tail[s - m] = y * f[p][h];
    }
    for (q, sp) in t.spike().iter().enumerate() {
        let p = nh - h + q;
        let mut y = forward_row(&f[p], by, rhs[m + h - 1 - q]);
        for (st, yt) in sp.iter().zip(ty) {
            y -= st * yt;
        }
        by = [by[1], by[2], y];
        tail[body - m + q] = y * f[p][h];
    }
}

/// One half's rows before the four-lane loop, backward: the junction, the bottom body's
/// extra row, then the last three pairs one by one (the top rows meet the junction through
/// the spike); writes their results (rows of the half) and returns the chains' windows
/// `(top, bottom)` for the loop.
#[inline(always)]
fn backward_head(
    t: &TwistedLdl,
    tail: &[f64],
    pairs: impl Fn(usize) -> [f64; 2],
    out: &mut [f64],
) -> ([f64; 3], [f64; 3]) {
    let nh = t.order();
    let h = HALF_BANDWIDTH;
    let f = t.padded_rows();
    let m = t.top_rows();
    let body = nh - h - m;
    let spike = t.spike();
    let mut bx = [0.0; 3];
    let mut junction = [0.0; 3];
    for q in (0..h).rev() {
        let p = nh - h + q;
        let x = backward_row(&f[p..p + 4], bx, tail[body - m + q]);
        bx = [bx[1], bx[2], x];
        junction[q] = x;
        out[m + h - 1 - q] = x;
    }
    for s in (m..body).rev() {
        let p = m + s;
        let x = backward_row(&f[p..p + 4], bx, tail[s - m]);
        bx = [bx[1], bx[2], x];
        out[nh - 1 - s] = x;
    }
    let mut tx = [0.0; 3];
    for s in (m - h..m).rev() {
        let w = pairs(s);
        let mut x = backward_row(&f[s..s + 4], tx, w[0]);
        for (sp, xf) in spike.iter().zip(junction) {
            x -= sp[s + h - m] * xf;
        }
        tx = [tx[1], tx[2], x];
        out[s] = x;
        let p = m + s;
        let x = backward_row(&f[p..p + 4], bx, w[1]);
        bx = [bx[1], bx[2], x];
        out[nh - 1 - s] = x;
    }
    (tx, bx)
}

/// Passes 3 and 4: `S z = r` by the split factor's two twisted halves, their four chains side
/// by side in one [`Quad`], with the operations of [`TwistedLdl::solve_in_place`] in its
/// order, then the separator (`SplitTwisted::separator`); `accel` gets `z` in rows (the
/// separator's rows `x_S`), and the correction `- H (C x_S)` is left to the corrector. `work`
/// holds the forward result by quads.
#[inline(always)]
fn solve<Q: Quad>(
    split: &SplitTwisted,
    quads: &QuadFactor,
    rhs: &[f64],
    work: &mut [[f64; 4]],
    accel: &mut [f64],
) -> [f64; MAX_SEPARATOR] {
    let n = split.order();
    let (c, w) = (split.half(), split.width());
    let [tl, tr] = split.halves();
    let nh = c;
    let h = HALF_BANDWIDTH;
    let m = tl.top_rows();
    let off = c + w;
    let qr = &quads.rows[..m + h];
    let (rhs, an) = (&rhs[..n], &mut accel[..n]);
    let wq = &mut work[..m];
    // forward: the quads (top position s = row s, bottom position m + s = row nh-1-s, in
    // each half)
    let zero = Q::new([0.0; 4]);
    let (mut y3, mut y2, mut y1) = (zero, zero, zero);
    for s in 0..m {
        let fs = &qr[s];
        let r = Q::new([rhs[s], rhs[nh - 1 - s], rhs[off + s], rhs[off + nh - 1 - s]]);
        let y = r
            .sub(Q::new(fs[0]).mul(y3))
            .sub(Q::new(fs[1]).mul(y2))
            .sub(Q::new(fs[2]).mul(y1));
        (y3, y2, y1) = (y2, y1, y);
        wq[s] = y.mul(Q::new(fs[h])).lanes();
    }
    let (y3, y2, y1) = (y3.lanes(), y2.lanes(), y1.lanes());
    let window = |l: usize| [y3[l], y2[l], y1[l]];
    let mut tails = [[0.0; HALF_BANDWIDTH + 1]; 2];
    forward_tail(tl, &rhs[..nh], window(0), window(1), &mut tails[0]);
    forward_tail(tr, &rhs[off..], window(2), window(3), &mut tails[1]);
    // backward: each half's head one by one, then the quads
    let (ltx, lbx) = backward_head(tl, &tails[0], |s| [wq[s][0], wq[s][1]], &mut an[..nh]);
    let (rtx, rbx) = backward_head(tr, &tails[1], |s| [wq[s][2], wq[s][3]], &mut an[off..]);
    let (mut x3, mut x2, mut x1) = (
        Q::new([ltx[0], lbx[0], rtx[0], rbx[0]]),
        Q::new([ltx[1], lbx[1], rtx[1], rbx[1]]),
        Q::new([ltx[2], lbx[2], rtx[2], rbx[2]]),
    );
    for s in (0..m - h).rev() {
        let x = Q::new(wq[s])
            .sub(Q::new(qr[s + 3][0]).mul(x3))
            .sub(Q::new(qr[s + 2][1]).mul(x2))
            .sub(Q::new(qr[s + 1][2]).mul(x1));
        (x3, x2, x1) = (x2, x1, x);
        let x = x.lanes();
        an[s] = x[0];
        an[nh - 1 - s] = x[1];
        an[off + s] = x[2];
        an[off + nh - 1 - s] = x[3];
    }
    let xs = split.separator(&rhs[c..c + w], an);
    an[c..c + w].copy_from_slice(&xs[..w]);
    xs
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn solve_avx2(
    split: &SplitTwisted,
    quads: &QuadFactor,
    rhs: &[f64],
    work: &mut [[f64; 4]],
    accel: &mut [f64],
) -> [f64; MAX_SEPARATOR] {
    solve::<std::arch::x86_64::__m256d>(split, quads, rhs, work, accel)
}

/// Pass 4: `a+ = z - H (C x_S)` (the split solve's last step, [`back_substitute`]'s
/// expression), then `u += dt v + b1 a + b2 a+`, `v += g1 a + g a+`, `a = a+`.
///
/// # Safety
/// The processor must run `V`'s instructions.
#[inline(always)]
unsafe fn correct<V: Lanes>(
    z: &[f64],
    split: &SplitTwisted,
    xs: &[f64; MAX_SEPARATOR],
    state: (&mut [f64], &mut [f64], &mut [f64]),
    corrector: [f64; 5],
) {
    let (u, v, a) = state;
    let n = z.len();
    let (u, v, a) = (&mut u[..n], &mut v[..n], &mut a[..n]);
    let h = split.h();
    assert!(h.iter().all(|ht| ht.len() == n));
    let (c, w) = (split.half(), split.width());
    let [dl, dr] = split.corrections(xs);
    let [dt, b1, b2, g1, gm] = corrector;
    let k: [V; 5] = std::array::from_fn(|j| V::splat(corrector[j]));
    let correct_row = |i: usize, an: f64, u: &mut [f64], v: &mut [f64], a: &mut [f64]| {
        u[i] += dt * v[i] + b1 * a[i] + b2 * an;
        v[i] += g1 * a[i] + gm * an;
        a[i] = an;
    };
    // the left half, the separator (x_S as it is), the right half
    for (range, d) in [(0..c, Some(dl)), (c..c + w, None), (c + w..n, Some(dr))] {
        let Some(d) = d else {
            for (i, &zi) in z.iter().enumerate().take(range.end).skip(range.start) {
                correct_row(i, zi, u, v, a);
            }
            continue;
        };
        let dv: [V; HALF_BANDWIDTH] = std::array::from_fn(|t| V::splat(d[t]));
        let whole = range.start + (range.len() / BLOCK) * BLOCK;
        for lo in (range.start..whole).step_by(BLOCK) {
            // SAFETY: rows lo..lo + 8 lie below n in every slice; the caller's contract.
            unsafe {
                let s = V::load(h[0].as_ptr().add(lo))
                    .mul(dv[0])
                    .add(V::load(h[1].as_ptr().add(lo)).mul(dv[1]))
                    .add(V::load(h[2].as_ptr().add(lo)).mul(dv[2]));
                let an = V::load(z.as_ptr().add(lo)).sub(s);
                let (ui, vi, ai) = (
                    V::load(u.as_ptr().add(lo)),
                    V::load(v.as_ptr().add(lo)),
                    V::load(a.as_ptr().add(lo)),
                );
                ui.add(k[0].mul(vi).add(k[1].mul(ai)).add(k[2].mul(an)))
                    .store(u.as_mut_ptr().add(lo));
                vi.add(k[3].mul(ai).add(k[4].mul(an)))
                    .store(v.as_mut_ptr().add(lo));
                an.store(a.as_mut_ptr().add(lo));
            }
        }
        for (i, &zi) in z.iter().enumerate().take(range.end).skip(whole) {
            correct_row(i, back_substitute(zi, h, i, &d), u, v, a);
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn independent_avx512(
    s: &mut BandStep,
    load_scale: f64,
    state: (&[f64], &[f64], &[f64]),
    predictor: [f64; 3],
) {
    use std::arch::x86_64::*;
    let n = s.n;
    let (u, v, a) = state;
    let (u, v, a) = (&u[..n], &v[..n], &a[..n]);
    let blocks = s.coefficients.len();
    assert!(
        blocks == n.div_ceil(BLOCK)
            && s.load.len() == blocks * BLOCK
            && s.rhs.len() == blocks * BLOCK
            && s.regular.len() == blocks
    );
    let [cu1, cu2, cv] = predictor;
    let (c1, c2, c3) = (_mm512_set1_pd(cu1), _mm512_set1_pd(cu2), _mm512_set1_pd(cv));
    // the predicted block b (zero past the last row: masked loads read nothing there)
    let predicted = |b: usize| -> (__m512d, __m512d) {
        let lo = b * BLOCK;
        if lo >= n {
            return (_mm512_setzero_pd(), _mm512_setzero_pd());
        }
        let rows = (n - lo).min(BLOCK);
        // SAFETY: rows lo..lo + rows lie below n in every slice (a whole block read plainly,
        // the last one through a mask).
        let (ui, vi, ai) = unsafe {
            if rows == BLOCK {
                (
                    _mm512_loadu_pd(u.as_ptr().add(lo)),
                    _mm512_loadu_pd(v.as_ptr().add(lo)),
                    _mm512_loadu_pd(a.as_ptr().add(lo)),
                )
            } else {
                let mask: __mmask8 = (1u8 << rows) - 1;
                (
                    _mm512_maskz_loadu_pd(mask, u.as_ptr().add(lo)),
                    _mm512_maskz_loadu_pd(mask, v.as_ptr().add(lo)),
                    _mm512_maskz_loadu_pd(mask, a.as_ptr().add(lo)),
                )
            }
        };
        (
            _mm512_add_pd(
                _mm512_add_pd(ui, _mm512_mul_pd(c1, vi)),
                _mm512_mul_pd(c2, ai),
            ),
            _mm512_add_pd(vi, _mm512_mul_pd(c3, ai)),
        )
    };
    // x_(i-3+m) for the lanes i of `cur`, in TERM_OFFSETS' order (m - 3 = 0, 1, 2, 3, -1,
    // -2, -3): [prev[8+d..], cur[..8+d]] below, [cur[d..], next[..d]] above
    let windows = |prev: __m512d, cur: __m512d, next: __m512d| -> [__m512d; TERMS] {
        let (p, c, x) = (
            _mm512_castpd_si512(prev),
            _mm512_castpd_si512(cur),
            _mm512_castpd_si512(next),
        );
        [
            cur,
            _mm512_castsi512_pd(_mm512_alignr_epi64::<1>(x, c)),
            _mm512_castsi512_pd(_mm512_alignr_epi64::<2>(x, c)),
            _mm512_castsi512_pd(_mm512_alignr_epi64::<3>(x, c)),
            _mm512_castsi512_pd(_mm512_alignr_epi64::<7>(c, p)),
            _mm512_castsi512_pd(_mm512_alignr_epi64::<6>(c, p)),
            _mm512_castsi512_pd(_mm512_alignr_epi64::<5>(c, p)),
        ]
    };
    // SAFETY: each plane holds 8 doubles.
    let pattern: [__m512d; PLANES] =
        std::array::from_fn(|t| unsafe { _mm512_loadu_pd(s.pattern[t].as_ptr()) });
    let scale = _mm512_set1_pd(load_scale);
    let zero = _mm512_setzero_pd();
    let (mut up_prev, mut vp_prev) = (zero, zero);
    let (mut up_cur, mut vp_cur) = predicted(0);
    for b in 0..blocks {
        let (up_next, vp_next) = predicted(b + 1);
        let vs = windows(vp_prev, vp_cur, vp_next);
        let us = windows(up_prev, up_cur, up_next);
        let product = |planes: &[__m512d; PLANES]| {
            let (mut pc, mut pk) = (
                _mm512_mul_pd(planes[0], vs[0]),
                _mm512_mul_pd(planes[TERMS], us[0]),
            );
            for t in 1..TERMS {
                pc = _mm512_add_pd(pc, _mm512_mul_pd(planes[t], vs[t]));
                pk = _mm512_add_pd(pk, _mm512_mul_pd(planes[TERMS + t], us[t]));
            }
            (pc, pk)
        };
        let (pc, pk) = if s.regular[b] {
            product(&pattern)
        } else {
            // SAFETY: as above.
            product(&std::array::from_fn(|t| unsafe {
                _mm512_loadu_pd(s.coefficients[b][t].as_ptr())
            }))
        };
        let lo = b * BLOCK;
        // SAFETY: `load` and `rhs` hold whole blocks.
        unsafe {
            let load = _mm512_loadu_pd(s.load.as_ptr().add(lo));
            let r = _mm512_sub_pd(_mm512_sub_pd(_mm512_mul_pd(scale, load), pc), pk);
            _mm512_storeu_pd(s.rhs.as_mut_ptr().add(lo), r);
        }
        (up_prev, vp_prev, up_cur, vp_cur) = (up_cur, vp_cur, up_next, vp_next);
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn independent_avx2(
    s: &mut BandStep,
    load_scale: f64,
    state: (&[f64], &[f64], &[f64]),
    predictor: [f64; 3],
) {
    // SAFETY: compiled for, and called only on, AVX2.
    unsafe { independent::<x86::Avx2>(s, load_scale, state, predictor) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn correct_avx512(
    z: &[f64],
    split: &SplitTwisted,
    xs: &[f64; MAX_SEPARATOR],
    state: (&mut [f64], &mut [f64], &mut [f64]),
    c: [f64; 5],
) {
    // SAFETY: compiled for, and called only on, AVX-512F.
    unsafe { correct::<x86::Avx512>(z, split, xs, state, c) }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn correct_avx2(
    z: &[f64],
    split: &SplitTwisted,
    xs: &[f64; MAX_SEPARATOR],
    state: (&mut [f64], &mut [f64], &mut [f64]),
    c: [f64; 5],
) {
    // SAFETY: compiled for, and called only on, AVX2.
    unsafe { correct::<x86::Avx2>(z, split, xs, state, c) }
}
