//! One flexible boom in the floating frame of the boom frame, stepped by Newmark's average
//! acceleration rule with its reaction on the frame condensed into an effective mass.
//!
//! The boom is the clamped FE cantilever of `crate::fe::mesh` (Hermite elements, eq. 9 of
//! the seed paper discretised); `w` is its elastic deflection in the frame (free DOFs, up
//! positive). The frame's motion moves the boom's root rigidly: a point at lateral distance
//! `d = y_r + s` from the frame's centre line rises by `z + sigma d phi` (sigma = +1 for the
//! left boom along +y, -1 for the right), so its inertia loads the boom with
//!
//! `M w'' + C w' + K w = -b1 (A + g_z) - sigma b2 phi''`,
//!
//! `b1 = M_fa 1_a` (the rigid-translation shape, root included: see `crate::fe::mesh`) and
//! `b2 = M_fa r_a`, `r` = `d` on the deflection DOFs and 1 on the slopes (the rigid-roll
//! shape), `A` the mount's acceleration along the frame's z axis, `g_z` gravity along it.
//! The boom acts back on the frame through its elastic inertia: a vertical force
//! `-b1^T w''` and a roll moment `-sigma b2^T w''` (its rigid inertia is part of the frame
//! body). Damping is Rayleigh `alpha M + beta K` of the clamped boom.
//!
//! One Newmark step (beta = 1/4, gamma = 1/2, unconditionally stable, no numerical damping):
//! with `S = M + dt/2 C + dt^2/4 K`, the new acceleration is affine in the frame's
//!
//! `w''_{n+1} = y - s1 (A + g_z) - sigma s2 phi''`, `y = S^-1 r_n`, `s_k = S^-1 b_k`,
//!
//! `r_n = -C (v_n + dt/2 a_n) - K (w_n + dt v_n + dt^2/4 a_n)`. Hence the boom's reaction on
//! the frame is a known force `-b1^T y` plus an added mass `-(b1^T s1)` times the frame's
//! acceleration (and likewise in roll): the frame is integrated with its rigid mass less
//! `b1^T s1` (less `b2^T s2` in roll), which makes the exchange implicit (no lag, no
//! added-mass instability) and consistent with the boom's own step.
//!
//! Modal booms keep the lowest `N` clamped modes (mass-normalised): `w = Phi q`, the same step
//! on the diagonal system `q'' + 2 zeta_i w_i q' + w_i^2 q = -Phi^T (...)`, with the modal
//! ratios of the same Rayleigh law.

use crate::error::{Error, NumericalError};
use crate::fe::{beam_modes_lowest, BeamMesh, ProfileCholesky, SymmetricProfile};

use super::layout::BoomsLayout;

/// The boom's matrices in full FE or modal form.
#[derive(Debug, Clone)]
enum Operators {
    Full {
        mass: Box<SymmetricProfile>,
        damping: Box<SymmetricProfile>,
        stiffness: Box<SymmetricProfile>,
        step: Box<ProfileCholesky>,
    },
    Modal {
        /// Mass-normalised shapes over the free DOFs, `shapes[i]`.
        shapes: Vec<Vec<f64>>,
        /// `2 zeta_i w_i`, 1/s.
        damping: Vec<f64>,
        /// `w_i^2`, 1/s^2.
        stiffness: Vec<f64>,
        /// The diagonal of `S`, `1 + dt/2 (2 zeta_i w_i) + dt^2/4 w_i^2`.
        step: Vec<f64>,
    },
}

/// Shared, per-mesh data of both booms (they are mirror images).
#[derive(Debug, Clone)]
pub struct BoomOperator {
    mesh: BeamMesh,
    ops: Operators,
    dt: f64,
    /// Coupling vectors in the coordinates that are stepped (free DOFs or modes).
    b1: Vec<f64>,
    b2: Vec<f64>,
    /// `S^-1 b1`, `S^-1 b2`.
    s1: Vec<f64>,
    s2: Vec<f64>,
    /// `b1^T s1` (kg), `b2^T s2` (kg m^2), `b1^T s2` (kg m).
    added_mass: f64,
    added_roll_inertia: f64,
    /// Static deflection (stepped coordinates) under gravity alone.
    static_state: Vec<f64>,
    /// Lateral distance of the root from the frame's centre line, m.
    root_offset: f64,
}

/// The state of one boom.
#[derive(Debug, Clone)]
pub struct BoomState {
    /// Displacement (free DOFs or modal coordinates).
    pub w: Vec<f64>,
    /// Velocity.
    pub v: Vec<f64>,
    /// Acceleration.
    pub a: Vec<f64>,
    /// `S^-1 r_n` of the step being taken.
    y: Vec<f64>,
    /// Scratch: the predicted velocity and displacement of the step being taken.
    p: Vec<f64>,
    q: Vec<f64>,
    /// -1 for the right boom, +1 for the left.
    pub sigma: f64,
}

/// A deflection row on a boom's stepped coordinates ([`BoomOperator::deflection_row`]).
#[derive(Debug, Clone)]
pub enum DeflectionRow {
    /// One coefficient per mode, in order (a modal boom).
    Modal(Vec<f64>),
    /// `(DOF, coefficient)` of the element's free DOFs (full FE).
    Nodal(Vec<(usize, f64)>),
}

impl DeflectionRow {
    /// The row applied to the stepped coordinates `w`.
    pub fn apply(&self, w: &[f64]) -> f64 {
        match self {
            DeflectionRow::Modal(row) => row.iter().zip(w).map(|(c, w)| c * w).sum(),
            DeflectionRow::Nodal(row) => row.iter().map(|(k, c)| c * w[*k]).sum(),
        }
    }
}

impl BoomOperator {
    /// Assembles the boom of `layout` for time step `dt`.
    pub fn new(layout: &BoomsLayout, dt: f64, gravity: f64) -> Result<Self, Error> {
        let mesh = layout.mesh();
        let beam = mesh.assemble();
        // b1 = M_fa 1_a (assembled), b2 = M_fa r_a with r = d on w, 1 on slopes
        let b2 = layout.roll_inertia_load(&mesh);
        let b1 = beam.rigid_inertia.clone();
        let alpha = layout.rayleigh_alpha;
        let beta = layout.rayleigh_beta;
        let gravity_load: Vec<f64> = b1.iter().map(|b| -b * gravity).collect();
        let full_static = beam.static_deflection(&gravity_load)?;
        let (ops, b1, b2, static_state) = match layout.modes {
            None => {
                let damping = SymmetricProfile::combine(alpha, &beam.mass, beta, &beam.stiffness);
                let mut s = SymmetricProfile::combine(1.0, &beam.mass, 0.5 * dt, &damping);
                s.scale_add(1.0, 0.25 * dt * dt, &beam.stiffness);
                let step = s
                    .cholesky("boom Newmark matrix S")
                    .map_err(crate::NumericalError::from)?;
                (
                    Operators::Full {
                        mass: Box::new(beam.mass.clone()),
                        damping: Box::new(damping),
                        stiffness: Box::new(beam.stiffness.clone()),
                        step: Box::new(step),
                    },
                    b1,
                    b2,
                    full_static,
                )
            }
            Some(count) => {
                let modes = beam_modes_lowest(&beam, count)?;
                let basis = modes.basis;
                let project = |v: &[f64]| -> Vec<f64> {
                    basis
                        .shapes
                        .iter()
                        .map(|phi| phi.iter().zip(v).map(|(p, x)| p * x).sum())
                        .collect()
                };
                let pb1 = project(&b1);
                let pb2 = project(&b2);
                let w = &basis.angular_frequency;
                let stiffness: Vec<f64> = w.iter().map(|w| w * w).collect();
                let damping: Vec<f64> = w.iter().map(|w| alpha + beta * w * w).collect();
                let q_static: Vec<f64> = pb1
                    .iter()
                    .zip(&stiffness)
                    .map(|(b, k)| -b * gravity / k)
                    .collect();
                let step = damping
                    .iter()
                    .zip(&stiffness)
                    .map(|(c, k)| 1.0 + 0.5 * dt * c + 0.25 * dt * dt * k)
                    .collect();
                (
                    Operators::Modal {
                        shapes: basis.shapes.clone(),
                        damping,
                        stiffness,
                        step,
                    },
                    pb1,
                    pb2,
                    q_static,
                )
            }
        };
        let mut op = Self {
            mesh,
            ops,
            dt,
            s1: b1.clone(),
            s2: b2.clone(),
            b1,
            b2,
            added_mass: 0.0,
            added_roll_inertia: 0.0,
            static_state,
            root_offset: layout.root_offset_m,
        };
        let mut s1 = std::mem::take(&mut op.s1);
        op.solve_step(&mut s1);
        let mut s2 = std::mem::take(&mut op.s2);
        op.solve_step(&mut s2);
        op.added_mass = dot(&op.b1, &s1);
        op.added_roll_inertia = dot(&op.b2, &s2);
        op.s1 = s1;
        op.s2 = s2;
        if !(op.added_mass.is_finite() && op.added_roll_inertia.is_finite()) {
            return Err(NumericalError::NotPositiveDefinite {
                matrix: "boom Newmark matrix S".into(),
                index: 0,
            }
            .into());
        }
        Ok(op)
    }

    fn solve_step(&self, x: &mut [f64]) {
        match &self.ops {
            Operators::Full { step, .. } => step.solve_in_place(x),
            Operators::Modal { step, .. } => {
                for (x, s) in x.iter_mut().zip(step) {
                    *x /= s;
                }
            }
        }
    }

    /// `out = -C p - K q` in the stepped coordinates.
    fn elastic_force(&self, p: &[f64], q: &[f64], out: &mut [f64]) {
        match &self.ops {
            Operators::Full {
                damping, stiffness, ..
            } => {
                out.iter_mut().for_each(|o| *o = 0.0);
                damping.mul_vec_add(-1.0, p, out);
                stiffness.mul_vec_add(-1.0, q, out);
            }
            Operators::Modal {
                damping, stiffness, ..
            } => {
                for ((o, (c, k)), (p, q)) in out
                    .iter_mut()
                    .zip(damping.iter().zip(stiffness))
                    .zip(p.iter().zip(q))
                {
                    *o = -c * p - k * q;
                }
            }
        }
    }

    /// The boom at rest in its static self-weight sag; `sigma` +1 (left) or -1 (right).
    pub fn static_state(&self, sigma: f64) -> BoomState {
        let n = self.b1.len();
        BoomState {
            w: self.static_state.clone(),
            v: vec![0.0; n],
            a: vec![0.0; n],
            y: vec![0.0; n],
            p: vec![0.0; n],
            q: vec![0.0; n],
            sigma,
        }
    }

    /// Added (condensed) mass `b1^T S^-1 b1` of one boom, kg.
    pub fn added_mass(&self) -> f64 {
        self.added_mass
    }

    /// Added roll inertia `b2^T S^-1 b2` of one boom about the frame's axis, kg m^2.
    pub fn added_roll_inertia(&self) -> f64 {
        self.added_roll_inertia
    }

    /// Mass of one boom, kg.
    pub fn mass(&self) -> f64 {
        self.mesh.section.mass_per_length() * self.mesh.length
    }

    /// Rigid roll inertia of one boom about the frame's centre line, `int rho A d^2`, kg m^2.
    pub fn rigid_roll_inertia(&self) -> f64 {
        let (a, b) = (self.root_offset, self.root_offset + self.mesh.length);
        self.mesh.section.mass_per_length() * (b.powi(3) - a.powi(3)) / 3.0
    }

    /// First half of a step: `y = S^-1 r_n`; returns the boom's known reaction on the frame
    /// `(force along the frame's z, moment about its x)` excluding the added-mass terms.
    pub fn begin_step(&self, s: &mut BoomState) -> (f64, f64) {
        let dt = self.dt;
        for (((p, q), w), (v, a)) in
            s.p.iter_mut()
                .zip(s.q.iter_mut())
                .zip(&s.w)
                .zip(s.v.iter().zip(&s.a))
        {
            *p = v + 0.5 * dt * a;
            *q = w + dt * v + 0.25 * dt * dt * a;
        }
        let mut y = std::mem::take(&mut s.y);
        self.elastic_force(&s.p, &s.q, &mut y);
        self.solve_step(&mut y);
        let force = -dot(&self.b1, &y);
        let moment = -s.sigma * dot(&self.b2, &y);
        s.y = y;
        (force, moment)
    }

    /// Second half: the frame's specific force along its z axis `A + g_z` (m/s^2) and roll
    /// acceleration `phi''` (rad/s^2) over the step give the new state.
    pub fn end_step(&self, s: &mut BoomState, specific_force: f64, roll_acceleration: f64) {
        let dt = self.dt;
        for i in 0..s.w.len() {
            let a_new =
                s.y[i] - self.s1[i] * specific_force - s.sigma * self.s2[i] * roll_acceleration;
            s.w[i] += dt * s.v[i] + 0.25 * dt * dt * (s.a[i] + a_new);
            s.v[i] += 0.5 * dt * (s.a[i] + a_new);
            s.a[i] = a_new;
        }
    }

    /// The state's free-DOF deflection (expands modal coordinates).
    pub fn deflection(&self, s: &BoomState) -> Vec<f64> {
        match &self.ops {
            Operators::Full { .. } => s.w.clone(),
            Operators::Modal { shapes, .. } => {
                let mut u = vec![0.0; self.mesh.dofs()];
                for (phi, q) in shapes.iter().zip(&s.w) {
                    for (u, p) in u.iter_mut().zip(phi) {
                        *u += p * q;
                    }
                }
                u
            }
        }
    }

    /// Elastic deflection at distance `s` (m) from the root, Hermite shape functions of the
    /// element holding it ([`crate::fe::BeamMesh::point_shape`]), from free-DOF values `u`.
    pub fn deflection_at(&self, u: &[f64], s: f64) -> f64 {
        let (d, n) = self.mesh.point_shape(s);
        let get = |k: usize| d[k].map_or(0.0, |i| u[i]);
        n[0] * get(0) + n[1] * get(1) + n[2] * get(2) + n[3] * get(3)
    }

    /// The deflection at distance `s` (m) from the root as a row on the stepped
    /// coordinates: the Hermite shape functions of the element holding the point, through
    /// the modes for a modal boom.
    pub fn deflection_row(&self, s: f64) -> DeflectionRow {
        let (d, n) = self.mesh.point_shape(s);
        let dofs: Vec<(usize, f64)> = (0..4).filter_map(|k| d[k].map(|i| (i, n[k]))).collect();
        match &self.ops {
            Operators::Full { .. } => DeflectionRow::Nodal(dofs),
            Operators::Modal { shapes, .. } => DeflectionRow::Modal(
                shapes
                    .iter()
                    .map(|phi| dofs.iter().map(|(i, c)| c * phi[*i]).sum())
                    .collect(),
            ),
        }
    }

    /// Tip deflection from the state, m.
    pub fn tip(&self, s: &BoomState) -> f64 {
        match &self.ops {
            Operators::Full { .. } => s.w[self.mesh.tip_dof()],
            Operators::Modal { shapes, .. } => shapes
                .iter()
                .zip(&s.w)
                .map(|(phi, q)| phi[self.mesh.tip_dof()] * q)
                .sum(),
        }
    }

    /// Static tip deflection (self-weight sag, negative), m.
    pub fn static_tip(&self) -> f64 {
        self.tip(&self.static_state(1.0))
    }

    /// Elastic energies of the state: `(kinetic of w' alone, strain)`, J, and the coupling
    /// work terms `(b1^T w', b2^T w', b1^T w)`.
    pub fn energy_terms(&self, s: &BoomState) -> (f64, f64, f64, f64, f64) {
        let (kin, strain) = match &self.ops {
            Operators::Full { mass, .. } => {
                let mut mv = vec![0.0; s.v.len()];
                mass.mul_vec(&s.v, &mut mv);
                (0.5 * dot(&s.v, &mv), self.mesh.strain_energy(&s.w))
            }
            Operators::Modal { stiffness, .. } => (
                0.5 * dot(&s.v, &s.v),
                0.5 * s
                    .w
                    .iter()
                    .zip(stiffness)
                    .map(|(q, k)| k * q * q)
                    .sum::<f64>(),
            ),
        };
        (
            kin,
            strain,
            dot(&self.b1, &s.v),
            s.sigma * dot(&self.b2, &s.v),
            dot(&self.b1, &s.w),
        )
    }

    /// Root offset, m.
    pub fn root_offset(&self) -> f64 {
        self.root_offset
    }

    /// Length, m.
    pub fn length(&self) -> f64 {
        self.mesh.length
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
