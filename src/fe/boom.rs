//! The damped FE boom: the assembled clamped beam, its modes and its damping matrix, with
//! the damping ratio that each mode ends up with (the paper's eq. 30-35 ratio `z_i` per mode).

use serde::Serialize;

use super::damping::{modal_damping_matrix, DampingModel, Rayleigh};
use super::linalg::SymmetricProfile;
use super::mesh::{BeamMesh, ClampedBeam};
use super::modal::{beam_modes, beam_modes_covering, BeamModes, DENSE_MODAL_MAX_DOFS};
use crate::error::{Error, NumericalError};

/// Largest number of elements accepted for a boom. Every mesh gets its lowest modes by
/// Lanczos (O(n)) and the step is O(n) too: the cap only bounds memory and run time (20 000
/// DOFs, a few MB per matrix, about 0.2 ms per step).
pub const MAX_ELEMENTS: usize = 10_000;

/// The one rule for an element count (every entry point uses it): `1..=`[`MAX_ELEMENTS`];
/// `source` and `field` name where the count came from.
pub fn check_elements(
    source: &str,
    field: &str,
    elements: usize,
) -> Result<usize, crate::InputError> {
    if (1..=MAX_ELEMENTS).contains(&elements) {
        Ok(elements)
    } else {
        Err(crate::InputError::invalid(
            source,
            field,
            elements,
            format!("the number of elements must be between 1 and {MAX_ELEMENTS}"),
        ))
    }
}

/// Modes [`DampedBoom::new`] solves (the report's table and any Rayleigh fit up to mode 24);
/// [`DampedBoom::with_modes`] solves what its caller reads.
pub const LARGE_MESH_MODES: usize = 24;

/// The FE boom with its damping.
#[derive(Debug, Clone)]
pub struct DampedBoom {
    /// K, M and the rigid inertia load.
    pub beam: ClampedBeam,
    /// The mesh's lowest modes (as many as asked for and the Rayleigh fit's, or all of them
    /// under modal damping).
    pub modes: BeamModes,
    /// The damping model used.
    pub damping_model: DampingModel,
    /// Rayleigh coefficients (Rayleigh model only).
    pub rayleigh: Option<Rayleigh>,
    /// The damping matrix C.
    pub damping: SymmetricProfile,
    /// Resulting damping ratio of every solved FE mode, ascending frequency.
    pub mode_damping_ratios: Vec<f64>,
}

/// A mode's frequency and damping ratio, as reported.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ModeDamping {
    /// Index from 1.
    pub index: usize,
    /// FE natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
}

impl DampedBoom {
    /// Assembles the mesh, solves its lowest [`LARGE_MESH_MODES`] modes and builds `C` for
    /// `damping_ratio` (the model's).
    pub fn new(
        mesh: BeamMesh,
        damping_model: DampingModel,
        damping_ratio: f64,
    ) -> Result<Self, Error> {
        Self::with_modes(mesh, damping_model, damping_ratio, LARGE_MESH_MODES, 0.0)
    }

    /// As [`DampedBoom::new`], solving at least `count` modes, the Rayleigh fit's two and at
    /// least one above `cover_angular_frequency` (rad/s; a step guard's or a modal path's
    /// band), or every mode under modal damping (dense). A run asks for the modes it reports
    /// and retains: 24 by default cost a 400-element run 1.4 ms more of Lanczos (issue 14).
    pub fn with_modes(
        mesh: BeamMesh,
        damping_model: DampingModel,
        damping_ratio: f64,
        count: usize,
        cover_angular_frequency: f64,
    ) -> Result<Self, Error> {
        check_elements(crate::error::REQUEST, "elements", mesh.elements)?;
        let beam = mesh.assemble();
        let modes = match damping_model {
            DampingModel::Modal if beam.mass.order() <= DENSE_MODAL_MAX_DOFS => beam_modes(&beam)?,
            _ => beam_modes_covering(
                &beam,
                count.max(damping_model.highest_fitting_mode()),
                cover_angular_frequency,
            )?,
        };
        let w = &modes.basis.angular_frequency;
        if matches!(damping_model, DampingModel::Modal) && w.len() < beam.mass.order() {
            return Err(crate::InputError::invalid(
                crate::error::REQUEST,
                "damping",
                "modal",
                format!(
                    "modal damping needs every mode: at most {} elements (use Rayleigh)",
                    DENSE_MODAL_MAX_DOFS / 2
                ),
            )
            .into());
        }
        damping_model.validate(w.len())?;
        let (rayleigh, damping, ratios) = match damping_model {
            DampingModel::Rayleigh {
                first_mode,
                second_mode,
            } => {
                let r = Rayleigh::fit(
                    w[first_mode - 1],
                    damping_ratio,
                    w[second_mode - 1],
                    damping_ratio,
                );
                let c = r.matrix(&beam.mass, &beam.stiffness);
                let ratios = w.iter().map(|&wi| r.ratio_at(wi)).collect();
                (Some(r), c, ratios)
            }
            DampingModel::Modal => {
                let ratios = vec![damping_ratio; w.len()];
                let c = modal_damping_matrix(&beam.mass, &modes.basis, &ratios);
                (None, c, ratios)
            }
        };
        if ratios.iter().any(|z: &f64| !z.is_finite() || *z < 0.0) {
            return Err(NumericalError::NoConvergence {
                what: "damping fit".into(),
                detail: "a mode's damping ratio is negative or not finite".into(),
            }
            .into());
        }
        Ok(Self {
            beam,
            modes,
            damping_model,
            rayleigh,
            damping,
            mode_damping_ratios: ratios,
        })
    }

    /// The first `count` modes with their ratios.
    pub fn mode_damping(&self, count: usize) -> Vec<ModeDamping> {
        self.modes
            .modes
            .iter()
            .zip(&self.mode_damping_ratios)
            .take(count)
            .map(|(m, &z)| ModeDamping {
                index: m.index,
                frequency_hz: m.frequency_hz(),
                damping_ratio: z,
            })
            .collect()
    }
}
