//! Hermite cubic Euler-Bernoulli beam element (the FE counterpart of the paper's beam
//! equation, eq. 9: `rho A w_tt + E I w_xxxx = q`).
//!
//! Degrees of freedom `[w_a, theta_a, w_b, theta_b]` (deflection, m; slope, rad) at the two
//! ends of an element of length `h`. With the cubic Hermite shape functions `N`:
//!
//! - stiffness `k_e = int E I N'' N''^T dx = E I / h^3 [[12, 6h, -12, 6h], [6h, 4h^2, -6h, 2h^2],
//!   [-12, -6h, 12, -6h], [6h, 2h^2, -6h, 4h^2]]`;
//! - consistent mass `m_e = int rho A N N^T dx = rho A h / 420 [[156, 22h, 54, -13h],
//!   [22h, 4h^2, 13h, -3h^2], [54, 13h, 156, -22h], [-13h, -3h^2, -22h, 4h^2]]`;
//! - lumped mass (HRZ: the consistent diagonal scaled to the element's mass):
//!   `diag(rho A h / 2, rho A h^3 / 78, rho A h / 2, rho A h^3 / 78)`;
//! - consistent load of a uniform line load `q` (N/m): `q h [1/2, h/12, 1/2, -h/12]`.
//!
//! The section (E I, rho A) is a [`BeamSection`] kept apart from the element.

use nalgebra::{SMatrix, SVector};
use serde::Serialize;

use crate::model::BeamSection;

/// A 4 x 4 element matrix.
pub type ElementMatrix = SMatrix<f64, 4, 4>;

/// A 4-vector of element DOFs.
pub type ElementVector = SVector<f64, 4>;

/// How the mass is discretised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum MassKind {
    /// Consistent mass (same shape functions as the stiffness): frequencies converge as h^4
    /// from above.
    #[default]
    Consistent,
    /// HRZ-lumped diagonal mass.
    Lumped,
}

/// Element stiffness `k_e`, N/m (and N m/rad, N/rad blocks), for an element of length `h` (m).
pub fn element_stiffness(section: &BeamSection, h: f64) -> ElementMatrix {
    let c = section.bending_stiffness() / h.powi(3);
    let h2 = h * h;
    c * ElementMatrix::new(
        12.0,
        6.0 * h,
        -12.0,
        6.0 * h,
        6.0 * h,
        4.0 * h2,
        -6.0 * h,
        2.0 * h2,
        -12.0,
        -6.0 * h,
        12.0,
        -6.0 * h,
        6.0 * h,
        2.0 * h2,
        -6.0 * h,
        4.0 * h2,
    )
}

/// Element mass `m_e`, kg (and kg m, kg m^2 blocks), for an element of length `h` (m).
pub fn element_mass(section: &BeamSection, h: f64, kind: MassKind) -> ElementMatrix {
    let rho_a = section.mass_per_length();
    let h2 = h * h;
    match kind {
        MassKind::Consistent => {
            (rho_a * h / 420.0)
                * ElementMatrix::new(
                    156.0,
                    22.0 * h,
                    54.0,
                    -13.0 * h,
                    22.0 * h,
                    4.0 * h2,
                    13.0 * h,
                    -3.0 * h2,
                    54.0,
                    13.0 * h,
                    156.0,
                    -22.0 * h,
                    -13.0 * h,
                    -3.0 * h2,
                    -22.0 * h,
                    4.0 * h2,
                )
        }
        MassKind::Lumped => {
            let m = rho_a * h / 2.0;
            let j = rho_a * h * h2 / 78.0;
            ElementMatrix::from_diagonal(&ElementVector::new(m, j, m, j))
        }
    }
}

/// Consistent nodal load of a uniform line load `q` (N/m) over an element of length `h` (m).
pub fn element_uniform_load(q: f64, h: f64) -> ElementVector {
    q * h * ElementVector::new(0.5, h / 12.0, 0.5, -h / 12.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section() -> BeamSection {
        BeamSection {
            youngs_modulus: 6.9e10,
            density: 2700.0,
            area: 1.61e-3,
            second_moment_of_area: 0.887e-7,
        }
    }

    /// Relative size of rounding in sums of a few terms of the element's magnitude.
    const ROUNDING: f64 = 1e-12;

    #[test]
    fn consistent_mass_sums_to_element_mass() {
        // rigid translation r = [1, 0, 1, 0]: r^T m_e r is the element's mass
        let s = section();
        let h = 0.3;
        let r = ElementVector::new(1.0, 0.0, 1.0, 0.0);
        for kind in [MassKind::Consistent, MassKind::Lumped] {
            let m = (r.transpose() * element_mass(&s, h, kind) * r)[0];
            let want = s.mass_per_length() * h;
            assert!(
                (m - want).abs() <= ROUNDING * want,
                "{kind:?}: {m} vs {want}"
            );
        }
    }

    #[test]
    fn uniform_load_is_consistent_with_the_mass() {
        // the load of q = rho A (unit acceleration) equals m_e times rigid translation
        let s = section();
        let h = 0.7;
        let r = ElementVector::new(1.0, 0.0, 1.0, 0.0);
        let from_mass = element_mass(&s, h, MassKind::Consistent) * r;
        let load = element_uniform_load(s.mass_per_length(), h);
        assert!((from_mass - load).norm() <= ROUNDING * load.norm());
    }
}
