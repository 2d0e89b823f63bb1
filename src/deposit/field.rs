//! The deposit grid `D(x, y) = sum_n (q / v) p(y - y_n, h_n(t_n(x)))`, as cell averages.
//!
//! Row `k` (centre `x_k = (k + 1/2) dx`) is the ground the nozzle line passes at
//! `t_k = t0 + x_k / v`; each nozzle's height there is interpolated linearly between samples.
//! Across the track each cell `[e_j, e_j+1]` receives the average of the pattern over it,
//!
//! `D_kj = (q / v) / dy sum_n [F((e_j+1 - y_n) / h_n) - F((e_j - y_n) / h_n)]`,
//!
//! so each row holds exactly `N q / v` litres per metre of travel whatever the cell size (the
//! conservation law), and a pattern that is piecewise polynomial is integrated exactly. A
//! nozzle at `h <= 0` lays its spray in the cell under it (the `h -> 0+` limit), reported by
//! [`super::ground`].

use super::motion::NozzleMotion;
use super::pattern::FanPattern;
use super::tilt::{tilt_angles, tilted_support, untilted_argument};

/// The grid and its dose, row-major (`dose[k * cols + j]`), L/m^2.
#[derive(Debug, Clone, PartialEq)]
pub struct DepositField {
    /// Row length along the track, m.
    pub dx_m: f64,
    /// Number of rows.
    pub rows: usize,
    /// Cell width across the track, m.
    pub dy_m: f64,
    /// Left edge of the first cell, m.
    pub y0_m: f64,
    /// Number of cells across.
    pub cols: usize,
    /// Dose per cell, L/m^2.
    pub dose_l_per_m2: Vec<f64>,
}

impl DepositField {
    /// Row `k`.
    pub fn row(&self, k: usize) -> &[f64] {
        &self.dose_l_per_m2[k * self.cols..(k + 1) * self.cols]
    }

    /// Centre of row `k`, m along the track.
    pub fn x_center_m(&self, k: usize) -> f64 {
        (k as f64 + 0.5) * self.dx_m
    }

    /// Centre of cell `j`, m across the track.
    pub fn y_center_m(&self, j: usize) -> f64 {
        self.y0_m + (j as f64 + 0.5) * self.dy_m
    }

    /// Field integral of the dose, L.
    pub fn total_l(&self) -> f64 {
        self.dose_l_per_m2.iter().sum::<f64>() * self.dx_m * self.dy_m
    }
}

/// Heights of every nozzle at time `t` (linear between samples), written into `heights`;
/// `cursor` is the sample interval of the previous call (rows come in increasing time).
fn heights_at(
    motion: &NozzleMotion,
    rest_height_m: f64,
    t: f64,
    cursor: &mut usize,
    heights: &mut [f64],
) {
    let ts = &motion.time_s;
    while *cursor + 2 < ts.len() && ts[*cursor + 1] <= t {
        *cursor += 1;
    }
    let i = *cursor;
    let w = ((t - ts[i]) / (ts[i + 1] - ts[i])).clamp(0.0, 1.0);
    for (h, d) in heights.iter_mut().zip(&motion.displacement_m) {
        *h = rest_height_m + d[i] + w * (d[i + 1] - d[i]);
    }
}

/// Lays the deposit of `motion` on a grid of `rows` rows of `dx_m` and `cols` cells of
/// `dy_m` from `y0_m`. `flow_l_per_s` is one nozzle's flow; with `fan_tilt` each fan leans
/// with the boom's slope (`super::tilt`; the caller has checked its footprint).
#[allow(clippy::too_many_arguments)]
pub fn lay_deposit(
    motion: &NozzleMotion,
    pattern: &FanPattern,
    rest_height_m: f64,
    flow_l_per_s: f64,
    dx_m: f64,
    rows: usize,
    y0_m: f64,
    dy_m: f64,
    cols: usize,
    fan_tilt: bool,
) -> DepositField {
    let mut dose = vec![0.0; rows * cols];
    let (lo, hi) = pattern.support();
    let per_cell = flow_l_per_s / motion.speed_m_s / dy_m;
    let mut heights = vec![0.0; motion.lateral_positions_m.len()];
    let mut alpha = vec![0.0; heights.len()];
    let mut cursor = 0usize;
    let t0 = motion.time_s[0];
    for k in 0..rows {
        let t = t0 + (k as f64 + 0.5) * dx_m / motion.speed_m_s;
        heights_at(motion, rest_height_m, t, &mut cursor, &mut heights);
        let row = &mut dose[k * cols..(k + 1) * cols];
        if fan_tilt {
            tilt_angles(&motion.lateral_positions_m, &heights, &mut alpha);
        }
        for ((&y_n, &h), &a) in motion.lateral_positions_m.iter().zip(&heights).zip(&alpha) {
            if h <= 0.0 {
                let j = ((y_n - y0_m) / dy_m).floor() as usize;
                row[j] += per_cell;
                continue;
            }
            if fan_tilt {
                let (lo, hi) = tilted_support((lo, hi), a).unwrap_or((lo, hi));
                let inv_h = 1.0 / h;
                let at = |e: f64| pattern.cumulative(untilted_argument((e - y_n) * inv_h, a));
                let j_from = ((y_n + lo * h - y0_m) / dy_m).floor().max(0.0) as usize;
                let j_to = (((y_n + hi * h - y0_m) / dy_m).ceil() as usize).min(cols);
                let mut previous = at(y0_m + j_from as f64 * dy_m);
                for (j, cell) in row.iter_mut().enumerate().take(j_to).skip(j_from) {
                    let next = at(y0_m + (j + 1) as f64 * dy_m);
                    *cell += per_cell * (next - previous);
                    previous = next;
                }
                continue;
            }
            let inv_h = 1.0 / h;
            // cells touching the footprint [y_n + lo h, y_n + hi h]
            let j_from = ((y_n + lo * h - y0_m) / dy_m).floor().max(0.0) as usize;
            let j_to = (((y_n + hi * h - y0_m) / dy_m).ceil() as usize).min(cols);
            let mut previous = pattern.cumulative((y0_m + j_from as f64 * dy_m - y_n) * inv_h);
            for (j, cell) in row.iter_mut().enumerate().take(j_to).skip(j_from) {
                let next = pattern.cumulative((y0_m + (j + 1) as f64 * dy_m - y_n) * inv_h);
                *cell += per_cell * (next - previous);
                previous = next;
            }
        }
    }
    DepositField {
        dx_m,
        rows,
        dy_m,
        y0_m,
        cols,
        dose_l_per_m2: dose,
    }
}
