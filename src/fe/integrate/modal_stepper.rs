//! Modal superposition of the one-way FE boom: the fast path for sweeps.
//!
//! With the mass-normalised modes `phi_i` of `K phi = w^2 M phi` and a damping that the modes
//! diagonalise (Rayleigh `C = a M + b K`, or modal), `w = sum_i phi_i q_i` turns
//! `M w'' + C w' + K w = b s(t)` into uncoupled oscillators
//!
//! `q_i'' + 2 z_i w_i q_i' + w_i^2 q_i = g_i s(t)`, `g_i = phi_i^T b`
//!
//! (the closed form's eq. 26-29 with the FE's modes). Each is advanced by its exact
//! first-order-hold propagator (the matrix exponential of [`LinearSystem::propagator`]):
//! for an input linear over each step, as the sampled input is, the recursion is exact; its
//! only error is the truncation to the retained modes. The truncated modes, stiff and (with
//! Rayleigh damping) heavily damped, follow the input quasi-statically: their static share
//! of the tip, `R = (K^-1 b)_tip - sum_retained phi_i(tip) g_i / w_i^2`, is added as
//! `R s(t)` (the mode-acceleration / static correction).
//!
//! Number of modes ([`retained_modes`]), the accuracy rule: every mode below
//! `1 / (MIN_STEPS_PER_PERIOD dt)` (the band the sampled input and the fixed-step FE resolve,
//! [`crate::fe::guards::MIN_STEPS_PER_PERIOD`] steps per period), and at least as many as bring
//! the truncated static tip share `|R|` under [`MODAL_TIP_RESIDUAL`] of the static tip
//! deflection `(K^-1 b)_tip`. The tip is the quantity reported; the effective modal mass
//! (which governs the root shear, not reported) converges much more slowly for a cantilever
//! (about `0.4 / N` left after N modes) and would not change the tip.

use super::drive::drive;
use super::stepper::FixedStepper;
use crate::error::NumericalError;
use crate::fe::boom::DampedBoom;
use crate::fe::guards::MIN_STEPS_PER_PERIOD;
use crate::fe::system::SampledInput;
use crate::lti::LinearSystem;
use nalgebra::{DMatrix, DVector};

/// Largest truncated static share of the tip, relative to the static tip deflection, that
/// the mode count rule accepts (before the static correction restores it).
pub const MODAL_TIP_RESIDUAL: f64 = 1e-3;

/// The modes retained for step `dt` by the module's rule (at least 1, at most the solved
/// modes).
pub fn retained_modes(boom: &DampedBoom, dt: f64) -> usize {
    let w = &boom.modes.basis.angular_frequency;
    let cutoff = 2.0 * std::f64::consts::PI / (MIN_STEPS_PER_PERIOD * dt);
    let by_frequency = w.iter().take_while(|&&wi| wi < cutoff).count();
    let by_tip = match static_tip_shares(boom) {
        Ok((total, shares)) => {
            let mut residual = total;
            let mut by_tip = shares.len();
            for (k, share) in shares.iter().enumerate() {
                residual -= share;
                if residual.abs() <= MODAL_TIP_RESIDUAL * total.abs() {
                    by_tip = k + 1;
                    break;
                }
            }
            by_tip
        }
        // K does not factorise (nor could the modes be solved): keep them all, and let
        // `ModalStepper::new` report the failing pivot
        Err(_) => w.len(),
    };
    by_frequency.max(by_tip).clamp(1, w.len())
}

/// `(K^-1 b)_tip` for the one-way load `b = -M_fa 1_a`, and each solved mode's share
/// `phi_i(tip) g_i / w_i^2`; an error with the failing pivot if `K` does not factorise.
fn static_tip_shares(boom: &DampedBoom) -> Result<(f64, Vec<f64>), NumericalError> {
    let beam = &boom.beam;
    let tip = beam.mesh.tip_dof();
    let load: Vec<f64> = beam.rigid_inertia.iter().map(|r| -r).collect();
    let total = beam.static_deflection(&load)?[tip];
    let shares = boom
        .modes
        .basis
        .shapes
        .iter()
        .zip(&boom.modes.basis.angular_frequency)
        .map(|(phi, w)| {
            let g: f64 = phi.iter().zip(&load).map(|(a, b)| a * b).sum();
            phi[tip] * g / (w * w)
        })
        .collect();
    Ok((total, shares))
}

/// Exact per-mode recursion of the one-way boom, input `s = y2''` (m/s^2), tip output.
/// Coefficients are stored mode-contiguous (structure of arrays); `step` allocates nothing.
#[derive(Debug, Clone)]
pub struct ModalStepper {
    dt: f64,
    /// `[phi_00, phi_01, phi_10, phi_11, g0_0, g0_1, g1_0, g1_1]` per mode (g1 per unit
    /// input change over the step).
    coefficients: Vec<[f64; 8]>,
    tip_shape: Vec<f64>,
    q: Vec<f64>,
    q_rate: Vec<f64>,
    static_correction: f64,
    s: f64,
}

impl ModalStepper {
    /// The stepper for the first `modes` of `boom` at step `dt` (s), from rest with input 0.
    pub fn new(boom: &DampedBoom, modes: usize, dt: f64) -> Result<Self, NumericalError> {
        let basis = &boom.modes.basis;
        let modes = modes.min(basis.shapes.len());
        let tip = boom.beam.mesh.tip_dof();
        let (total, shares) = static_tip_shares(boom)?;
        if !total.is_finite() {
            return Err(NumericalError::Diverged {
                time: 0.0,
                step: 0,
                detail: format!("static tip deflection (K^-1 b)_tip = {total}"),
            });
        }
        let load: Vec<f64> = boom.beam.rigid_inertia.iter().map(|r| -r).collect();
        let mut coefficients = Vec::with_capacity(modes);
        for k in 0..modes {
            let w = basis.angular_frequency[k];
            let z = boom.mode_damping_ratios[k];
            let g: f64 = basis.shapes[k].iter().zip(&load).map(|(a, b)| a * b).sum();
            let system = LinearSystem {
                a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]),
                b: DVector::from_column_slice(&[0.0, g]),
                c: DMatrix::zeros(0, 2),
                d: DVector::zeros(0),
            };
            let p = system.propagator(dt);
            coefficients.push([
                p.phi[(0, 0)],
                p.phi[(0, 1)],
                p.phi[(1, 0)],
                p.phi[(1, 1)],
                p.g0[0],
                p.g0[1],
                p.g1[0] / dt,
                p.g1[1] / dt,
            ]);
        }
        let tip_shape = basis.shapes[..modes].iter().map(|phi| phi[tip]).collect();
        let static_correction = total - shares[..modes].iter().sum::<f64>();
        Ok(Self {
            dt,
            coefficients,
            tip_shape,
            q: vec![0.0; modes],
            q_rate: vec![0.0; modes],
            static_correction,
            s: 0.0,
        })
    }

    /// Number of retained modes.
    pub fn modes(&self) -> usize {
        self.q.len()
    }

    /// The step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Back to rest, input 0.
    pub fn reset(&mut self) {
        self.q.fill(0.0);
        self.q_rate.fill(0.0);
        self.s = 0.0;
    }

    /// One exact step with the input linear from `s0` (right limit now) to `s1` (left
    /// limit at the new time). No allocation.
    #[inline]
    pub fn step(&mut self, s0: f64, s1: f64) {
        let ds = s1 - s0;
        for ((c, q), r) in self
            .coefficients
            .iter()
            .zip(self.q.iter_mut())
            .zip(self.q_rate.iter_mut())
        {
            let (q0, r0) = (*q, *r);
            *q = c[0] * q0 + c[1] * r0 + c[4] * s0 + c[6] * ds;
            *r = c[2] * q0 + c[3] * r0 + c[5] * s0 + c[7] * ds;
        }
        self.s = s1;
    }

    /// Sets the current input value (after a jump at the current time; the modal
    /// coordinates are continuous).
    #[inline]
    pub fn set_input(&mut self, s: f64) {
        self.s = s;
    }

    /// Tip deflection relative to the root `w(L)`, m, static correction included.
    #[inline]
    pub fn tip_rel(&self) -> f64 {
        let modal: f64 = self.tip_shape.iter().zip(&self.q).map(|(a, b)| a * b).sum();
        modal + self.static_correction * self.s
    }

    /// The static share of the truncated modes per unit input, m / (m/s^2).
    pub fn static_correction(&self) -> f64 {
        self.static_correction
    }
}

impl FixedStepper for ModalStepper {
    /// Nothing to choose: the one output, the tip, is checked.
    type Watch = ();

    fn dt(&self) -> f64 {
        self.dt
    }

    fn step_to(&mut self, s_left: f64) {
        self.step(self.s, s_left);
    }

    fn set_input(&mut self, s_right: f64) {
        self.s = s_right;
    }

    fn check_step(&self, (): ()) -> Result<(), String> {
        if self.tip_rel().is_finite() {
            Ok(())
        } else {
            Err("modal tip is not finite".into())
        }
    }
}

/// Tip history on the input's grid (k = 0..=steps) by modal superposition with `modes`
/// modes (see [`retained_modes`]), in the one loop [`drive()`].
pub fn integrate_modal(
    boom: &DampedBoom,
    modes: usize,
    input: &SampledInput,
) -> Result<Vec<f64>, NumericalError> {
    let mut stepper = ModalStepper::new(boom, modes, input.dt)?;
    let mut tip = Vec::with_capacity(input.steps() + 1);
    drive(&mut stepper, input, (), |_, s| tip.push(s.tip_rel()))?;
    Ok(tip)
}
