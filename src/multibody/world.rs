//! The rapier world of the flexible multibody sprayer and one time step (PHYSICS.md, "The
//! flexible multibody model").
//!
//! ## Bodies and joints (rapier multibody joints: exact reduced coordinates)
//! rapier's multibody joints allow at most one free rotation per joint, and a dynamic root's
//! locked axes are not honoured (its root joint is free), so the chassis's three free motions
//! are a chain from a fixed root:
//!
//! - root (fixed) -> carrier (translation along z and rotation about y at the chassis centre of
//!   mass: heave and pitch) -> chassis (rotation about x: roll). The carrier is a massless
//!   hinge in the chain; rapier needs a body there, given [`CARRIER_MASS_KG`] (1e-9 of the
//!   chassis: below every tolerance). The chassis orientation is `R_y(pitch) R_x(roll)`, so
//!   yaw is held exactly.
//! - chassis -> frame (translation along the chassis z axis and, unless locked, rotation about
//!   the chassis x axis, at the mount). All other relative motion is held exactly.
//!
//! Constant forward speed: the world is the frame moving with the sprayer at speed `v`
//! (Galilean: a uniform translation adds no inertia force), and the road is read at
//! `x_world = x + v t`. Lateral motion is held by the chain.
//!
//! ## Forces (all applied by this module, held over the step; rapier's gravity is off)
//! - weights: chassis `M_c g` at its centre of mass, frame `m2 g` at its centre of mass, both
//!   booms' `2 rho A L g` at the mount;
//! - tyres: vertical `max(0, k delta + c delta')` at each hub ([`super::road`]);
//! - suspension: `P - k2 dz - c2 dz'` along the chassis z axis on the frame at the mount and
//!   its opposite on the chassis (P = (m2 + 2 rho A L) g, the static load); roll
//!   `-k_phi dphi - c_phi dphi'` about the chassis x axis, equal and opposite;
//! - booms ([`super::boom`]): their elastic reaction through the condensed effective mass: the
//!   frame body carries the booms' rigid mass and inertia less `b1^T S^-1 b1` per boom (a
//!   point mass removed at the mount) and less `b2^T S^-1 b2` of roll inertia, plus the known
//!   force `-b1^T y` and moment `-sigma b2^T y`. The removed point mass would also lighten
//!   the frame fore-aft and sideways, where the booms are rigid: that share is given back as
//!   the inertia force `-dm (a - n (n . a))` with the mount's acceleration of the previous step (a lag
//!   on a correction of order 1e-3 of the pitch and roll inertia).
//!
//! rapier integrates (symplectic Euler, one substep). The booms are then stepped with the
//! frame's acceleration over that step, `(v_{n+1} - v_n) / dt` at the mount, so the boom and
//! the frame see the same acceleration: the exchange is implicit.

use rapier3d_f64::prelude::*;

use super::boom::{BoomOperator, BoomState};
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
    pub speed: f64,
    /// Step, s.
    pub dt: f64,
    /// Tyre contact.
    pub contact: ContactModel,
    /// Boom coupling.
    pub coupling: BoomCoupling,
    /// Vertical velocity given to the sprayer by an impulse on the chassis over the first step,
    /// m/s (0 = at rest; the energy check).
    pub initial_heave_velocity: f64,
    /// `true` switches every damper off (tyres, suspension, roll, booms): the energy check.
    pub dampers_off: bool,
}

#[derive(Debug, Clone, Copy)]
struct Wheel {
    local_hub: Vector,
    stiffness: f64,
    damping: f64,
    radius: f64,
    track: Track,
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

/// The world.
pub struct DriveWorld {
    world: PhysicsWorld,
    chassis: RigidBodyHandle,
    frame: RigidBodyHandle,
    carrier_joint: MultibodyJointHandle,
    chassis_joint: MultibodyJointHandle,
    frame_joint: MultibodyJointHandle,
    layout: Layout,
    options: WorldOptions,
    road: Box<dyn RoadProfile>,
    wheels: [Wheel; 4],
    boom: BoomOperator,
    booms: [BoomState; 2],
    /// Removed point mass at the mount (both booms), kg.
    added_mass: f64,
    /// Preload of the suspension, N.
    preload: f64,
    /// Frame (m2 + rigid booms) true mass properties about the frame origin (mount), local.
    frame_true: MassProperties,
    prev_mount_acceleration: Vector,
    chassis_com0: Vector,
    mount0: Vector,
    steps: usize,
    roll_locked: bool,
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

impl DriveWorld {
    /// Builds the world at static equilibrium on `road`.
    pub fn new(
        layout: &Layout,
        road: Box<dyn RoadProfile>,
        options: &WorldOptions,
    ) -> Result<Self, Error> {
        let g = layout.gravity_m_s2;
        let boom = BoomOperator::new(&layout.booms, options.dt, g)?;
        let mut booms_layout = layout.booms;
        if options.dampers_off {
            booms_layout.rayleigh_alpha = 0.0;
            booms_layout.rayleigh_beta = 0.0;
        }
        let boom = if options.dampers_off {
            BoomOperator::new(&booms_layout, options.dt, g)?
        } else {
            boom
        };
        let two_way = options.coupling == BoomCoupling::TwoWay;
        let added_mass = if two_way {
            2.0 * boom.added_mass()
        } else {
            0.0
        };
        let added_roll = if two_way {
            2.0 * boom.added_roll_inertia()
        } else {
            0.0
        };
        let com_c = v3(layout.chassis.com_m);
        let mount = v3(layout.frame.mount_m);
        let f = &layout.frame;
        let boom_mass = boom.mass();
        let boom_roll = 2.0 * boom.rigid_roll_inertia();
        let frame_com_local = v3(f.com_m) - mount;
        let true_parts = [
            (f.mass_kg, frame_com_local, f.inertia_kg_m2),
            (2.0 * boom_mass, Vector::ZERO, [boom_roll, 0.0, boom_roll]),
        ];
        let frame_true = mass_properties(&true_parts);
        let sim_parts = [
            true_parts[0],
            true_parts[1],
            (-added_mass, Vector::ZERO, [-added_roll, 0.0, 0.0]),
        ];
        let frame_sim = mass_properties(&sim_parts);

        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = options.dt;
        world.integration_parameters.num_solver_iterations = 1;
        let root = world.insert_body(RigidBodyBuilder::fixed());
        let tiny = CARRIER_MASS_KG;
        let carrier = world.insert_body(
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
        let chassis = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(com_c)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    c.mass_kg,
                    v3(c.inertia_kg_m2),
                ))
                .can_sleep(false),
        );
        let frame = world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(mount)
                .additional_mass_properties(frame_sim)
                .can_sleep(false),
        );
        // rapier sums the additional mass properties lazily, at the next step; the forces of
        // the first step need the right centres of mass now
        {
            let PhysicsWorld {
                bodies, colliders, ..
            } = &mut world;
            for h in [carrier, chassis, frame] {
                bodies[h].recompute_mass_properties_from_colliders(colliders);
            }
        }
        let free = |axes: JointAxesMask| JointAxesMask::all() & !axes;
        let carrier_joint = world
            .multibody_joints
            .insert(
                root,
                carrier,
                GenericJointBuilder::new(free(JointAxesMask::LIN_Z | JointAxesMask::ANG_Y))
                    .local_frame1(Pose::from_translation(com_c))
                    .build(),
                true,
            )
            .expect("a fixed root and a new body form a multibody");
        let chassis_joint = world
            .multibody_joints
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
        let frame_joint = world
            .multibody_joints
            .insert(
                chassis,
                frame,
                GenericJointBuilder::new(free(frame_free))
                    .local_frame1(Pose::from_translation(mount - com_c))
                    .build(),
                true,
            )
            .expect("the chain is a tree");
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
        let mut out = Self {
            world,
            chassis,
            frame,
            carrier_joint,
            chassis_joint,
            frame_joint,
            layout: layout.clone(),
            options: *options,
            road,
            wheels,
            boom,
            booms,
            added_mass,
            preload: (f.mass_kg + 2.0 * boom_mass) * g,
            frame_true,
            prev_mount_acceleration: Vector::ZERO,
            chassis_com0: com_c,
            mount0: mount,
            steps: 0,
            roll_locked,
            last_forces: [0.0; 4],
            static_deflection: Vec::new(),
            static_tip: 0.0,
        };
        out.static_deflection = out.boom.deflection(&out.boom.static_state(1.0));
        out.static_tip = out.boom.static_tip();
        out.last_forces = out.tyre_forces()?;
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

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.options.dt
    }

    fn body(&self, h: RigidBodyHandle) -> &RigidBody {
        &self.world.bodies[h]
    }

    fn joint_coords(&self, h: MultibodyJointHandle) -> ([f64; 6], Vec<f64>) {
        let (mb, id) = self.world.multibody_joints.get(h).expect("joint exists");
        let link = mb.link(id).expect("link exists");
        let c = link.joint().coords();
        let v = mb.joint_velocity(link);
        (
            [c[0], c[1], c[2], c[3], c[4], c[5]],
            v.iter().copied().collect(),
        )
    }

    /// Current velocities from the multibody's generalized velocities (rapier refreshes the
    /// links' rigid-body velocities only at the start of the next step): `(chassis centre of
    /// mass velocity, chassis angular velocity, frame angular velocity, frame joint rate)`.
    fn velocities(&self) -> (Vector, Vector, Vector, Vector) {
        let (_, cv) = self.joint_coords(self.carrier_joint);
        let (_, rv) = self.joint_coords(self.chassis_joint);
        let (_, fv) = self.joint_coords(self.frame_joint);
        let rot = *self.body(self.chassis).rotation();
        let n_x = rot * Vector::X;
        let n_z = rot * Vector::Z;
        let v_c = Vector::new(0.0, 0.0, cv[0]);
        let w_c = Vector::new(0.0, cv[1], 0.0) + n_x * rv[0];
        let droll = if self.roll_locked { 0.0 } else { fv[1] };
        let w_f = w_c + n_x * droll;
        (v_c, w_c, w_f, n_z * fv[0])
    }

    /// Velocity of a point fixed on the chassis, world.
    fn chassis_point_velocity(&self, p: Vector) -> Vector {
        let (v_c, w_c, _, _) = self.velocities();
        v_c + w_c.cross(p - self.body(self.chassis).translation())
    }

    /// Velocity of a point fixed on the frame, world.
    fn frame_point_velocity(&self, p: Vector) -> Vector {
        let (_, _, w_f, rel) = self.velocities();
        let m = self.body(self.frame).translation();
        self.chassis_point_velocity(m) + rel + w_f.cross(p - m)
    }

    fn hub(&self, w: &Wheel) -> Vector {
        self.body(self.chassis)
            .position()
            .transform_point(w.local_hub)
    }

    /// Tyre forces of the current state, N (vertical, up).
    fn tyre_forces(&self) -> Result<[f64; 4], NumericalError> {
        let speed = self.options.speed;
        let t = self.time();
        let mut out = [0.0; 4];
        for (w, f) in self.wheels.iter().zip(&mut out) {
            let hub = self.hub(w);
            let vel = self.chassis_point_velocity(hub);
            let x = hub.x + speed * t;
            let contact = self.options.contact;
            let road = contact.effective_height(self.road.as_ref(), w.track, x, w.radius);
            let slope = contact.effective_slope(self.road.as_ref(), w.track, x, w.radius);
            let deflection = road - (hub.z - w.radius);
            if deflection >= w.radius {
                return Err(NumericalError::Diverged {
                    time: t,
                    step: self.steps,
                    detail: format!("a tyre was pressed flat (deflection {deflection:.4} m)"),
                });
            }
            if deflection > 0.0 {
                let rate = slope * (speed + vel.x) - vel.z;
                *f = (w.stiffness * deflection + w.damping * rate).max(0.0);
            }
        }
        Ok(out)
    }

    fn frame_axes(&self) -> (Vector, Vector) {
        let r = self.body(self.frame).rotation();
        (*r * Vector::Z, *r * Vector::X)
    }

    fn mount_velocity(&self) -> Vector {
        self.frame_point_velocity(self.body(self.frame).translation())
    }

    /// Advances one step. Returns the sample at the new time.
    pub fn step(&mut self) -> Result<Sample, Error> {
        let dt = self.options.dt;
        let g = self.layout.gravity_m_s2;
        let forces = self.tyre_forces()?;
        let hubs: Vec<Vector> = self.wheels.iter().map(|w| self.hub(w)).collect();
        let (fc, fv) = self.joint_coords(self.frame_joint);
        let dz = fc[2];
        let dz_rate = fv[0];
        let (droll, droll_rate) = if self.roll_locked {
            (0.0, 0.0)
        } else {
            (fc[3], fv[1])
        };
        let fl = self.layout.frame;
        let damp = !self.options.dampers_off;
        let susp = self.preload
            - fl.stiffness_n_per_m * dz
            - if damp {
                fl.damping_n_s_per_m * dz_rate
            } else {
                0.0
            };
        let roll_moment = if self.roll_locked {
            0.0
        } else {
            -fl.roll_stiffness_n_m_per_rad.unwrap_or(0.0) * droll
                - if damp {
                    fl.roll_damping_n_m_s_per_rad * droll_rate
                } else {
                    0.0
                }
        };
        let chassis_rot = *self.body(self.chassis).rotation();
        let (nc_z, nc_x) = (chassis_rot * Vector::Z, chassis_rot * Vector::X);
        let (nf_z, nf_x) = self.frame_axes();
        let mount = self.body(self.frame).translation();
        let v_mount0 = self.mount_velocity();
        let w_frame0 = self.velocities().2;
        let two_way = self.options.coupling == BoomCoupling::TwoWay;
        let (mut boom_force, mut boom_moment) = (0.0, 0.0);
        for s in &mut self.booms {
            let (f, m) = self.boom.begin_step(s);
            boom_force += f;
            boom_moment += m;
        }
        let frame_com = self
            .body(self.frame)
            .position()
            .transform_point(v3(self.layout.frame.com_m) - self.mount0);
        {
            let ch = &mut self.world.bodies[self.chassis];
            ch.reset_forces(false);
            ch.reset_torques(false);
            ch.add_force(
                Vector::new(0.0, 0.0, -self.layout.chassis.mass_kg * g),
                false,
            );
            if self.steps == 0 && self.options.initial_heave_velocity != 0.0 {
                // the initial heave: an impulse over the first step
                let total = self.layout.total_mass_kg();
                ch.add_force(
                    Vector::new(0.0, 0.0, total * self.options.initial_heave_velocity / dt),
                    false,
                );
            }
            for (hub, f) in hubs.iter().zip(&forces) {
                ch.add_force_at_point(Vector::new(0.0, 0.0, *f), *hub, false);
            }
            ch.add_force_at_point(-susp * nc_z, mount, false);
            ch.add_torque(-roll_moment * nc_x, false);
        }
        {
            let boom_weight = 2.0 * self.boom.mass() * g;
            let dm = self.added_mass;
            let a_prev = self.prev_mount_acceleration;
            let fr = &mut self.world.bodies[self.frame];
            fr.reset_forces(false);
            fr.reset_torques(false);
            fr.add_force_at_point(
                Vector::new(0.0, 0.0, -self.layout.frame.mass_kg * g),
                frame_com,
                false,
            );
            fr.add_force_at_point(Vector::new(0.0, 0.0, -boom_weight), mount, false);
            fr.add_force_at_point(susp * nc_z, mount, false);
            fr.add_torque(roll_moment * nc_x, false);
            if two_way {
                let known = boom_force + dm * g * nf_z.z;
                let horizontal = a_prev - nf_z * nf_z.dot(a_prev);
                fr.add_force_at_point(nf_z * known - horizontal * dm, mount, false);
                fr.add_torque(nf_x * boom_moment, false);
            }
        }
        self.world.step();
        self.steps += 1;
        let v_mount1 = self.mount_velocity();
        let w_frame1 = self.velocities().2;
        let a = (v_mount1 - v_mount0) / dt;
        let specific = nf_z.dot(a) + g * nf_z.z;
        let roll_acc = nf_x.dot(w_frame1 - w_frame0) / dt;
        for s in &mut self.booms {
            self.boom.end_step(s, specific, roll_acc);
        }
        self.prev_mount_acceleration = a;
        self.last_forces = self.tyre_forces()?;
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
    /// static equilibrium: the frame's exact rigid motion plus the elastic deflection
    /// (Hermite shape functions of the element holding the point) outside the centre section,
    /// which moves rigidly with the frame.
    pub fn axis_displacements(&self, ys: &[f64]) -> Vec<f64> {
        let pose = self.body(self.frame).position();
        let (nf_z, _) = self.frame_axes();
        let yr = self.boom.root_offset();
        let u = [
            self.boom.deflection(&self.booms[0]),
            self.boom.deflection(&self.booms[1]),
        ];
        let u0 = &self.static_deflection;
        ys.iter()
            .map(|&y| {
                let rigid = pose.transform_point(Vector::new(0.0, y, 0.0)).z - self.mount0.z;
                if y.abs() < yr {
                    return rigid;
                }
                let i = if y > 0.0 { 0 } else { 1 };
                let s = (y.abs() - yr).min(self.boom.length());
                rigid + nf_z.z * self.boom.deflection_at(&u[i], s) - self.boom.deflection_at(u0, s)
            })
            .collect()
    }

    /// The current sample.
    pub fn sample(&self) -> Sample {
        let (cc, _) = self.joint_coords(self.carrier_joint);
        let (rc, _) = self.joint_coords(self.chassis_joint);
        let (fc, _) = self.joint_coords(self.frame_joint);
        let roll = rc[3];
        let droll = if self.roll_locked { 0.0 } else { fc[3] };
        let pose = self.body(self.frame).position();
        let (nf_z, _) = self.frame_axes();
        let reach = self.boom.root_offset() + self.boom.length();
        let static_tip = self.static_tip;
        let mut tip_abs = [0.0; 2];
        let mut tip_rel = [0.0; 2];
        for (i, sigma) in [(0usize, 1.0), (1, -1.0)] {
            let w = self.boom.tip(&self.booms[i]);
            let rigid = pose.transform_point(Vector::new(0.0, sigma * reach, 0.0)).z;
            let z = rigid + nf_z.z * w;
            let z0 = self.mount0.z + static_tip;
            tip_abs[i] = z - z0;
            tip_rel[i] = w - static_tip;
        }
        Sample {
            t: self.time(),
            heave: self.body(self.chassis).translation().z - self.chassis_com0.z,
            pitch: cc[4],
            roll,
            frame_z: self.body(self.frame).translation().z - self.mount0.z,
            frame_roll: roll + droll,
            tip_abs,
            tip_rel,
            wheel_force: self.last_forces,
        }
    }

    /// Total mechanical energy, J, from the static state's datum: kinetic (chassis, frame
    /// with the booms' rigid inertia, booms' elastic motion), gravity, tyres, suspension and
    /// boom strain. Exact for the undamped model up to the integrators' own error.
    pub fn energy(&self) -> f64 {
        let g = self.layout.gravity_m_s2;
        let ch = self.body(self.chassis);
        let c = &self.layout.chassis;
        let (v_c, w, wf, _) = self.velocities();
        let r = *ch.rotation();
        let wl = r.inverse() * w;
        let i = v3(c.inertia_kg_m2);
        let mut e = 0.5 * c.mass_kg * v_c.length_squared()
            + 0.5 * (i.x * wl.x * wl.x + i.y * wl.y * wl.y + i.z * wl.z * wl.z);
        e += c.mass_kg * g * (ch.translation().z - self.chassis_com0.z);
        // frame and rigid booms with their true mass properties
        let fr = self.body(self.frame);
        let pose = fr.position();
        let com = pose.transform_point(self.frame_true.local_com);
        let v = self.frame_point_velocity(com);
        let wfl = pose.rotation.inverse() * wf;
        let inertia = self.frame_true.reconstruct_inertia_matrix();
        let iw = inertia * wfl;
        e += 0.5 * self.frame_true.mass() * v.length_squared() + 0.5 * wfl.dot(iw);
        let com0 = self.mount0 + self.frame_true.local_com;
        e += self.frame_true.mass() * g * (com.z - com0.z);
        // booms' elastic motion in the floating frame
        let (nf_z, nf_x) = self.frame_axes();
        let vz = nf_z.dot(self.mount_velocity());
        let wx = nf_x.dot(wf);
        let s0 = self.boom.static_state(1.0);
        let (_, strain0, _, _, b1w0) = self.boom.energy_terms(&s0);
        for s in &self.booms {
            let (kin, strain, b1v, b2v, b1w) = self.boom.energy_terms(s);
            e += kin + vz * b1v + wx * b2v + strain - strain0 + g * (b1w - b1w0);
        }
        // tyres
        let t = self.time();
        for wh in &self.wheels {
            let hub = self.hub(wh);
            let x = hub.x + self.options.speed * t;
            let road =
                self.options
                    .contact
                    .effective_height(self.road.as_ref(), wh.track, x, wh.radius);
            let d = road - (hub.z - wh.radius);
            if d > 0.0 {
                e += 0.5 * wh.stiffness * d * d;
            }
        }
        for (wh, ws) in self.wheels.iter().zip(&self.layout.wheels) {
            let d0 = ws.static_load_n / wh.stiffness;
            e -= 0.5 * wh.stiffness * d0 * d0;
        }
        // suspension
        let (fc, _) = self.joint_coords(self.frame_joint);
        let fl = self.layout.frame;
        e += -self.preload * fc[2] + 0.5 * fl.stiffness_n_per_m * fc[2] * fc[2];
        if !self.roll_locked {
            e += 0.5 * fl.roll_stiffness_n_m_per_rad.unwrap_or(0.0) * fc[3] * fc[3];
        }
        e
    }
}
