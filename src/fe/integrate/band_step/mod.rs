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
use crate::fe::linalg::{BandedBordered, SplitTwisted};

mod correct;
mod lanes;
mod products;
mod solve;

use correct::correct;
#[cfg(target_arch = "x86_64")]
use lanes::x86;
pub use lanes::SimdLevel;
use lanes::{Lanes, Quad};
use products::independent;
#[cfg(target_arch = "x86_64")]
use products::independent_avx512;
use solve::{solve, QuadFactor};

const PAD: usize = HALF_BANDWIDTH;
type Row = [f64; HALF_BANDWIDTH + 1];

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

/// The band step: the matrices by blocks of rows, the split twisted factor of `S` and the
/// work vectors (allocated once).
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
    /// For `C`, `K` on a band of `n` rows without border rows, the load `b` and the split
    /// twisted factor of `S`; `None` if the shapes disagree.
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
        let coefficients = (load_scale, predictor, corrector);
        match self.level {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the level was detected on this processor (`detect`, `with_level`).
            SimdLevel::Avx512 => unsafe { step_avx512(self, (u, v, a), coefficients) },
            #[cfg(target_arch = "x86_64")]
            // SAFETY: as above.
            SimdLevel::Avx2 => unsafe { step_avx2(self, (u, v, a), coefficients) },
            _ => step_portable(self, (u, v, a), coefficients),
        }
    }
}

/// A step's `(load_scale, predictor, corrector)`.
type StepCoefficients = (f64, [f64; 3], [f64; 5]);

/// Passes 3 and 4 (the split solve, then the correction and the corrector), for `V` lanes and
/// `Q` quads.
///
/// # Safety
/// The processor must run `V`'s and `Q`'s instructions.
#[inline(always)]
unsafe fn solve_and_correct<V: Lanes, Q: Quad>(
    s: &mut BandStep,
    state: (&mut [f64], &mut [f64], &mut [f64]),
    corrector: [f64; 5],
) {
    let n = s.n;
    let xs = solve::<Q>(&s.split, &s.quads, &s.rhs[..n], &mut s.work, &mut s.accel);
    // SAFETY: the caller's contract.
    unsafe { correct::<V>(&s.accel, &s.split, &xs, state, corrector) }
}

/// Every pass compiled for AVX-512F (which includes AVX2, the quads' instructions).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn step_avx512(
    s: &mut BandStep,
    (u, v, a): (&mut [f64], &mut [f64], &mut [f64]),
    (load_scale, predictor, corrector): StepCoefficients,
) {
    independent_avx512(s, load_scale, (&*u, &*v, &*a), predictor);
    // SAFETY: compiled for, and called only on, AVX-512F.
    unsafe { solve_and_correct::<x86::Avx512, std::arch::x86_64::__m256d>(s, (u, v, a), corrector) }
}

/// Every pass compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn step_avx2(
    s: &mut BandStep,
    (u, v, a): (&mut [f64], &mut [f64], &mut [f64]),
    (load_scale, predictor, corrector): StepCoefficients,
) {
    // SAFETY: compiled for, and called only on, AVX2.
    unsafe {
        independent::<x86::Avx2>(s, load_scale, (&*u, &*v, &*a), predictor);
        solve_and_correct::<x86::Avx2, std::arch::x86_64::__m256d>(s, (u, v, a), corrector)
    }
}

/// Every pass in the portable lanes and quads.
fn step_portable(
    s: &mut BandStep,
    (u, v, a): (&mut [f64], &mut [f64], &mut [f64]),
    (load_scale, predictor, corrector): StepCoefficients,
) {
    // SAFETY: the portable lanes and quads run everywhere.
    unsafe {
        independent::<[f64; BLOCK]>(s, load_scale, (&*u, &*v, &*a), predictor);
        solve_and_correct::<[f64; BLOCK], [f64; 4]>(s, (u, v, a), corrector)
    }
}
