//! The band step's SIMD vocabulary: the instruction set chosen at run time
//! ([`SimdLevel`]), eight-lane blocks of rows ([`Lanes`]: portable, AVX-512, AVX2) and the
//! split solve's four chains ([`Quad`]: portable, AVX). Every operation is `f64`'s IEEE
//! operation lane by lane, without fused multiply-add, so every level rounds alike.

use super::BLOCK;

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

/// Eight doubles, added and multiplied lane by lane with the IEEE operations of `f64` (no
/// fused multiply-add: the lanes round exactly as the scalar code).
pub(super) trait Lanes: Copy {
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

/// `f` lane by lane: the portable lanes' and quads' operations.
#[inline(always)]
fn lanewise<const N: usize>(a: [f64; N], b: [f64; N], f: impl Fn(f64, f64) -> f64) -> [f64; N] {
    std::array::from_fn(|l| f(a[l], b[l]))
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
        lanewise(self, o, |x, y| x + y)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        lanewise(self, o, |x, y| x - y)
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        lanewise(self, o, |x, y| x * y)
    }
}

#[cfg(target_arch = "x86_64")]
pub(super) mod x86 {
    use super::Lanes;
    use std::arch::x86_64::*;

    /// One AVX-512 register.
    #[derive(Clone, Copy)]
    pub(crate) struct Avx512(__m512d);

    /// Two AVX registers.
    #[derive(Clone, Copy)]
    pub(crate) struct Avx2([__m256d; 2]);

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

    /// `op` on both halves of two [`Avx2`] values.
    macro_rules! halves {
        ($a:ident, $b:ident, $op:ident) => {
            unsafe { Self([$op($a.0[0], $b.0[0]), $op($a.0[1], $b.0[1])]) }
        };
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
            halves!(self, o, _mm256_add_pd)
        }
        #[inline(always)]
        fn sub(self, o: Self) -> Self {
            halves!(self, o, _mm256_sub_pd)
        }
        #[inline(always)]
        fn mul(self, o: Self) -> Self {
            halves!(self, o, _mm256_mul_pd)
        }
    }
}

/// Four doubles, the chains of the split factor's two halves (each half's top and bottom
/// chain), with `f64`'s IEEE operations lane by lane.
pub(super) trait Quad: Copy {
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
        lanewise(self, o, |x, y| x - y)
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        lanewise(self, o, |x, y| x * y)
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
