//! Uniformity figures of a deposit over its treated area (PHYSICS.md, "Spray deposit").
//!
//! `CV = std / mean` with the population standard deviation (divide by the count):
//! - `cv_across`: over the treated lateral cells of each row (one value per row);
//! - `cv_along`: over the treated rows at each lateral cell (one value per cell);
//! - `cv_field`: over every treated cell.
//!
//! The dose ratio is the local dose over the nominal dose `q / (v s)`; `within_10_percent`
//! and `within_25_percent` are the shares of treated cells with `|D / D0 - 1| <= 0.10, 0.25`.

use serde::Serialize;

use super::field::DepositField;
use crate::error::NumericalError;

/// Smallest, mean and largest of a set of values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    /// Smallest.
    pub min: f64,
    /// Mean.
    pub mean: f64,
    /// Largest.
    pub max: f64,
}

impl Spread {
    fn of(values: &[f64]) -> Self {
        let (mut min, mut max, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
        for &v in values {
            min = min.min(v);
            max = max.max(v);
            sum += v;
        }
        Self {
            min,
            mean: sum / values.len() as f64,
            max,
        }
    }
}

/// Smallest and largest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    /// Smallest.
    pub min: f64,
    /// Largest.
    pub max: f64,
}

/// The figures of one deposit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DepositMetrics {
    /// CV across the track, per row: min, mean, max.
    pub cv_across: Spread,
    /// CV along the track, per lateral cell: min, mean, max.
    pub cv_along: Spread,
    /// CV over the whole treated area.
    pub cv_field: f64,
    /// Local over nominal dose: min, max.
    pub dose_ratio: Range,
    /// Share of the treated area within +-10 % of the nominal dose, in [0, 1].
    pub within_10_percent: f64,
    /// Share of the treated area within +-25 % of the nominal dose, in [0, 1].
    pub within_25_percent: f64,
    /// Mean dose over the treated area, L/m^2.
    pub mean_dose_l_per_m2: f64,
    /// `cv_along` at each treated lateral cell (the lateral CV profile).
    #[serde(skip)]
    pub cv_along_profile: Vec<f64>,
    /// Mean dose ratio at each treated lateral cell.
    #[serde(skip)]
    pub mean_ratio_profile: Vec<f64>,
}

/// Compensated (Neumaier) sum: a naive sum of a million cells loses ~1e-10 relative, which
/// would swamp a CV that is zero in exact arithmetic.
fn compensated_sum(values: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut carry) = (0.0f64, 0.0f64);
    for v in values {
        let t = sum + v;
        carry += if sum.abs() >= v.abs() {
            (sum - t) + v
        } else {
            (v - t) + sum
        };
        sum = t;
    }
    sum + carry
}

/// Mean and population CV of values given by `get(i)`, `i < n` (two passes).
fn mean_cv(n: usize, get: impl Fn(usize) -> f64) -> (f64, f64) {
    let mean = compensated_sum((0..n).map(&get)) / n as f64;
    let var = compensated_sum((0..n).map(|i| (get(i) - mean).powi(2))) / n as f64;
    (mean, var.sqrt() / mean)
}

/// The figures over the cells `cols.0..cols.1` of every row.
pub fn deposit_metrics(
    field: &DepositField,
    cols: (usize, usize),
    nominal_dose_l_per_m2: f64,
) -> Result<DepositMetrics, NumericalError> {
    let (c0, c1) = cols;
    let (width, rows) = (c1 - c0, field.rows);
    let at = |k: usize, j: usize| field.dose_l_per_m2[k * field.cols + c0 + j];
    let cv_across: Vec<f64> = (0..rows).map(|k| mean_cv(width, |j| at(k, j)).1).collect();
    let along: Vec<(f64, f64)> = (0..width).map(|j| mean_cv(rows, |k| at(k, j))).collect();
    let (mean, cv_field) = mean_cv(rows * width, |i| at(i / width, i % width));
    let (mut lo, mut hi, mut in10, mut in25) = (f64::INFINITY, f64::NEG_INFINITY, 0usize, 0usize);
    for k in 0..rows {
        for j in 0..width {
            let r = at(k, j) / nominal_dose_l_per_m2;
            lo = lo.min(r);
            hi = hi.max(r);
            in10 += usize::from((r - 1.0).abs() <= 0.10);
            in25 += usize::from((r - 1.0).abs() <= 0.25);
        }
    }
    let cells = (rows * width) as f64;
    let m = DepositMetrics {
        cv_across: Spread::of(&cv_across),
        cv_along: Spread::of(&along.iter().map(|a| a.1).collect::<Vec<_>>()),
        cv_field,
        dose_ratio: Range { min: lo, max: hi },
        within_10_percent: in10 as f64 / cells,
        within_25_percent: in25 as f64 / cells,
        mean_dose_l_per_m2: mean,
        cv_along_profile: along.iter().map(|a| a.1).collect(),
        mean_ratio_profile: along.iter().map(|a| a.0 / nominal_dose_l_per_m2).collect(),
    };
    let finite = [m.cv_across.max, m.cv_along.max, m.cv_field, lo, hi]
        .iter()
        .all(|v| v.is_finite());
    if !finite || mean <= 0.0 {
        return Err(NumericalError::Diverged {
            time: 0.0,
            step: 0,
            detail: format!("deposit figures are not finite (mean dose {mean} L/m^2)"),
        });
    }
    Ok(m)
}
