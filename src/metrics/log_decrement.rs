//! Damping from a free decay by the logarithmic decrement, the paper's eq. (50).
//!
//! Successive peaks of a viscously damped free vibration, one damped period `T_d` apart,
//! shrink by `exp(z w T_d)`, so the logarithmic decrement over `n` periods is
//! `delta = ln(h_i / h_{i+n}) / n = 2 pi z / sqrt(1 - z^2)`. Two inversions:
//!
//! - small-damping form, the paper's eq. (50): `z = delta / (2 pi)`;
//! - exact form: `z = delta / sqrt(4 pi^2 + delta^2)`.
//!
//! At z = 0.12 the small-damping form reads 0.7 % high (0.1209). boomdyn's identification
//! ([`identify_by_log_decrement`]) reports the exact form as its `damping_ratio` and the
//! small-damping form beside it (`damping_ratio_small_damping`), the one to set against the
//! paper's z31 = 0.12, which was obtained with eq. (50).
//!
//! From a sampled record: peaks and valleys above a prominence threshold (a fraction of the
//! record's range, raised to several noise standard deviations on a noisy record), refined
//! by a local parabola; the half-cycle swings `a_j = |v_{j+1} - v_j|` between successive
//! extrema, which cancel a constant offset and shrink by `exp(delta / 2)` per half period;
//! `delta` from a least-squares line through `ln a_j` (weights `a_j^2`, the inverse variance
//! of `ln a_j` under additive noise), which for two swings `n` periods apart is eq. (50)
//! itself. The damped period is twice the slope of the extrema's times. The same holds for
//! an acceleration record (the paper's sensor), see [`crate::reference::free_decay`].

use std::f64::consts::PI;

use serde::Serialize;

use super::error::MetricsError;
use super::noise::noise_std;
use super::peaks::{find_extrema, refine_extremum};
use super::series::{check_series, mean_interval};

/// Logarithmic decrement per period from peaks `h_i` and `h_{i+n}` that are `n` periods
/// apart: `ln(h_i / h_{i+n}) / n`.
pub fn logarithmic_decrement(h_i: f64, h_i_plus_n: f64, n: f64) -> f64 {
    (h_i / h_i_plus_n).ln() / n
}

/// Damping ratio from a logarithmic decrement by the paper's small-damping eq. (50),
/// `delta / (2 pi)`.
pub fn damping_ratio_small_damping(delta: f64) -> f64 {
    delta / (2.0 * PI)
}

/// Damping ratio from a logarithmic decrement, exact for viscous damping:
/// `delta / sqrt(4 pi^2 + delta^2)`.
pub fn damping_ratio_exact(delta: f64) -> f64 {
    delta / (4.0 * PI * PI + delta * delta).sqrt()
}

/// Fewest samples worth analysing.
const MIN_SAMPLES: usize = 8;
/// Fewest alternating extrema used: three half-cycle swings, 1.5 oscillations.
pub const MIN_EXTREMA: usize = 4;
/// Prominence floor as a fraction of the record's range: keeps every swing down to 1 % of
/// the range on a clean record (the exact ratios hold at any amplitude).
pub const PROMINENCE_FRACTION_OF_RANGE: f64 = 0.01;
/// Prominence floor in noise standard deviations: a wiggle of white noise rarely stands out
/// by more than about 6 standard deviations over a few thousand samples.
pub const PROMINENCE_NOISE_FACTOR: f64 = 7.0;
/// Largest relative deviation of an extremum's spacing from the median half period before the
/// run of extrema is cut there (a detection in the noise tail falls at a random time).
const SPACING_TOLERANCE: f64 = 0.3;
/// Refinement half-window as a fraction of the half period: +-T_d / 6. The parabola is only
/// a rough model of the swing over this window, but every extremum of a damped sinusoid has
/// the same shape up to scale, so the ratios stay exact, and the wide window averages noise.
const REFINE_FRACTION_OF_HALF_PERIOD: f64 = 1.0 / 3.0;

/// Result of a logarithmic-decrement identification.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LogDecrement {
    /// Damping ratio, exact inversion of the decrement (dimensionless).
    pub damping_ratio: f64,
    /// Damping ratio by the paper's small-damping eq. (50).
    pub damping_ratio_small_damping: f64,
    /// Logarithmic decrement per damped period (dimensionless).
    pub logarithmic_decrement: f64,
    /// Undamped natural frequency `f_d / sqrt(1 - z^2)`, Hz.
    pub frequency_hz: f64,
    /// Damped frequency, Hz.
    pub damped_frequency_hz: f64,
    /// Alternating extrema used.
    pub extrema_used: usize,
    /// Damped periods between the first and last extremum used.
    pub cycles_spanned: f64,
    /// Time of the first extremum used, s.
    pub first_extremum_time_s: f64,
    /// Time of the last extremum used, s.
    pub last_extremum_time_s: f64,
    /// Prominence threshold, in the record's unit.
    pub min_prominence: f64,
    /// Estimated noise standard deviation, in the record's unit.
    pub noise_std: f64,
}

/// Identifies damping ratio and frequency of the free decay `x(t)` by the logarithmic
/// decrement (see the module doc). `t` strictly increasing, nearly uniform.
pub fn identify_by_log_decrement(t: &[f64], x: &[f64]) -> Result<LogDecrement, MetricsError> {
    check_series(t, x, MIN_SAMPLES)?;
    let noise = noise_std(x);
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let min_prominence =
        (PROMINENCE_FRACTION_OF_RANGE * (hi - lo)).max(PROMINENCE_NOISE_FACTOR * noise);
    let too_few = |found: usize| MetricsError::TooFewOscillations {
        found,
        required: MIN_EXTREMA,
        min_prominence,
        noise_std: noise,
    };
    if hi == lo {
        return Err(too_few(0));
    }
    // first pass on the raw record: a rough half period
    let rough = find_extrema(t, x, min_prominence);
    if rough.len() < 2 {
        return Err(too_few(rough.len()));
    }
    let rough_half_period = median(rough.windows(2).map(|w| w[1].time - w[0].time).collect());
    let half_width = (REFINE_FRACTION_OF_HALF_PERIOD * rough_half_period / mean_interval(t))
        .round()
        .max(1.0) as usize;
    // second pass on the moving average over 2 h + 1 samples: a linear time-invariant filter
    // maps a damped sinusoid to one with the same z and w, so the ratios are unchanged while
    // the noise drops by sqrt(2 h + 1)
    let (ts, xs) = moving_average(t, x, half_width);
    let smoothed_noise = noise / ((2 * half_width + 1) as f64).sqrt();
    let (lo_s, hi_s) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let min_prominence = (PROMINENCE_FRACTION_OF_RANGE * (hi_s - lo_s))
        .max(PROMINENCE_NOISE_FACTOR * smoothed_noise);
    let too_few = |found: usize| MetricsError::TooFewOscillations {
        found,
        required: MIN_EXTREMA,
        min_prominence,
        noise_std: noise,
    };
    let detected = find_extrema(ts, &xs, min_prominence);
    if detected.len() < MIN_EXTREMA {
        return Err(too_few(detected.len()));
    }
    let all_refined: Vec<_> = detected
        .iter()
        .map(|e| refine_extremum(ts, &xs, e.index, half_width, e.kind))
        .collect();
    // the leading run of evenly spaced extrema (a detection in the noise tail falls at a
    // random time)
    let median_half_period = median(
        all_refined
            .windows(2)
            .map(|w| w[1].time - w[0].time)
            .collect(),
    );
    let mut used = 1;
    while used < all_refined.len() {
        let gap = all_refined[used].time - all_refined[used - 1].time;
        if (gap / median_half_period - 1.0).abs() > SPACING_TOLERANCE {
            break;
        }
        used += 1;
    }
    if used < MIN_EXTREMA {
        return Err(too_few(used));
    }
    let refined = &all_refined[..used];

    // ln a_j = c - (delta / 2) j, weights a_j^2
    let swings: Vec<f64> = refined
        .windows(2)
        .map(|w| (w[1].value - w[0].value).abs())
        .collect();
    let points: Vec<(f64, f64, f64)> = swings
        .iter()
        .enumerate()
        .map(|(j, &a)| (j as f64, a.ln(), a * a))
        .collect();
    let decrement_per_half = -weighted_slope(&points);
    let logarithmic_decrement = 2.0 * decrement_per_half;
    if logarithmic_decrement.is_nan() || logarithmic_decrement <= 0.0 {
        return Err(MetricsError::NotDecaying {
            decay_rate: logarithmic_decrement,
        });
    }
    let times: Vec<(f64, f64, f64)> = refined
        .iter()
        .enumerate()
        .map(|(j, r)| (j as f64, r.time, 1.0))
        .collect();
    let damped_period = 2.0 * weighted_slope(&times);
    let damping_ratio = damping_ratio_exact(logarithmic_decrement);
    let damped_frequency_hz = 1.0 / damped_period;
    let first = refined[0].time;
    let last = refined[refined.len() - 1].time;
    Ok(LogDecrement {
        damping_ratio,
        damping_ratio_small_damping: damping_ratio_small_damping(logarithmic_decrement),
        logarithmic_decrement,
        frequency_hz: damped_frequency_hz / (1.0 - damping_ratio * damping_ratio).sqrt(),
        damped_frequency_hz,
        extrema_used: refined.len(),
        cycles_spanned: (last - first) / damped_period,
        first_extremum_time_s: first,
        last_extremum_time_s: last,
        min_prominence,
        noise_std: noise,
    })
}

/// Median of a non-empty list.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Centred moving average over `2 h + 1` samples, on the samples where the window fits.
fn moving_average<'a>(t: &'a [f64], x: &[f64], h: usize) -> (&'a [f64], Vec<f64>) {
    let w = 2 * h + 1;
    if x.len() < w {
        return (t, x.to_vec());
    }
    let mut sum: f64 = x[..w].iter().sum();
    let mut out = Vec::with_capacity(x.len() - 2 * h);
    out.push(sum / w as f64);
    for k in w..x.len() {
        sum += x[k] - x[k - w];
        out.push(sum / w as f64);
    }
    (&t[h..x.len() - h], out)
}

/// Slope of the weighted least-squares line through `(x, y, weight)` points (at least two
/// distinct x).
fn weighted_slope(points: &[(f64, f64, f64)]) -> f64 {
    let sw: f64 = points.iter().map(|p| p.2).sum();
    let mx = points.iter().map(|p| p.2 * p.0).sum::<f64>() / sw;
    let my = points.iter().map(|p| p.2 * p.1).sum::<f64>() / sw;
    let sxy: f64 = points.iter().map(|p| p.2 * (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| p.2 * (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::free_decay::{time_grid, FreeDecay};

    /// Closed-form algebra; only rounding separates the two.
    const EXACT: f64 = 1e-12;
    /// Peaks refined by parabola on a clean 1 kHz record: the exact-ratio argument leaves
    /// only the sampling grid's sub-sample offset, far below 1e-4.
    const CLEAN_RECOVERY: f64 = 1e-4;

    #[test]
    fn forms_invert_the_decrement() {
        let z: f64 = 0.12;
        let delta = 2.0 * PI * z / (1.0 - z * z).sqrt();
        assert!((damping_ratio_exact(delta) - z).abs() < EXACT);
        // small-damping form reads high by 1/sqrt(1 - z^2)
        let small = damping_ratio_small_damping(delta);
        assert!((small - z / (1.0 - z * z).sqrt()).abs() < EXACT);
        // eq. (50) with h_i / h_{i+n} = exp(n delta)
        assert!((logarithmic_decrement(1.0, (-3.0 * delta).exp(), 3.0) - delta).abs() < EXACT);
    }

    #[test]
    fn recovers_a_clean_decay_with_offset() {
        let d = FreeDecay {
            amplitude: 0.5,
            damping_ratio: 0.05,
            frequency_hz: 2.0,
            phase: 0.4,
            offset: 0.2,
        };
        let t = time_grid(1e-3, 5000);
        let x: Vec<f64> = t.iter().map(|&s| d.displacement(s)).collect();
        let e = identify_by_log_decrement(&t, &x).unwrap();
        assert!(
            (e.damping_ratio / d.damping_ratio - 1.0).abs() < CLEAN_RECOVERY,
            "{e:?}"
        );
        assert!(
            (e.frequency_hz / d.frequency_hz - 1.0).abs() < CLEAN_RECOVERY,
            "{e:?}"
        );
        assert!(e.extrema_used > 10, "{e:?}");
    }

    #[test]
    fn a_single_swing_is_too_few() {
        let t = time_grid(1e-2, 100);
        let x: Vec<f64> = t.iter().map(|&s| (PI * s).sin()).collect();
        let e = identify_by_log_decrement(&t, &x).unwrap_err();
        assert!(
            matches!(e, MetricsError::TooFewOscillations { found: 1, .. }),
            "{e}"
        );
    }
}
