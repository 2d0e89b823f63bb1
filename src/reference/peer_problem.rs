//! The benchmark problem that the peer codes solve (benches/peers/common.py: OpenSees and a
//! NumPy banded Newmark), shared by the benches and the test that checks our tip against
//! theirs.
//!
//! A 5 m type A cantilever (paper Table 2) of Hermite elements, consistent mass, Rayleigh
//! damping `C = a M + b K` with ratio 0.12 at the first two *closed-form* cantilever modes
//! (`a = 2 z w1 w2 / (w1 + w2)`, `b = 2 z / (w1 + w2)`), driven by a root acceleration
//! `s(t) = 10 m/s^2` for `t < 0.09 s`, then 0; Newmark average acceleration, dt = 1 ms,
//! 5000 steps, from rest with zero initial acceleration.
//!
//! Two details follow the peers rather than boomdyn's one-way model:
//! - the load is `-M_ff r s(t)` with `r` the unit translation of the *free* DOFs (OpenSees'
//!   `UniformExcitation`), not boomdyn's `-M_fa 1_a` (which also keeps the clamped root
//!   node's inertia coupling, see [`crate::fe::mesh`]): the two differ by O(1/N);
//! - the input is sampled at the step ends, `s_k = s(k dt)` for k >= 1 and `s_0 = 0` (both
//!   peers start with `a = 0`), so the pulse acts over steps 1..=89.
//!
//! A second start, [`PeerStart::TimeZero`] (`s_0 = ... = s_89 = 10 m/s^2`), checks that each
//! code starts from equilibrium: at rest `M a_0 = -(M_ff r) s_0`, so `a_0 = -r s_0`
//! (benches/peers/check_agreement.py runs both).

use super::cantilever::UniformCantilever;
use crate::error::NumericalError;
use crate::excitation::PiecewiseLinear;
use crate::fe::{LinearDynamics, NewmarkParameters, NewmarkStepper, Rayleigh};

/// The peers' problem at a given mesh.
#[derive(Debug, Clone, Copy)]
pub struct PeerProblem {
    /// Number of elements.
    pub elements: usize,
}

/// Damping ratio at modes 1 and 2.
pub const PEER_DAMPING_RATIO: f64 = 0.12;
/// Step, s.
pub const PEER_DT: f64 = 1e-3;
/// Number of steps (5 s).
pub const PEER_STEPS: usize = 5000;
/// Root acceleration of the pulse, m/s^2.
pub const PEER_PULSE_ACCELERATION: f64 = 10.0;
/// `beta_i L` of cantilever modes 1 and 2 as the peers write them (9 digits: their
/// frequencies differ from the exact roots' by about 1e-9 relative, which shows in the tip).
pub const PEER_BETA_L: [f64; 2] = [1.87510407, 4.69409113];
/// Pulse duration, s.
pub const PEER_PULSE_DURATION: f64 = 0.09;

/// Where the sampled pulse starts (benches/peers/common.py `STARTS`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeerStart {
    /// `s_0 = 0`, the pulse on steps 1..=89: the peer problem (zero initial acceleration).
    FirstStep,
    /// `s_0 = ... = s_89 = 10 m/s^2`: the initial acceleration from equilibrium is `-r s_0`.
    TimeZero,
}

impl PeerStart {
    /// The name the peer scripts use.
    pub fn name(self) -> &'static str {
        match self {
            PeerStart::FirstStep => "first-step",
            PeerStart::TimeZero => "time-zero",
        }
    }

    /// The input at step `k` from this start, m/s^2.
    pub fn input(self, k: usize) -> f64 {
        let t = k as f64 * PEER_DT;
        let started = k >= 1 || self == PeerStart::TimeZero;
        if started && t < PEER_PULSE_DURATION - 1e-12 {
            PEER_PULSE_ACCELERATION
        } else {
            0.0
        }
    }
}

impl PeerProblem {
    /// The cantilever.
    pub fn cantilever() -> UniformCantilever {
        UniformCantilever::type_a()
    }

    /// Rayleigh coefficients from the closed-form modes 1 and 2, with the peers' 9-digit
    /// `beta_i L` ([`PEER_BETA_L`]).
    pub fn rayleigh() -> Rayleigh {
        let section = Self::cantilever().section;
        let length = Self::cantilever().length;
        let w = PEER_BETA_L.map(|b| (b / length).powi(2) * section.wave_constant());
        Rayleigh::fit(w[0], PEER_DAMPING_RATIO, w[1], PEER_DAMPING_RATIO)
    }

    /// `M u'' + C u' + K u = -(M_ff r) s(t)`.
    pub fn system(&self) -> LinearDynamics {
        let beam = Self::cantilever().mesh(self.elements).assemble();
        let dof_lengths = beam.mesh.dof_lengths();
        let n = beam.mass.order();
        let r: Vec<f64> = (0..n).map(|i| if i % 2 == 0 { 1.0 } else { 0.0 }).collect();
        let mut load = vec![0.0; n];
        beam.mass.mul_vec_add(-1.0, &r, &mut load);
        LinearDynamics {
            damping: Self::rayleigh().matrix(&beam.mass, &beam.stiffness),
            mass: beam.mass,
            stiffness: beam.stiffness,
            load,
            dof_lengths,
        }
    }

    /// Index of the tip deflection.
    pub fn tip_dof(&self) -> usize {
        2 * self.elements - 2
    }

    /// The input at step `k` (see the module doc), m/s^2.
    pub fn input(k: usize) -> f64 {
        PeerStart::FirstStep.input(k)
    }

    /// The sampled input joined linearly (what a step sees), as a record for the adaptive
    /// solver: 0 at t = 0, 10 m/s^2 from dt to 0.089 s, 0 from 0.09 s to 5 s.
    pub fn record() -> PiecewiseLinear {
        let last_on = (PEER_PULSE_DURATION / PEER_DT).round() as usize - 1;
        PiecewiseLinear::new(
            vec![
                0.0,
                PEER_DT,
                last_on as f64 * PEER_DT,
                (last_on + 1) as f64 * PEER_DT,
                PEER_STEPS as f64 * PEER_DT,
            ],
            vec![
                0.0,
                PEER_PULSE_ACCELERATION,
                PEER_PULSE_ACCELERATION,
                0.0,
                0.0,
            ],
        )
        .expect("a valid record")
    }

    /// The Newmark stepper at rest (effective matrix factorised).
    pub fn stepper(&self) -> Result<NewmarkStepper, NumericalError> {
        self.stepper_from(PeerStart::FirstStep)
    }

    /// The Newmark stepper at rest with the initial acceleration from equilibrium under
    /// `start`'s `s_0`.
    pub fn stepper_from(&self, start: PeerStart) -> Result<NewmarkStepper, NumericalError> {
        NewmarkStepper::new(
            self.system(),
            NewmarkParameters::average_acceleration(),
            PEER_DT,
            start.input(0),
        )
    }

    /// Runs the 5000 steps on `stepper` (from its current state) and returns the tip at
    /// every step, k = 0..=5000.
    pub fn run(&self, stepper: &mut NewmarkStepper) -> Vec<f64> {
        self.run_from(stepper, PeerStart::FirstStep)
    }

    /// As [`PeerProblem::run`] with `start`'s input.
    pub fn run_from(&self, stepper: &mut NewmarkStepper, start: PeerStart) -> Vec<f64> {
        let tip = self.tip_dof();
        let mut out = Vec::with_capacity(PEER_STEPS + 1);
        out.push(stepper.displacement()[tip]);
        for k in 1..=PEER_STEPS {
            stepper.step(start.input(k));
            out.push(stepper.displacement()[tip]);
        }
        out
    }
}
