//! One sweep row: the case's parameters then its metrics, SI (speed in km/h; the unit ends
//! each column's name), written by the `csv` crate (a section name holding a comma, a quote or
//! a line break is quoted), numbers in the tables' shortest round-trip form
//! ([`crate::output::write_number`]). Each method has its columns: [`COLUMNS`] (closed form),
//! [`FE_COLUMNS`] (the same and `elements`), [`DRIVE_COLUMNS`].

use super::drive::{DriveMetrics, WHEELS};
use super::drive_axes::{contact_name, coupling_name, road_cells, roll_name};
use super::method::{CaseMetrics, CaseOutcome};
use super::spec::Case;

/// The columns of `sweep.csv` for the closed form, in order.
pub const COLUMNS: [&str; 18] = [
    "case",
    "section",
    "speed_kmh",
    "pulse_force_n",
    "length_m",
    "area_m2",
    "second_moment_of_area_m4",
    "fixed_end_mass_kg",
    "suspension_stiffness_n_per_m",
    "suspension_damping_n_s_per_m",
    "tip_abs_max_m",
    "tip_abs_t_max_s",
    "tip_abs_min_m",
    "tip_abs_t_min_s",
    "tip_rel_max_m",
    "tip_rel_min_m",
    "period_s",
    "settling_time_s",
];

/// The columns for `fe` and `fe-modal`: [`COLUMNS`] with `elements` (per boom) after the
/// suspension damping.
pub const FE_COLUMNS: [&str; 19] = [
    "case",
    "section",
    "speed_kmh",
    "pulse_force_n",
    "length_m",
    "area_m2",
    "second_moment_of_area_m4",
    "fixed_end_mass_kg",
    "suspension_stiffness_n_per_m",
    "suspension_damping_n_s_per_m",
    "elements",
    "tip_abs_max_m",
    "tip_abs_t_max_s",
    "tip_abs_min_m",
    "tip_abs_t_min_s",
    "tip_rel_max_m",
    "tip_rel_min_m",
    "period_s",
    "settling_time_s",
];

/// The columns for `drive`: the case (the model's swept parameters, elements and modes per
/// boom, `boom_modes` empty for full FE; the road: `terrain` is `block`, `iso8608` or
/// `iso8608-correlated`, with `block_side` for the block, `iso_class` and `seed` for a
/// profile, empty otherwise; contact, coupling, roll suspension), then the summary of
/// `boomdyn drive`: each absolute tip's extremes (vertical displacement from static
/// equilibrium), the chassis roll's (positive raises the left side), each wheel's peak tyre
/// force and the time it spent off the road.
pub const DRIVE_COLUMNS: [&str; 32] = [
    "case",
    "section",
    "speed_kmh",
    "length_m",
    "area_m2",
    "second_moment_of_area_m4",
    "fixed_end_mass_kg",
    "suspension_stiffness_n_per_m",
    "suspension_damping_n_s_per_m",
    "elements",
    "boom_modes",
    "terrain",
    "block_side",
    "iso_class",
    "seed",
    "contact",
    "coupling",
    "roll_suspension",
    "tip_left_abs_max_m",
    "tip_left_abs_min_m",
    "tip_right_abs_max_m",
    "tip_right_abs_min_m",
    "roll_max_rad",
    "roll_min_rad",
    "front_left_peak_force_n",
    "front_left_airborne_s",
    "front_right_peak_force_n",
    "front_right_airborne_s",
    "rear_left_peak_force_n",
    "rear_left_airborne_s",
    "rear_right_peak_force_n",
    "rear_right_airborne_s",
];

/// The columns of a method, by the name its spec records (`method = NAME`).
pub fn columns_of(method: &str) -> Option<&'static [&'static str]> {
    match method {
        "closed-form" => Some(&COLUMNS),
        "fe" | "fe-modal" => Some(&FE_COLUMNS),
        "drive" => Some(&DRIVE_COLUMNS),
        _ => None,
    }
}

/// The header line of `columns`.
pub fn header_of(columns: &[&str]) -> Vec<u8> {
    let mut w = csv_writer(Vec::new());
    w.write_record(columns).expect("writing to memory");
    w.into_inner().expect("writing to memory")
}

/// A CSV writer with the sweep's dialect (comma, `\n`, quotes only where needed).
pub fn csv_writer<W: std::io::Write>(w: W) -> csv::Writer<W> {
    csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .quote_style(csv::QuoteStyle::Necessary)
        .from_writer(w)
}

/// The closed form's header line.
pub fn header() -> Vec<u8> {
    header_of(&COLUMNS)
}

/// Appends one row for `case` and its outcome to `w`; `cell` is a scratch string.
pub fn write_outcome<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    outcome: &CaseOutcome,
    cell: &mut String,
) -> csv::Result<()> {
    match outcome {
        CaseOutcome::Boom(m, elements) => write_boom_row(w, case, m, *elements, cell),
        CaseOutcome::Drive(d) => write_drive_row(w, case, d, cell),
    }
}

/// Appends one closed-form row ([`COLUMNS`]) for `case` and its metrics to `w`; `cell` is a
/// scratch string.
pub fn write_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    m: &CaseMetrics,
    cell: &mut String,
) -> csv::Result<()> {
    write_boom_row(w, case, m, None, cell)
}

fn write_drive_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    d: &DriveMetrics,
    cell: &mut String,
) -> csv::Result<()> {
    let mut num = |w: &mut csv::Writer<W>, x: f64| {
        cell.clear();
        crate::output::write_number(x, cell);
        w.write_field(cell.as_bytes())
    };
    w.write_field(case.index.to_string())?;
    w.write_field(&case.section)?;
    let model = &case.model;
    for x in [
        case.speed.km_h(),
        model.boom.length,
        model.boom.section.area,
        model.boom.section.second_moment_of_area,
        model.suspension.fixed_end_mass,
        model.suspension.stiffness,
        model.suspension.damping,
    ] {
        num(w, x)?;
    }
    let elements = case
        .elements
        .unwrap_or(crate::multibody::LayoutOptions::default().elements);
    w.write_field(elements.to_string())?;
    w.write_field(
        case.drive
            .boom_modes
            .map_or(String::new(), |n| n.to_string()),
    )?;
    for c in road_cells(&case.drive.road) {
        w.write_field(c)?;
    }
    w.write_field(contact_name(case.drive.contact))?;
    w.write_field(coupling_name(case.drive.coupling))?;
    w.write_field(roll_name(case.drive.roll_locked))?;
    for x in d.tip_left_m.iter().chain(&d.tip_right_m).chain(&d.roll_rad) {
        num(w, *x)?;
    }
    debug_assert_eq!(d.wheels.len(), WHEELS.len());
    for wheel in &d.wheels {
        num(w, wheel.peak_force_n)?;
        num(w, wheel.airborne_s)?;
    }
    w.write_record(None::<&[u8]>)
}

fn write_boom_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    m: &CaseMetrics,
    elements: Option<usize>,
    cell: &mut String,
) -> csv::Result<()> {
    let mut num = |w: &mut csv::Writer<W>, x: Option<f64>| {
        cell.clear();
        if let Some(x) = x {
            crate::output::write_number(x, cell);
        }
        w.write_field(cell.as_bytes())
    };
    w.write_field(case.index.to_string())?;
    w.write_field(&case.section)?;
    let model = &case.model;
    for x in [
        case.speed.km_h(),
        case.pulse_force,
        model.boom.length,
        model.boom.section.area,
        model.boom.section.second_moment_of_area,
        model.suspension.fixed_end_mass,
        model.suspension.stiffness,
        model.suspension.damping,
    ] {
        num(w, Some(x))?;
    }
    if let Some(n) = elements {
        w.write_field(n.to_string())?;
    }
    for x in [
        m.tip_abs.max,
        m.tip_abs.t_max,
        m.tip_abs.min,
        m.tip_abs.t_min,
        m.tip_rel.max,
        m.tip_rel.min,
    ] {
        num(w, Some(x))?;
    }
    num(w, m.period_s)?;
    num(w, m.settling_time_s)?;
    w.write_record(None::<&[u8]>)
}
