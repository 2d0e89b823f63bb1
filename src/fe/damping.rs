//! Damping of the FE boom: Rayleigh or modal, both fitted to the model's ratio (the paper's
//! measured `z31 = 0.12`, eq. 50).
//!
//! - Rayleigh: `C = a M + b K`; mode i then has the ratio `z(w_i) = a / (2 w_i) + b w_i / 2`.
//!   Fitted to ratios `z_i`, `z_j` at modes i and j:
//!   `a = 2 w_i w_j (z_i w_j - z_j w_i) / (w_j^2 - w_i^2)`,
//!   `b = 2 (z_j w_j - z_i w_i) / (w_j^2 - w_i^2)`. Banded like `M` and `K`. The ratio grows
//!   with frequency above mode j: the high modes are heavily damped.
//! - Modal: `C = M Phi diag(2 z_i w_i) Phi^T M` over the full mass-normalised basis: every mode
//!   gets exactly its ratio. The matrix is dense (stored in full profile).

use serde::Serialize;

use super::eigen::ModalBasis;
use super::linalg::SymmetricProfile;
use crate::error::InputError;

/// Rayleigh coefficients of `C = a M + b K`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rayleigh {
    /// Mass coefficient a, 1/s.
    pub mass_coefficient: f64,
    /// Stiffness coefficient b, s.
    pub stiffness_coefficient: f64,
}

impl Rayleigh {
    /// Fits `z(w_i) = z_i`, `z(w_j) = z_j` (angular frequencies in rad/s, distinct).
    pub fn fit(w_i: f64, z_i: f64, w_j: f64, z_j: f64) -> Self {
        assert!(
            w_i > 0.0 && w_j > 0.0 && w_i != w_j,
            "need two distinct frequencies"
        );
        let d = w_j * w_j - w_i * w_i;
        Self {
            mass_coefficient: 2.0 * w_i * w_j * (z_i * w_j - z_j * w_i) / d,
            stiffness_coefficient: 2.0 * (z_j * w_j - z_i * w_i) / d,
        }
    }

    /// Damping ratio at angular frequency `w` (rad/s).
    pub fn ratio_at(&self, w: f64) -> f64 {
        self.mass_coefficient / (2.0 * w) + self.stiffness_coefficient * w / 2.0
    }

    /// `C = a M + b K` (same profile as `M` and `K` when theirs agree).
    pub fn matrix(
        &self,
        mass: &SymmetricProfile,
        stiffness: &SymmetricProfile,
    ) -> SymmetricProfile {
        SymmetricProfile::combine(
            self.mass_coefficient,
            mass,
            self.stiffness_coefficient,
            stiffness,
        )
    }
}

/// `C = M Phi diag(2 z_i w_i) Phi^T M` over all modes of `basis` (dense).
pub fn modal_damping_matrix(
    mass: &SymmetricProfile,
    basis: &ModalBasis,
    ratios: &[f64],
) -> SymmetricProfile {
    let n = mass.order();
    assert_eq!(basis.shapes.len(), n, "modal damping needs the full basis");
    assert_eq!(ratios.len(), n);
    // M phi_i for each mode
    let mut m_phi = vec![vec![0.0; n]; n];
    for (phi, out) in basis.shapes.iter().zip(&mut m_phi) {
        mass.mul_vec(phi, out);
    }
    let mut c = SymmetricProfile::zeros(vec![0; n]);
    for (k, v) in m_phi.iter().enumerate() {
        let g = 2.0 * ratios[k] * basis.angular_frequency[k];
        for i in 0..n {
            let gi = g * v[i];
            for (j, vj) in v.iter().enumerate().take(i + 1) {
                c.add(i, j, gi * vj);
            }
        }
    }
    c
}

/// Which damping model the FE boom uses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DampingModel {
    /// Rayleigh fitted to the model's ratio at two modes (1-based indices, distinct).
    Rayleigh {
        /// First fitting mode.
        first_mode: usize,
        /// Second fitting mode.
        second_mode: usize,
    },
    /// The model's ratio on every mode.
    Modal,
}

impl Default for DampingModel {
    fn default() -> Self {
        DampingModel::Rayleigh {
            first_mode: 1,
            second_mode: 2,
        }
    }
}

impl DampingModel {
    /// The highest mode the damping reads: the higher of the Rayleigh fit's two, or 0 (modal
    /// damping reads every mode, which its boom solves densely).
    pub fn highest_fitting_mode(&self) -> usize {
        match *self {
            DampingModel::Rayleigh {
                first_mode,
                second_mode,
            } => first_mode.max(second_mode),
            DampingModel::Modal => 0,
        }
    }

    /// Checks the fitting modes against the number of FE modes.
    pub fn validate(&self, mode_count: usize) -> Result<(), InputError> {
        if let DampingModel::Rayleigh {
            first_mode,
            second_mode,
        } = *self
        {
            for m in [first_mode, second_mode] {
                if m < 1 || m > mode_count {
                    return Err(InputError::invalid(
                        crate::error::REQUEST,
                        "rayleigh_modes",
                        m,
                        format!("a fitting mode must be between 1 and {mode_count} (the FE modes)"),
                    ));
                }
            }
            if first_mode == second_mode {
                return Err(InputError::invalid(
                    crate::error::REQUEST,
                    "rayleigh_modes",
                    first_mode,
                    "the two fitting modes must differ",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rounding of a 2 x 2 solve with numbers of order 1..100.
    const FIT_TOLERANCE: f64 = 1e-13;

    #[test]
    fn rayleigh_hits_both_ratios() {
        let r = Rayleigh::fit(5.3, 0.12, 33.0, 0.08);
        assert!((r.ratio_at(5.3) - 0.12).abs() < FIT_TOLERANCE);
        assert!((r.ratio_at(33.0) - 0.08).abs() < FIT_TOLERANCE);
    }
}
