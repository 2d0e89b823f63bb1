//! The cascade's structured exact recursion under the seed paper's rectangular pulse, eq. (7)
//! (`F(t) = F0` on `0 <= t < t0`), with the trailing edge `t0` anywhere: on the grid or not.
//!
//! The input is constant on each side of the edge, so with `k_e = floor(t0 / dt)` and
//! `h1 = t0 - k_e dt`:
//!
//! - steps `k < k_e`: `x+ = Phi x + G0(dt) F0` (the whole step under the pulse);
//! - step `k_e` (only when `0 < h1 < dt`): the two exact sub-steps `[0, h1)` at `F0` and
//!   `[h1, dt)` at zero fold into `x+ = Phi x + (G0(dt) - G0(dt - h1)) F0`, since
//!   `e^(A (dt - h1)) G0(h1) = int_(dt - h1)^dt e^(A s) b ds`: one matrix exponential per
//!   case, for `G0(dt - h1)` ([`CascadeStepper::edge_gains`]);
//! - steps after the edge: `x+ = Phi x`.
//!
//! An edge within [`crate::lti::GRID_SNAP_TOLERANCE`] `dt` of a sample counts as on it, as
//! in the general recursion ([`crate::lti::LinearSystem::record_response`]), which this
//! equals up to rounding (`tests/it/closed_form/pulse_stepper.rs`).

use super::stepper::{CascadeStepper, EdgeGains};
use crate::excitation::RectangularPulse;
use crate::lti::LinearSystem;

/// Where a pulse's trailing edge falls on the grid `t = k dt`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgePlacement {
    /// On the sample `k dt` (within the snap tolerance): steps `0..k` are under the pulse.
    OnGrid(usize),
    /// Inside step `k` (from `k dt` to `(k + 1) dt`), `h2` (s) before its end.
    Inside {
        /// The step containing the edge.
        step: usize,
        /// `(k + 1) dt - t0`, s, in `(0, dt)`.
        h2: f64,
    },
}

impl EdgePlacement {
    /// Locates the trailing edge `t0` (s, >= 0) on the grid of step `dt` (s).
    pub fn locate(t0: f64, dt: f64) -> Self {
        let nearest = (t0 / dt).round();
        if (t0 - nearest * dt).abs() <= crate::lti::GRID_SNAP_TOLERANCE * dt {
            return Self::OnGrid(nearest as usize);
        }
        let mut k = (t0 / dt).floor().max(0.0) as usize;
        // the division may round across a sample: keep k dt < t0 < (k + 1) dt
        if (k + 1) as f64 * dt <= t0 {
            k += 1;
        } else if k > 0 && k as f64 * dt >= t0 {
            k -= 1;
        }
        Self::Inside {
            step: k,
            h2: (k + 1) as f64 * dt - t0,
        }
    }

    /// Number of whole steps under the pulse (before the edge's step, or before the edge).
    pub fn full_steps(&self) -> usize {
        match *self {
            Self::OnGrid(k) | Self::Inside { step: k, .. } => k,
        }
    }
}

/// The structured exact stepper driven by a rectangular pulse (see the module doc).
#[derive(Debug, Clone)]
pub struct PulseStepper {
    stepper: CascadeStepper,
    amplitude: f64,
    placement: EdgePlacement,
    edge: Option<EdgeGains>,
    step_index: usize,
}

impl PulseStepper {
    /// The stepper of `system` (the cascade's force-driven system, tip shapes `tip_shapes`)
    /// for `pulse` on the grid of step `dt` (s), from rest.
    pub fn new(
        system: &LinearSystem,
        tip_shapes: &[f64],
        pulse: &RectangularPulse,
        dt: f64,
    ) -> Self {
        let stepper = CascadeStepper::new(system, tip_shapes, dt);
        let placement = EdgePlacement::locate(pulse.duration, dt);
        let edge = match placement {
            EdgePlacement::OnGrid(_) => None,
            EdgePlacement::Inside { h2, .. } => Some(stepper.edge_gains(system, h2)),
        };
        Self {
            stepper,
            amplitude: pulse.amplitude,
            placement,
            edge,
            step_index: 0,
        }
    }

    /// Where the pulse's edge falls.
    pub fn placement(&self) -> EdgePlacement {
        self.placement
    }

    /// One exact step, from `k dt` to `(k + 1) dt` (k = the steps taken so far).
    #[inline]
    pub fn step(&mut self) {
        let k = self.step_index;
        let full = self.placement.full_steps();
        if k < full {
            self.stepper.step(self.amplitude, self.amplitude);
        } else if let (true, Some(gains)) = (k == full, &self.edge) {
            self.stepper.step_edge(self.amplitude, gains);
        } else {
            self.stepper.step(0.0, 0.0);
        }
        self.step_index = k + 1;
    }

    /// Steps taken.
    pub fn step_index(&self) -> usize {
        self.step_index
    }

    /// The cascade state after the steps taken (displacements, tip).
    #[inline]
    pub fn state(&self) -> &CascadeStepper {
        &self.stepper
    }
}
