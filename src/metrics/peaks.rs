//! Peaks and valleys of a sampled signal, kept only if they stand out by a prominence
//! threshold, and refined between samples by a local least-squares parabola.
//!
//! - A peak is a sample (or the middle of a flat run) higher than its neighbours. Its
//!   prominence is how far it rises above the higher of the two lowest points reached when
//!   walking away from it on each side until a higher sample (or the record's end): the
//!   usual topographic definition (as in SciPy's `find_peaks`). A valley is a peak of `-x`.
//!   The first and last samples are never extrema: a record may start or end mid-swing.
//! - A noise wiggle has a prominence of a few noise standard deviations, an oscillation's
//!   extremum about its half-cycle swing, so a threshold between the two separates them.
//! - Refinement fits `x ~ a + b s + c s^2` (`s = t - t_k`) by least squares over
//!   `k - h ..= k + h`, re-centred on the vertex until it stays put: with `h` a fraction of
//!   the half period, this averages noise and removes the sampling grid's offset.

use serde::Serialize;

/// Which way an extremum points.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ExtremumKind {
    /// A local maximum.
    Peak,
    /// A local minimum.
    Valley,
}

/// A detected peak or valley.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extremum {
    /// Peak or valley.
    pub kind: ExtremumKind,
    /// Sample index (the middle of a flat run).
    pub index: usize,
    /// Sample time, s.
    pub time: f64,
    /// Sample value, in the signal's unit.
    pub value: f64,
    /// Prominence, in the signal's unit (> 0).
    pub prominence: f64,
}

/// Peaks of `x` (sampled at `t`) whose prominence is at least `min_prominence`, in time order.
///
/// Linear time: the candidate tops are found in one pass, their prominences in one pass each
/// way (a stack of "previous higher" samples), so a long noisy record costs O(n) whatever
/// its shape.
pub fn find_peaks(t: &[f64], x: &[f64], min_prominence: f64) -> Vec<Extremum> {
    assert_eq!(t.len(), x.len(), "one time per sample");
    let tops = flat_tops(x);
    let (left, _) = bases_towards(x, tops.iter().map(|&(first, _)| first), Direction::Left);
    let (right, _) = bases_towards(
        x,
        tops.iter().rev().map(|&(_, last)| last),
        Direction::Right,
    );
    let mut out = Vec::new();
    for (k, &(first, last)) in tops.iter().enumerate() {
        // `right` was filled from the last top backwards
        let base = left[k].max(right[tops.len() - 1 - k]);
        let prominence = x[first] - base;
        if prominence >= min_prominence {
            let index = (first + last) / 2;
            out.push(Extremum {
                kind: ExtremumKind::Peak,
                index,
                time: t[index],
                value: x[index],
                prominence,
            });
        }
    }
    out
}

/// Candidate peaks: maximal runs `x[first..=last]` of equal samples, higher than the sample
/// before and the sample after (so never touching the record's ends), in time order.
fn flat_tops(x: &[f64]) -> Vec<(usize, usize)> {
    let n = x.len();
    let mut out = Vec::new();
    let mut i = 1;
    while i + 1 < n {
        if x[i - 1] < x[i] {
            // end of a possible flat top
            let mut j = i;
            while j + 1 < n && x[j + 1] == x[i] {
                j += 1;
            }
            if j + 1 < n && x[j + 1] < x[i] {
                out.push((i, j));
            }
            i = j + 1;
        } else {
            i += 1;
        }
    }
    out
}

/// Which way [`bases_towards`] walks from a top.
#[derive(Clone, Copy)]
enum Direction {
    Left,
    Right,
}

/// For each query index `q` (all increasing in the walking order: increasing for `Left`,
/// decreasing for `Right`), the lowest sample met when walking from `q` in `direction`
/// until a sample higher than `x[q]` (or the record's end), `x[q]` included: the base of a
/// top on that side.
///
/// One pass with a stack of "previous higher" samples, each holding the lowest sample
/// between it and the entry below it. Walking to sample `i`, the entries not higher than
/// `x[i]` are popped and their lows merged, so the entry left on top is the nearest higher
/// sample and the merged low is the minimum over everything after it. Every sample is
/// pushed and popped at most once: O(n) time, O(n) memory at worst (a monotone record).
/// The minima are the same numbers the walk sample by sample would find, so the result is
/// bit-identical to it. Also returns the number of stack operations (pushes and pops), at
/// most `2 n`.
fn bases_towards(
    x: &[f64],
    queries: impl Iterator<Item = usize>,
    direction: Direction,
) -> (Vec<f64>, usize) {
    let n = x.len();
    let at = |step: usize| match direction {
        Direction::Left => step,
        Direction::Right => n - 1 - step,
    };
    // (value of the entry, lowest sample after the entry below it, up to this entry)
    let mut stack: Vec<(f64, f64)> = Vec::new();
    let mut out = Vec::new();
    let mut step = 0;
    let mut operations = 0;
    for q in queries {
        let target = match direction {
            Direction::Left => q,
            Direction::Right => n - 1 - q,
        };
        while step <= target {
            let v = x[at(step)];
            let mut low = v;
            while let Some(&(top, top_low)) = stack.last() {
                if top > v {
                    break;
                }
                low = low.min(top_low);
                stack.pop();
                operations += 1;
            }
            stack.push((v, low));
            operations += 1;
            step += 1;
        }
        out.push(stack.last().map_or(x[q], |&(_, low)| low));
    }
    (out, operations)
}

/// Valleys of `x` whose prominence is at least `min_prominence`, in time order.
pub fn find_valleys(t: &[f64], x: &[f64], min_prominence: f64) -> Vec<Extremum> {
    let negated: Vec<f64> = x.iter().map(|v| -v).collect();
    find_peaks(t, &negated, min_prominence)
        .into_iter()
        .map(|e| Extremum {
            kind: ExtremumKind::Valley,
            value: -e.value,
            ..e
        })
        .collect()
}

/// Peaks and valleys above `min_prominence`, in time order and alternating: where two of a
/// kind follow each other, the more extreme one is kept.
pub fn find_extrema(t: &[f64], x: &[f64], min_prominence: f64) -> Vec<Extremum> {
    let mut all = find_peaks(t, x, min_prominence);
    all.extend(find_valleys(t, x, min_prominence));
    all.sort_by_key(|e| e.index);
    let mut out: Vec<Extremum> = Vec::with_capacity(all.len());
    for e in all {
        match out.last_mut() {
            Some(last) if last.kind == e.kind => {
                let more_extreme = match e.kind {
                    ExtremumKind::Peak => e.value > last.value,
                    ExtremumKind::Valley => e.value < last.value,
                };
                if more_extreme {
                    *last = e;
                }
            }
            _ => out.push(e),
        }
    }
    out
}

/// An extremum located between samples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RefinedExtremum {
    /// Time of the vertex, s.
    pub time: f64,
    /// Value at the vertex, in the signal's unit.
    pub value: f64,
}

/// Re-centring passes of [`refine_extremum`]; the vertex moves by less than a sample after
/// the first pass on a smooth signal, so a few passes are plenty.
const REFINE_PASSES: usize = 4;

/// Refines the extremum near sample `index` by a least-squares parabola over `index - h ..=
/// index + h` (clipped to the record, `h >= 1`), re-centred on the vertex. Falls back to the
/// sample itself if the parabola does not curve the right way (noise larger than the swing)
/// or its vertex stays outside the window.
pub fn refine_extremum(
    t: &[f64],
    x: &[f64],
    index: usize,
    half_width: usize,
    kind: ExtremumKind,
) -> RefinedExtremum {
    let n = x.len();
    let h = half_width.max(1);
    let fallback = RefinedExtremum {
        time: t[index],
        value: x[index],
    };
    let mut centre = index;
    let mut result = None;
    for _ in 0..REFINE_PASSES {
        let lo = centre.saturating_sub(h);
        let hi = (centre + h).min(n - 1);
        if hi - lo < 2 {
            return fallback;
        }
        let Some((vertex_time, vertex_value)) =
            fit_parabola_vertex(&t[lo..=hi], &x[lo..=hi], t[centre], kind)
        else {
            return fallback;
        };
        let inside = vertex_time >= t[lo] && vertex_time <= t[hi];
        let nearest = nearest_index(t, vertex_time.clamp(t[lo], t[hi]));
        if inside {
            result = Some(RefinedExtremum {
                time: vertex_time,
                value: vertex_value,
            });
        }
        if nearest == centre {
            break;
        }
        // outside the window: move towards the vertex and fit again
        result = if inside { result } else { None };
        centre = nearest;
    }
    result.unwrap_or(fallback)
}

fn nearest_index(t: &[f64], time: f64) -> usize {
    let k = t.partition_point(|&s| s < time);
    if k == 0 {
        0
    } else if k >= t.len() || time - t[k - 1] <= t[k] - time {
        k - 1
    } else {
        k
    }
}

/// Vertex of the least-squares parabola through `(t, x)`, `s = t - origin`; `None` if it
/// curves the wrong way for `kind` or is singular.
fn fit_parabola_vertex(
    t: &[f64],
    x: &[f64],
    origin: f64,
    kind: ExtremumKind,
) -> Option<(f64, f64)> {
    // normal equations for [a, b, c] in a + b s + c s^2
    let (mut s0, mut s1, mut s2, mut s3, mut s4) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut y0, mut y1, mut y2) = (0.0, 0.0, 0.0);
    for (&ti, &xi) in t.iter().zip(x) {
        let s = ti - origin;
        let s_2 = s * s;
        s0 += 1.0;
        s1 += s;
        s2 += s_2;
        s3 += s_2 * s;
        s4 += s_2 * s_2;
        y0 += xi;
        y1 += xi * s;
        y2 += xi * s_2;
    }
    let m = nalgebra::Matrix3::new(s0, s1, s2, s1, s2, s3, s2, s3, s4);
    let coef = m.lu().solve(&nalgebra::Vector3::new(y0, y1, y2))?;
    let (a, b, c) = (coef[0], coef[1], coef[2]);
    let curves_right = match kind {
        ExtremumKind::Peak => c < 0.0,
        ExtremumKind::Valley => c > 0.0,
    };
    if !curves_right || !c.is_finite() {
        return None;
    }
    let s = -b / (2.0 * c);
    Some((origin + s, a + b * s + c * s * s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A parabola is fitted exactly by a parabola: only rounding remains.
    const EXACT: f64 = 1e-10;

    /// The walk sample by sample (the definition, quadratic at worst): the reference the
    /// linear pass must reproduce exactly.
    fn prominence_by_walking(x: &[f64], first: usize, last: usize) -> f64 {
        let v = x[first];
        let mut left_min = v;
        for &y in x[..first].iter().rev() {
            if y > v {
                break;
            }
            left_min = left_min.min(y);
        }
        let mut right_min = v;
        for &y in &x[last + 1..] {
            if y > v {
                break;
            }
            right_min = right_min.min(y);
        }
        v - left_min.max(right_min)
    }

    /// Deterministic pseudo-random numbers in [0, 1) (64-bit LCG, top 53 bits).
    fn uniform(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn linear_pass_equals_the_walk_on_random_records() {
        let mut seed = 12345u64;
        for case in 0..400 {
            let n = 2 + case % 97;
            // coarse levels give many plateaus and equal neighbours; a trend gives long walks
            let levels = [3.0, 10.0, 1e6][case % 3];
            let trend = [0.0, 0.05, -0.05][(case / 3) % 3];
            let x: Vec<f64> = (0..n)
                .map(|k| (uniform(&mut seed) * levels).floor() + trend * k as f64)
                .collect();
            let t = grid(n, 1.0);
            let fast = find_peaks(&t, &x, f64::NEG_INFINITY);
            let tops = flat_tops(&x);
            assert_eq!(fast.len(), tops.len());
            for (e, &(first, last)) in fast.iter().zip(&tops) {
                assert_eq!(e.index, (first + last) / 2);
                let walked = prominence_by_walking(&x, first, last);
                assert_eq!(
                    e.prominence.to_bits(),
                    walked.to_bits(),
                    "case {case}: {x:?}"
                );
            }
        }
    }

    /// Steps the sample-by-sample walk takes to find every top's two bases.
    fn walk_steps(x: &[f64]) -> usize {
        flat_tops(x)
            .iter()
            .map(|&(first, last)| {
                let v = x[first];
                let left = x[..first].iter().rev().take_while(|&&y| y <= v).count();
                let right = x[last + 1..].iter().take_while(|&&y| y <= v).count();
                left + right + 2
            })
            .sum()
    }

    #[test]
    fn cost_is_linear_on_a_rising_record_of_wiggles() {
        // peaks at odd k on a rising trend: every walk to the left runs back to the start
        // (about n^2 / 4 steps in all), the stack pass pushes and pops each sample once
        let rising = |n: usize| -> Vec<f64> {
            (0..n)
                .map(|k| 0.1 * k as f64 + if k % 2 == 1 { 1.0 } else { 0.0 })
                .collect()
        };
        for n in [1_000usize, 10_000, 100_000, 1_000_000] {
            let x = rising(n);
            let tops = flat_tops(&x);
            assert_eq!(tops.len(), (n - 1) / 2);
            let (_, left) = bases_towards(&x, tops.iter().map(|&(f, _)| f), Direction::Left);
            let (_, right) =
                bases_towards(&x, tops.iter().rev().map(|&(_, l)| l), Direction::Right);
            assert!(left <= 2 * n && right <= 2 * n, "n = {n}: {left} + {right}");
            if n <= 10_000 {
                // the walk is quadratic on the same record (too slow to count above 1e4)
                assert!(walk_steps(&x) >= n * n / 5, "n = {n}: {}", walk_steps(&x));
            }
        }
        // the answer: right base x[k + 1] (the walk left reaches 0 at the start, lower)
        let x = rising(1001);
        let p = find_peaks(&grid(x.len(), 1.0), &x, 0.0);
        assert_eq!(p[10].index, 21);
        assert_eq!(p[10].prominence, x[21] - x[22]);
    }

    fn grid(n: usize, dt: f64) -> Vec<f64> {
        (0..n).map(|k| k as f64 * dt).collect()
    }

    #[test]
    fn prominence_separates_a_wiggle_from_a_peak() {
        // big peak 5 at index 2, wiggle 1.2 over 1.0 at index 5, valley 0 at 3
        let x = [0.0, 2.0, 5.0, 0.0, 1.0, 1.2, 1.0, 1.1, 0.0];
        let t = grid(x.len(), 1.0);
        let all = find_peaks(&t, &x, 0.0);
        assert_eq!(all.iter().map(|e| e.index).collect::<Vec<_>>(), [2, 5, 7]);
        // 5 - max(0 left, 0 right) = 5; 1.2 - max(0 left, 0 right) = 1.2 (walk right
        // reaches the end without a higher sample); 1.1 - max(1.0 left until 1.2, 0) = 0.1
        assert!((all[0].prominence - 5.0).abs() < EXACT);
        assert!((all[1].prominence - 1.2).abs() < EXACT);
        assert!((all[2].prominence - 0.1).abs() < EXACT);
        let big = find_peaks(&t, &x, 0.5);
        assert_eq!(big.iter().map(|e| e.index).collect::<Vec<_>>(), [2, 5]);
    }

    #[test]
    fn flat_top_is_one_peak_at_its_middle_and_ends_are_not_extrema() {
        let x = [3.0, 0.0, 2.0, 2.0, 2.0, 0.0, 3.0];
        let t = grid(x.len(), 1.0);
        let p = find_peaks(&t, &x, 0.0);
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].index, 3);
        let v = find_valleys(&t, &x, 0.0);
        assert_eq!(v.iter().map(|e| e.index).collect::<Vec<_>>(), [1, 5]);
    }

    #[test]
    fn extrema_of_a_sine_alternate() {
        let t = grid(4001, 1e-3);
        let x: Vec<f64> = t.iter().map(|&s| (2.0 * PI * s).sin()).collect();
        let e = find_extrema(&t, &x, 0.5);
        assert_eq!(e.len(), 8);
        for w in e.windows(2) {
            assert_ne!(w[0].kind, w[1].kind);
        }
        assert_eq!(e[0].kind, ExtremumKind::Peak);
    }

    #[test]
    fn refinement_finds_a_parabola_vertex_between_samples() {
        let t = grid(101, 0.01);
        let x: Vec<f64> = t
            .iter()
            .map(|&s| 2.0 - 3.0 * (s - 0.4537).powi(2))
            .collect();
        let p = find_peaks(&t, &x, 0.0);
        let r = refine_extremum(&t, &x, p[0].index, 5, ExtremumKind::Peak);
        assert!((r.time - 0.4537).abs() < EXACT, "{r:?}");
        assert!((r.value - 2.0).abs() < EXACT, "{r:?}");
    }
}
