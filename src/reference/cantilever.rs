//! A uniform clamped-free Euler-Bernoulli cantilever with exact answers, shared by the FE
//! tests and benches: natural frequencies `w_i = (beta_i L / L)^2 sqrt(E I / (rho A))` with
//! `cos(bL) cosh(bL) = -1`, static tip deflections `P L^3 / (3 E I)` (tip load) and
//! `q L^4 / (8 E I)` (uniform load). The paper's sections (Table 2) at L = 5 m.

use crate::closed_form::cantilever_root;
use crate::fe::{BeamMesh, MassKind};
use crate::model::BeamSection;

/// A uniform cantilever.
#[derive(Debug, Clone, Copy)]
pub struct UniformCantilever {
    /// Section.
    pub section: BeamSection,
    /// Length, m.
    pub length: f64,
}

impl UniformCantilever {
    /// Paper Table 2, type A, aluminium 6063-T5, L = 5 m.
    pub fn type_a() -> Self {
        Self::aluminium(1.61e-3, 0.887e-7)
    }

    /// Paper Table 2, type B, aluminium 6063-T5, L = 5 m.
    pub fn type_b() -> Self {
        Self::aluminium(2.09e-3, 2.36e-7)
    }

    fn aluminium(area: f64, second_moment_of_area: f64) -> Self {
        Self {
            section: BeamSection {
                youngs_modulus: 6.9e10,
                density: 2700.0,
                area,
                second_moment_of_area,
            },
            length: 5.0,
        }
    }

    /// Exact angular frequency of mode `i` (from 1), rad/s.
    pub fn angular_frequency(&self, i: usize) -> f64 {
        let beta_l = cantilever_root(i).expect("cantilever roots converge");
        (beta_l / self.length).powi(2) * self.section.wave_constant()
    }

    /// Exact tip deflection under a tip load `p` (N), m.
    pub fn tip_deflection_under_tip_load(&self, p: f64) -> f64 {
        p * self.length.powi(3) / (3.0 * self.section.bending_stiffness())
    }

    /// Exact tip deflection under a uniform load `q` (N/m), m.
    pub fn tip_deflection_under_uniform_load(&self, q: f64) -> f64 {
        q * self.length.powi(4) / (8.0 * self.section.bending_stiffness())
    }

    /// A consistent-mass mesh of `elements` equal elements.
    pub fn mesh(&self, elements: usize) -> BeamMesh {
        BeamMesh {
            length: self.length,
            elements,
            section: self.section,
            mass_kind: MassKind::Consistent,
        }
    }
}
