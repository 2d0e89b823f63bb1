//! The treated area: the part of the ground the figures (CV, dose ratio, shares) are taken
//! over.
//!
//! - Along the track: the rows every nozzle has passed during the record. The nozzles lie on
//!   one line across the track, so row `x` (measured from the nozzle line at the record's
//!   first sample) is passed by all of them at `t = t0 + x / v`; rows `x_k = (k + 1/2) dx`,
//!   `k = 0..floor(v T / dx)`, cover `[0, v T]` rounded down to whole rows.
//! - Across the track: the swaths `[y_n - s/2, y_n + s/2]` of the nozzles whose swath is fully
//!   overlapped at rest, i.e. every point of it receives spray from every lattice position
//!   whose rest footprint reaches it. A lattice nozzle missing beyond the boom's end (at
//!   `y_1 - s`) reaches `y_1 - s + hi h0` (`[lo h0, hi h0]` the rest footprint), so the first
//!   treated nozzle is the first with `y_a - s/2 >= y_1 - s + hi h0`, the last the last with
//!   `y_b + s/2 <= y_N + s + lo h0`. The zone is a whole number of swaths, so a static boom's
//!   periodic deposit is sampled over whole periods. For 0.5 m, 0.5 m and 110 deg (footprint
//!   half-width 0.714 m) that drops one nozzle's swath at each end: 23 of 25 swaths, 11.5 m.

use crate::error::InputError;

/// Slack on position comparisons, m: far below any grid cell, far above rounding.
const POSITION_SLACK_M: f64 = 1e-9;

/// The treated area.
#[derive(Debug, Clone, PartialEq)]
pub struct TreatedArea {
    /// Index of the first treated nozzle.
    pub first_nozzle: usize,
    /// Index of the last treated nozzle.
    pub last_nozzle: usize,
    /// Lateral zone start, m.
    pub lateral_from_m: f64,
    /// Lateral zone end, m.
    pub lateral_to_m: f64,
    /// Number of treated rows (all rows of the grid).
    pub rows: usize,
    /// Treated length along the track, m.
    pub length_m: f64,
    /// Time the nozzles take to cross the treated length, s.
    pub time_s: f64,
}

/// The first and last treated nozzle (see the module doc).
pub fn treated_nozzles(
    source: &str,
    lateral_positions_m: &[f64],
    spacing_m: f64,
    rest_footprint_m: (f64, f64),
) -> Result<(usize, usize), InputError> {
    let y = lateral_positions_m;
    let (lo, hi) = rest_footprint_m;
    let (first, last) = (y[0], y[y.len() - 1]);
    let a = y
        .iter()
        .position(|&v| v - 0.5 * spacing_m >= first - spacing_m + hi - POSITION_SLACK_M);
    let b = y
        .iter()
        .rposition(|&v| v + 0.5 * spacing_m <= last + spacing_m + lo + POSITION_SLACK_M);
    match (a, b) {
        (Some(a), Some(b)) if a <= b => Ok((a, b)),
        _ => Err(InputError::invalid(
            source,
            "nozzles",
            y.len(),
            format!(
                "no nozzle's swath is fully overlapped: the rest footprint [{lo:.3}, {hi:.3}] m \
                 is too wide for {} nozzles {spacing_m} m apart",
                y.len()
            ),
        )),
    }
}
