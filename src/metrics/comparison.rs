//! Comparison of a simulated response with a measured record, by the paper's measures
//! (sec. 3.1): Pearson correlation and the maximum relative error of the extreme values,
//! plus the largest pointwise difference over the measured peak and the RMS difference.
//! The measured record is first aligned onto the simulation's grid
//! ([`super::align_onto_grid`]): only the overlap counts.

use serde::Serialize;

use super::abs_difference::max_abs_diff_over_peak;
use super::correlation::pearson_correlation;
use super::error::MetricsError;
use super::extreme_error::{extreme_value_error, ExtremeValueError};
use super::resample::{align_onto_grid, AlignedSeries};
use crate::excitation::PiecewiseLinear;

/// Agreement of a simulated series with a measured one, over their overlap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparison {
    /// Pearson correlation coefficient (dimensionless).
    pub correlation: f64,
    /// The paper's maximum relative error of the extreme values (fraction, not %).
    pub max_relative_error: f64,
    /// `max|sim - meas| / max|meas|` (fraction).
    pub max_abs_diff_over_peak: f64,
    /// Root-mean-square of `sim - meas`, in the series' unit (m for the tip).
    pub rms_difference: f64,
    /// The extreme values and their errors.
    pub extreme_values: ExtremeValueError,
    /// Start of the overlap window, s.
    pub overlap_start_s: f64,
    /// End of the overlap window, s.
    pub overlap_end_s: f64,
    /// Grid samples compared.
    pub samples: usize,
}

/// Compares two series already on one grid.
pub fn compare_aligned(aligned: &AlignedSeries) -> Result<Comparison, MetricsError> {
    let (sim, meas) = (&aligned.simulated, &aligned.measured);
    let correlation = pearson_correlation(sim, meas)?;
    let extreme_values = extreme_value_error(sim, meas)?;
    let max_abs_diff_over_peak = max_abs_diff_over_peak(sim, meas)?;
    let rms_difference = (sim
        .iter()
        .zip(meas)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        / sim.len() as f64)
        .sqrt();
    Ok(Comparison {
        correlation,
        max_relative_error: extreme_values.max_relative_error,
        max_abs_diff_over_peak,
        rms_difference,
        extreme_values,
        overlap_start_s: aligned.time[0],
        overlap_end_s: aligned.time[aligned.time.len() - 1],
        samples: aligned.time.len(),
    })
}

/// Aligns `measured` onto the simulation grid and compares.
pub fn compare_with_record(
    grid_time: &[f64],
    simulated: &[f64],
    measured: &PiecewiseLinear,
) -> Result<Comparison, MetricsError> {
    compare_aligned(&align_onto_grid(grid_time, simulated, measured)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact algebra on a linear record; only rounding remains.
    const EXACT: f64 = 1e-12;

    #[test]
    fn scaled_record_gives_hand_values() {
        // measured = 0.8 sim on its own samples, sim linear -> interpolation exact
        let grid: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1).collect();
        let sim: Vec<f64> = grid.iter().map(|t| t - 0.4).collect(); // -0.4 .. 0.6
        let measured = PiecewiseLinear::new(vec![0.0, 1.0], vec![0.8 * -0.4, 0.8 * 0.6]).unwrap();
        let c = compare_with_record(&grid, &sim, &measured).unwrap();
        assert!((c.correlation - 1.0).abs() < EXACT);
        // up: |0.6 - 0.48| / 0.48 = 0.25; down: |-0.4 + 0.32| / 0.32 = 0.25
        assert!((c.max_relative_error - 0.25).abs() < EXACT, "{c:?}");
        // max |0.2 sim| = 0.12 over max|meas| = 0.48
        assert!((c.max_abs_diff_over_peak - 0.25).abs() < EXACT, "{c:?}");
        assert_eq!(c.samples, 11);
    }
}
