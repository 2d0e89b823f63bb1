//! The crossing summary (`summary.json` of `boomdyn obstacle`): per axle, the static load and
//! the peak, impulse and duration of the dynamic tyre force.
//!
//! - `peak_force_n`: the largest dynamic force `F - F_static` of the record. When the wheels
//!   leave the block airborne this is usually the landing, not the climb.
//! - `impulse_n_s`: the integral (trapezoidal, over the samples) of the dynamic force over its
//!   first positive lobe, the push that lifts the axle onto the block: the first interval where
//!   it exceeds 5 % of the peak, extended to the zero crossings on either side. Over the whole
//!   record the integral is the axle's change of momentum, which vanishes once it is back at
//!   rest, so only a lobe's impulse measures the push; the first lobe is what the paper's pulse
//!   `F0 t0` stands for. `first_lobe_*` give its peak and its bounds.
//! - `duration_s`: the total time the dynamic force exceeds 5 % of its peak.

use serde::Serialize;

use super::history::AxleHistory;
use crate::model::Assumption;

/// Fraction of the peak above which the dynamic force counts towards `duration_s`.
pub const DURATION_FRACTION: f64 = 0.05;

/// One axle's figures. SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxleSummary {
    /// Static load of the axle (both tyres), N.
    pub static_load_n: f64,
    /// Largest dynamic force, N.
    pub peak_force_n: f64,
    /// Time of the peak, s.
    pub t_peak_s: f64,
    /// Smallest dynamic force, N (`-static_load_n` while the wheels are off the ground).
    pub min_force_n: f64,
    /// Time of the smallest dynamic force, s.
    pub t_min_s: f64,
    /// Impulse of the dynamic force over its first positive lobe, N s.
    pub impulse_n_s: f64,
    /// Largest dynamic force within the first positive lobe, N.
    pub first_lobe_peak_n: f64,
    /// Time of the first lobe's peak, s.
    pub first_lobe_t_peak_s: f64,
    /// Start of the first positive lobe (last sample at or below zero before it), s.
    pub first_lobe_start_s: f64,
    /// End of the first positive lobe (first sample at or below zero after it), s.
    pub first_lobe_end_s: f64,
    /// Total time the dynamic force exceeds 5 % of its peak, s.
    pub duration_s: f64,
    /// Total time both tyres of the axle carry no load (wheels off the ground), s.
    pub airborne_s: f64,
    /// Largest rise of the axle above its static height, m.
    pub axle_rise_m: f64,
}

impl AxleSummary {
    /// The figures of a history sampled at `time` (equally spaced).
    pub fn from_history(time: &[f64], h: &AxleHistory) -> Self {
        let f = &h.force_dynamic;
        let n = f.len();
        let dt = if n > 1 { time[1] - time[0] } else { 0.0 };
        let (mut kmax, mut kmin) = (0, 0);
        for k in 0..n {
            if f[k] > f[kmax] {
                kmax = k;
            }
            if f[k] < f[kmin] {
                kmin = k;
            }
        }
        let peak = f[kmax];
        let threshold = DURATION_FRACTION * peak;
        // first lobe: first sample above the threshold, widened to the zero crossings
        let (mut lo, mut hi, mut lobe_peak_k) = (0, 0, 0);
        let mut impulse = 0.0;
        if let Some(k0) = f.iter().position(|&x| peak > 0.0 && x > threshold) {
            lo = k0;
            while lo > 0 && f[lo] > 0.0 {
                lo -= 1;
            }
            hi = k0;
            while hi + 1 < n && f[hi] > 0.0 {
                hi += 1;
            }
            lobe_peak_k = lo;
            for k in lo..hi {
                // the end samples are at or below zero: clipping them to zero integrates the
                // lobe between its (sampled) zero crossings
                let (x0, x1) = (f[k].max(0.0), f[k + 1].max(0.0));
                impulse += 0.5 * (x0 + x1) * (time[k + 1] - time[k]);
                if f[k + 1] > f[lobe_peak_k] {
                    lobe_peak_k = k + 1;
                }
            }
        }
        let above = f.iter().filter(|&&x| peak > 0.0 && x > threshold).count();
        let airborne = h.force_total.iter().filter(|&&x| x <= 0.0).count();
        let rise = h.axle_y.iter().fold(f64::NEG_INFINITY, |m, &y| m.max(y));
        Self {
            static_load_n: h.static_load,
            peak_force_n: peak,
            t_peak_s: time[kmax],
            min_force_n: f[kmin],
            t_min_s: time[kmin],
            impulse_n_s: impulse,
            first_lobe_peak_n: f[lobe_peak_k],
            first_lobe_t_peak_s: time[lobe_peak_k],
            first_lobe_start_s: time[lo],
            first_lobe_end_s: time[hi],
            duration_s: above as f64 * dt,
            airborne_s: airborne as f64 * dt,
            axle_rise_m: rise,
        }
    }
}

/// Everything `summary.json` of `boomdyn obstacle` holds.
#[derive(Debug, Clone, Serialize)]
pub struct CrossingSummary {
    /// Model name.
    pub model: String,
    /// Model source.
    pub model_source: String,
    /// Forward speed, km/h.
    pub speed_kmh: f64,
    /// rapier step, s.
    pub dt_s: f64,
    /// Simulated duration, s.
    pub duration_s: f64,
    /// Whether the block was there.
    pub with_obstacle: bool,
    /// Tyre contact: `point`, `envelope` or `radial-springs`.
    pub contact: String,
    /// Number of radial springs (`null` for the other contacts).
    pub radial_springs: Option<usize>,
    /// Damper onset: `immediate` or `ramped`.
    pub damper_onset: String,
    /// Wheel radius, m.
    pub wheel_radius_m: f64,
    /// Block height, m.
    pub obstacle_height_m: f64,
    /// Block length, m.
    pub obstacle_length_m: f64,
    /// Time a rigid circle on the enveloping profile spends over the block,
    /// `(2 sqrt(2 R h - h^2) + length) / v`, s (`null` without the block).
    pub geometric_contact_time_s: Option<f64>,
    /// The paper's pulse duration `t0 = length / v`, s.
    pub paper_pulse_duration_s: f64,
    /// Front axle.
    pub front: AxleSummary,
    /// Rear axle.
    pub rear: AxleSummary,
    /// Values of the model that are assumptions.
    pub assumptions: Vec<Assumption>,
}
