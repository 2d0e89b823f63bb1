//! A linear second-order system driven by one scalar input:
//! `M u'' + C u' + K u = b s(t)`, with `M`, `C`, `K` symmetric (profile storage) and a fixed
//! load shape `b`.
//!
//! Both FE couplings have this form: one-way, `b = -M_fa 1_a` and `s = y2''` (the root
//! acceleration, m/s^2); coupled, `b` the unit load on the axle DOF and `s = F(t)` (N).
//! The input is given on the time grid as left and right limits (equal except at a jump).

use crate::excitation::{PiecewiseLinear, RecordCursor};

/// `M u'' + C u' + K u = b s(t)`.
#[derive(Debug, Clone)]
pub struct LinearDynamics {
    /// Mass M.
    pub mass: super::SymmetricProfile,
    /// Damping C.
    pub damping: super::SymmetricProfile,
    /// Stiffness K.
    pub stiffness: super::SymmetricProfile,
    /// Load shape b (per unit input).
    pub load: Vec<f64>,
    /// Length per unit of each DOF, m: 1 for a displacement, the element length for a
    /// rotation ([`super::BeamMesh::dof_lengths`]); it scales the adaptive reference's
    /// absolute tolerance per DOF.
    pub dof_lengths: Vec<f64>,
}

impl LinearDynamics {
    /// Number of DOFs.
    pub fn dofs(&self) -> usize {
        self.mass.order()
    }
}

/// The input `s` on the grid `t_k = k dt`, k = 0..=steps: value just before and just after
/// each grid time (they differ only at a jump; before t = 0 the system is at rest).
#[derive(Debug, Clone, PartialEq)]
pub struct SampledInput {
    /// Step, s.
    pub dt: f64,
    /// `s(t_k^-)`.
    pub left: Vec<f64>,
    /// `s(t_k^+)`.
    pub right: Vec<f64>,
}

impl SampledInput {
    /// A continuous input from its samples.
    pub fn continuous(dt: f64, values: Vec<f64>) -> Self {
        Self {
            dt,
            left: values.clone(),
            right: values,
        }
    }

    /// A piecewise-linear record sampled at `k dt` (left and right limits at each sample).
    pub fn from_record(record: &PiecewiseLinear, dt: f64, steps: usize) -> Self {
        let t = |k: usize| k as f64 * dt;
        // snap record jumps that sit on the grid up to rounding (pulse edges at t0 = k dt): the
        // first record time within the tolerance of `k dt`, found by a forward cursor (the
        // grid times increase), so sampling is O(steps + samples)
        let tol = 1e-9 * dt;
        let mut cursor = record.cursor();
        let snap = |c: &mut RecordCursor, k: usize| {
            let tk = t(k);
            let i = c.partition_point(|r| r - tk < -tol);
            match c.times().get(i) {
                Some(&r) if (r - tk).abs() <= tol => r,
                _ => tk,
            }
        };
        let mut left = Vec::with_capacity(steps + 1);
        let mut right = Vec::with_capacity(steps + 1);
        for k in 0..=steps {
            let tk = snap(&mut cursor, k);
            left.push(if k == 0 { 0.0 } else { cursor.value_left(tk) });
            right.push(cursor.value_right(tk));
        }
        Self { dt, left, right }
    }

    /// Number of steps (samples - 1).
    pub fn steps(&self) -> usize {
        self.left.len() - 1
    }

    /// Linear interpolation of the right-continuous input at any `t` in the grid's span.
    pub fn value_at(&self, t: f64) -> f64 {
        let x = t / self.dt;
        let k = (x.floor() as usize).min(self.steps().saturating_sub(1));
        let f = (x - k as f64).clamp(0.0, 1.0);
        self.right[k] + f * (self.left[k + 1] - self.right[k])
    }
}
