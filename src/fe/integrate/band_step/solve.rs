//! Pass 3 of the band step: `S z = r` by the split factor's two twisted halves, their four
//! substitution chains side by side in one [`Quad`], then the separator.

use super::lanes::Quad;
use super::Row;
use crate::fe::linalg::banded::HALF_BANDWIDTH;
use crate::fe::linalg::{SplitTwisted, TwistedLdl, MAX_SEPARATOR};

/// The split factor's halves by quads of positions: lanes `[left s, left m + s, right s,
/// right m + s]` (each half's top chain's row beside its bottom chain's), for the
/// substitutions' four-lane loops.
#[derive(Debug, Clone)]
pub(super) struct QuadFactor {
    /// `rows[s][k]`: entry `k` of the four positions' factor rows, `s = 0..m + 3` (the
    /// bottom lanes read three quads past the top chains' end; the top lanes' entries there
    /// are zero where the top chains read them).
    rows: Vec<[[f64; 4]; HALF_BANDWIDTH + 1]>,
}

impl QuadFactor {
    pub(super) fn new(split: &SplitTwisted) -> Self {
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

/// Pass 3: `S z = r` by the split factor's two twisted halves, their four chains side
/// by side in one [`Quad`], with the operations of [`TwistedLdl::solve_in_place`] in its
/// order, then the separator (`SplitTwisted::separator`); `accel` gets `z` in rows (the
/// separator's rows `x_S`), and the correction `- H (C x_S)` is left to the corrector. `work`
/// holds the forward result by quads.
#[inline(always)]
pub(super) fn solve<Q: Quad>(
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
    // the halves have one order, so one twisted shape: the lanes run in step
    assert!(tr.order() == nh && tr.top_rows() == m && tl.order() == nh);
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
