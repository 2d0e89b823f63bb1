//! One sweep row from a case and its outcome: the sweep fills the neutral row of
//! [`crate::output`] (`BoomRow`, `DriveRow`), which decides the columns of `sweep.csv` and
//! writes them.

use super::drive_axes::{contact_name, coupling_name, road_cells, roll_name};
use super::method::CaseOutcome;
use super::spec::Case;
use crate::output::{write_boom_row, write_drive_row, BoomRow, CaseMetrics, DriveRow, RowCase};

/// The case cells of `case`.
fn row_case(case: &Case) -> RowCase<'_> {
    let model = &case.model;
    RowCase {
        index: case.index,
        section: &case.section,
        speed_kmh: case.speed.km_h(),
        length_m: model.boom.length,
        area_m2: model.boom.section.area,
        second_moment_of_area_m4: model.boom.section.second_moment_of_area,
        fixed_end_mass_kg: model.suspension.fixed_end_mass,
        suspension_stiffness_n_per_m: model.suspension.stiffness,
        suspension_damping_n_s_per_m: model.suspension.damping,
    }
}

/// Appends one row for `case` and its outcome to `w`; `cell` is a scratch string.
pub fn write_outcome<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    outcome: &CaseOutcome,
    cell: &mut String,
) -> csv::Result<()> {
    match outcome {
        CaseOutcome::Boom(m, elements) => write_boom(w, case, m, *elements, cell),
        CaseOutcome::Drive(d) => {
            let road = road_cells(&case.drive.road);
            let row = DriveRow {
                case: row_case(case),
                elements: case
                    .elements
                    .unwrap_or(crate::multibody::LayoutOptions::default().elements),
                boom_modes: case.drive.boom_modes,
                road: &road,
                contact: contact_name(case.drive.contact),
                coupling: coupling_name(case.drive.coupling),
                roll_suspension: roll_name(case.drive.roll_locked),
                metrics: d,
            };
            write_drive_row(w, &row, cell)
        }
    }
}

/// Appends one closed-form row (`COLUMNS`) for `case` and its metrics to `w`; `cell` is a
/// scratch string.
pub fn write_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    m: &CaseMetrics,
    cell: &mut String,
) -> csv::Result<()> {
    write_boom(w, case, m, None, cell)
}

fn write_boom<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    m: &CaseMetrics,
    elements: Option<usize>,
    cell: &mut String,
) -> csv::Result<()> {
    let row = BoomRow {
        case: row_case(case),
        pulse_force_n: case.pulse_force,
        elements,
        metrics: m,
    };
    write_boom_row(w, &row, cell)
}
