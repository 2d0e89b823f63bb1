//! One-way FE boom: the paper's cascade with the beam stage discretised (PHYSICS.md,
//! paper eq. 9-10 in FE form). The root motion `y2(t)` is prescribed by the suspension stage;
//! the deflection relative to the moving clamp solves
//!
//! `M w'' + C w' + K w = -(M_fa 1_a) y2''(t)`,
//!
//! and the tip is `w(L)` relative to the root, `y2 + w(L)` absolute. `y2''` is sampled on
//! the output grid (the closed-form cascade's `root_acceleration`, continuous, or a measured
//! base-acceleration record) and taken linear between samples.

use super::boom::DampedBoom;
use super::system::LinearDynamics;

/// The one-way system for a damped boom: input `s = y2''` (m/s^2).
pub fn one_way_system(boom: &DampedBoom) -> LinearDynamics {
    LinearDynamics {
        mass: boom.beam.mass.clone(),
        damping: boom.damping.clone(),
        stiffness: boom.beam.stiffness.clone(),
        load: boom.beam.rigid_inertia.iter().map(|r| -r).collect(),
        dof_lengths: boom.beam.mesh.dof_lengths(),
    }
}
