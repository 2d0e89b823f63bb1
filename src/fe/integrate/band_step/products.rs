//! Passes 1 and 2 of the band step: predict `u~`, `v~`, then `r = c b - C v~ - K u~` block
//! by block (see the module doc of [`super`]).

use super::lanes::Lanes;
use super::{BandStep, BLOCK, PAD, PLANES, TERMS, TERM_OFFSETS};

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
pub(super) unsafe fn independent<V: Lanes>(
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

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
pub(super) fn independent_avx512(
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
