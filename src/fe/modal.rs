//! Modal analysis of the clamped beam: its modes signed like the closed form's, refined by
//! the Rayleigh quotient, with participation factors for a rigid root motion (the FE form of
//! the paper's frequency equation, eq. 20-25). The eigenpairs come from [`super::eigen`]: the
//! dense solver up to [`DENSE_MODAL_MAX_DOFS`], subspace iteration above.
//!
//! Participation factor of mode i for a load shape `r` (here the rigid inertia `M_fa 1_a`):
//! `Gamma_i = phi_i^T r`, so that `q_i'' + 2 z_i w_i q_i' + w_i^2 q_i = -Gamma_i y2''`.

use super::eigen::{lowest_modes, solve_modes, ModalBasis};
use super::mesh::ClampedBeam;
use crate::error::NumericalError;

/// One mode of the FE cantilever, scaled like the closed form's (for side-by-side tables).
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct BeamMode {
    /// Index from 1.
    pub index: usize,
    /// Angular frequency w_i, rad/s.
    pub angular_frequency: f64,
    /// Participation `Gamma_i / sqrt(rho A L)`: the closed form's `eta_i` (dimensionless).
    pub participation: f64,
    /// Tip shape `phi_i(L) sqrt(rho A L)`: the closed form's `X_i(L)` (dimensionless).
    pub tip_shape: f64,
}

impl BeamMode {
    /// Natural frequency, Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.angular_frequency / (2.0 * std::f64::consts::PI)
    }
}

/// The modes of a clamped beam, with shapes signed like the closed form's
/// (`sign phi_i(L) = (-1)^(i+1)`), and their participation in a rigid root motion.
#[derive(Debug, Clone)]
pub struct BeamModes {
    /// Mass-normalised basis (signed as above).
    pub basis: ModalBasis,
    /// Per-mode summary, ascending frequency.
    pub modes: Vec<BeamMode>,
    /// `Gamma_i = phi_i^T M_fa 1_a`, kg^(1/2).
    pub participation: Vec<f64>,
}

/// Modal analysis of a clamped beam.
///
/// Each frequency is then refined by its Rayleigh quotient `w^2 = 2 U(phi) / (phi^T M phi)`
/// with the strain energy `U` summed element by element from curvatures
/// ([`crate::fe::BeamMesh::strain_energy`]). The eigensolver's result carries the rounding of
/// `K` itself (entries `eps |K|`, which a smooth mode sees amplified by about `(L / h)^4`:
/// 1e-10 relative for mode 1 at 80 elements); the quotient's error is quadratic in the
/// shape's error and the element energies do not cancel, so the refined low frequencies are
/// accurate to about 1e-13 relative.
pub fn beam_modes(beam: &ClampedBeam) -> Result<BeamModes, NumericalError> {
    Ok(finish_beam_modes(
        beam,
        solve_modes(&beam.stiffness, &beam.mass)?,
    ))
}

/// The lowest `count` modes of a clamped beam by subspace iteration
/// ([`super::eigen::lowest_modes`]: linear in the mesh), refined, signed and with
/// participation factors exactly as [`beam_modes`].
pub fn beam_modes_lowest(beam: &ClampedBeam, count: usize) -> Result<BeamModes, NumericalError> {
    let count = count.min(beam.mass.order());
    Ok(finish_beam_modes(
        beam,
        lowest_modes(&beam.stiffness, &beam.mass, count)?,
    ))
}

/// Largest number of DOFs for which the modal analysis solves every mode densely (O(n^3):
/// about a second at 2000 DOFs); larger meshes get their lowest modes only.
pub const DENSE_MODAL_MAX_DOFS: usize = 2000;

/// All modes (dense) up to [`DENSE_MODAL_MAX_DOFS`], else the lowest `count`.
pub fn beam_modes_up_to(beam: &ClampedBeam, count: usize) -> Result<BeamModes, NumericalError> {
    if beam.mass.order() <= DENSE_MODAL_MAX_DOFS {
        beam_modes(beam)
    } else {
        beam_modes_lowest(beam, count)
    }
}

fn finish_beam_modes(beam: &ClampedBeam, mut basis: ModalBasis) -> BeamModes {
    let n = beam.mass.order();
    let mut m_phi = vec![0.0; n];
    for (w, phi) in basis.angular_frequency.iter_mut().zip(&basis.shapes) {
        beam.mass.mul_vec(phi, &mut m_phi);
        let modal_mass: f64 = phi.iter().zip(&m_phi).map(|(a, b)| a * b).sum();
        *w = (2.0 * beam.mesh.strain_energy(phi) / modal_mass).sqrt();
    }
    let tip = beam.mesh.tip_dof();
    let root_mass = beam.total_mass().sqrt();
    let mut modes = Vec::with_capacity(basis.shapes.len());
    let mut participation = Vec::with_capacity(basis.shapes.len());
    for (k, phi) in basis.shapes.iter_mut().enumerate() {
        let want_positive = k % 2 == 0;
        if (phi[tip] > 0.0) != want_positive {
            phi.iter_mut().for_each(|v| *v = -*v);
        }
        let gamma: f64 = phi
            .iter()
            .zip(&beam.rigid_inertia)
            .map(|(a, b)| a * b)
            .sum();
        participation.push(gamma);
        modes.push(BeamMode {
            index: k + 1,
            angular_frequency: basis.angular_frequency[k],
            participation: gamma / root_mass,
            tip_shape: phi[tip] * root_mass,
        });
    }
    BeamModes {
        basis,
        modes,
        participation,
    }
}
