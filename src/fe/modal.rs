//! Modal analysis of the clamped beam: its modes signed like the closed form's, refined by
//! the Rayleigh quotient, with participation factors for a rigid root motion (the FE form of
//! the paper's frequency equation, eq. 20-25). The eigenpairs come from [`super::eigen`]: the
//! shift-invert Lanczos solver for every mesh, the dense one as its oracle (and for modal
//! damping up to [`DENSE_MODAL_MAX_DOFS`]).
//!
//! Participation factor of mode i for a load shape `r` (here the rigid inertia `M_fa 1_a`):
//! `Gamma_i = phi_i^T r`, so that `q_i'' + 2 z_i w_i q_i' + w_i^2 q_i = -Gamma_i y2''`.

use super::eigen::lanczos::lowest_modes;
use super::eigen::{solve_modes, ModalBasis};
use super::linalg::cantilever_flexibility::CantileverFlexibility;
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

/// The lowest `count` modes of a clamped beam by shift-invert Lanczos
/// ([`super::eigen::lanczos::lowest_modes`]: linear in the mesh) with `K^-1` by statics
/// (`super::linalg::cantilever_flexibility`: no loss of digits at any mesh), refined, signed
/// and with participation factors exactly as [`beam_modes`] (the dense oracle).
pub fn beam_modes_lowest(beam: &ClampedBeam, count: usize) -> Result<BeamModes, NumericalError> {
    let count = count.min(beam.mass.order());
    let flexibility = CantileverFlexibility::new(
        beam.mesh.elements,
        beam.mesh.element_length(),
        beam.mesh.section.bending_stiffness(),
    );
    let solve = |b: &mut [f64]| flexibility.solve_in_place(b);
    Ok(finish_beam_modes(
        beam,
        lowest_modes(&solve, &beam.mass, count)?,
    ))
}

/// The modal path of every mesh: the lowest `count` modes ([`beam_modes_lowest`]).
pub fn beam_modes_up_to(beam: &ClampedBeam, count: usize) -> Result<BeamModes, NumericalError> {
    beam_modes_lowest(beam, count)
}

/// The lowest `count` modes and more, doubling the count until the highest solved mode lies
/// above `cover_angular_frequency` (rad/s) or every mode is solved.
pub fn beam_modes_covering(
    beam: &ClampedBeam,
    count: usize,
    cover_angular_frequency: f64,
) -> Result<BeamModes, NumericalError> {
    let n = beam.mass.order();
    let mut count = count.clamp(1, n);
    loop {
        let modes = beam_modes_lowest(beam, count)?;
        let top = modes.modes.last().map_or(0.0, |m| m.angular_frequency);
        if top > cover_angular_frequency || count == n {
            return Ok(modes);
        }
        count = (2 * count).min(n);
    }
}

/// Largest number of DOFs for which every mode is solved (densely, O(n^3): about a second at
/// 2000 DOFs), which only modal damping needs.
pub const DENSE_MODAL_MAX_DOFS: usize = 2000;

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
