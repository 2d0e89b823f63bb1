//! The seed paper's three-stage cascade, solved exactly (PHYSICS.md, paper eq. 1-48).
//!
//! 1. Front axle, eq. (1)-(7): `m1 y1'' + c1 y1' + k1 y1 = F(t)`.
//! 2. Boom suspension, eq. (8), relative coordinate `z2 = y2 - y1`:
//!    `m2 z2'' + c2 z2' + k2 z2 = -m2 y1''`; the root's absolute acceleration is then
//!    `y2'' = -(c2 z2' + k2 z2) / m2`.
//! 3. Cantilever modes, eq. (9)-(48): `q_i'' + 2 z_i w_i q_i' + w_i^2 q_i = -eta_i y2''`,
//!    tip deflection relative to the root `w(L) = sum_i X_i(L) q_i`, absolute `y2 + w(L)`.
//!
//! Each stage drives the next one-way, as in the paper. The chain is one block-triangular
//! linear system solved by [`LinearSystem`] (matrix exponential): exact for the pulse at every
//! sample, and exact for piecewise-linear records by recursion. With a base-acceleration
//! input the first two stages are replaced by the measured `y2''` (integrated exactly, from
//! rest, for the absolute root height).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::cantilever::CantileverMode;
use super::pulse_stepper::EdgePlacement;
use crate::error::NumericalError;
use crate::excitation::{Excitation, RectangularPulse};
use crate::lti::LinearSystem;
use crate::model::Model;

/// Physical parameters of the cascade, SI.
#[derive(Debug, Clone, Serialize)]
pub struct CascadeParameters {
    /// m1, kg.
    pub axle_mass: f64,
    /// c1, N s/m.
    pub axle_damping: f64,
    /// k1, N/m.
    pub axle_stiffness: f64,
    /// m2, kg.
    pub root_mass: f64,
    /// c2, N s/m.
    pub suspension_damping: f64,
    /// k2, N/m.
    pub suspension_stiffness: f64,
    /// Retained cantilever modes with their damping ratios.
    pub modes: Vec<CantileverMode>,
}

impl CascadeParameters {
    /// The model's parameters with the first `mode_count` modes at the boom's damping ratio.
    pub fn from_model(model: &Model, mode_count: usize) -> Result<Self, NumericalError> {
        let modes = super::cantilever::cantilever_modes(
            &model.boom.section,
            model.boom.length,
            mode_count,
            model.boom.damping_ratio,
        )?;
        Ok(Self {
            axle_mass: model.sprayer.front_axle_mass,
            axle_damping: model.sprayer.tyre_damping,
            axle_stiffness: model.sprayer.tyre_stiffness,
            root_mass: model.suspension.fixed_end_mass,
            suspension_damping: model.suspension.damping,
            suspension_stiffness: model.suspension.stiffness,
            modes,
        })
    }
}

/// The cascade's time histories, sampled at `t = k dt`. SI units.
#[derive(Debug, Clone, Serialize)]
pub struct CascadeResponse {
    /// Time, s.
    pub time: Vec<f64>,
    /// The input: axle force (N) or root acceleration (m/s^2).
    pub input: Vec<f64>,
    /// Front-axle displacement y1, m (absent for a base-acceleration input).
    pub y1: Option<Vec<f64>>,
    /// Boom root displacement y2, m.
    pub y2: Vec<f64>,
    /// Boom root acceleration y2'', m/s^2.
    pub root_acceleration: Vec<f64>,
    /// Tip deflection relative to the root w(L, t), m.
    pub tip_rel: Vec<f64>,
    /// Absolute tip displacement y2 + w(L, t), m.
    pub tip_abs: Vec<f64>,
}

/// The root displacement and the modal coordinates, sampled at `t = k dt`: the boom's whole
/// deflected shape is `y2(t) + sum_i X_i(s) q_i(t)` at distance `s` from the root (eq. 9-48).
#[derive(Debug, Clone)]
pub struct ModalResponse {
    /// Time, s.
    pub time: Vec<f64>,
    /// Boom root displacement y2, m.
    pub y2: Vec<f64>,
    /// Modal coordinates `q_i(t)`, m, one history per retained mode (mode order).
    pub modal: Vec<Vec<f64>>,
}

/// How a pulse is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PulseEvaluation {
    /// Each sample from the closed-form expression.
    Direct,
    /// The structured exact recursion ([`super::PulseStepper`]): the edge's step split into
    /// two exact sub-steps when the edge lies off the grid.
    Recursion,
}

// output rows
const OUT_Y1: usize = 0;
const OUT_Y2: usize = 1;
const OUT_ROOT_ACC: usize = 2;
const OUT_TIP_REL: usize = 3;
const OUT_TIP_ABS: usize = 4;

/// The cascade as a linear system.
#[derive(Debug, Clone)]
pub struct Cascade {
    /// The parameters it was built from.
    pub parameters: CascadeParameters,
    force_system: LinearSystem,
    base_system: LinearSystem,
}

impl Cascade {
    /// Builds both forms (force input, base-acceleration input).
    pub fn new(parameters: CascadeParameters) -> Self {
        let force_system = force_driven_system(&parameters);
        let base_system = base_driven_system(&parameters.modes);
        Self {
            parameters,
            force_system,
            base_system,
        }
    }

    /// The structured exact stepper of the force-driven system for step `dt` (s).
    pub fn stepper(&self, dt: f64) -> super::CascadeStepper {
        let tips: Vec<f64> = self.parameters.modes.iter().map(|m| m.tip_shape).collect();
        super::CascadeStepper::new(&self.force_system, &tips, dt)
    }

    /// The structured exact stepper driven by `pulse` on the grid of step `dt` (s), from rest:
    /// the sweep's fast path, for an edge on or off the grid ([`super::PulseStepper`]).
    pub fn pulse_stepper(&self, pulse: &RectangularPulse, dt: f64) -> super::PulseStepper {
        let tips: Vec<f64> = self.parameters.modes.iter().map(|m| m.tip_shape).collect();
        super::PulseStepper::new(&self.force_system, &tips, pulse, dt)
    }

    /// Response to a pulse by the structured stepper (exact), when both pulse edges lie on
    /// the grid; `None` otherwise (see [`Cascade::pulse_response_stepped`] for any edge).
    pub fn pulse_response_on_grid(
        &self,
        pulse: &RectangularPulse,
        dt: f64,
        steps: usize,
    ) -> Result<Option<CascadeResponse>, NumericalError> {
        match EdgePlacement::locate(pulse.duration, dt) {
            EdgePlacement::OnGrid(_) => self.pulse_response_stepped(pulse, dt, steps).map(Some),
            EdgePlacement::Inside { .. } => Ok(None),
        }
    }

    /// Response to a pulse by the structured stepper (exact), the trailing edge on the grid
    /// or inside a step (split there into two exact sub-steps: [`super::PulseStepper`]).
    pub fn pulse_response_stepped(
        &self,
        pulse: &RectangularPulse,
        dt: f64,
        steps: usize,
    ) -> Result<CascadeResponse, NumericalError> {
        let mut stepper = self.pulse_stepper(pulse, dt);
        let placement = stepper.placement();
        let p = &self.parameters;
        let (c2m, k2m) = (
            p.suspension_damping / p.root_mass,
            p.suspension_stiffness / p.root_mass,
        );
        let n = steps + 1;
        // the sampled input: an edge on the grid is at its sample, one off it is `value`'s
        let input_at = |k: usize| match placement {
            EdgePlacement::OnGrid(k_end) => {
                if k < k_end {
                    pulse.amplitude
                } else {
                    0.0
                }
            }
            EdgePlacement::Inside { .. } => pulse.value(k as f64 * dt),
        };
        let mut r = CascadeResponse {
            time: (0..n).map(|k| crate::grid::sample_time(dt, k)).collect(),
            input: (0..n).map(input_at).collect(),
            y1: Some(Vec::with_capacity(n)),
            y2: Vec::with_capacity(n),
            root_acceleration: Vec::with_capacity(n),
            tip_rel: Vec::with_capacity(n),
            tip_abs: Vec::with_capacity(n),
        };
        let record = |s: &super::CascadeStepper, r: &mut CascadeResponse| {
            let (y1, y2, w) = (s.axle_displacement(), s.root_displacement(), s.tip_rel());
            let (z2, u2) = s.suspension_state();
            if let Some(v) = r.y1.as_mut() {
                v.push(y1);
            }
            r.y2.push(y2);
            r.root_acceleration.push(-(c2m * u2 + k2m * z2));
            r.tip_rel.push(w);
            r.tip_abs.push(y2 + w);
        };
        record(stepper.state(), &mut r);
        for k in 0..steps {
            stepper.step();
            record(stepper.state(), &mut r);
            let last = r.tip_abs[k + 1];
            if !last.is_finite() {
                return Err(NumericalError::Diverged {
                    time: (k + 1) as f64 * dt,
                    step: k + 1,
                    detail: "non-finite tip displacement".into(),
                });
            }
        }
        Ok(r)
    }

    /// The force-driven linear system (states `y1, y1', z2, z2', q_i, q_i'`).
    pub fn force_system(&self) -> &LinearSystem {
        &self.force_system
    }

    /// Response to an excitation on the grid `t = k dt`, `k = 0..=steps`.
    pub fn respond(
        &self,
        excitation: &Excitation,
        dt: f64,
        steps: usize,
        pulse_evaluation: PulseEvaluation,
    ) -> Result<CascadeResponse, NumericalError> {
        if let (Excitation::Pulse(p), PulseEvaluation::Recursion) = (excitation, pulse_evaluation) {
            return self.pulse_response_stepped(p, dt, steps);
        }
        // the input is evaluated at `k dt`; the reported times are rounded to the grid
        let input: Vec<f64> = (0..=steps)
            .map(|k| excitation.value(k as f64 * dt))
            .collect();
        let time: Vec<f64> = (0..=steps)
            .map(|k| crate::grid::sample_time(dt, k))
            .collect();
        let (rows, base) = match excitation {
            // `Recursion` returned above
            Excitation::Pulse(p) => (
                self.force_system
                    .pulse_response(p.amplitude, p.duration, dt, steps)?,
                false,
            ),
            Excitation::Force(r) => (self.force_system.record_response(r, dt, steps)?, false),
            Excitation::BaseAcceleration(r) => {
                (self.base_system.record_response(r, dt, steps)?, true)
            }
        };
        let col = |i: usize| rows.iter().map(|y| y[i]).collect::<Vec<f64>>();
        Ok(CascadeResponse {
            y1: (!base).then(|| col(OUT_Y1)),
            y2: col(OUT_Y2),
            root_acceleration: col(OUT_ROOT_ACC),
            tip_rel: col(OUT_TIP_REL),
            tip_abs: col(OUT_TIP_ABS),
            time,
            input,
        })
    }
}

impl Cascade {
    /// The root displacement and every modal coordinate for an excitation, by the exact
    /// first-order-hold recursion (a pulse is taken as its record, jumps included), so that a
    /// caller can evaluate the deflected shape anywhere along the boom.
    pub fn modal_response(
        &self,
        excitation: &Excitation,
        dt: f64,
        steps: usize,
    ) -> Result<ModalResponse, NumericalError> {
        let (system, first_mode) = match excitation {
            Excitation::BaseAcceleration(_) => (&self.base_system, 2),
            _ => (&self.force_system, 4),
        };
        let modes = self.parameters.modes.len();
        let mut outputs = system.clone();
        outputs.c = DMatrix::zeros(1 + modes, system.states());
        outputs.c.row_mut(0).copy_from(&system.c.row(OUT_Y2));
        for i in 0..modes {
            outputs.c[(1 + i, first_mode + 2 * i)] = 1.0;
        }
        // y2 and q_i are states: no feedthrough
        outputs.d = DVector::zeros(1 + modes);
        let rows = match excitation {
            Excitation::Pulse(p) => {
                outputs.record_response(&p.to_record(steps as f64 * dt), dt, steps)?
            }
            Excitation::Force(r) | Excitation::BaseAcceleration(r) => {
                outputs.record_response(r, dt, steps)?
            }
        };
        Ok(ModalResponse {
            time: (0..=steps).map(|k| k as f64 * dt).collect(),
            y2: rows.iter().map(|y| y[0]).collect(),
            modal: (0..modes)
                .map(|i| rows.iter().map(|y| y[1 + i]).collect())
                .collect(),
        })
    }
}

/// Writes the modal rows: `q' = p`, `p' = -w^2 q - 2 z w p - eta y2''`, where `y2''` is the
/// row vector `acc` (over the upstream states) plus `acc_u` times the input.
fn add_modes(
    a: &mut DMatrix<f64>,
    b: &mut DVector<f64>,
    c: &mut DMatrix<f64>,
    modes: &[CantileverMode],
    first: usize,
    acc: &[f64],
    acc_u: f64,
) {
    for (i, m) in modes.iter().enumerate() {
        let (q, p) = (first + 2 * i, first + 2 * i + 1);
        let w = m.angular_frequency;
        a[(q, p)] = 1.0;
        a[(p, q)] = -w * w;
        a[(p, p)] = -2.0 * m.damping_ratio * w;
        for (j, &aj) in acc.iter().enumerate() {
            a[(p, j)] -= m.participation * aj;
        }
        b[p] -= m.participation * acc_u;
        c[(OUT_TIP_REL, q)] = m.tip_shape;
        c[(OUT_TIP_ABS, q)] = m.tip_shape;
    }
}

fn force_driven_system(p: &CascadeParameters) -> LinearSystem {
    let n = 4 + 2 * p.modes.len();
    let mut a = DMatrix::zeros(n, n);
    let mut b = DVector::zeros(n);
    let mut c = DMatrix::zeros(5, n);
    let mut d = DVector::zeros(5);
    let (m1, c1, k1) = (p.axle_mass, p.axle_damping, p.axle_stiffness);
    let (m2, c2, k2) = (p.root_mass, p.suspension_damping, p.suspension_stiffness);
    // stage 1: y1' = v1, v1' = (F - c1 v1 - k1 y1) / m1
    a[(0, 1)] = 1.0;
    a[(1, 0)] = -k1 / m1;
    a[(1, 1)] = -c1 / m1;
    b[1] = 1.0 / m1;
    // stage 2: z2' = u2, u2' = -y1'' - (c2 u2 + k2 z2) / m2
    a[(2, 3)] = 1.0;
    a[(3, 0)] = k1 / m1;
    a[(3, 1)] = c1 / m1;
    b[3] = -1.0 / m1;
    a[(3, 2)] = -k2 / m2;
    a[(3, 3)] = -c2 / m2;
    // root acceleration y2'' = -(c2 u2 + k2 z2) / m2
    let acc = [0.0, 0.0, -k2 / m2, -c2 / m2];
    add_modes(&mut a, &mut b, &mut c, &p.modes, 4, &acc, 0.0);
    c[(OUT_Y1, 0)] = 1.0;
    for row in [OUT_Y2, OUT_TIP_ABS] {
        c[(row, 0)] = 1.0;
        c[(row, 2)] = 1.0;
    }
    c[(OUT_ROOT_ACC, 2)] = acc[2];
    c[(OUT_ROOT_ACC, 3)] = acc[3];
    d[OUT_ROOT_ACC] = 0.0;
    LinearSystem { a, b, c, d }
}

fn base_driven_system(modes: &[CantileverMode]) -> LinearSystem {
    // states: y2, y2', q_i, q_i'; input u = y2''
    let n = 2 + 2 * modes.len();
    let mut a = DMatrix::zeros(n, n);
    let mut b = DVector::zeros(n);
    let mut c = DMatrix::zeros(5, n);
    let mut d = DVector::zeros(5);
    a[(0, 1)] = 1.0;
    b[1] = 1.0;
    add_modes(&mut a, &mut b, &mut c, modes, 2, &[], 1.0);
    c[(OUT_Y2, 0)] = 1.0;
    c[(OUT_TIP_ABS, 0)] = 1.0;
    d[OUT_ROOT_ACC] = 1.0;
    LinearSystem { a, b, c, d }
}

impl Cascade {
    /// The paper's eq. (6) reading of the axle: `Y1 = Z + Y0`, with the block's own
    /// displacement `Y0 = h` on `0 <= t < t0` added to the axle (eq. (7) drops it, and so does
    /// the force-driven stage 1). This returns the part of the response due to `Y0` alone; the
    /// full eq. (6) response is this plus the pulse response ([`Cascade::respond`]).
    ///
    /// Stage 2 sees the axle motion `y1 = Z + Y0` including the steps: `m2 y2'' + c2 (y2' -
    /// y1') + k2 (y2 - y1) = 0` with `y1` jumping by `+h` at 0 and `-h` at `t0`. The root
    /// height `y2` is continuous; the damper's impulse `c2 h` makes `y2'` jump by `c2 h / m2`,
    /// and that impulse in `y2''` makes each boom mode's rate jump by `-eta_i c2 h / m2`. So
    /// the step at 0 is the free response from `z2 = y2 - y1 = -h`, `z2' = c2 h / m2`,
    /// `q_i' = -eta_i c2 h / m2` (the axle states `Z, Z'` untouched), with `h` added to the
    /// reported `y1`, `y2` and absolute tip; the step at `t0` subtracts the same response
    /// shifted by `t0` (exactly, also off the grid). The sampled `y2''` omits the impulse.
    pub fn block_displacement_response(
        &self,
        height: f64,
        duration: f64,
        dt: f64,
        steps: usize,
    ) -> Result<CascadeResponse, NumericalError> {
        let p = &self.parameters;
        let sys = &self.force_system;
        let n = sys.states();
        let mut x0 = DVector::zeros(n);
        let kick = p.suspension_damping * height / p.root_mass;
        x0[2] = -height;
        x0[3] = kick;
        for (i, m) in p.modes.iter().enumerate() {
            x0[5 + 2 * i] = -m.participation * kick;
        }
        let phi = sys.propagator(dt).phi;
        // S(t) for t = k dt >= 0: the step's outputs (h added where the axle is counted)
        let step_outputs = |x: &DVector<f64>| {
            let mut y = sys.output(x, 0.0);
            for row in [OUT_Y1, OUT_Y2, OUT_TIP_ABS] {
                y[row] += height;
            }
            y
        };
        let mut rows: Vec<DVector<f64>> = Vec::with_capacity(steps + 1);
        let mut x = x0.clone();
        for _ in 0..=steps {
            rows.push(step_outputs(&x));
            x = &phi * &x;
        }
        // minus S(t - t0) for t >= t0
        let first = (duration / dt).round();
        let first = if (duration - first * dt).abs() <= crate::lti::GRID_SNAP_TOLERANCE * dt {
            first as usize
        } else {
            (duration / dt).ceil() as usize
        };
        if first <= steps {
            let lag = first as f64 * dt - duration;
            let mut x = if lag > 0.0 {
                &sys.propagator(lag).phi * &x0
            } else {
                x0.clone()
            };
            for row in rows.iter_mut().skip(first) {
                *row -= step_outputs(&x);
                x = &phi * &x;
            }
        }
        if let Some(k) = rows.iter().position(|r| r.iter().any(|v| !v.is_finite())) {
            return Err(NumericalError::Diverged {
                time: k as f64 * dt,
                step: k,
                detail: "non-finite response to the block's displacement".into(),
            });
        }
        let col = |i: usize| rows.iter().map(|y| y[i]).collect::<Vec<f64>>();
        Ok(CascadeResponse {
            time: (0..=steps).map(|k| k as f64 * dt).collect(),
            input: vec![0.0; steps + 1],
            y1: Some(col(OUT_Y1)),
            y2: col(OUT_Y2),
            root_acceleration: col(OUT_ROOT_ACC),
            tip_rel: col(OUT_TIP_REL),
            tip_abs: col(OUT_TIP_ABS),
        })
    }
}

impl CascadeResponse {
    /// Adds `other` sample by sample (same grid; superposition of two linear responses).
    pub fn add(&mut self, other: &CascadeResponse) {
        let sum = |a: &mut Vec<f64>, b: &[f64]| a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
        if let (Some(a), Some(b)) = (self.y1.as_mut(), other.y1.as_ref()) {
            sum(a, b);
        }
        sum(&mut self.y2, &other.y2);
        sum(&mut self.root_acceleration, &other.root_acceleration);
        sum(&mut self.tip_rel, &other.tip_rel);
        sum(&mut self.tip_abs, &other.tip_abs);
    }
}
