//! FE frequencies beside the closed-form ones (what `boomdyn modes` prints).

use serde::Serialize;

use super::element::MassKind;
use super::mesh::BeamMesh;
use super::modal::beam_modes_up_to;
use crate::closed_form::cantilever_modes;
use crate::error::{Error, InputError};
use crate::model::Model;

/// One row: mode index, both frequencies and the FE's relative error.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FrequencyRow {
    /// Mode index from 1.
    pub index: usize,
    /// Closed-form frequency, Hz.
    pub closed_form_hz: f64,
    /// FE frequency, Hz.
    pub fe_hz: f64,
    /// `(fe - closed form) / closed form`.
    pub rel_error: f64,
}

/// The table, as `{"modes": [...]}`.
#[derive(Debug, Clone, Serialize)]
pub struct FrequencyTable {
    /// Rows, ascending.
    pub modes: Vec<FrequencyRow>,
}

/// The first `count` modes of the model's boom with `elements` elements.
pub fn frequency_table(
    model: &Model,
    elements: usize,
    mass_kind: MassKind,
    count: usize,
) -> Result<FrequencyTable, Error> {
    super::boom::check_elements(crate::error::REQUEST, "elements", elements)?;
    let max = (2 * elements).min(crate::model::MAX_MODES);
    if count < 1 || count > max {
        return Err(InputError::invalid(
            crate::error::REQUEST,
            "count",
            count,
            format!(
                "must be between 1 and {max} ({elements} elements have {} modes)",
                2 * elements
            ),
        )
        .into());
    }
    let mesh = BeamMesh {
        length: model.boom.length,
        elements,
        section: model.boom.section,
        mass_kind,
    };
    let fe = beam_modes_up_to(&mesh.assemble(), count)?;
    let cf = cantilever_modes(&model.boom.section, model.boom.length, count, 0.0)?;
    Ok(FrequencyTable {
        modes: cf
            .iter()
            .zip(&fe.modes)
            .map(|(c, f)| FrequencyRow {
                index: c.index,
                closed_form_hz: c.frequency_hz(),
                fe_hz: f.frequency_hz(),
                rel_error: (f.angular_frequency - c.angular_frequency) / c.angular_frequency,
            })
            .collect(),
    })
}
