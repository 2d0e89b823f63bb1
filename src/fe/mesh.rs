//! Mesh and assembly of a uniform cantilever of Hermite elements, clamped at the root.
//!
//! `N` equal elements of length `h = L / N`; node `k = 0..=N` at `x = k h`. The root node
//! (k = 0) is clamped to the suspension point, so its two DOFs are not unknowns: the free
//! DOFs are `w_k` at `2 (k - 1)` and `theta_k` at `2 (k - 1) + 1`, k = 1..=N. The assembled
//! `K` and `M` are banded with half-bandwidth 3 and kept in that storage.
//!
//! A rigid translation of the whole beam, root included, by `y2` (the moving clamp) gives the
//! inertia load per unit root acceleration `M_fa 1_a` over the free rows `f` and all DOFs
//! `a` (the influence vector `r` of `-M r y2''` extended over the clamped node; it equals the
//! consistent load of the line load `rho A`). Dropping the root column, as `M_ff r` would,
//! loses the first element's coupling to the root and is not the continuum's `-rho A y2''`.

use serde::Serialize;

use super::element::{element_mass, element_stiffness, element_uniform_load, MassKind};
use super::linalg::SymmetricProfile;
use crate::model::BeamSection;

/// Half-bandwidth of the assembled beam matrices (two DOFs per node, neighbour nodes only).
pub const BEAM_BANDWIDTH: usize = 3;

/// How a cantilever is discretised.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct BeamMesh {
    /// Length L, m.
    pub length: f64,
    /// Number of equal elements N (>= 1).
    pub elements: usize,
    /// Section (E, I, rho, A).
    pub section: BeamSection,
    /// Consistent or lumped mass.
    pub mass_kind: MassKind,
}

/// The assembled clamped cantilever.
#[derive(Debug, Clone)]
pub struct ClampedBeam {
    /// The mesh it was built from.
    pub mesh: BeamMesh,
    /// Stiffness `K` over the free DOFs.
    pub stiffness: SymmetricProfile,
    /// Mass `M` over the free DOFs.
    pub mass: SymmetricProfile,
    /// Inertia load per unit root acceleration, `M_fa 1_a`, kg (see the module doc).
    pub rigid_inertia: Vec<f64>,
}

impl BeamMesh {
    /// Element length h = L / N, m.
    pub fn element_length(&self) -> f64 {
        self.length / self.elements as f64
    }

    /// Number of free DOFs, 2 N.
    pub fn dofs(&self) -> usize {
        2 * self.elements
    }

    /// The length per unit of each free DOF, m: 1 for a deflection (m), the element length h
    /// for a rotation (rad: the deflection it makes over one element). The adaptive
    /// reference states each DOF's absolute tolerance through it.
    pub fn dof_lengths(&self) -> Vec<f64> {
        let h = self.element_length();
        (0..self.dofs())
            .map(|i| if i % 2 == 0 { 1.0 } else { h })
            .collect()
    }

    /// Index of the tip deflection `w(L)`.
    pub fn tip_dof(&self) -> usize {
        2 * self.elements - 2
    }

    /// Free-DOF indices of element `e` (0-based); `None` for the clamped root's DOFs.
    pub fn element_dofs(&self, e: usize) -> [Option<usize>; 4] {
        let b = 2 * e;
        if e == 0 {
            [None, None, Some(0), Some(1)]
        } else {
            [Some(b - 2), Some(b - 1), Some(b), Some(b + 1)]
        }
    }

    /// The element holding the point at distance `s` (m) from the root (the last one past
    /// the tip), its free-DOF indices and the Hermite shape functions there:
    /// `w(s) = sum_k n_k u_(dofs_k)`, `n = [1 - 3 xi^2 + 2 xi^3, h (xi - 2 xi^2 + xi^3),
    /// 3 xi^2 - 2 xi^3, h (xi^3 - xi^2)]`, `xi = (s - e h) / h` clamped to `[0, 1]`.
    pub fn point_shape(&self, s: f64) -> ([Option<usize>; 4], [f64; 4]) {
        let h = self.element_length();
        let e = ((s / h).floor() as usize).min(self.elements - 1);
        let xi = ((s - e as f64 * h) / h).clamp(0.0, 1.0);
        let (x2, x3) = (xi * xi, xi * xi * xi);
        let shape = [
            1.0 - 3.0 * x2 + 2.0 * x3,
            h * (xi - 2.0 * x2 + x3),
            3.0 * x2 - 2.0 * x3,
            h * (x3 - x2),
        ];
        (self.element_dofs(e), shape)
    }

    /// Assembles `K`, `M` and the rigid inertia load.
    pub fn assemble(&self) -> ClampedBeam {
        assert!(self.elements >= 1, "a mesh needs at least one element");
        let n = self.dofs();
        let h = self.element_length();
        let k_e = element_stiffness(&self.section, h);
        let m_e = element_mass(&self.section, h, self.mass_kind);
        let mut stiffness = SymmetricProfile::banded(n, BEAM_BANDWIDTH);
        let mut mass = SymmetricProfile::banded(n, BEAM_BANDWIDTH);
        let mut rigid_inertia = vec![0.0; n];
        let rigid = [1.0, 0.0, 1.0, 0.0];
        for e in 0..self.elements {
            let dofs = self.element_dofs(e);
            for a in 0..4 {
                let Some(i) = dofs[a] else { continue };
                for b in 0..4 {
                    rigid_inertia[i] += m_e[(a, b)] * rigid[b];
                    match dofs[b] {
                        Some(j) if j <= i => {
                            stiffness.add(i, j, k_e[(a, b)]);
                            mass.add(i, j, m_e[(a, b)]);
                        }
                        _ => {}
                    }
                }
            }
        }
        ClampedBeam {
            mesh: *self,
            stiffness,
            mass,
            rigid_inertia,
        }
    }

    /// Consistent load vector of a uniform line load `q` (N/m, upward) over the free DOFs.
    pub fn uniform_load(&self, q: f64) -> Vec<f64> {
        let mut f = vec![0.0; self.dofs()];
        let f_e = element_uniform_load(q, self.element_length());
        for e in 0..self.elements {
            for (a, dof) in self.element_dofs(e).into_iter().enumerate() {
                if let Some(i) = dof {
                    f[i] += f_e[a];
                }
            }
        }
        f
    }
}

impl BeamMesh {
    /// Strain energy `u^T K u / 2`, J, computed element by element from the end curvatures
    /// (the Hermite curvature is linear in the element, so `int kappa^2 dx = h (k_a^2 +
    /// k_a k_b + k_b^2) / 3`): a sum of positive terms, accurate to rounding of the
    /// curvatures, where `u^T K u` from the assembled `K` would cancel (by a factor of order
    /// `(L / h)^4` for a smooth `u`).
    pub fn strain_energy(&self, u: &[f64]) -> f64 {
        assert_eq!(u.len(), self.dofs());
        let h = self.element_length();
        let mut total = 0.0;
        for e in 0..self.elements {
            let d = self.element_dofs(e);
            let get = |k: usize| d[k].map_or(0.0, |i| u[i]);
            let (w1, t1, w2, t2) = (get(0), get(1), get(2), get(3));
            let chord = (w2 - w1) / h;
            let k_a = (6.0 * chord - 4.0 * t1 - 2.0 * t2) / h;
            let k_b = (-6.0 * chord + 2.0 * t1 + 4.0 * t2) / h;
            total += h * (k_a * k_a + k_a * k_b + k_b * k_b) / 3.0;
        }
        0.5 * self.section.bending_stiffness() * total
    }
}

impl ClampedBeam {
    /// Static deflection under the load `f`: `K u = f`, by statics
    /// (`super::linalg::cantilever_flexibility`: the factorised `K` loses about `eps (L /
    /// h)^4` of a smooth deflection, 20 % at 10 000 elements).
    pub fn static_deflection(&self, f: &[f64]) -> Result<Vec<f64>, crate::NumericalError> {
        let mut u = f.to_vec();
        super::linalg::cantilever_flexibility::CantileverFlexibility::new(
            self.mesh.elements,
            self.mesh.element_length(),
            self.mesh.section.bending_stiffness(),
        )
        .solve_in_place(&mut u);
        if u.iter().all(|v| v.is_finite()) {
            Ok(u)
        } else {
            Err(crate::NumericalError::NotPositiveDefinite {
                matrix: "beam stiffness K (flexibility solve)".into(),
                index: 0,
            })
        }
    }

    /// Total mass of the beam, `1_a^T M_aa 1_a = rho A L`, kg.
    pub fn total_mass(&self) -> f64 {
        self.mesh.section.mass_per_length() * self.mesh.length
    }
}
