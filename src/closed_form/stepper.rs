//! The cascade's exact recursion, specialised to its structure (the fast path for sweeps).
//!
//! The force-driven cascade is block lower-triangular: the axle and suspension states
//! `s = (y1, y1', z2, z2')` drive every mode, and the modes `m_i = (q_i, q_i')` do not drive
//! each other. Its exact propagator `e^(A h)` keeps that pattern, so one step is
//!
//! `s+ = P s + g0 u0 + g1 (u1 - u0)/h`, `m_i+ = Q_i s + R_i m_i + ...`,
//!
//! about `16 + 12 N` multiply-adds for N modes instead of `(4 + 2N)^2` (dense). The blocks are
//! cut from the same matrix exponential as [`crate::lti::LinearSystem::propagator`]; the entries
//! outside the pattern are zero in exact arithmetic and are dropped.

use crate::lti::LinearSystem;

/// Mode block of the propagator: rows `(q_i, q_i')`, columns `(s, q_i, q_i')`.
#[derive(Debug, Clone, Copy)]
struct ModeBlock {
    phi: [[f64; 6]; 2],
    g0: [f64; 2],
    g1: [f64; 2],
    tip_shape: f64,
}

/// The input gains of one step that contains an input edge (see
/// [`CascadeStepper::edge_gains`]): upstream rows, then `(q_i, q_i')` per mode.
#[derive(Debug, Clone)]
pub struct EdgeGains {
    upstream: [f64; 4],
    modes: Vec<[f64; 2]>,
}

/// Exact fixed-step recursion of the force-driven cascade.
#[derive(Debug, Clone)]
pub struct CascadeStepper {
    dt: f64,
    upstream_phi: [[f64; 4]; 4],
    upstream_g0: [f64; 4],
    upstream_g1: [f64; 4],
    modes: Vec<ModeBlock>,
    upstream: [f64; 4],
    modal: Vec<[f64; 2]>,
}

impl CascadeStepper {
    /// Builds the stepper for step `dt` (s) from the force-driven system of a cascade whose
    /// modes have tip shapes `tip_shapes` (states ordered `y1, y1', z2, z2', q_i, q_i'`).
    pub fn new(system: &LinearSystem, tip_shapes: &[f64], dt: f64) -> Self {
        let p = system.propagator(dt);
        let mut upstream_phi = [[0.0; 4]; 4];
        let (mut upstream_g0, mut upstream_g1) = ([0.0; 4], [0.0; 4]);
        for (r, row) in upstream_phi.iter_mut().enumerate() {
            for (c, entry) in row.iter_mut().enumerate() {
                *entry = p.phi[(r, c)];
            }
            upstream_g0[r] = p.g0[r];
            upstream_g1[r] = p.g1[r] / dt;
        }
        let modes = tip_shapes
            .iter()
            .enumerate()
            .map(|(i, &tip_shape)| {
                let rows = [4 + 2 * i, 5 + 2 * i];
                let cols = [0, 1, 2, 3, 4 + 2 * i, 5 + 2 * i];
                let mut phi = [[0.0; 6]; 2];
                for (a, &r) in rows.iter().enumerate() {
                    for (b, &c) in cols.iter().enumerate() {
                        phi[a][b] = p.phi[(r, c)];
                    }
                }
                ModeBlock {
                    phi,
                    g0: [p.g0[rows[0]], p.g0[rows[1]]],
                    g1: [p.g1[rows[0]] / dt, p.g1[rows[1]] / dt],
                    tip_shape,
                }
            })
            .collect::<Vec<_>>();
        Self {
            dt,
            upstream_phi,
            upstream_g0,
            upstream_g1,
            modal: vec![[0.0; 2]; modes.len()],
            modes,
            upstream: [0.0; 4],
        }
    }

    /// The step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Back to rest.
    pub fn reset(&mut self) {
        self.upstream = [0.0; 4];
        self.modal.iter_mut().for_each(|m| *m = [0.0; 2]);
    }

    /// One exact step with the input going linearly from `u0` to `u1` (N) over the step.
    ///
    /// The sums are grouped as balanced trees, the input terms apart: the state's
    /// dependency chain from one step to the next is then one multiply and two adds deep
    /// (a left-to-right sum of six products would be six adds deep).
    #[inline]
    pub fn step(&mut self, u0: f64, u1: f64) {
        let s = self.upstream;
        let du = u1 - u0;
        for (block, m) in self.modes.iter().zip(self.modal.iter_mut()) {
            let [r0, r1] = &block.phi;
            let forced0 = block.g0[0] * u0 + block.g1[0] * du;
            let forced1 = block.g0[1] * u0 + block.g1[1] * du;
            let q = ((r0[0] * s[0] + r0[1] * s[1]) + (r0[2] * s[2] + r0[3] * s[3]))
                + ((r0[4] * m[0] + r0[5] * m[1]) + forced0);
            let q_rate = ((r1[0] * s[0] + r1[1] * s[1]) + (r1[2] * s[2] + r1[3] * s[3]))
                + ((r1[4] * m[0] + r1[5] * m[1]) + forced1);
            *m = [q, q_rate];
        }
        let p = &self.upstream_phi;
        let (g0, g1) = (&self.upstream_g0, &self.upstream_g1);
        self.upstream = std::array::from_fn(|r| {
            let row = &p[r];
            ((row[0] * s[0] + row[1] * s[1]) + (row[2] * s[2] + row[3] * s[3]))
                + (g0[r] * u0 + g1[r] * du)
        });
    }

    /// The input gains of a step whose input is `u = 1` on `[0, h1)` and zero on
    /// `[h1, dt)`, `0 < h1 < dt`: `int_0^h1 e^(A (dt - s)) b ds = G0(dt) - G0(dt - h1)`, in
    /// the stepper's structured layout. One matrix exponential (of order `n + 1`, for
    /// `G0(dt - h1)`): built once per pulse edge, not per step. `h2 = dt - h1` is passed as
    /// the caller computes it (the general recursion's own sub-step).
    pub fn edge_gains(&self, system: &LinearSystem, h2: f64) -> EdgeGains {
        let tail = system.step_state(h2);
        let upstream = std::array::from_fn(|r| self.upstream_g0[r] - tail[r]);
        let modes = self
            .modes
            .iter()
            .enumerate()
            .map(|(i, block)| {
                let rows = [4 + 2 * i, 5 + 2 * i];
                [block.g0[0] - tail[rows[0]], block.g0[1] - tail[rows[1]]]
            })
            .collect();
        EdgeGains { upstream, modes }
    }

    /// One exact step whose input is `u` up to an edge inside the step and zero after it,
    /// with the edge's gains from [`CascadeStepper::edge_gains`] (same sums, same grouping
    /// as [`CascadeStepper::step`]).
    #[inline]
    pub fn step_edge(&mut self, u: f64, gains: &EdgeGains) {
        let s = self.upstream;
        for ((block, m), g) in self
            .modes
            .iter()
            .zip(self.modal.iter_mut())
            .zip(&gains.modes)
        {
            let [r0, r1] = &block.phi;
            let forced0 = g[0] * u;
            let forced1 = g[1] * u;
            let q = ((r0[0] * s[0] + r0[1] * s[1]) + (r0[2] * s[2] + r0[3] * s[3]))
                + ((r0[4] * m[0] + r0[5] * m[1]) + forced0);
            let q_rate = ((r1[0] * s[0] + r1[1] * s[1]) + (r1[2] * s[2] + r1[3] * s[3]))
                + ((r1[4] * m[0] + r1[5] * m[1]) + forced1);
            *m = [q, q_rate];
        }
        let p = &self.upstream_phi;
        let g = &gains.upstream;
        self.upstream = std::array::from_fn(|r| {
            let row = &p[r];
            ((row[0] * s[0] + row[1] * s[1]) + (row[2] * s[2] + row[3] * s[3])) + g[r] * u
        });
    }

    /// Tip deflection relative to the root w(L), m.
    #[inline]
    pub fn tip_rel(&self) -> f64 {
        self.modes
            .iter()
            .zip(&self.modal)
            .map(|(b, m)| b.tip_shape * m[0])
            .sum()
    }

    /// Boom-root displacement y2 = y1 + z2, m.
    #[inline]
    pub fn root_displacement(&self) -> f64 {
        self.upstream[0] + self.upstream[2]
    }

    /// Suspension relative state `(z2, z2')`, m and m/s.
    #[inline]
    pub fn suspension_state(&self) -> (f64, f64) {
        (self.upstream[2], self.upstream[3])
    }

    /// Front-axle displacement y1, m.
    #[inline]
    pub fn axle_displacement(&self) -> f64 {
        self.upstream[0]
    }
}
