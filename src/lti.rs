//! Exact solution of a linear time-invariant system `x' = A x + b u(t)`, `y = C x + d u`.
//!
//! The matrix exponential is the system's solution operator, so nothing here is a numerical
//! integration: rounding is the only error.
//!
//! - Step input from rest: `x(t) = S(t) = int_0^t e^(A s) b ds`, the upper-right block of
//!   `exp([[A, b], [0, 0]] t)`. A rectangular pulse is `F0 [S(t) - H(t - t0) S(t - t0)]`.
//! - Piecewise-linear input (first-order hold), exact over each interval of length h:
//!   `x(h) = Phi x(0) + G0 u(0) + G1 (u(h) - u(0)) / h`, with `[Phi, G0, G1]` the top block row
//!   of `exp([[A, b, 0], [0, 0, 1], [0, 0, 0]] h)` (Van Loan). Cost per step is one `n x n`
//!   product: linear in the number of samples.
//!
//! A failure is an [`LtiError`] carrying the failing output sample's index; at a caller
//! returning the crate's [`NumericalError`] it converts (`?`) with the same text.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector};

use crate::error::NumericalError;
use crate::excitation::{PiecewiseLinear, RecordCursor};

/// The error of an LTI response.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LtiError {
    /// Output sample `step` (at `time`) is not finite: the system or its input overflowed.
    #[error("solution diverged at t = {time} s (step {step}): non-finite output")]
    NonFinite {
        /// Index of the output sample, from 0.
        step: usize,
        /// Its time, s.
        time: f64,
    },
}

impl From<LtiError> for crate::error::Error {
    fn from(e: LtiError) -> Self {
        NumericalError::from(e).into()
    }
}

impl From<LtiError> for NumericalError {
    fn from(e: LtiError) -> Self {
        match e {
            LtiError::NonFinite { step, time } => NumericalError::Diverged {
                time,
                step,
                detail: "non-finite output".into(),
            },
        }
    }
}

/// Relative distance (in units of the output step) under which a record's sample time is
/// taken to be on the output grid: far below any physical time scale, far above rounding.
pub const GRID_SNAP_TOLERANCE: f64 = 1e-9;

/// `x' = A x + b u`, `y = C x + d u`.
#[derive(Debug, Clone)]
pub struct LinearSystem {
    /// State matrix A (n x n).
    pub a: DMatrix<f64>,
    /// Input vector b (n).
    pub b: DVector<f64>,
    /// Output matrix C (p x n).
    pub c: DMatrix<f64>,
    /// Feedthrough d (p).
    pub d: DVector<f64>,
}

/// The exact one-interval propagator for a first-order-hold input.
#[derive(Debug, Clone)]
pub struct Propagator {
    /// e^(A h).
    pub phi: DMatrix<f64>,
    /// Response to a constant unit input over the interval.
    pub g0: DVector<f64>,
    /// Response to a unit input slope (1/s) over the interval.
    pub g1: DVector<f64>,
}

impl LinearSystem {
    /// Number of states.
    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// Number of outputs.
    pub fn outputs(&self) -> usize {
        self.c.nrows()
    }

    /// State at time `t` after a unit step input applied from rest at t = 0.
    pub fn step_state(&self, t: f64) -> DVector<f64> {
        let n = self.states();
        if t <= 0.0 {
            return DVector::zeros(n);
        }
        let mut m = DMatrix::zeros(n + 1, n + 1);
        m.view_mut((0, 0), (n, n)).copy_from(&(&self.a * t));
        m.view_mut((0, n), (n, 1)).copy_from(&(&self.b * t));
        let e = m.exp();
        e.view((0, n), (n, 1)).into_owned().column(0).into_owned()
    }

    /// The exact propagator over an interval of length `h` (s).
    pub fn propagator(&self, h: f64) -> Propagator {
        let n = self.states();
        let mut m = DMatrix::zeros(n + 2, n + 2);
        m.view_mut((0, 0), (n, n)).copy_from(&(&self.a * h));
        m.view_mut((0, n), (n, 1)).copy_from(&(&self.b * h));
        m[(n, n + 1)] = h;
        let e = m.exp();
        Propagator {
            phi: e.view((0, 0), (n, n)).into_owned(),
            g0: e.view((0, n), (n, 1)).column(0).into_owned(),
            g1: e.view((0, n + 1), (n, 1)).column(0).into_owned(),
        }
    }

    /// Outputs `C x + d u` (one gemv and one axpy into the one vector returned).
    pub fn output(&self, x: &DVector<f64>, u: f64) -> DVector<f64> {
        let mut y = DVector::zeros(self.outputs());
        y.gemv(1.0, &self.c, x, 0.0);
        y.axpy(u, &self.d, 1.0);
        y
    }

    /// Outputs at `t = k dt`, k = 0..=steps, for a rectangular pulse `amplitude` on `[0, t0)`,
    /// each sample evaluated directly from the closed form (no recursion).
    pub fn pulse_response(
        &self,
        amplitude: f64,
        t0: f64,
        dt: f64,
        steps: usize,
    ) -> Result<Vec<DVector<f64>>, LtiError> {
        let mut out = Vec::with_capacity(steps + 1);
        for k in 0..=steps {
            let t = k as f64 * dt;
            let mut x = self.step_state(t);
            if t >= t0 {
                x -= self.step_state(t - t0);
            }
            x *= amplitude;
            let u = if t < t0 { amplitude } else { 0.0 };
            let y = self.output(&x, u);
            check_finite(&y, t, k)?;
            out.push(y);
        }
        Ok(out)
    }

    /// Outputs at `t = k dt`, k = 0..=steps, for a piecewise-linear input, by the exact
    /// first-order-hold recursion. Record samples between grid points split the step there.
    pub fn record_response(
        &self,
        input: &PiecewiseLinear,
        dt: f64,
        steps: usize,
    ) -> Result<Vec<DVector<f64>>, LtiError> {
        let tol = GRID_SNAP_TOLERANCE * dt;
        // snap sample times lying on the grid, keep the rest as interior breakpoints
        let mut breaks: Vec<f64> = Vec::new();
        for &t in input.times() {
            let k = (t / dt).round();
            let snapped = if (t - k * dt).abs() <= tol { k * dt } else { t };
            if snapped > 0.0 && breaks.last().is_none_or(|&b| snapped > b + tol) {
                breaks.push(snapped);
            }
        }
        let mut cursor = input.cursor();
        let value_right = |c: &mut RecordCursor, t: f64| {
            let t = snap_to_record(c, t, tol);
            c.value_right(t)
        };
        let value_left = |c: &mut RecordCursor, t: f64| {
            let t = snap_to_record(c, t, tol);
            c.value_left(t)
        };

        let full = self.propagator(dt);
        let mut cache: HashMap<u64, Propagator> = HashMap::new();
        let n = self.states();
        let mut x = DVector::zeros(n);
        let mut next = DVector::zeros(n);
        let mut out = Vec::with_capacity(steps + 1);
        out.push(self.output(&x, value_right(&mut cursor, 0.0)));
        let mut b = 0usize;
        for k in 0..steps {
            let (t_start, t_end) = (k as f64 * dt, (k + 1) as f64 * dt);
            while b < breaks.len() && breaks[b] <= t_start + tol {
                b += 1;
            }
            let mut ta = t_start;
            loop {
                let interior = b < breaks.len() && breaks[b] < t_end - tol;
                let tb = if interior { breaks[b] } else { t_end };
                let h = tb - ta;
                let p = if !interior && ta == t_start {
                    &full
                } else {
                    cache
                        .entry(h.to_bits())
                        .or_insert_with(|| self.propagator(h))
                };
                let (u0, u1) = (value_right(&mut cursor, ta), value_left(&mut cursor, tb));
                next.gemv(1.0, &p.phi, &x, 0.0);
                next.axpy(u0, &p.g0, 1.0);
                next.axpy((u1 - u0) / h, &p.g1, 1.0);
                std::mem::swap(&mut x, &mut next);
                ta = tb;
                if !interior {
                    break;
                }
                b += 1;
            }
            let y = self.output(&x, value_right(&mut cursor, t_end));
            check_finite(&y, t_end, k + 1)?;
            out.push(y);
        }
        Ok(out)
    }
}

/// Maps a grid time onto the record's own sample time when they agree within `tol`, so that
/// left and right limits at a jump are taken at the sample itself.
fn snap_to_record(cursor: &mut RecordCursor, t: f64, tol: f64) -> f64 {
    let k = cursor.partition_point(|s| s < t - tol);
    match cursor.times().get(k) {
        Some(&s) if (s - t).abs() <= tol => s,
        _ => t,
    }
}

fn check_finite(y: &DVector<f64>, time: f64, step: usize) -> Result<(), LtiError> {
    if y.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(LtiError::NonFinite { step, time })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A response that overflows is an error at its first non-finite output sample (found
    /// here independently, sample by sample from the step response), never a NaN in the
    /// result; at the crate's boundary it keeps its text.
    #[test]
    fn an_overflowing_response_is_an_error_at_its_first_non_finite_sample() {
        // x' = 100 x + u: the step response (e^(100 t) - 1) / 100 overflows f64 near t = 7.1 s
        let system = LinearSystem {
            a: DMatrix::from_element(1, 1, 100.0),
            b: DVector::from_element(1, 1.0),
            c: DMatrix::identity(1, 1),
            d: DVector::zeros(1),
        };
        let (dt, steps) = (0.1, 100);
        let first = (0..=steps)
            .find(|&k| !system.step_state(k as f64 * dt)[0].is_finite())
            .expect("the step response overflows within 10 s");
        assert!(first > 0, "finite at first");
        let e = system.pulse_response(1.0, 100.0, dt, steps).unwrap_err();
        assert_eq!(
            e,
            LtiError::NonFinite {
                step: first,
                time: first as f64 * dt
            }
        );
        let text = e.to_string();
        assert_eq!(NumericalError::from(e).to_string(), text);
    }
}
