//! The exact linear reference of the multibody sprayer (PHYSICS.md, "The flexible multibody
//! model", linear reference): the linearisation of [`super::world`] about static equilibrium,
//! point contact, no lift-off,
//!
//! `M q'' + C q' + K q = K_u u + C_u u'`,
//!
//! with `u` the road heights under the four wheels (contract order) and
//! `q = [z_c, theta, phi, s, psi, w_left, w_right]`: chassis centre-of-mass heave, pitch
//! (about +y through the centre of mass, positive lowers the front), roll (about +x, positive
//! raises the left), the frame's translation `s` along the chassis z axis at the mount and its
//! roll `psi` about the chassis x axis through the mount (absent when locked), and each boom's
//! clamped FE DOFs (or lowest clamped modes) relative to the frame.
//!
//! ## Lagrangian route
//! Every mass point's position `r(q)` is written rigidly: a chassis point `c + R_c (p - c)`; a
//! frame point `c + R_c [(m - c) + s e_z + R_x(psi) (p - m)]` (`c` the chassis centre of mass,
//! `m` the mount); a boom point at `p = (x_m, sigma (y_r + eta), z_m)` on the frame plus the
//! elastic `w(eta)` along the frame's z axis (the booms' rigid inertia from their undeformed
//! geometry, as [`super::world`] has it). Then, at `q = 0`:
//!
//! - `M = sum m J^T J + rotational terms`, J = dr/dq (all three components: a mass above the
//!   centre of mass moves fore-aft under pitch and sideways under roll), for the chassis, the
//!   frame (m2 at its centre of mass, its inertia turning with `theta` and `phi + psi`) and
//!   the booms (`rho A` along each boom; their pair has its centroid at the mount and roll and
//!   yaw inertia `2 int rho A y^2`). Elastic-rigid coupling: `int rho A J_z^T N = b1` for
//!   heave and `s`, `-(x_m - x_c) b1` for pitch, `sigma b2` for `phi` and `psi`, with
//!   `b1 = int rho A N`, `b2 = int rho A (y_r + eta) N` (exact for the Hermite elements).
//! - `K = sum k_i J_i^T J_i + k2 (s) + k_phi (psi) + K_boom + K_g`, with the geometric
//!   stiffness of the static loads `K_g = sum_j W_j d2 z_j/dq2 - sum_i F0_i d2 z_hub,i/dq2`
//!   (`W_j` the weights at their points, `F0_i` the static tyre loads). For
//!   `R_c = R_y(theta) R_x(phi)` (either order gives the same Hessian at equilibrium),
//!   `d2 z/dtheta2 = d2 z/dphi2 = -(z - z_c)`, `d2 z/dpsi2 = d2 z/dphi dpsi = -(z - z_m)`,
//!   cross terms with pitch and with `s` vanish. In roll this is PHYSICS.md's
//!   `sum_i F0_i (z_hub,i - z_c) - W_f (z_f - z_c) - W_b (z_mount - z_c)`, and the same form in
//!   pitch. The suspension's preload and the springs along coordinates add nothing more.
//! - `C = sum c_i J_i^T J_i + c2 (s) + c_phi (psi) + Rayleigh alpha M_b + beta K_b` on each
//!   boom's elastic DOFs.
//! - road: `K_u[:, i] = k_i J_i^T`, `C_u[:, i] = c_i J_i^T`, `J_i = dz_hub,i/dq`.
//!
//! ## Exact solution for a road linear between samples
//! With `p = M q' - C_u u` the input's rate drops out:
//! `q' = M^-1 (p + C_u u)`, `p' = -K q - C M^-1 (p + C_u u) + K_u u`, a first-order system
//! `x' = A x + B u` without `u'`. Each wheel's input, linear between its samples (the output
//! grid plus the road's own breakpoints), is propagated by the first-order-hold matrix
//! exponential of [`crate::closed_form::LinearSystem`] (Van Loan; rounding the only error)
//! and the four responses are superposed.

use faer::linalg::solvers::DenseSolveCore;
use faer::{Mat, Side};
use nalgebra::{DMatrix, DVector};

use super::layout::Layout;
use super::road::{RoadProfile, Track};
use super::world::Sample;
use crate::closed_form::LinearSystem;
use crate::error::{Error, NumericalError};
use crate::excitation::PiecewiseLinear;
use crate::fe::beam_modes_lowest;

/// Index of the chassis heave in `q`.
pub const HEAVE: usize = 0;
/// Index of the chassis pitch.
pub const PITCH: usize = 1;
/// Index of the chassis roll.
pub const ROLL: usize = 2;
/// Index of the frame's translation along the chassis z axis.
pub const FRAME_LIFT: usize = 3;

/// Number of outputs that are displacements (heave, pitch, roll, frame_z, frame_roll, tip abs
/// left/right, tip rel left/right).
const DISPLACEMENT_OUTPUTS: usize = 9;

/// The linearised model.
#[derive(Debug, Clone)]
pub struct LinearModel {
    /// Mass matrix M (n x n), kg / kg m / kg m^2.
    pub mass: Mat<f64>,
    /// Damping matrix C.
    pub damping: Mat<f64>,
    /// Stiffness matrix K, geometric stiffness included.
    pub stiffness: Mat<f64>,
    /// Geometric stiffness of the static loads alone (part of `stiffness`).
    pub geometric_stiffness: Mat<f64>,
    /// `K_u` (n x 4): generalised force per metre of road under each wheel.
    pub road_stiffness: Mat<f64>,
    /// `C_u` (n x 4): generalised force per m/s of road rate under each wheel.
    pub road_damping: Mat<f64>,
    /// Index of the frame roll `psi`, `None` when locked.
    pub frame_roll: Option<usize>,
    /// First index of the left boom's DOFs and the count per boom.
    pub boom_start: usize,
    /// DOFs (or modes) per boom.
    pub boom_dofs: usize,
    /// Output rows over q: heave, pitch, roll, frame_z, frame_roll, tip_abs[2], tip_rel[2].
    outputs: Mat<f64>,
    /// `dz_hub,i / dq`, one row per wheel.
    hub_rows: Mat<f64>,
    /// Static tyre loads, N.
    static_loads: [f64; 4],
    /// Tyre stiffness and damping.
    tyres: [(f64, f64); 4],
    /// Hub x at t = 0, m, and the track of each wheel.
    hub_x: [f64; 4],
    /// Rigid rows of the frame's axis height at lateral y: `[heave + pitch arm + lift, roll]`
    /// coefficients (the roll coefficient multiplies y).
    pitch_arm: f64,
    /// Lateral offset of the boom roots, m.
    root_offset: f64,
    /// Boom mesh and, for modal booms, the shapes (to evaluate the deflection at a nozzle).
    mesh: crate::fe::BeamMesh,
    shapes: Option<Vec<Vec<f64>>>,
}

/// Wheel i's track (contract order: front_left, front_right, rear_left, rear_right).
pub fn wheel_track(i: usize) -> Track {
    if i.is_multiple_of(2) {
        Track::Left
    } else {
        Track::Right
    }
}

/// The boom's elastic matrices in the coordinates of `q` (full FE or modal).
struct BoomBlock {
    mass: Mat<f64>,
    damping: Mat<f64>,
    stiffness: Mat<f64>,
    /// `int rho A N` and `int rho A (y_r + eta) N` in these coordinates.
    b1: Vec<f64>,
    b2: Vec<f64>,
    /// Tip deflection per coordinate.
    tip: Vec<f64>,
    /// Modal shapes over the FE DOFs (`None` for full FE).
    shapes: Option<Vec<Vec<f64>>>,
}

fn boom_block(layout: &Layout) -> Result<BoomBlock, Error> {
    let booms = &layout.booms;
    let mesh = booms.mesh();
    let beam = mesh.assemble();
    let n = mesh.dofs();
    let b2 = booms.roll_inertia_load(&mesh);
    let b1 = beam.rigid_inertia.clone();
    let (alpha, beta) = (booms.rayleigh_alpha, booms.rayleigh_beta);
    let dense = |p: &crate::fe::SymmetricProfile| Mat::from_fn(n, n, |i, j| p.get(i, j));
    let mut tip = vec![0.0; n];
    tip[mesh.tip_dof()] = 1.0;
    match booms.modes {
        None => {
            let (m, k) = (dense(&beam.mass), dense(&beam.stiffness));
            let c = Mat::from_fn(n, n, |i, j| alpha * m[(i, j)] + beta * k[(i, j)]);
            Ok(BoomBlock {
                mass: m,
                damping: c,
                stiffness: k,
                b1,
                b2,
                tip,
                shapes: None,
            })
        }
        Some(count) => {
            let basis = beam_modes_lowest(&beam, count)?.basis;
            let r = basis.shapes.len();
            let project = |v: &[f64]| -> Vec<f64> {
                basis
                    .shapes
                    .iter()
                    .map(|phi| phi.iter().zip(v).map(|(p, x)| p * x).sum())
                    .collect()
            };
            let w2: Vec<f64> = basis.angular_frequency.iter().map(|w| w * w).collect();
            Ok(BoomBlock {
                mass: Mat::from_fn(r, r, |i, j| if i == j { 1.0 } else { 0.0 }),
                damping: Mat::from_fn(r, r, |i, j| if i == j { alpha + beta * w2[i] } else { 0.0 }),
                stiffness: Mat::from_fn(r, r, |i, j| if i == j { w2[i] } else { 0.0 }),
                b1: project(&b1),
                b2: project(&b2),
                tip: basis.shapes.iter().map(|phi| phi[mesh.tip_dof()]).collect(),
                shapes: Some(basis.shapes.clone()),
            })
        }
    }
}

/// A rigid point's velocity Jacobian columns (3-vectors) over the rigid DOFs.
fn rigid_jacobian(
    p: [f64; 3],
    c: [f64; 3],
    m: [f64; 3],
    on_frame: bool,
    frame_roll: bool,
) -> Vec<[f64; 3]> {
    let d = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
    let e = [p[0] - m[0], p[1] - m[1], p[2] - m[2]];
    let mut cols = vec![
        [0.0, 0.0, 1.0],    // heave
        [d[2], 0.0, -d[0]], // pitch: y x d
        [0.0, -d[2], d[1]], // roll: x x d
    ];
    cols.push(if on_frame { [0.0, 0.0, 1.0] } else { [0.0; 3] });
    if frame_roll {
        cols.push(if on_frame {
            [0.0, -e[2], e[1]]
        } else {
            [0.0; 3]
        });
    }
    cols
}

impl LinearModel {
    /// Linearises `layout` about its static equilibrium.
    pub fn from_layout(layout: &Layout) -> Result<Self, Error> {
        let g = layout.gravity_m_s2;
        let roll_free = !layout.roll_locked();
        let nr = if roll_free { 5 } else { 4 };
        let psi = roll_free.then_some(4);
        let boom = boom_block(layout)?;
        let nb = boom.b1.len();
        let n = nr + 2 * nb;
        let (mut mm, mut cc, mut kk, mut kg) = (
            Mat::<f64>::zeros(n, n),
            Mat::<f64>::zeros(n, n),
            Mat::<f64>::zeros(n, n),
            Mat::<f64>::zeros(n, n),
        );
        let c = layout.chassis.com_m;
        let fr = &layout.frame;
        let mnt = fr.mount_m;
        let add_point_mass = |mm: &mut Mat<f64>, mass: f64, cols: &[[f64; 3]]| {
            for (i, a) in cols.iter().enumerate() {
                for (j, b) in cols.iter().enumerate() {
                    mm[(i, j)] += mass * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
                }
            }
        };
        // chassis: translation of its centre of mass, rotation
        let ci = layout.chassis.inertia_kg_m2;
        add_point_mass(
            &mut mm,
            layout.chassis.mass_kg,
            &rigid_jacobian(c, c, mnt, false, roll_free),
        );
        mm[(ROLL, ROLL)] += ci[0];
        mm[(PITCH, PITCH)] += ci[1];
        // frame and the booms' rigid inertia (pair centroid at the mount)
        let boom_mass = layout.booms.mass_kg();
        let l = layout.booms.length_m;
        let yr = layout.booms.root_offset_m;
        let boom_roll =
            layout.booms.density_kg_per_m3 * layout.booms.area_m2 * ((yr + l).powi(3) - yr.powi(3))
                / 3.0;
        let fi = fr.inertia_kg_m2;
        add_point_mass(
            &mut mm,
            fr.mass_kg,
            &rigid_jacobian(fr.com_m, c, mnt, true, roll_free),
        );
        add_point_mass(
            &mut mm,
            2.0 * boom_mass,
            &rigid_jacobian(mnt, c, mnt, true, roll_free),
        );
        let frame_roll_inertia = fi[0] + 2.0 * boom_roll;
        let roll_dofs: Vec<usize> = std::iter::once(ROLL).chain(psi).collect();
        for &i in &roll_dofs {
            for &j in &roll_dofs {
                mm[(i, j)] += frame_roll_inertia;
            }
        }
        mm[(PITCH, PITCH)] += fi[1];
        // booms' elastic DOFs and their coupling to the rigid motion
        let pitch_arm = -(mnt[0] - c[0]);
        for (k, sigma) in [(0usize, 1.0f64), (1, -1.0)] {
            let o = nr + k * nb;
            for i in 0..nb {
                for j in 0..nb {
                    mm[(o + i, o + j)] += boom.mass[(i, j)];
                    cc[(o + i, o + j)] += boom.damping[(i, j)];
                    kk[(o + i, o + j)] += boom.stiffness[(i, j)];
                }
                let mut couple = vec![(HEAVE, boom.b1[i]), (PITCH, pitch_arm * boom.b1[i])];
                couple.push((ROLL, sigma * boom.b2[i]));
                couple.push((FRAME_LIFT, boom.b1[i]));
                if let Some(p) = psi {
                    couple.push((p, sigma * boom.b2[i]));
                }
                for (r, v) in couple {
                    mm[(r, o + i)] += v;
                    mm[(o + i, r)] += v;
                }
            }
        }
        // tyres
        let mut hub_rows = Mat::<f64>::zeros(4, n);
        let mut road_stiffness = Mat::<f64>::zeros(n, 4);
        let mut road_damping = Mat::<f64>::zeros(n, 4);
        let mut static_loads = [0.0; 4];
        let mut tyres = [(0.0, 0.0); 4];
        let mut hub_x = [0.0; 4];
        for (w, wheel) in layout.wheels.iter().enumerate() {
            let cols = rigid_jacobian(wheel.hub_m, c, mnt, false, roll_free);
            let (k, cd) = (wheel.stiffness_n_per_m, wheel.damping_n_s_per_m);
            for (i, a) in cols.iter().enumerate() {
                hub_rows[(w, i)] = a[2];
                road_stiffness[(i, w)] = k * a[2];
                road_damping[(i, w)] = cd * a[2];
                for (j, b) in cols.iter().enumerate() {
                    kk[(i, j)] += k * a[2] * b[2];
                    cc[(i, j)] += cd * a[2] * b[2];
                }
            }
            // -F0 d2 z_hub/dq2: d2z/dtheta2 = d2z/dphi2 = -(z_hub - z_c)
            let f0 = wheel.static_load_n;
            let dz = wheel.hub_m[2] - c[2];
            kg[(PITCH, PITCH)] += f0 * dz;
            kg[(ROLL, ROLL)] += f0 * dz;
            static_loads[w] = f0;
            tyres[w] = (k, cd);
            hub_x[w] = wheel.hub_m[0];
        }
        // gravity: + W d2 z/dq2 for the frame (at its centre of mass) and the booms (at the mount)
        for (weight, point) in [(fr.mass_kg * g, fr.com_m), (2.0 * boom_mass * g, mnt)] {
            let dz_c = point[2] - c[2];
            let dz_m = point[2] - mnt[2];
            kg[(PITCH, PITCH)] -= weight * dz_c;
            kg[(ROLL, ROLL)] -= weight * dz_c;
            if let Some(p) = psi {
                kg[(p, p)] -= weight * dz_m;
                kg[(ROLL, p)] -= weight * dz_m;
                kg[(p, ROLL)] -= weight * dz_m;
            }
        }
        // suspension
        kk[(FRAME_LIFT, FRAME_LIFT)] += fr.stiffness_n_per_m;
        cc[(FRAME_LIFT, FRAME_LIFT)] += fr.damping_n_s_per_m;
        if let Some(p) = psi {
            kk[(p, p)] += fr.roll_stiffness_n_m_per_rad.unwrap_or(0.0);
            cc[(p, p)] += fr.roll_damping_n_m_s_per_rad;
        }
        let stiffness = &kk + &kg;
        // outputs over q
        let mut outputs = Mat::<f64>::zeros(DISPLACEMENT_OUTPUTS, n);
        outputs[(0, HEAVE)] = 1.0;
        outputs[(1, PITCH)] = 1.0;
        outputs[(2, ROLL)] = 1.0;
        outputs[(3, HEAVE)] = 1.0;
        outputs[(3, PITCH)] = pitch_arm;
        outputs[(3, FRAME_LIFT)] = 1.0;
        outputs[(4, ROLL)] = 1.0;
        if let Some(p) = psi {
            outputs[(4, p)] = 1.0;
        }
        let reach = yr + l;
        for (k, sigma) in [(0usize, 1.0f64), (1, -1.0)] {
            let o = nr + k * nb;
            outputs[(5 + k, HEAVE)] = 1.0;
            outputs[(5 + k, PITCH)] = pitch_arm;
            outputs[(5 + k, FRAME_LIFT)] = 1.0;
            outputs[(5 + k, ROLL)] = sigma * reach;
            if let Some(p) = psi {
                outputs[(5 + k, p)] = sigma * reach;
            }
            for (i, t) in boom.tip.iter().enumerate() {
                outputs[(5 + k, o + i)] = *t;
                outputs[(7 + k, o + i)] = *t;
            }
        }
        Ok(Self {
            mass: mm,
            damping: cc,
            stiffness,
            geometric_stiffness: kg,
            road_stiffness,
            road_damping,
            frame_roll: psi,
            boom_start: nr,
            boom_dofs: nb,
            outputs,
            hub_rows,
            static_loads,
            tyres,
            hub_x,
            pitch_arm,
            root_offset: layout.booms.root_offset_m,
            mesh: layout.booms.mesh(),
            shapes: boom.shapes,
        })
    }

    /// The output row over q of the boom axis's vertical displacement at lateral `y` (m,
    /// world at rest): the frame's rigid motion plus, outside the centre section, the elastic
    /// deflection by the Hermite shape functions of the FE boom (PHYSICS.md; the contract's
    /// nozzle value).
    pub fn axis_row(&self, y: f64) -> Vec<f64> {
        let n = self.dofs();
        let mut row = vec![0.0; n];
        row[HEAVE] = 1.0;
        row[PITCH] = self.pitch_arm;
        row[FRAME_LIFT] = 1.0;
        row[ROLL] = y;
        if let Some(p) = self.frame_roll {
            row[p] = y;
        }
        let yr = self.root_offset;
        if y.abs() < yr {
            return row;
        }
        let side = if y > 0.0 { 0 } else { 1 };
        let o = self.boom_start + side * self.boom_dofs;
        let mesh = &self.mesh;
        let s = (y.abs() - yr).min(mesh.length);
        let (dofs, shape) = mesh.point_shape(s);
        let mut fe = vec![0.0; mesh.dofs()];
        for (k, dof) in dofs.into_iter().enumerate() {
            if let Some(i) = dof {
                fe[i] = shape[k];
            }
        }
        match &self.shapes {
            None => {
                for (i, v) in fe.iter().enumerate() {
                    row[o + i] = *v;
                }
            }
            Some(shapes) => {
                for (m, phi) in shapes.iter().enumerate() {
                    row[o + m] = phi.iter().zip(&fe).map(|(a, b)| a * b).sum();
                }
            }
        }
        row
    }

    /// Number of generalised coordinates.
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    /// `dz_hub,i / dq` of wheel `i`.
    pub fn hub_row(&self, i: usize) -> Vec<f64> {
        (0..self.dofs()).map(|j| self.hub_rows[(i, j)]).collect()
    }

    /// The generalised force of gravity and the static tyre loads at `q = 0` (zero at
    /// equilibrium: the layout's loads balance the weights in heave, pitch and roll), N / N m.
    pub fn static_residual(layout: &Layout) -> [f64; 3] {
        let g = layout.gravity_m_s2;
        let c = layout.chassis.com_m;
        let mnt = layout.frame.mount_m;
        let mut r = [0.0; 3];
        let weights = [
            (layout.chassis.mass_kg * g, c),
            (layout.frame.mass_kg * g, layout.frame.com_m),
            (2.0 * layout.booms.mass_kg() * g, mnt),
        ];
        for (w, p) in weights {
            let cols = rigid_jacobian(p, c, mnt, false, false);
            for (ri, col) in r.iter_mut().zip(&cols) {
                *ri -= w * col[2];
            }
        }
        for wheel in &layout.wheels {
            let cols = rigid_jacobian(wheel.hub_m, c, mnt, false, false);
            for (ri, col) in r.iter_mut().zip(&cols) {
                *ri += wheel.static_load_n * col[2];
            }
        }
        r
    }

    /// The response on `t = k dt`, k = 0..=steps, at forward `speed` (m/s) over `road`
    /// (point contact, read at each hub's x at rest plus `speed t`). `breakpoints_x` are road
    /// positions where the profile has a kink or jump (a feature's edges): each wheel's input
    /// gets a sample there, so the first-order hold is exact for a road linear between the
    /// grid and these points.
    pub fn respond(
        &self,
        road: &dyn RoadProfile,
        speed: f64,
        dt: f64,
        steps: usize,
        breakpoints_x: &[f64],
    ) -> Result<Vec<Sample>, Error> {
        Ok(self
            .respond_with_axis(road, speed, dt, steps, breakpoints_x, &[])?
            .0)
    }

    /// As [`Self::respond`], with the boom axis's displacement at each lateral position of
    /// `axis_y` (m) per step (`[step][k]`, the contract's nozzle values).
    pub fn respond_with_axis(
        &self,
        road: &dyn RoadProfile,
        speed: f64,
        dt: f64,
        steps: usize,
        breakpoints_x: &[f64],
        axis_y: &[f64],
    ) -> Result<(Vec<Sample>, Vec<Vec<f64>>), Error> {
        let n = self.dofs();
        let minv = self
            .mass
            .llt(Side::Lower)
            .map_err(|_| NumericalError::NotPositiveDefinite {
                matrix: "linear multibody mass M".into(),
                index: 0,
            })?
            .inverse();
        let c_minv = &self.damping * &minv;
        let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
        for i in 0..n {
            for j in 0..n {
                a[(i, n + j)] = minv[(i, j)];
                a[(n + i, j)] = -self.stiffness[(i, j)];
                a[(n + i, n + j)] = -c_minv[(i, j)];
            }
        }
        // outputs: displacements, hub heights, hub rates (J M^-1 (p + C_u u))
        let axis0 = DISPLACEMENT_OUTPUTS + 8;
        let p_out = axis0 + axis_y.len();
        let mut c_out = DMatrix::<f64>::zeros(p_out, 2 * n);
        for (k, &y) in axis_y.iter().enumerate() {
            for (j, v) in self.axis_row(y).into_iter().enumerate() {
                c_out[(axis0 + k, j)] = v;
            }
        }
        for j in 0..n {
            for r in 0..DISPLACEMENT_OUTPUTS {
                c_out[(r, j)] = self.outputs[(r, j)];
            }
        }
        let j_minv = &self.hub_rows * &minv;
        for w in 0..4 {
            for j in 0..n {
                c_out[(DISPLACEMENT_OUTPUTS + w, j)] = self.hub_rows[(w, j)];
                c_out[(DISPLACEMENT_OUTPUTS + 4 + w, n + j)] = j_minv[(w, j)];
            }
        }
        let minv_cu = &minv * &self.road_damping;
        let c_minv_cu = &self.damping * &minv_cu;
        let t_end = steps as f64 * dt;
        let mut total = vec![DVector::<f64>::zeros(p_out); steps + 1];
        let mut inputs: Vec<PiecewiseLinear> = Vec::with_capacity(4);
        for w in 0..4 {
            let track = wheel_track(w);
            let mut times: Vec<f64> = (0..=steps).map(|k| k as f64 * dt).collect();
            for &xb in breakpoints_x {
                let t = (xb - self.hub_x[w]) / speed;
                if t > 0.0 && t < t_end {
                    times.push(t);
                }
            }
            times.sort_by(f64::total_cmp);
            times.dedup_by(|b, a| (*b - *a).abs() <= 1e-9 * dt);
            let values: Vec<f64> = times
                .iter()
                .map(|&t| road.height(track, self.hub_x[w] + speed * t))
                .collect();
            let record =
                PiecewiseLinear::new(times, values).map_err(|e| NumericalError::NoConvergence {
                    what: "road input record".into(),
                    detail: e.to_string(),
                })?;
            inputs.push(record);
        }
        // wheels with the same input (both tracks alike) share one run: their input columns
        // are summed, which keeps a symmetric input's response symmetric to rounding
        let mut done = [false; 4];
        for w in 0..4 {
            if done[w] {
                continue;
            }
            let group: Vec<usize> = (w..4)
                .filter(|&v| {
                    !done[v]
                        && inputs[v].times() == inputs[w].times()
                        && inputs[v].values() == inputs[w].values()
                })
                .collect();
            for &v in &group {
                done[v] = true;
            }
            if inputs[w].values().iter().all(|&v| v == 0.0) {
                continue;
            }
            let mut b = DVector::<f64>::zeros(2 * n);
            let mut d = DVector::<f64>::zeros(p_out);
            for &g in &group {
                for i in 0..n {
                    b[i] += minv_cu[(i, g)];
                    b[n + i] += self.road_stiffness[(i, g)] - c_minv_cu[(i, g)];
                }
                for v in 0..4 {
                    let mut s = 0.0;
                    for j in 0..n {
                        s += self.hub_rows[(v, j)] * minv_cu[(j, g)];
                    }
                    d[DISPLACEMENT_OUTPUTS + 4 + v] += s;
                }
            }
            let system = LinearSystem {
                a: a.clone(),
                b,
                c: c_out.clone(),
                d,
            };
            let out = system.record_response(&inputs[w], dt, steps)?;
            for (acc, y) in total.iter_mut().zip(out) {
                *acc += y;
            }
        }
        let mut samples = Vec::with_capacity(steps + 1);
        let axis: Vec<Vec<f64>> = total
            .iter()
            .map(|y| (0..axis_y.len()).map(|k| y[axis0 + k]).collect())
            .collect();
        for (k, y) in total.iter().enumerate() {
            let t = k as f64 * dt;
            let mut wheel_force = [0.0; 4];
            for (w, f) in wheel_force.iter_mut().enumerate() {
                let x = self.hub_x[w] + speed * t;
                let track = wheel_track(w);
                let u = inputs[w].value(t);
                let rate = speed * central_slope(road, track, x);
                let (kt, ct) = self.tyres[w];
                *f = self.static_loads[w]
                    + kt * (u - y[DISPLACEMENT_OUTPUTS + w])
                    + ct * (rate - y[DISPLACEMENT_OUTPUTS + 4 + w]);
            }
            samples.push(Sample {
                t,
                heave: y[0],
                pitch: y[1],
                roll: y[2],
                frame_z: y[3],
                frame_roll: y[4],
                tip_abs: [y[5], y[6]],
                tip_rel: [y[7], y[8]],
                wheel_force,
            });
        }
        Ok((samples, axis))
    }
}

/// Step of the central difference for the road's slope in the force output, m.
const SLOPE_STEP_M: f64 = 1e-6;

fn central_slope(road: &dyn RoadProfile, track: Track, x: f64) -> f64 {
    (road.height(track, x + SLOPE_STEP_M) - road.height(track, x - SLOPE_STEP_M))
        / (2.0 * SLOPE_STEP_M)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multibody::LayoutOptions;

    /// Exact algebra on entries of order 1e5-1e6: rounding.
    const ALGEBRA_TOL: f64 = 1e-9;

    fn layout(roll_locked: bool) -> Layout {
        let model = crate::model::load_model(None).unwrap();
        let options = LayoutOptions {
            elements: 6,
            boom_modes: None,
            roll_locked,
        };
        Layout::from_model(&model, &options).unwrap()
    }

    #[test]
    fn matrices_are_symmetric_and_mass_positive() {
        for locked in [false, true] {
            let m = LinearModel::from_layout(&layout(locked)).unwrap();
            let n = m.dofs();
            for i in 0..n {
                for j in 0..n {
                    for a in [&m.mass, &m.damping, &m.stiffness] {
                        let s = a[(i, i)].abs().max(a[(j, j)].abs()).max(1.0);
                        assert!((a[(i, j)] - a[(j, i)]).abs() <= ALGEBRA_TOL * s);
                    }
                }
            }
            assert!(m.mass.llt(Side::Lower).is_ok());
        }
    }

    #[test]
    fn axis_row_at_the_tips_is_the_tip_output_full_and_modal() {
        let model = crate::model::load_model(None).unwrap();
        for modes in [None, Some(4)] {
            let options = LayoutOptions {
                elements: 6,
                boom_modes: modes,
                roll_locked: false,
            };
            let lay = Layout::from_model(&model, &options).unwrap();
            let m = LinearModel::from_layout(&lay).unwrap();
            let reach = lay.booms.root_offset_m + lay.booms.length_m;
            for (k, y) in [(0usize, reach), (1, -reach)] {
                let row = m.axis_row(y);
                for (j, v) in row.iter().enumerate() {
                    assert!(
                        (v - m.outputs[(5 + k, j)]).abs() < ALGEBRA_TOL,
                        "{modes:?} {y} {j}"
                    );
                }
            }
            // the centre section moves rigidly: no elastic coefficient
            let row = m.axis_row(0.5);
            assert!(row[m.boom_start..].iter().all(|&v| v == 0.0));
        }
    }

    #[test]
    fn roll_geometric_stiffness_is_physics_md_form() {
        let lay = layout(false);
        let m = LinearModel::from_layout(&lay).unwrap();
        let g = lay.gravity_m_s2;
        let zc = lay.chassis.com_m[2];
        let mut expect: f64 = lay
            .wheels
            .iter()
            .map(|w| w.static_load_n * (w.hub_m[2] - zc))
            .sum();
        expect -= lay.frame.mass_kg * g * (lay.frame.com_m[2] - zc);
        expect -= 2.0 * lay.booms.mass_kg() * g * (lay.frame.mount_m[2] - zc);
        let got = m.geometric_stiffness[(ROLL, ROLL)];
        assert!(
            (got - expect).abs() <= ALGEBRA_TOL * expect.abs(),
            "{got} vs {expect}"
        );
        assert!(m.geometric_stiffness[(PITCH, PITCH)] < 0.0);
    }
}
