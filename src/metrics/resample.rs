//! Alignment of a measured record onto a simulation's time grid: the measured values are
//! interpolated linearly at the grid times that lie inside both records (the overlap window);
//! grid times outside it are dropped, never extrapolated.

use serde::Serialize;

use super::error::MetricsError;
use crate::excitation::PiecewiseLinear;

/// Two series on one time grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AlignedSeries {
    /// Common times, s.
    pub time: Vec<f64>,
    /// Simulated values at `time`.
    pub simulated: Vec<f64>,
    /// Measured values interpolated at `time`.
    pub measured: Vec<f64>,
}

/// Grid times within this fraction of a grid step of the measured record's ends count as
/// inside it (grid times `k dt` carry rounding).
const END_SLACK_FRACTION_OF_STEP: f64 = 1e-6;

/// The simulated series `(grid_time, simulated)` and `measured` interpolated onto the part of
/// the grid inside the measured record's time span.
pub fn align_onto_grid(
    grid_time: &[f64],
    simulated: &[f64],
    measured: &PiecewiseLinear,
) -> Result<AlignedSeries, MetricsError> {
    if grid_time.len() != simulated.len() {
        return Err(MetricsError::LengthMismatch {
            left: grid_time.len(),
            right: simulated.len(),
        });
    }
    let (m0, m1) = (measured.times()[0], measured.end_time());
    let step = if grid_time.len() > 1 {
        (grid_time[grid_time.len() - 1] - grid_time[0]) / (grid_time.len() - 1) as f64
    } else {
        0.0
    };
    let slack = END_SLACK_FRACTION_OF_STEP * step;
    let mut out = AlignedSeries {
        time: Vec::new(),
        simulated: Vec::new(),
        measured: Vec::new(),
    };
    for (&t, &s) in grid_time.iter().zip(simulated) {
        if t >= m0 - slack && t <= m1 + slack {
            out.time.push(t);
            out.simulated.push(s);
            out.measured.push(measured.value(t.clamp(m0, m1)));
        }
    }
    if out.time.len() < 2 {
        return Err(MetricsError::NoOverlap {
            sim_start: grid_time.first().copied().unwrap_or(f64::NAN),
            sim_end: grid_time.last().copied().unwrap_or(f64::NAN),
            measured_start: m0,
            measured_end: m1,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Linear interpolation of a linear function is exact up to rounding.
    const EXACT: f64 = 1e-12;

    #[test]
    fn interpolates_on_the_overlap_only() {
        let measured = PiecewiseLinear::new(vec![0.25, 0.55], vec![1.0, 4.0]).unwrap();
        let grid: Vec<f64> = (0..11).map(|k| k as f64 * 0.1).collect();
        let sim: Vec<f64> = grid.iter().map(|t| 10.0 * t).collect();
        let a = align_onto_grid(&grid, &sim, &measured).unwrap();
        assert_eq!(a.time.len(), 3); // 0.3, 0.4, 0.5
        for (k, &t) in a.time.iter().enumerate() {
            assert!((a.measured[k] - (1.0 + 10.0 * (t - 0.25))).abs() < EXACT);
            assert!((a.simulated[k] - 10.0 * t).abs() < EXACT);
        }
    }

    #[test]
    fn grid_end_with_rounding_is_inside() {
        let measured = PiecewiseLinear::new(vec![0.0, 0.3], vec![0.0, 3.0]).unwrap();
        let grid: Vec<f64> = (0..4).map(|k| k as f64 * 0.1).collect(); // 0.30000000000000004
        let a = align_onto_grid(&grid, &[0.0; 4], &measured).unwrap();
        assert_eq!(a.time.len(), 4);
        assert!((a.measured[3] - 3.0).abs() < EXACT);
    }

    #[test]
    fn disjoint_records_are_an_error() {
        let measured = PiecewiseLinear::new(vec![5.0, 6.0], vec![0.0, 1.0]).unwrap();
        let grid = [0.0, 1.0, 2.0];
        let e = align_onto_grid(&grid, &[0.0; 3], &measured).unwrap_err();
        assert!(matches!(e, MetricsError::NoOverlap { .. }), "{e}");
    }
}
