//! The sprayer's kinematic chain in rapier's reduced coordinates: joint coordinates in, link
//! poses, body Jacobians, the mass matrix and the velocity-product (bias) accelerations out
//! (PHYSICS.md, "The flexible multibody model"; Shabana, *Dynamics of Multibody Systems*,
//! ch. 5, for the Lagrange form).
//!
//! The chain is a rapier [`Multibody`]: root (fixed) -> carrier (heave along z, pitch about
//! y) -> chassis (roll about x) -> frame (translation along the chassis z axis and, unless
//! locked, roll about the chassis x axis). rapier does the forward kinematics: from the
//! coordinates `q` it places every link and fills each link's body Jacobian `J_i` (6 x n:
//! the velocity of its centre of mass and its angular velocity, world axes, per unit `q'`).
//! From these, for links of mass `m_i` and world inertia `I_i` (about the centre of mass),
//!
//! `M(q) = sum_i m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i`,
//!
//! the kinetic energy `T = q'^T M q' / 2` (rapier's own `augmented_mass` without its implicit
//! gyroscopic term: [`Chain::rapier_mass_matrix`] reads rapier's for the check), and the
//! velocity-product terms of Lagrange's equations
//!
//! `M q'' + h(q, q') = Q`, `h = sum_i m_i Jv_i^T (J'_i q')_v + Jw_i^T [I_i (J'_i q')_w +
//! w_i x I_i w_i]`,
//!
//! with `J'_i q'` (the links' accelerations at zero `q''`, [`Chain::bias_accelerations`]) by
//! the rigid-chain recursion from the root outwards. Each joint's axes are fixed in its parent
//! link (rapier's joint frames), so its prismatic axis `u` and revolute axis `n` turn with the
//! parent, `u' = w_p x u`, `n' = w_p x n`, and at zero `q''`, with `o` the joint origin (the
//! link's pose origin), `c` a centre of mass, `w_p`, `alpha_p`, `a_p` the parent's angular
//! velocity, angular and centre-of-mass bias accelerations (zero for the fixed root):
//!
//! `alpha = alpha_p + w_p x sum_rev n q'_k`,
//!
//! `a_o = a_p + alpha_p x (o - c_p) + w_p x (w_p x (o - c_p)) + 2 w_p x sum_prism u q'_k`,
//!
//! `a_c = a_o + alpha x (c - o) + w x (w x (c - o))`
//!
//! (the acceleration of a point sliding in a rotating body: transport, centripetal and
//! Coriolis terms). The axes are read from rapier's Jacobian columns of the link's own
//! coordinates (`jv` of a prismatic one is `u`, `jw` of a revolute one is `n`). The directional
//! difference of rapier's kinematics, `(J(q + eps q') - J(q)) q' / eps` ([`BIAS_STEP_S`],
//! [`Chain::bias_accelerations_by_difference`]), is its check. The applied forces enter
//! through the same Jacobians as generalized forces `Q = sum J_p^T F`
//! ([`LinkState::point_row`]).
//!
//! Coordinates are held here (the master copy) and written to rapier's joints as
//! displacements before each forward kinematics pass; rapier's one-angle revolute and
//! prismatic joints add them exactly.

// small dense algebra over the joint coordinates: indices address rows and columns together
#![allow(clippy::needless_range_loop)]

use rapier3d_f64::prelude::*;

use crate::error::NumericalError;

/// Most joint coordinates of the chain (heave, pitch, roll, frame heave, frame roll).
pub const NQ: usize = 5;

/// A vector of generalized coordinates, velocities or forces (unused trailing entries zero).
pub type Gen = [f64; NQ];

/// A square matrix over the generalized coordinates.
pub type GenMatrix = [[f64; NQ]; NQ];

/// Step of the directional difference that checks the bias accelerations, s (the coordinates
/// move by `eps q'`, below 1e-6 m and rad: truncation `O(eps)` of a term of order `w^2` and
/// rounding near 1e-9 of it).
pub const BIAS_STEP_S: f64 = 1e-6;

/// One joint of the chain: the parent link (`None`: the fixed root) and the link's own
/// prismatic and revolute coordinates (axes fixed in the parent).
struct JointSpec {
    parent: Option<usize>,
    prismatic: &'static [usize],
    revolute: &'static [usize],
}

/// The chain's joints by link (see the module doc).
const JOINTS: [JointSpec; 3] = [
    JointSpec {
        parent: None,
        prismatic: &[HEAVE],
        revolute: &[PITCH],
    },
    JointSpec {
        parent: Some(CARRIER),
        prismatic: &[],
        revolute: &[ROLL],
    },
    JointSpec {
        parent: Some(CHASSIS),
        prismatic: &[FRAME_HEAVE],
        revolute: &[FRAME_ROLL],
    },
];

/// Coordinates that move each link (its ancestors' and its own, a prefix of `q`): the other
/// Jacobian columns are zero.
const LINK_COORDINATES: [usize; 3] = [PITCH + 1, ROLL + 1, NQ];

/// Link index of the carrier, the chassis and the frame in [`Chain`]'s arrays.
pub const CARRIER: usize = 0;
/// See [`CARRIER`].
pub const CHASSIS: usize = 1;
/// See [`CARRIER`].
pub const FRAME: usize = 2;

/// Index of each coordinate in the generalized vectors.
pub const HEAVE: usize = 0;
/// See [`HEAVE`].
pub const PITCH: usize = 1;
/// See [`HEAVE`].
pub const ROLL: usize = 2;
/// See [`HEAVE`].
pub const FRAME_HEAVE: usize = 3;
/// See [`HEAVE`].
pub const FRAME_ROLL: usize = 4;

/// One link's state after forward kinematics.
#[derive(Debug, Clone, Copy)]
pub struct LinkState {
    /// World pose.
    pub pose: Pose,
    /// Centre of mass, world.
    pub com: Vector,
    /// Body Jacobian rows: `jv[k]` the centre of mass velocity, `jw[k]` the angular velocity
    /// per unit `q'_k`, world.
    pub jv: [Vector; NQ],
    /// See `jv`.
    pub jw: [Vector; NQ],
    /// World inertia about the centre of mass.
    pub inertia: Matrix,
    /// Mass, kg.
    pub mass: f64,
    /// Number of leading coordinates that move the link (the Jacobian columns from it on are
    /// zero).
    pub columns: usize,
}

impl LinkState {
    /// Velocity of the centre of mass and angular velocity for `v`.
    pub fn velocity(&self, v: &Gen) -> (Vector, Vector) {
        let mut lin = Vector::ZERO;
        let mut ang = Vector::ZERO;
        for k in 0..self.columns {
            lin += self.jv[k] * v[k];
            ang += self.jw[k] * v[k];
        }
        (lin, ang)
    }

    /// The generalized row of a world direction `d` at the world point `p` fixed on the link:
    /// `row . q' = d . v_p`.
    pub fn point_row(&self, p: Vector, d: Vector) -> Gen {
        let rxd = (p - self.com).cross(d);
        let mut row = [0.0; NQ];
        for (k, r) in row.iter_mut().enumerate().take(self.columns) {
            *r = d.dot(self.jv[k]) + rxd.dot(self.jw[k]);
        }
        row
    }

    /// The generalized row of the angular velocity about the world axis `n`.
    pub fn angular_row(&self, n: Vector) -> Gen {
        let mut row = [0.0; NQ];
        for (k, r) in row.iter_mut().enumerate().take(self.columns) {
            *r = n.dot(self.jw[k]);
        }
        row
    }
}

/// The chain, its rapier sets and the coordinates.
pub struct Chain {
    bodies: RigidBodySet,
    joints: MultibodyJointSet,
    multibody: MultibodyIndex,
    /// Multibody link ids of the carrier, chassis and frame.
    link_ids: [usize; 3],
    /// Local mass properties of each link.
    mprops: [MassProperties; 3],
    /// Local inertia matrix of each link about its centre of mass.
    local_inertia: [Matrix; 3],
    /// Assembly index of each link's first coordinate.
    assembly: [usize; 3],
    ndofs: usize,
    q: Gen,
    links: [LinkState; 3],
}

impl std::fmt::Debug for Chain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Chain")
            .field("ndofs", &self.ndofs)
            .field("q", &self.q)
            .finish_non_exhaustive()
    }
}

impl Chain {
    /// Takes the rapier sets holding the chain of `bodies` (carrier, chassis, frame), whose
    /// joints are already inserted as a multibody from a fixed root.
    pub fn new(
        mut bodies: RigidBodySet,
        joints: MultibodyJointSet,
        handles: [RigidBodyHandle; 3],
    ) -> Result<Self, NumericalError> {
        let colliders = ColliderSet::new();
        for h in handles {
            bodies[h].recompute_mass_properties_from_colliders(&colliders);
        }
        let link = |h: RigidBodyHandle| {
            joints
                .rigid_body_link(h)
                .copied()
                .expect("every chain body is a multibody link")
        };
        let ids = handles.map(link);
        let multibody = ids[0].multibody;
        let mut joints = joints;
        let mb = joints
            .get_multibody_mut(multibody)
            .expect("the chain's multibody exists");
        // a fixed root is a free 6-coordinate root until rapier resolves its type here
        mb.forward_kinematics(&bodies, true);
        let assembly = ids.map(|l| mb.link(l.id).expect("link exists").assembly_id());
        let ndofs = mb.ndofs();
        if ndofs > NQ || assembly != [HEAVE, ROLL, FRAME_HEAVE] {
            return Err(NumericalError::Diverged {
                time: 0.0,
                step: 0,
                detail: format!(
                    "the multibody chain has {ndofs} coordinates assembled at {assembly:?}: \
                     expected heave and pitch, roll, frame heave (and roll)"
                ),
            });
        }
        let mprops = handles.map(|h| bodies[h].mass_properties().local_mprops);
        let local_inertia = mprops.map(|m| m.reconstruct_inertia_matrix());
        let zero = LinkState {
            pose: Pose::IDENTITY,
            com: Vector::ZERO,
            jv: [Vector::ZERO; NQ],
            jw: [Vector::ZERO; NQ],
            inertia: Matrix::ZERO,
            mass: 0.0,
            columns: 0,
        };
        let mut chain = Self {
            bodies,
            joints,
            multibody,
            link_ids: ids.map(|l| l.id),
            mprops,
            local_inertia,
            assembly,
            ndofs,
            q: [0.0; NQ],
            links: [zero; 3],
        };
        chain.set_coordinates(&[0.0; NQ]);
        Ok(chain)
    }

    /// Number of joint coordinates (4 with the frame's roll locked, else 5).
    pub fn ndofs(&self) -> usize {
        self.ndofs
    }

    /// The coordinates.
    pub fn coordinates(&self) -> &Gen {
        &self.q
    }

    /// A link's state at the coordinates last set.
    pub fn link(&self, i: usize) -> &LinkState {
        &self.links[i]
    }

    /// Moves the chain to `q` and runs rapier's forward kinematics.
    pub fn set_coordinates(&mut self, q: &Gen) {
        let mb = self
            .joints
            .get_multibody_mut(self.multibody)
            .expect("the chain's multibody exists");
        // rapier's coordinates, read back, so that the displacement lands on `q`
        let mut current = [0.0; NQ];
        for (l, &a) in self.link_ids.iter().zip(&self.assembly) {
            let link = mb.link(*l).expect("link exists");
            let c = link.joint().coords();
            let locked = link.joint().data.locked_axes;
            let mut k = a;
            for (axis, value) in c.iter().enumerate() {
                if !locked.contains(JointAxesMask::from_bits_truncate(1 << axis)) {
                    current[k] = *value;
                    k += 1;
                }
            }
        }
        let mut disp = [0.0; NQ];
        for k in 0..self.ndofs {
            disp[k] = q[k] - current[k];
        }
        mb.apply_displacements(&disp[..self.ndofs]);
        mb.forward_kinematics(&self.bodies, false);
        for (i, &l) in self.link_ids.iter().enumerate() {
            let link = mb.link(l).expect("link exists");
            let pose = *link.local_to_world();
            let j = mb.body_jacobian(l);
            let mp = &self.mprops[i];
            let r = Matrix::from_quat(pose.rotation);
            let state = &mut self.links[i];
            state.pose = pose;
            state.com = pose.transform_point(mp.local_com);
            state.mass = mp.mass();
            state.inertia = r * self.local_inertia[i] * r.transpose();
            let columns = LINK_COORDINATES[i].min(self.ndofs);
            state.columns = columns;
            for k in 0..NQ {
                if k < columns {
                    state.jv[k] = Vector::new(j[(0, k)], j[(1, k)], j[(2, k)]);
                    state.jw[k] = Vector::new(j[(3, k)], j[(4, k)], j[(5, k)]);
                } else {
                    state.jv[k] = Vector::ZERO;
                    state.jw[k] = Vector::ZERO;
                }
            }
        }
        self.q = *q;
    }

    /// The mass matrix at the coordinates last set (unused trailing coordinates get a unit
    /// diagonal).
    pub fn mass_matrix(&self) -> GenMatrix {
        let mut m = [[0.0; NQ]; NQ];
        for l in &self.links {
            let mut iw = [Vector::ZERO; NQ];
            for k in 0..l.columns {
                iw[k] = l.inertia * l.jw[k];
            }
            for a in 0..l.columns {
                for b in a..l.columns {
                    let v = l.mass * l.jv[a].dot(l.jv[b]) + l.jw[a].dot(iw[b]);
                    m[a][b] += v;
                    if a != b {
                        m[b][a] += v;
                    }
                }
            }
        }
        for (k, row) in m.iter_mut().enumerate().skip(self.ndofs) {
            row[k] = 1.0;
        }
        m
    }

    /// The links' velocity-product (bias) accelerations `J' q'` at the coordinates last set
    /// for the velocity `v`: `(linear at the centre of mass, angular)` per link, world axes,
    /// by the recursion of the module doc.
    pub fn bias_accelerations(&self, v: &Gen) -> [(Vector, Vector); 3] {
        let mut out = [(Vector::ZERO, Vector::ZERO); 3];
        for (i, joint) in JOINTS.iter().enumerate() {
            let l = &self.links[i];
            let o = l.pose.translation;
            let (_, w) = l.velocity(v);
            let (a_o, alpha) = match joint.parent {
                None => (Vector::ZERO, Vector::ZERO),
                Some(p) => {
                    let parent = &self.links[p];
                    let (_, w_p) = parent.velocity(v);
                    let (a_p, alpha_p) = out[p];
                    let mut slide = Vector::ZERO;
                    for &k in joint.prismatic.iter().filter(|&&k| k < self.ndofs) {
                        slide += l.jv[k] * v[k];
                    }
                    let mut spin = Vector::ZERO;
                    for &k in joint.revolute.iter().filter(|&&k| k < self.ndofs) {
                        spin += l.jw[k] * v[k];
                    }
                    let r = o - parent.com;
                    (
                        a_p + alpha_p.cross(r) + w_p.cross(w_p.cross(r)) + 2.0 * w_p.cross(slide),
                        alpha_p + w_p.cross(spin),
                    )
                }
            };
            let r = l.com - o;
            out[i] = (a_o + alpha.cross(r) + w.cross(w.cross(r)), alpha);
        }
        out
    }

    /// Moves the chain to `q` (as [`Self::set_coordinates`]) and returns the links' bias
    /// accelerations there for the velocity `v` by a directional difference of rapier's
    /// kinematics, `(J(q + eps v) - J(q)) v / eps` (`BIAS_STEP_S`, 1e-6 s): the check of
    /// [`Self::bias_accelerations`] (truncation `O(eps)`). Runs rapier's forward kinematics at
    /// `q + eps v`, then at `q`.
    pub fn bias_accelerations_by_difference(&mut self, q: &Gen, v: &Gen) -> [(Vector, Vector); 3] {
        let eps = BIAS_STEP_S;
        let mut shifted = *q;
        for k in 0..self.ndofs {
            shifted[k] += eps * v[k];
        }
        self.set_coordinates(&shifted);
        let there = self.links;
        self.set_coordinates(q);
        std::array::from_fn(|i| {
            let (v0, w0) = self.links[i].velocity(v);
            let (v1, w1) = there[i].velocity(v);
            ((v1 - v0) / eps, (w1 - w0) / eps)
        })
    }

    /// The velocity-product generalized force `h(q, v)` of Lagrange's equations from the
    /// links' bias accelerations `bias` (see the module doc).
    pub fn velocity_product_force(&self, v: &Gen, bias: &[(Vector, Vector); 3]) -> Gen {
        let mut h = [0.0; NQ];
        for (l, (bl, ba)) in self.links.iter().zip(bias) {
            let (_, w) = l.velocity(v);
            let f = *bl * l.mass;
            let tau = l.inertia * *ba + w.cross(l.inertia * w);
            for (k, hk) in h.iter_mut().enumerate().take(l.columns) {
                *hk += f.dot(l.jv[k]) + tau.dot(l.jw[k]);
            }
        }
        h
    }

    /// rapier's own mass matrix at the coordinates last set (its `augmented_mass` without
    /// damping, springs or gyroscopic terms), through the inverse it factorises: for the
    /// check of [`Self::mass_matrix`]. Slow (n solves).
    pub fn rapier_mass_matrix(&mut self) -> GenMatrix {
        let n = self.ndofs;
        let mb = self
            .joints
            .get_multibody_mut(self.multibody)
            .expect("the chain's multibody exists");
        // refreshes rapier's world mass properties and factorises M
        mb.update_rigid_bodies(&mut self.bodies, true);
        let _ = mb.dof_inverse_inertia(&self.bodies);
        let lu = mb.inv_augmented_mass();
        let mut inv = [[0.0; NQ]; NQ];
        for c in 0..n {
            let mut e = nalgebra::DVector::<f64>::zeros(n);
            e[c] = 1.0;
            lu.solve_mut(&mut e);
            for r in 0..n {
                inv[r][c] = e[r];
            }
        }
        let mut m = [[0.0; NQ]; NQ];
        invert(&inv, n, &mut m);
        for (k, row) in m.iter_mut().enumerate().skip(n) {
            row[k] = 1.0;
        }
        m
    }
}

fn invert(a: &GenMatrix, n: usize, out: &mut GenMatrix) {
    for c in 0..n {
        let mut e = [0.0; NQ];
        e[c] = 1.0;
        let x = solve(a, &e, n).expect("an invertible matrix");
        for r in 0..n {
            out[r][c] = x[r];
        }
    }
}

/// Solves `a x = b` over the first `n` coordinates by Gaussian elimination with partial
/// pivoting; `None` if a pivot vanishes.
pub fn solve(a: &GenMatrix, b: &Gen, n: usize) -> Option<Gen> {
    let mut m = *a;
    let mut x = *b;
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))?;
        if m[p][c] == 0.0 || !m[p][c].is_finite() {
            return None;
        }
        m.swap(c, p);
        x.swap(c, p);
        for r in c + 1..n {
            let f = m[r][c] / m[c][c];
            if f != 0.0 {
                for k in c..n {
                    m[r][k] -= f * m[c][k];
                }
                x[r] -= f * x[c];
            }
        }
    }
    for c in (0..n).rev() {
        let mut s = x[c];
        for k in c + 1..n {
            s -= m[c][k] * x[k];
        }
        x[c] = s / m[c][c];
    }
    Some(x)
}
