//! The first-order form of `M u'' + C u' + K u = b s(t)` as diffsol equations with their
//! sparse operators, assembled from the profiles of `M`, `C` and `K`:
//!
//! `B x' = J x + e r(t)`, `x = [w; u; v]`, `B = [I 0 0; 0 I 0; 0 0 M]`,
//!
//! `J = [J_ww 0 0; 0 0 I; b g^T -K -C]`.
//!
//! Without the cascade stages `w` is empty, `r = s` and `e = [0; b]`. With them (paper eq. 1
//! and 8) `w = [y1, v1, z2, u2]`, `r = F` (the axle force), `e = [0, 1/m1, 0, -1/m1; 0; 0]`,
//! `y1' = v1`, `v1' = a1 = (F - c1 v1 - k1 y1) / m1`, `z2' = u2`, `u2' = -a1 + a2`, and the
//! root acceleration `s = y2'' = a2 = -(c2 u2 + k2 z2) / m2 = g^T w` couples the stages into
//! the boom rows through `b g^T` (a column pair of `n` entries).
//!
//! The system is linear, so `J` and `B` are constant: both are built once, in compressed
//! column form on the union of the profiles (the clamped beam's band, the coupled model's
//! bordered band), and handed to diffsol with that sparsity. Nothing of order `n^2` is formed
//! (diffsol's builder would probe the sparsity with an `n^2`-lane vector; this type is given
//! to `OdeBuilder::build_from_eqn`, which does not probe). The input `r(t)` is linear on the
//! current segment of the record ([`InputSegment`]), set by the caller between stops.

use std::cell::Cell;

use ::diffsol::{
    ConstantOp, FaerContext, FaerSparseMat, FaerVec, LinearOp, Matrix, MatrixCommon, NonLinearOp,
    NonLinearOpJacobian, OdeEquations, OdeEquationsRef, Op, ParameterisedOp, UnitCallable, Vector,
};
use faer::sparse::SymbolicSparseColMat;

use crate::closed_form::CascadeParameters;
use crate::error::NumericalError;
use crate::fe::linalg::SymmetricProfile;
use crate::fe::system::LinearDynamics;

/// The sparsity pattern type of diffsol's faer sparse matrix.
type Sparsity = SymbolicSparseColMat<usize>;

/// Number of cascade-stage states (`y1, v1, z2, u2`).
pub const STAGE_STATES: usize = 4;

/// The input on one record segment: `r(t)` linear from `(start_s, start_value)` to
/// `(end_s, end_value)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputSegment {
    /// Segment start, s.
    pub start_s: f64,
    /// Input just after the start (N or m/s^2).
    pub start_value: f64,
    /// Segment end, s.
    pub end_s: f64,
    /// Input just before the end.
    pub end_value: f64,
}

impl InputSegment {
    /// `r(t)` on the segment (the start value on a degenerate segment).
    pub fn value_at(&self, t: f64) -> f64 {
        if self.end_s > self.start_s {
            self.start_value
                + (self.end_value - self.start_value) * (t - self.start_s)
                    / (self.end_s - self.start_s)
        } else {
            self.start_value
        }
    }
}

/// `B x' = J x + e r(t)` with `J`, `B` sparse (see the module doc).
pub struct FirstOrderEquations {
    nstates: usize,
    jacobian: FaerSparseMat<f64>,
    jacobian_sparsity: Sparsity,
    mass: FaerSparseMat<f64>,
    mass_sparsity: Sparsity,
    input_column: FaerVec<f64>,
    segment: Cell<InputSegment>,
    ctx: FaerContext,
}

/// Appends `scale * A` of the symmetric profile `a` to the triplets, rows and columns offset
/// by `row0` and `col0` (both triangles).
fn push_profile(
    a: &SymmetricProfile,
    scale: f64,
    row0: usize,
    col0: usize,
    indices: &mut Vec<(usize, usize)>,
    values: &mut Vec<f64>,
) {
    for (i, &first) in a.first_columns().iter().enumerate() {
        for (j, &value) in (first..=i).zip(a.row(i)) {
            indices.push((row0 + i, col0 + j));
            values.push(scale * value);
            if j != i {
                indices.push((row0 + j, col0 + i));
                values.push(scale * value);
            }
        }
    }
}

fn sparse(
    n: usize,
    indices: Vec<(usize, usize)>,
    values: Vec<f64>,
    ctx: FaerContext,
    what: &str,
) -> Result<(FaerSparseMat<f64>, Sparsity), NumericalError> {
    let failed = |detail: String| NumericalError::Diverged {
        time: 0.0,
        step: 0,
        detail: format!("diffsol: assembling the sparse {what}: {detail}"),
    };
    let m = FaerSparseMat::try_from_triplets(n, n, indices, values, ctx)
        .map_err(|e| failed(e.to_string()))?;
    let pattern = m.inner()[0]
        .symbolic()
        .to_owned()
        .map_err(|e| failed(format!("{e:?}")))?;
    Ok((m, pattern))
}

impl FirstOrderEquations {
    /// The first-order form of `system`, with the cascade stages when `stages` is given.
    pub fn new(
        system: &LinearDynamics,
        stages: Option<&CascadeParameters>,
    ) -> Result<Self, NumericalError> {
        let n = system.dofs();
        let ns = if stages.is_some() { STAGE_STATES } else { 0 };
        let nstates = ns + 2 * n;
        let (u0, v0) = (ns, ns + n);
        let ctx = FaerContext::default();
        // J
        let mut indices = Vec::new();
        let mut values = Vec::new();
        let mut input_column = vec![0.0; nstates];
        // the root acceleration s = g^T w (stages) or the input itself
        let mut g = Vec::new();
        if let Some(p) = stages {
            let (m1, c1, k1) = (p.axle_mass, p.axle_damping, p.axle_stiffness);
            let (m2, c2, k2) = (p.root_mass, p.suspension_damping, p.suspension_stiffness);
            let stage_entries = [
                (0, 1, 1.0),
                (1, 0, -k1 / m1),
                (1, 1, -c1 / m1),
                (2, 3, 1.0),
                (3, 0, k1 / m1),
                (3, 1, c1 / m1),
                (3, 2, -k2 / m2),
                (3, 3, -c2 / m2),
            ];
            for (i, j, value) in stage_entries {
                indices.push((i, j));
                values.push(value);
            }
            input_column[1] = 1.0 / m1;
            input_column[3] = -1.0 / m1;
            g = vec![(2, -k2 / m2), (3, -c2 / m2)];
        } else {
            input_column[v0..].copy_from_slice(&system.load);
        }
        for i in 0..n {
            indices.push((u0 + i, v0 + i));
            values.push(1.0);
        }
        for (i, &b) in system.load.iter().enumerate() {
            if b != 0.0 {
                for &(j, gj) in &g {
                    indices.push((v0 + i, j));
                    values.push(b * gj);
                }
            }
        }
        push_profile(&system.stiffness, -1.0, v0, u0, &mut indices, &mut values);
        push_profile(&system.damping, -1.0, v0, v0, &mut indices, &mut values);
        let (jacobian, jacobian_sparsity) = sparse(nstates, indices, values, ctx, "Jacobian")?;
        // B
        let mut indices: Vec<(usize, usize)> = (0..v0).map(|i| (i, i)).collect();
        let mut values = vec![1.0; v0];
        push_profile(&system.mass, 1.0, v0, v0, &mut indices, &mut values);
        let (mass, mass_sparsity) = sparse(nstates, indices, values, ctx, "mass matrix")?;
        Ok(Self {
            nstates,
            jacobian,
            jacobian_sparsity,
            mass,
            mass_sparsity,
            input_column: FaerVec::from_vec(input_column, ctx),
            segment: Cell::new(InputSegment {
                start_s: 0.0,
                start_value: 0.0,
                end_s: 0.0,
                end_value: 0.0,
            }),
            ctx,
        })
    }

    /// An upper bound on [`Self::nonzeros`] (both matrices together), from the profiles alone:
    /// `J` holds the stage block (8), the identity (`n`), `b g^T` (at most `2 n`), `K` and `C`
    /// on both triangles; `B` the identity on `w, u` and `M` on both triangles.
    pub fn stored_entries_bound(system: &LinearDynamics, with_stages: bool) -> usize {
        let n = system.dofs();
        let both_triangles = |a: &SymmetricProfile| 2 * a.stored_entries() - n;
        let (ns, stage_block) = if with_stages {
            (STAGE_STATES, 8 + 2 * n)
        } else {
            (0, 0)
        };
        stage_block
            + n
            + both_triangles(&system.stiffness)
            + both_triangles(&system.damping)
            + ns
            + n
            + both_triangles(&system.mass)
    }

    /// Sets the record segment the next steps integrate over.
    pub fn set_segment(&self, segment: InputSegment) {
        self.segment.set(segment);
    }

    /// Stored entries of `J` and of `B` (structural, zeros in a profile included).
    pub fn nonzeros(&self) -> (usize, usize) {
        (
            self.jacobian_sparsity.row_idx().len(),
            self.mass_sparsity.row_idx().len(),
        )
    }

    /// Entry `(i, j)` of `J` (zero outside its pattern), for checks.
    pub fn jacobian_entry(&self, i: usize, j: usize) -> f64 {
        matrix_entry(&self.jacobian, i, j)
    }

    /// Entry `(i, j)` of `B` (zero outside its pattern), for checks.
    pub fn mass_entry(&self, i: usize, j: usize) -> f64 {
        matrix_entry(&self.mass, i, j)
    }

    /// Entry `i` of the input column `e`.
    pub fn input_entry(&self, i: usize) -> f64 {
        self.input_column.clone_as_vec()[i]
    }
}

fn matrix_entry(m: &FaerSparseMat<f64>, i: usize, j: usize) -> f64 {
    let a = &m.inner()[0];
    a.row_idx_of_col(j)
        .zip(a.val_of_col(j))
        .find(|(r, _)| *r == i)
        .map_or(0.0, |(_, v)| *v)
}

/// Copies the values of `src` into `dst`, both on the same pattern.
fn copy_values(src: &FaerSparseMat<f64>, dst: &mut FaerSparseMat<f64>) {
    let values = src.inner()[0].val();
    for batch in dst.inner_mut() {
        assert_eq!(
            batch.val().len(),
            values.len(),
            "the matrix was not created on the operator's sparsity"
        );
        batch.val_mut().copy_from_slice(values);
    }
}

/// The right-hand side `J x + e r(t)`.
pub struct FirstOrderRhs<'a>(&'a FirstOrderEquations);
/// The mass matrix `B`.
pub struct FirstOrderMass<'a>(&'a FirstOrderEquations);
/// The initial state: rest.
pub struct FirstOrderInit<'a>(&'a FirstOrderEquations);

macro_rules! first_order_op {
    ($name:ident) => {
        impl Op for $name<'_> {
            type T = f64;
            type V = FaerVec<f64>;
            type M = FaerSparseMat<f64>;
            type C = FaerContext;
            fn context(&self) -> &FaerContext {
                &self.0.ctx
            }
            fn nstates(&self) -> usize {
                self.0.nstates
            }
            fn nout(&self) -> usize {
                self.0.nstates
            }
            fn nparams(&self) -> usize {
                0
            }
        }
    };
}
first_order_op!(FirstOrderRhs);
first_order_op!(FirstOrderMass);
first_order_op!(FirstOrderInit);

impl NonLinearOp for FirstOrderRhs<'_> {
    fn call_inplace(&self, x: &FaerVec<f64>, t: f64, y: &mut FaerVec<f64>) {
        self.0.jacobian.gemv(1.0, x, 0.0, y);
        y.axpy(self.0.segment.get().value_at(t), &self.0.input_column, 1.0);
    }
}

impl NonLinearOpJacobian for FirstOrderRhs<'_> {
    fn jac_mul_inplace(&self, _x: &FaerVec<f64>, _t: f64, v: &FaerVec<f64>, y: &mut FaerVec<f64>) {
        self.0.jacobian.gemv(1.0, v, 0.0, y);
    }

    fn jacobian_inplace(&self, _x: &FaerVec<f64>, _t: f64, y: &mut FaerSparseMat<f64>) {
        copy_values(&self.0.jacobian, y);
    }

    fn jacobian_sparsity(&self) -> Option<Sparsity> {
        Some(self.0.jacobian_sparsity.clone())
    }
}

impl LinearOp for FirstOrderMass<'_> {
    fn gemv_inplace(&self, x: &FaerVec<f64>, _t: f64, beta: f64, y: &mut FaerVec<f64>) {
        self.0.mass.gemv(1.0, x, beta, y);
    }

    fn matrix_inplace(&self, _t: f64, y: &mut FaerSparseMat<f64>) {
        copy_values(&self.0.mass, y);
    }

    fn sparsity(&self) -> Option<Sparsity> {
        Some(self.0.mass_sparsity.clone())
    }
}

impl ConstantOp for FirstOrderInit<'_> {
    fn call_inplace(&self, _t: f64, y: &mut FaerVec<f64>) {
        y.fill(0.0);
    }
}

impl Op for FirstOrderEquations {
    type T = f64;
    type V = FaerVec<f64>;
    type M = FaerSparseMat<f64>;
    type C = FaerContext;
    fn context(&self) -> &FaerContext {
        &self.ctx
    }
    fn nstates(&self) -> usize {
        self.nstates
    }
    fn nout(&self) -> usize {
        self.nstates
    }
    fn nparams(&self) -> usize {
        0
    }
}

impl<'a> OdeEquationsRef<'a> for FirstOrderEquations {
    type Mass = FirstOrderMass<'a>;
    type Rhs = FirstOrderRhs<'a>;
    type Root = ParameterisedOp<'a, UnitCallable<FaerSparseMat<f64>>>;
    type Init = FirstOrderInit<'a>;
    type Out = ParameterisedOp<'a, UnitCallable<FaerSparseMat<f64>>>;
    type Reset = ParameterisedOp<'a, UnitCallable<FaerSparseMat<f64>>>;
}

impl OdeEquations for FirstOrderEquations {
    fn rhs(&self) -> FirstOrderRhs<'_> {
        FirstOrderRhs(self)
    }
    fn mass(&self) -> Option<FirstOrderMass<'_>> {
        Some(FirstOrderMass(self))
    }
    fn init(&self) -> FirstOrderInit<'_> {
        FirstOrderInit(self)
    }
    fn set_params(&mut self, p: &FaerVec<f64>) {
        // no parameters: the builder hands over an empty vector
        debug_assert_eq!(p.len(), 0);
    }
    fn get_params(&self, _p: &mut FaerVec<f64>) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A handful of products and sums of O(1) numbers: only rounding separates the two.
    const EXACT: f64 = 1e-12;

    /// Half-bandwidth of the clamped beam's matrices (2 DOFs per node, 2 nodes per element).
    const BEAM_BANDWIDTH: usize = 3;

    fn banded(n: usize, bandwidth: usize, diagonal: f64, seed: f64) -> SymmetricProfile {
        let mut a = SymmetricProfile::banded(n, bandwidth);
        for i in 0..n {
            a.add(i, i, diagonal + 0.1 * i as f64);
            for j in i.saturating_sub(bandwidth)..i {
                a.add(i, j, ((seed * (i * 7 + j) as f64).sin()) * 0.3);
            }
        }
        a
    }

    fn system(n: usize, bandwidth: usize) -> LinearDynamics {
        LinearDynamics {
            mass: banded(n, bandwidth, 2.0, 0.3),
            damping: banded(n, bandwidth, 0.5, 0.7),
            stiffness: banded(n, bandwidth, 40.0, 1.1),
            dof_lengths: vec![1.0; n],
            load: (0..n)
                .map(|i| {
                    if i % 3 == 2 {
                        0.0
                    } else {
                        1.0 + 0.1 * i as f64
                    }
                })
                .collect(),
        }
    }

    fn stages() -> CascadeParameters {
        CascadeParameters {
            axle_mass: 300.0,
            axle_damping: 2000.0,
            axle_stiffness: 4e5,
            root_mass: 120.0,
            suspension_damping: 900.0,
            suspension_stiffness: 6e4,
            modes: Vec::new(),
        }
    }

    /// The right-hand side written directly from the second-order form (the closures the
    /// builder was given before).
    fn direct_rhs(
        s: &LinearDynamics,
        p: Option<&CascadeParameters>,
        x: &[f64],
        r: f64,
    ) -> Vec<f64> {
        let n = s.dofs();
        let ns = if p.is_some() { STAGE_STATES } else { 0 };
        let mut y = vec![0.0; ns + 2 * n];
        let root_acceleration = if let Some(p) = p {
            let a1 = (r - p.axle_damping * x[1] - p.axle_stiffness * x[0]) / p.axle_mass;
            let a2 = -(p.suspension_damping * x[3] + p.suspension_stiffness * x[2]) / p.root_mass;
            y[..4].copy_from_slice(&[x[1], a1, x[3], -a1 + a2]);
            a2
        } else {
            r
        };
        let (u, v) = x[ns..].split_at(n);
        let (yu, yv) = y[ns..].split_at_mut(n);
        yu.copy_from_slice(v);
        for (yi, b) in yv.iter_mut().zip(&s.load) {
            *yi = b * root_acceleration;
        }
        s.stiffness.mul_vec_add(-1.0, u, yv);
        s.damping.mul_vec_add(-1.0, v, yv);
        y
    }

    #[test]
    fn operators_reproduce_the_second_order_system() {
        let s = system(9, 2);
        let p = stages();
        for with_stages in [false, true] {
            let p = with_stages.then_some(&p);
            let eqn = FirstOrderEquations::new(&s, p).unwrap();
            let nstates = eqn.nstates();
            let ctx = *eqn.context();
            let x: Vec<f64> = (0..nstates).map(|i| (0.37 * i as f64).cos()).collect();
            let segment = InputSegment {
                start_s: 0.1,
                start_value: 3.0,
                end_s: 0.3,
                end_value: -1.0,
            };
            eqn.set_segment(segment);
            let t = 0.25;
            assert!((segment.value_at(t) - 0.0).abs() < EXACT);
            let xv = FaerVec::from_vec(x.clone(), ctx);
            let mut y = FaerVec::zeros(nstates, ctx);
            eqn.rhs().call_inplace(&xv, 0.15, &mut y);
            let expected = direct_rhs(&s, p, &x, segment.value_at(0.15));
            let scale = expected.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (got, want) in y.clone_as_vec().iter().zip(&expected) {
                assert!((got - want).abs() <= EXACT * scale, "{got} vs {want}");
            }
            // the Jacobian's product is the homogeneous part, and its matrix is that product
            eqn.rhs().jac_mul_inplace(&xv, t, &xv, &mut y);
            let homogeneous = direct_rhs(&s, p, &x, 0.0);
            let matrix = eqn.rhs().jacobian(&xv, t);
            let mut from_matrix = FaerVec::zeros(nstates, ctx);
            matrix.gemv(1.0, &xv, 0.0, &mut from_matrix);
            for ((a, b), want) in y
                .clone_as_vec()
                .iter()
                .zip(from_matrix.clone_as_vec())
                .zip(&homogeneous)
            {
                assert!((a - want).abs() <= EXACT * scale && (b - want).abs() <= EXACT * scale);
            }
            // B x = [x_w; x_u; M x_v], plus beta y
            let mut bx = FaerVec::from_vec(vec![1.0; nstates], ctx);
            eqn.mass().unwrap().gemv_inplace(&xv, t, 2.0, &mut bx);
            let n = s.dofs();
            let v0 = nstates - n;
            let mut m_v = vec![0.0; n];
            s.mass.mul_vec(&x[v0..], &mut m_v);
            let bx = bx.clone_as_vec();
            for i in 0..nstates {
                let want = 2.0 + if i < v0 { x[i] } else { m_v[i - v0] };
                assert!((bx[i] - want).abs() <= EXACT * scale, "row {i}");
            }
            assert_eq!(eqn.mass_entry(0, 0), 1.0);
            assert_eq!(eqn.jacobian_entry(v0, v0 - n), -s.stiffness.get(0, 0));
            assert_eq!(
                eqn.input_entry(v0),
                if with_stages { 0.0 } else { s.load[0] }
            );
        }
    }

    #[test]
    fn stored_entries_are_linear_in_the_dofs_and_within_the_bound() {
        let p = stages();
        let mut per_state = Vec::new();
        for n in [200, 20_000] {
            let s = system(n, BEAM_BANDWIDTH);
            let eqn = FirstOrderEquations::new(&s, Some(&p)).unwrap();
            let (jacobian, mass) = eqn.nonzeros();
            assert!(jacobian + mass <= FirstOrderEquations::stored_entries_bound(&s, true));
            per_state.push((eqn.nstates() as f64, (jacobian + mass) as f64));
        }
        // per boom DOF (two states): bands of 7 in K, C and M, two identities, at most 2 in
        // b g^T: at most 12.5 per state; a dense pattern would be of the order of n per state
        assert!(
            per_state.iter().all(|(n, e)| e / n <= 12.5),
            "{per_state:?}"
        );
        // and so do the entries added from the small to the large system
        let [(n0, e0), (n1, e1)] = [per_state[0], per_state[1]];
        assert!((e1 - e0) / (n1 - n0) <= 12.5, "{per_state:?}");
    }
}
