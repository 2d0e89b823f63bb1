//! Pass 4 of the band step: the split solve's correction `a+ = z - H (C x_S)` and the
//! Newmark corrector.

use super::lanes::Lanes;
use super::BLOCK;
use crate::fe::linalg::banded::HALF_BANDWIDTH;
use crate::fe::linalg::split_twisted::back_substitute;
use crate::fe::linalg::{SplitTwisted, MAX_SEPARATOR};

/// Pass 4: `a+ = z - H (C x_S)` (the split solve's last step, [`back_substitute`]'s
/// expression), then `u += dt v + b1 a + b2 a+`, `v += g1 a + g a+`, `a = a+`.
///
/// # Safety
/// The processor must run `V`'s instructions.
#[inline(always)]
pub(super) unsafe fn correct<V: Lanes>(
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
