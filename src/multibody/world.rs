//! The multibody world of the flexible sprayer and one time step (PHYSICS.md, "The flexible
//! multibody model").
//!
//! ## Bodies and joints (rapier multibody joints: exact reduced coordinates)
//! rapier's multibody joints allow at most one free rotation per joint, so the chassis's three
//! free motions are a chain from a fixed root ([`super::chain`]):
//!
//! - root (fixed) -> carrier (translation along z and rotation about y at the chassis centre of
//!   mass: heave and pitch) -> chassis (rotation about x: roll). The carrier is a massless
//!   hinge in the chain; rapier needs a body there, given [`CARRIER_MASS_KG`] (1e-9 of the
//!   chassis: below every tolerance). The chassis orientation is `R_y(pitch) R_x(roll)`, so
//!   yaw is held exactly.
//! - chassis -> frame (translation along the chassis z axis and, unless locked, rotation about
//!   the chassis x axis, at the mount). All other relative motion is held exactly. The frame
//!   link carries m2 and the booms' rigid mass (at the mount) and roll inertia.
//!
//! Constant forward speed: the world is the frame moving with the sprayer at speed `v`
//! (Galilean: a uniform translation adds no inertia force), and the road is read at
//! `x_world = x + v t`. Lateral motion is held by the chain.
//!
//! ## Equations (Lagrange's, in the joint coordinates q)
//! `M(q) q'' + h(q, q') = Q(q, q', t) + Q_boom`, with rapier's kinematics giving `M`, `h` and
//! the Jacobians ([`super::chain`]), and the generalized forces
//! - weights: chassis `M_c g` at its centre of mass, frame link `(m2 + 2 rho A L) g` at its;
//! - tyres: vertical `max(0, k delta + c delta')` at each hub ([`super::road`]), through the
//!   hub's row of the chassis Jacobian;
//! - suspension: the internal pair along the chassis z axis does work on the frame-heave
//!   coordinate alone, `P - k2 dz - c2 dz'` (P = (m2 + 2 rho A L) g, the static load); roll
//!   `-k_phi dphi - c_phi dphi'` on the frame-roll coordinate;
//! - booms ([`super::boom`]): their elastic reaction along the frame's z axis at the mount and
//!   about its x axis, `-b1^T w''` and `-sigma b2^T w''`, with the boom's Newmark acceleration
//!   affine in the frame's: `w'' = y - s1 (A + g_z) - sigma s2 phi''`, `A` and `phi''` the
//!   mount's acceleration along the frame's z axis and the frame's roll acceleration, both
//!   `row . q'' + bias`. So the reaction is a known force plus an added mass `-b1^T s1` on the
//!   mount's z row and `-b2^T s2` on the frame's roll row of `M`: the exchange is implicit and
//!   exact in every direction (the booms' cross terms cancel between the mirrored pair).
//!
//! ## Integrator (second order)
//! Newmark's central-difference member (beta = 0, gamma = 1/2; velocity Verlet) on `q`, with
//! the velocity-dependent forces implicit: from `(q_n, q'_n, q''_n)`
//!
//! `q_{n+1} = q_n + dt q'_n + dt^2/2 q''_n`, `q'* = q'_n + dt/2 q''_n`,
//!
//! `(M_eff + dt/2 D) q''_{n+1} = Q(q_{n+1}, q'*, t_{n+1}) - h(q_{n+1}, q'*) + Q_boom,known`,
//! `q'_{n+1} = q'* + dt/2 q''_{n+1}`,
//!
//! `D = -dQ/dq'` the dampers' (tyres in contact, suspension, roll), exact for forces linear in
//! the velocity; `h`'s velocity products are read at `q'*` (an `O(dt)` change of a term of
//! order `w^2`, far below the step's error). The booms take the same step (Newmark average
//! acceleration, beta = 1/4) with the frame's `q''_{n+1}`. Both are second order; the
//! central difference is explicit in `q` and stable for `w dt < 2` (the stiffest chassis mode
//! is near 60 rad/s; the booms' stiff modes are in their implicit partition). It replaces
//! rapier's pipeline step (symplectic Euler, first order, and the broad phase, islands and
//! solver of a world without contacts): rapier supplies the chassis's kinematics and inertia.
//!
//! The tyre force reported is the law at the new state, `max(0, k delta + c delta')` with
//! `q'_{n+1}`.

// small dense algebra over the joint coordinates: indices address rows and columns together
#![allow(clippy::needless_range_loop)]

use rapier3d_f64::prelude::*;

use super::boom::{BoomOperator, BoomState, DeflectionRow};
use super::chain::{
    solve, Chain, Gen, CARRIER, CHASSIS, FRAME, FRAME_HEAVE, FRAME_ROLL, HEAVE, NQ, PITCH, ROLL,
};
use super::layout::Layout;
use super::road::{ContactModel, RoadProfile, Track};
use crate::error::{Error, NumericalError};

/// Mass of the massless heave-pitch hinge body, kg.
pub const CARRIER_MASS_KG: f64 = 1e-6;

/// Whether the booms act back on the frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoomCoupling {
    /// Booms loaded by the frame and acting back on it.
    TwoWay,
    /// Booms driven by the frame's motion, no elastic reaction (the paper's assumption; their
    /// rigid mass stays on the frame).
    OneWay,
}

/// How the world is integrated and excited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorldOptions {
    /// Forward speed, m/s.
    pub speed: crate::model::ForwardSpeed,
    /// Step, s.
    pub dt: f64,
    /// Tyre contact.
    pub contact: ContactModel,
    /// Boom coupling.
    pub coupling: BoomCoupling,
    /// Vertical velocity of the whole sprayer at t = 0 (a rigid heave of the chain from its
    /// static equilibrium), m/s (0 = at rest; the energy check).
    pub initial_heave_velocity: f64,
    /// `true` switches every damper off (tyres, suspension, roll, booms): the energy check.
    pub dampers_off: bool,
}

/// One step's outputs, SI, every displacement from static equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Chassis centre-of-mass heave, m.
    pub heave: f64,
    /// Chassis pitch (positive lowers the front), rad.
    pub pitch: f64,
    /// Chassis roll (positive raises the left side), rad.
    pub roll: f64,
    /// Mount heave (absolute), m.
    pub frame_z: f64,
    /// Frame roll (absolute), rad.
    pub frame_roll: f64,
    /// Absolute tip displacement, left and right, m.
    pub tip_abs: [f64; 2],
    /// Elastic tip deflection in the frame, left and right, m.
    pub tip_rel: [f64; 2],
    /// Tyre forces, N, in the contract's wheel order.
    pub wheel_force: [f64; 4],
}

fn v3(a: [f64; 3]) -> Vector {
    Vector::new(a[0], a[1], a[2])
}

/// Mass properties of point masses and bodies about a common origin, composed exactly:
/// `(mass, com, inertia tensor about com)` from parts `(mass, com, inertia about own com)`.
fn compose(parts: &[(f64, Vector, [f64; 3])]) -> (f64, Vector, [[f64; 3]; 3]) {
    let mass: f64 = parts.iter().map(|p| p.0).sum();
    let mut com = Vector::ZERO;
    for p in parts {
        com += p.1 * p.0;
    }
    com /= mass;
    let mut t = [[0.0; 3]; 3];
    for (m, c, i) in parts {
        let r = *c - com;
        let r = [r.x, r.y, r.z];
        let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        for a in 0..3 {
            for b in 0..3 {
                let delta = if a == b { 1.0 } else { 0.0 };
                t[a][b] += m * (r2 * delta - r[a] * r[b]);
            }
            t[a][a] += i[a];
        }
    }
    (mass, com, t)
}

fn mass_properties(parts: &[(f64, Vector, [f64; 3])]) -> MassProperties {
    let (mass, com, t) = compose(parts);
    let m = Matrix::from_cols(
        Vector::new(t[0][0], t[1][0], t[2][0]),
        Vector::new(t[0][1], t[1][1], t[2][1]),
        Vector::new(t[0][2], t[1][2], t[2][2]),
    );
    MassProperties::with_inertia_matrix(com, mass, m)
}

#[derive(Debug, Clone, Copy)]
struct Wheel {
    local_hub: Vector,
    stiffness: f64,
    damping: f64,
    radius: f64,
    track: Track,
}

/// A tyre's contact at the current configuration.
#[derive(Debug, Clone, Copy)]
struct Contact {
    /// Tyre deflection, m (negative: off the road).
    deflection: f64,
    /// Slope of the effective road.
    slope: f64,
    /// The hub's vertical and fore-aft velocity rows.
    row_z: Gen,
    row_x: Gen,
}

/// The world.
pub struct DriveWorld {
    chain: Chain,
    layout: Layout,
    options: WorldOptions,
    road: Box<dyn RoadProfile>,
    wheels: [Wheel; 4],
    boom: BoomOperator,
    booms: [BoomState; 2],
    /// Removed point mass at the mount (both booms), kg.
    added_mass: f64,
    /// Removed roll inertia (both booms), kg m^2.
    added_roll: f64,
    /// Preload of the suspension, N.
    preload: f64,
    /// Generalized velocity and acceleration.
    v: Gen,
    a: Gen,
    /// Centre of mass of each link at static equilibrium.
    com0: [Vector; 3],
    mount0: Vector,
    steps: usize,
    roll_locked: bool,
    contacts: [Contact; 4],
    last_forces: [f64; 4],
    /// Free-DOF static sag and its tip value (the datum of every boom output).
    static_deflection: Vec<f64>,
    static_tip: f64,
}

impl std::fmt::Debug for DriveWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DriveWorld")
            .field("layout", &self.layout)
            .field("steps", &self.steps)
            .finish_non_exhaustive()
    }
}

const Z: Vector = Vector::Z;

impl DriveWorld {
    /// Builds the world at static equilibrium on `road`.
    pub fn new(
        layout: &Layout,
        road: Box<dyn RoadProfile>,
        options: &WorldOptions,
    ) -> Result<Self, Error> {
        let g = layout.gravity_m_s2;
        let mut booms_layout = layout.booms;
        if options.dampers_off {
            booms_layout.rayleigh_alpha = 0.0;
            booms_layout.rayleigh_beta = 0.0;
        }
        let boom = BoomOperator::new(&booms_layout, options.dt, g)?;
        let two_way = options.coupling == BoomCoupling::TwoWay;
        let (added_mass, added_roll) = if two_way {
            (2.0 * boom.added_mass(), 2.0 * boom.added_roll_inertia())
        } else {
            (0.0, 0.0)
        };
        let com_c = v3(layout.chassis.com_m);
        let mount = v3(layout.frame.mount_m);
        let f = &layout.frame;
        let boom_mass = boom.mass();
        let boom_roll = 2.0 * boom.rigid_roll_inertia();
        let frame_com_local = v3(f.com_m) - mount;
        let frame_true = mass_properties(&[
            (f.mass_kg, frame_com_local, f.inertia_kg_m2),
            (2.0 * boom_mass, Vector::ZERO, [boom_roll, 0.0, boom_roll]),
        ]);

        let mut bodies = RigidBodySet::new();
        let mut joints = MultibodyJointSet::new();
        let root = bodies.insert(RigidBodyBuilder::fixed());
        let tiny = CARRIER_MASS_KG;
        let carrier = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(com_c)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    tiny,
                    Vector::new(tiny, tiny, tiny),
                ))
                .can_sleep(false),
        );
        let c = &layout.chassis;
        let chassis = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(com_c)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    c.mass_kg,
                    v3(c.inertia_kg_m2),
                ))
                .can_sleep(false),
        );
        let frame = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(mount)
                .additional_mass_properties(frame_true)
                .can_sleep(false),
        );
        let free = |axes: JointAxesMask| JointAxesMask::all() & !axes;
        joints
            .insert(
                root,
                carrier,
                GenericJointBuilder::new(free(JointAxesMask::LIN_Z | JointAxesMask::ANG_Y))
                    .local_frame1(Pose::from_translation(com_c))
                    .build(),
                true,
            )
            .expect("a fixed root and a new body form a multibody");
        joints
            .insert(
                carrier,
                chassis,
                GenericJointBuilder::new(free(JointAxesMask::ANG_X)).build(),
                true,
            )
            .expect("the chain is a tree");
        let roll_locked = layout.roll_locked();
        let frame_free = if roll_locked {
            JointAxesMask::LIN_Z
        } else {
            JointAxesMask::LIN_Z | JointAxesMask::ANG_X
        };
        joints
            .insert(
                chassis,
                frame,
                GenericJointBuilder::new(free(frame_free))
                    .local_frame1(Pose::from_translation(mount - com_c))
                    .build(),
                true,
            )
            .expect("the chain is a tree");
        let chain = Chain::new(bodies, joints, [carrier, chassis, frame])?;
        let wheels = [0, 1, 2, 3].map(|i| {
            let w = &layout.wheels[i];
            Wheel {
                local_hub: v3(w.hub_m) - com_c,
                stiffness: w.stiffness_n_per_m,
                damping: if options.dampers_off {
                    0.0
                } else {
                    w.damping_n_s_per_m
                },
                radius: w.radius_m,
                track: if i % 2 == 0 {
                    Track::Left
                } else {
                    Track::Right
                },
            }
        });
        let booms = [boom.static_state(1.0), boom.static_state(-1.0)];
        let mut v = [0.0; NQ];
        v[HEAVE] = options.initial_heave_velocity;
        let com0 = [CARRIER, CHASSIS, FRAME].map(|i| chain.link(i).com);
        let no_contact = Contact {
            deflection: 0.0,
            slope: 0.0,
            row_z: [0.0; NQ],
            row_x: [0.0; NQ],
        };
        let mut out = Self {
            chain,
            layout: layout.clone(),
            options: *options,
            road,
            wheels,
            boom,
            booms,
            added_mass,
            added_roll,
            preload: (f.mass_kg + 2.0 * boom_mass) * g,
            v,
            a: [0.0; NQ],
            com0,
            mount0: mount,
            steps: 0,
            roll_locked,
            contacts: [no_contact; 4],
            last_forces: [0.0; 4],
            static_deflection: Vec::new(),
            static_tip: 0.0,
        };
        out.static_deflection = out.boom.deflection(&out.boom.static_state(1.0));
        out.static_tip = out.boom.static_tip();
        out.contacts = out.contacts()?;
        out.last_forces = out.tyre_forces(&out.v);
        Ok(out)
    }

    /// The layout simulated.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The boom operator (mesh, modes, coupling).
    pub fn boom(&self) -> &BoomOperator {
        &self.boom
    }

    /// Boom states, left then right.
    pub fn booms(&self) -> &[BoomState; 2] {
        &self.booms
    }

    /// The kinematic chain (rapier's multibody) at the current state.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The kinematic chain, taking the world apart (for checks that move the chain freely).
    pub fn into_chain(self) -> Chain {
        self.chain
    }

    /// rapier's own mass matrix of the chain at the current state (the check of
    /// `Chain::mass_matrix`; slow).
    pub fn rapier_mass_matrix(&mut self) -> super::chain::GenMatrix {
        self.chain.rapier_mass_matrix()
    }

    /// Generalized velocities.
    pub fn velocities(&self) -> &Gen {
        &self.v
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.options.dt
    }

    /// The tyres' contacts at the current configuration and time.
    fn contacts(&self) -> Result<[Contact; 4], NumericalError> {
        let speed = self.options.speed.m_per_s();
        let t = self.time();
        let ch = self.chain.link(CHASSIS);
        let mut out = [Contact {
            deflection: 0.0,
            slope: 0.0,
            row_z: [0.0; NQ],
            row_x: [0.0; NQ],
        }; 4];
        for (w, c) in self.wheels.iter().zip(&mut out) {
            let hub = ch.pose.transform_point(w.local_hub);
            let x = hub.x + speed * t;
            let contact = self.options.contact;
            let road = contact.effective_height(self.road.as_ref(), w.track, x, w.radius);
            let deflection = road - (hub.z - w.radius);
            if deflection >= w.radius {
                return Err(NumericalError::Diverged {
                    time: t,
                    step: self.steps,
                    detail: format!("a tyre was pressed flat (deflection {deflection:.4} m)"),
                });
            }
            c.deflection = deflection;
            if deflection > 0.0 {
                c.slope = contact.effective_slope(self.road.as_ref(), w.track, x, w.radius);
                c.row_z = ch.point_row(hub, Z);
                c.row_x = ch.point_row(hub, Vector::X);
            }
        }
        Ok(out)
    }

    /// Tyre forces of the current contacts at the velocity `v`, N (vertical, up).
    fn tyre_forces(&self, v: &Gen) -> [f64; 4] {
        let speed = self.options.speed.m_per_s();
        std::array::from_fn(|i| {
            let (w, c) = (&self.wheels[i], &self.contacts[i]);
            if c.deflection <= 0.0 {
                return 0.0;
            }
            let rate = c.slope * (speed + dot(&c.row_x, v)) - dot(&c.row_z, v);
            (w.stiffness * c.deflection + w.damping * rate).max(0.0)
        })
    }

    /// The frame's axes (z, x), the mount's z row, the frame's roll row, and the bias of the
    /// mount's acceleration along z and of the roll acceleration.
    fn frame_rows(&self, bias: &[(Vector, Vector); 3]) -> (Vector, Gen, Gen, f64, f64) {
        let fr = self.chain.link(FRAME);
        let (nz, nx) = (fr.pose.rotation * Z, fr.pose.rotation * Vector::X);
        let mount = fr.pose.translation;
        let row_z = fr.point_row(mount, nz);
        let row_x = fr.angular_row(nx);
        let (bl, ba) = bias[FRAME];
        let (_, w) = fr.velocity(&self.v);
        let r = mount - fr.com;
        let bias_mount = bl + ba.cross(r) + w.cross(w.cross(r));
        (nz, row_z, row_x, nz.dot(bias_mount), nx.dot(ba))
    }

    /// Advances one step. Returns the sample at the new time.
    pub fn step(&mut self) -> Result<Sample, Error> {
        let dt = self.options.dt;
        let g = self.layout.gravity_m_s2;
        let n = self.chain.ndofs();
        // predictor
        let mut q1 = *self.chain.coordinates();
        let mut vs = self.v;
        for k in 0..n {
            q1[k] += dt * self.v[k] + 0.5 * dt * dt * self.a[k];
            vs[k] += 0.5 * dt * self.a[k];
        }
        self.chain.set_coordinates(&q1);
        let bias = self.chain.bias_accelerations(&vs);
        self.steps += 1;
        self.v = vs;
        self.contacts = self.contacts()?;
        let mut m = self.chain.mass_matrix();
        let mut rhs = self.chain.velocity_product_force(&vs, &bias);
        rhs.iter_mut().for_each(|h| *h = -*h);
        let mut damping = [[0.0; NQ]; NQ];
        // weights
        for i in [CHASSIS, FRAME] {
            let l = self.chain.link(i);
            axpy(-l.mass * g, &l.point_row(l.com, Z), &mut rhs);
        }
        // tyres
        let forces = self.tyre_forces(&vs);
        for ((w, c), f) in self.wheels.iter().zip(&self.contacts).zip(forces) {
            if f > 0.0 {
                axpy(f, &c.row_z, &mut rhs);
                for (a, row) in damping.iter_mut().enumerate() {
                    for (b, d) in row.iter_mut().enumerate() {
                        *d += w.damping * c.row_z[a] * (c.row_z[b] - c.slope * c.row_x[b]);
                    }
                }
            }
        }
        // suspension
        let q = *self.chain.coordinates();
        let fl = self.layout.frame;
        let damp = !self.options.dampers_off;
        let (c2, c_roll) = if damp {
            (fl.damping_n_s_per_m, fl.roll_damping_n_m_s_per_rad)
        } else {
            (0.0, 0.0)
        };
        rhs[FRAME_HEAVE] +=
            self.preload - fl.stiffness_n_per_m * q[FRAME_HEAVE] - c2 * vs[FRAME_HEAVE];
        damping[FRAME_HEAVE][FRAME_HEAVE] += c2;
        if !self.roll_locked {
            rhs[FRAME_ROLL] += -fl.roll_stiffness_n_m_per_rad.unwrap_or(0.0) * q[FRAME_ROLL]
                - c_roll * vs[FRAME_ROLL];
            damping[FRAME_ROLL][FRAME_ROLL] += c_roll;
        }
        // booms: known reaction and added mass
        let (nz, row_z, row_x, bias_z, bias_roll) = self.frame_rows(&bias);
        let two_way = self.options.coupling == BoomCoupling::TwoWay;
        let (mut boom_force, mut boom_moment) = (0.0, 0.0);
        for s in &mut self.booms {
            let (f, mo) = self.boom.begin_step(s);
            boom_force += f;
            boom_moment += mo;
        }
        if two_way {
            let (dm, di) = (self.added_mass, self.added_roll);
            axpy(boom_force + dm * (bias_z + g * nz.z), &row_z, &mut rhs);
            axpy(boom_moment + di * bias_roll, &row_x, &mut rhs);
            for a in 0..n {
                for b in 0..n {
                    m[a][b] -= dm * row_z[a] * row_z[b] + di * row_x[a] * row_x[b];
                }
            }
        }
        for a in 0..n {
            for b in 0..n {
                m[a][b] += 0.5 * dt * damping[a][b];
            }
        }
        let a1 = solve(&m, &rhs, n).ok_or_else(|| NumericalError::Diverged {
            time: self.time(),
            step: self.steps,
            detail: "the chain's effective mass matrix is singular".into(),
        })?;
        for k in 0..n {
            self.v[k] = vs[k] + 0.5 * dt * a1[k];
        }
        self.a = a1;
        let specific = dot(&row_z, &a1) + bias_z + g * nz.z;
        let roll_acc = dot(&row_x, &a1) + bias_roll;
        for s in &mut self.booms {
            self.boom.end_step(s, specific, roll_acc);
        }
        self.last_forces = self.tyre_forces(&self.v);
        let sample = self.sample();
        let finite = [
            sample.heave,
            sample.pitch,
            sample.roll,
            sample.tip_abs[0],
            sample.tip_abs[1],
        ]
        .iter()
        .all(|v| v.is_finite() && v.abs() < 1e3);
        if !finite {
            return Err(NumericalError::Diverged {
                time: self.time(),
                step: self.steps,
                detail: format!("state {sample:?}"),
            }
            .into());
        }
        Ok(sample)
    }

    /// Vertical displacement of the boom axis at each lateral `y` (m, world at rest) from
    /// static equilibrium (see [`AxisSampler`]).
    pub fn axis_displacements(&self, ys: &[f64]) -> Vec<f64> {
        AxisSampler::new(self, ys).displacements(self)
    }

    /// The current sample.
    pub fn sample(&self) -> Sample {
        let q = self.chain.coordinates();
        let roll = q[ROLL];
        let droll = if self.roll_locked { 0.0 } else { q[FRAME_ROLL] };
        let fr = self.chain.link(FRAME);
        let pose = fr.pose;
        let nz = pose.rotation * Z;
        let reach = self.boom.root_offset() + self.boom.length();
        let static_tip = self.static_tip;
        let mut tip_abs = [0.0; 2];
        let mut tip_rel = [0.0; 2];
        for (i, sigma) in [(0usize, 1.0), (1, -1.0)] {
            let w = self.boom.tip(&self.booms[i]);
            let rigid = pose.transform_point(Vector::new(0.0, sigma * reach, 0.0)).z;
            let z = rigid + nz.z * w;
            let z0 = self.mount0.z + static_tip;
            tip_abs[i] = z - z0;
            tip_rel[i] = w - static_tip;
        }
        Sample {
            t: self.time(),
            heave: self.chain.link(CHASSIS).com.z - self.com0[CHASSIS].z,
            pitch: q[PITCH],
            roll,
            frame_z: pose.translation.z - self.mount0.z,
            frame_roll: roll + droll,
            tip_abs,
            tip_rel,
            wheel_force: self.last_forces,
        }
    }

    /// Total mechanical energy, J, from the static state's datum: kinetic (`q'^T M q' / 2`
    /// of the chain, the frame link with the booms' rigid inertia, and the booms' elastic
    /// motion), gravity, tyres, suspension and boom strain. Exact for the undamped model up
    /// to the integrators' own error.
    pub fn energy(&self) -> f64 {
        let g = self.layout.gravity_m_s2;
        let v = &self.v;
        let m = self.chain.mass_matrix();
        let mut e = 0.0;
        for a in 0..self.chain.ndofs() {
            e += 0.5 * v[a] * dot(&m[a], v);
        }
        for i in [CHASSIS, FRAME] {
            let l = self.chain.link(i);
            e += l.mass * g * (l.com.z - self.com0[i].z);
        }
        // booms' elastic motion in the floating frame
        let fr = self.chain.link(FRAME);
        let (nz, nx) = (fr.pose.rotation * Z, fr.pose.rotation * Vector::X);
        let vz = dot(&fr.point_row(fr.pose.translation, nz), v);
        let wx = dot(&fr.angular_row(nx), v);
        let s0 = self.boom.static_state(1.0);
        let (_, strain0, _, _, b1w0) = self.boom.energy_terms(&s0);
        for s in &self.booms {
            let (kin, strain, b1v, b2v, b1w) = self.boom.energy_terms(s);
            e += kin + vz * b1v + wx * b2v + strain - strain0 + g * (b1w - b1w0);
        }
        // tyres
        for (wh, c) in self.wheels.iter().zip(&self.contacts) {
            if c.deflection > 0.0 {
                e += 0.5 * wh.stiffness * c.deflection * c.deflection;
            }
        }
        for (wh, ws) in self.wheels.iter().zip(&self.layout.wheels) {
            let d0 = ws.static_load_n / wh.stiffness;
            e -= 0.5 * wh.stiffness * d0 * d0;
        }
        // suspension
        let q = self.chain.coordinates();
        let fl = self.layout.frame;
        e += -self.preload * q[FRAME_HEAVE] + 0.5 * fl.stiffness_n_per_m * q[FRAME_HEAVE].powi(2);
        if !self.roll_locked {
            e += 0.5 * fl.roll_stiffness_n_m_per_rad.unwrap_or(0.0) * q[FRAME_ROLL].powi(2);
        }
        e
    }
}

/// The boom axis's vertical displacement at fixed lateral positions, precomputed: the frame's
/// exact rigid motion plus the elastic deflection (Hermite shape functions of the element
/// holding the point, on the stepped coordinates) outside the centre section, which moves
/// rigidly with the frame.
#[derive(Debug, Clone)]
pub struct AxisSampler {
    points: Vec<AxisPoint>,
}

#[derive(Debug, Clone)]
struct AxisPoint {
    y: f64,
    /// Boom (0 left, 1 right) and its deflection row; `None` inside the centre section.
    boom: Option<(usize, DeflectionRow)>,
    /// Static deflection there (the datum), m.
    datum: f64,
}

impl AxisSampler {
    /// Precomputes the points `ys` (m, world at rest) of `world`'s booms.
    pub fn new(world: &DriveWorld, ys: &[f64]) -> Self {
        let boom = &world.boom;
        let yr = boom.root_offset();
        let points = ys
            .iter()
            .map(|&y| {
                if y.abs() < yr {
                    return AxisPoint {
                        y,
                        boom: None,
                        datum: 0.0,
                    };
                }
                let i = if y > 0.0 { 0 } else { 1 };
                let s = (y.abs() - yr).min(boom.length());
                let datum = boom.deflection_at(&world.static_deflection, s);
                AxisPoint {
                    y,
                    boom: Some((i, boom.deflection_row(s))),
                    datum,
                }
            })
            .collect();
        Self { points }
    }

    /// The displacements at the world's current state, m.
    pub fn displacements(&self, world: &DriveWorld) -> Vec<f64> {
        let pose = world.chain.link(FRAME).pose;
        // the frame's rotation: a point (0, y, 0) of the frame rises by y R_zy
        let r = Matrix::from_quat(pose.rotation);
        let (rzy, nz) = (r.y_axis.z, r.z_axis);
        let dz = pose.translation.z - world.mount0.z;
        self.points
            .iter()
            .map(|p| {
                let rigid = dz + p.y * rzy;
                match &p.boom {
                    None => rigid,
                    Some((i, row)) => {
                        let u = row.apply(&world.booms[*i].w);
                        rigid + nz.z * u - p.datum
                    }
                }
            })
            .collect()
    }
}

fn dot(a: &Gen, b: &Gen) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn axpy(s: f64, x: &Gen, y: &mut Gen) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += s * x;
    }
}
