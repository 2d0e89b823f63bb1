//! Coupled FE model (beyond the paper): one linear system holding the front axle (m1), the
//! boom root (m2) and both booms, so that the booms' inertia loads the suspension and the
//! suspension loads the axle (the paper's cascade drops both feedbacks, PHYSICS.md).
//!
//! Unknowns: each boom's deflection relative to the root `w` (its clamped-beam DOFs), the
//! root height `y2` and the axle height `y1` (absolute, from equilibrium). With the absolute
//! boom DOFs `w + r y2` the kinetic energy gives the mass coupling `r_M = M_fa 1_a` (the
//! one-way load shape) between each boom and `y2`; the strain energy of a rigid translation
//! is zero, so `K` does not couple them:
//!
//! - boom: `M w'' + C w' + K w + r_M y2'' = 0` (the one-way equation with `y2''` unknown);
//! - root: `(m2 + 2 rho A L) y2'' + sum_booms r_M^T w'' + c2 (y2' - y1') + k2 (y2 - y1) = 0`;
//! - axle: `m_a y1'' + c1 y1' + k1 y1 + c2 (y1' - y2') + k2 (y1 - y2) = F(t)`.
//!
//! Mass bookkeeping (PHYSICS.md): the paper's m1 is the front axle's share of the whole
//! sprayer, booms and suspension included, so the axle's own mass is
//! `m_a = m1 - m2 - 2 rho A L` and the chain's total is m1, the mass the paper's eq. (1) puts
//! behind the same force. (Before this was fixed the axle carried m1 and the chain
//! `m1 + m2 + 2 rho A L`: the booms and m2 counted twice.)
//!
//! The boom damping acts on the relative deflection, as in the one-way model. DOF order:
//! left boom, right boom, `y2`, `y1`; the booms are banded and the `y2` row is dense, so
//! the profile Cholesky has no fill outside the profile.

use super::boom::DampedBoom;
use super::linalg::SymmetricProfile;
use super::system::LinearDynamics;
use crate::closed_form::CascadeParameters;
use crate::error::InputError;

/// The coupled axle's own mass `m1 - m2 - 2 rho A L`, kg; an error naming the fields when the
/// boom frame and booms would outweigh the front axle's share.
pub fn coupled_axle_mass(
    boom: &DampedBoom,
    parameters: &CascadeParameters,
) -> Result<f64, InputError> {
    let booms = 2.0 * boom.beam.total_mass();
    let m = parameters.axle_mass - parameters.root_mass - booms;
    if m > 0.0 {
        Ok(m)
    } else {
        Err(InputError::invalid(
            "model",
            "sprayer.front_axle_mass_kg",
            parameters.axle_mass,
            format!(
                "the coupled model's axle is m1 - m2 - 2 rho A L = {m:.3} kg: m1 must exceed the \
                 boom frame m2 = {} kg plus both booms {booms:.3} kg, which it already carries",
                parameters.root_mass
            ),
        ))
    }
}

/// Indices of the coupled system's outputs.
#[derive(Debug, Clone, Copy)]
pub struct CoupledLayout {
    /// DOFs of one boom.
    pub boom_dofs: usize,
    /// Index of the right boom's tip deflection.
    pub tip: usize,
    /// Index of y2.
    pub root: usize,
    /// Index of y1.
    pub axle: usize,
}

/// The coupled system, input `s = F(t)` (N) on the axle; an error when the axle's own mass
/// ([`coupled_axle_mass`]) is not positive.
pub fn coupled_system(
    boom: &DampedBoom,
    parameters: &CascadeParameters,
) -> Result<(LinearDynamics, CoupledLayout), InputError> {
    let axle_mass = coupled_axle_mass(boom, parameters)?;
    let nb = boom.beam.mesh.dofs();
    let root = 2 * nb;
    let axle = root + 1;
    let n = axle + 1;
    let (mb, cb, kb) = (&boom.beam.mass, &boom.damping, &boom.beam.stiffness);
    let mut first = Vec::with_capacity(n);
    for offset in [0, nb] {
        for i in 0..nb {
            let f = mb.first_columns()[i]
                .min(cb.first_columns()[i])
                .min(kb.first_columns()[i]);
            first.push(offset + f);
        }
    }
    first.push(0);
    first.push(root);
    let mut mass = SymmetricProfile::zeros(first);
    let mut damping = mass.zeros_like();
    let mut stiffness = mass.zeros_like();
    for offset in [0, nb] {
        for (dst, src) in [(&mut mass, mb), (&mut damping, cb), (&mut stiffness, kb)] {
            for i in 0..nb {
                for j in src.first_columns()[i]..=i {
                    dst.add(offset + i, offset + j, src.get(i, j));
                }
            }
        }
        for (i, r) in boom.beam.rigid_inertia.iter().enumerate() {
            mass.add(root, offset + i, *r);
        }
    }
    let p = parameters;
    mass.add(root, root, p.root_mass + 2.0 * boom.beam.total_mass());
    mass.add(axle, axle, axle_mass);
    stiffness.add(root, root, p.suspension_stiffness);
    stiffness.add(axle, axle, p.axle_stiffness + p.suspension_stiffness);
    stiffness.add(axle, root, -p.suspension_stiffness);
    damping.add(root, root, p.suspension_damping);
    damping.add(axle, axle, p.axle_damping + p.suspension_damping);
    damping.add(axle, root, -p.suspension_damping);
    let mut load = vec![0.0; n];
    load[axle] = 1.0;
    // both booms, then the root and the axle (displacements)
    let boom_lengths = boom.beam.mesh.dof_lengths();
    let dof_lengths = [boom_lengths.as_slice(), &boom_lengths, &[1.0, 1.0]].concat();
    Ok((
        LinearDynamics {
            mass,
            damping,
            stiffness,
            load,
            dof_lengths,
        },
        CoupledLayout {
            boom_dofs: nb,
            tip: nb + boom.beam.mesh.tip_dof(),
            root,
            axle,
        },
    ))
}
