//! The table of `boomdyn sweep`, `sweep.csv`: one row per case, the case's parameters then
//! its metrics, SI (speed in km/h; the unit ends each column's name), written by the `csv`
//! crate (a section name holding a comma, a quote or a line break is quoted), numbers in the
//! tables' shortest round-trip form ([`write_number`]). Each method has its columns:
//! [`COLUMNS`] (closed form), [`FE_COLUMNS`] (the same and `elements`), [`DRIVE_COLUMNS`].
//!
//! The sweep fills the neutral rows [`BoomRow`] and [`DriveRow`] from its cases and the
//! metrics its runners computed ([`CaseMetrics`], [`DriveMetrics`]); this file alone decides
//! the columns, their order and the numbers' spelling.

use super::write_number;
use crate::metrics::Extrema;

/// The metrics a closed-form or FE sweep row reports for one case (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseMetrics {
    /// Absolute tip displacement y2 + w(L), m.
    pub tip_abs: Extrema,
    /// Tip deflection relative to the root w(L), m (only its extreme values are reported).
    pub tip_rel: Extrema,
    /// Dominant period of the absolute tip motion, s.
    pub period_s: Option<f64>,
    /// Settling time of the absolute tip (5 % band), s.
    pub settling_time_s: Option<f64>,
}

/// The wheels in row order (the names of `summary.json`'s `wheels`).
pub const WHEELS: [&str; 4] = ["front_left", "front_right", "rear_left", "rear_right"];

/// One wheel's row cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelMetrics {
    /// Peak total tyre force, N.
    pub peak_force_n: f64,
    /// Time without road contact (force zero), s.
    pub airborne_s: f64,
}

/// What a drive row reports for one case (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveMetrics {
    /// Left tip, absolute vertical displacement from static equilibrium: `[max, min]`, m.
    pub tip_left_m: [f64; 2],
    /// Right tip, the same, m.
    pub tip_right_m: [f64; 2],
    /// Chassis roll `[max, min]`, rad (positive raises the left side).
    pub roll_rad: [f64; 2],
    /// The wheels in [`WHEELS`] order.
    pub wheels: [WheelMetrics; 4],
}

/// The case cells every row starts with: its index, its section's name and the swept model
/// parameters (SI, speed in km/h).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowCase<'a> {
    /// Case index in the sweep's product.
    pub index: u64,
    /// Cross-section name.
    pub section: &'a str,
    /// Forward speed, km/h.
    pub speed_kmh: f64,
    /// Boom length, m.
    pub length_m: f64,
    /// Cross-section area, m^2.
    pub area_m2: f64,
    /// Second moment of area, m^4.
    pub second_moment_of_area_m4: f64,
    /// Suspension fixed-end mass m2, kg.
    pub fixed_end_mass_kg: f64,
    /// Suspension stiffness k2, N/m.
    pub suspension_stiffness_n_per_m: f64,
    /// Suspension damping c2, N s/m.
    pub suspension_damping_n_s_per_m: f64,
}

/// A closed-form ([`COLUMNS`]) or FE ([`FE_COLUMNS`], with `elements`) row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoomRow<'a> {
    /// The case cells.
    pub case: RowCase<'a>,
    /// Pulse force amplitude, N.
    pub pulse_force_n: f64,
    /// Elements per boom (FE rows only).
    pub elements: Option<usize>,
    /// The metrics.
    pub metrics: &'a CaseMetrics,
}

/// A drive row ([`DRIVE_COLUMNS`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveRow<'a> {
    /// The case cells.
    pub case: RowCase<'a>,
    /// Elements per boom.
    pub elements: usize,
    /// Modes per boom, `None` for full FE (an empty cell).
    pub boom_modes: Option<usize>,
    /// The road cells `terrain, block_side, iso_class, seed` (empty where they do not apply).
    pub road: &'a [String; 4],
    /// The contact model's name.
    pub contact: &'a str,
    /// The coupling's name.
    pub coupling: &'a str,
    /// The roll suspension's name.
    pub roll_suspension: &'a str,
    /// The metrics.
    pub metrics: &'a DriveMetrics,
}

/// The first cells of every row: the case, its section and the speed.
const CASE_COLUMNS: [&str; 3] = ["case", "section", "speed_kmh"];

/// The swept model parameters, in the order [`RowCase`] lists them after the speed.
const PARAMETER_COLUMNS: [&str; 6] = [
    "length_m",
    "area_m2",
    "second_moment_of_area_m4",
    "fixed_end_mass_kg",
    "suspension_stiffness_n_per_m",
    "suspension_damping_n_s_per_m",
];

/// The metrics of a closed-form or FE row ([`CaseMetrics`]).
const BOOM_METRIC_COLUMNS: [&str; 8] = [
    "tip_abs_max_m",
    "tip_abs_t_max_s",
    "tip_abs_min_m",
    "tip_abs_t_min_s",
    "tip_rel_max_m",
    "tip_rel_min_m",
    "period_s",
    "settling_time_s",
];

/// The columns of `sweep.csv` for the closed form, in order.
pub const COLUMNS: [&str; 18] = join(&[
    &CASE_COLUMNS,
    &["pulse_force_n"],
    &PARAMETER_COLUMNS,
    &BOOM_METRIC_COLUMNS,
]);

/// The columns for `fe` and `fe-modal`: [`COLUMNS`] with `elements` (per boom) after the
/// suspension damping.
pub const FE_COLUMNS: [&str; 19] = join(&[
    &CASE_COLUMNS,
    &["pulse_force_n"],
    &PARAMETER_COLUMNS,
    &["elements"],
    &BOOM_METRIC_COLUMNS,
]);

/// The columns for `drive`: the case (the model's swept parameters, elements and modes per
/// boom, `boom_modes` empty for full FE; the road: `terrain` is `block`, `iso8608` or
/// `iso8608-correlated`, with `block_side` for the block, `iso_class` and `seed` for a
/// profile, empty otherwise; contact, coupling, roll suspension), then the summary of
/// `boomdyn drive`: each absolute tip's extremes (vertical displacement from static
/// equilibrium), the chassis roll's (positive raises the left side), each wheel's peak tyre
/// force and the time it spent off the road.
pub const DRIVE_COLUMNS: [&str; 32] = join(&[
    &CASE_COLUMNS,
    &PARAMETER_COLUMNS,
    &[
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
    ],
]);

/// The column groups `parts` one after the other; `N` must be their total length (checked
/// when the constant is evaluated, at compile time).
const fn join<const N: usize>(parts: &[&[&'static str]]) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut p, mut j) = (0, 0);
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            out[j] = parts[p][i];
            i += 1;
            j += 1;
        }
        p += 1;
    }
    assert!(
        j == N,
        "the column groups do not add up to the table's width"
    );
    out
}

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

/// Writes one count cell (`None`: an empty cell); `cell` is a scratch string.
fn count_cell<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    n: Option<u64>,
    cell: &mut String,
) -> csv::Result<()> {
    use std::fmt::Write as _;
    cell.clear();
    if let Some(n) = n {
        write!(cell, "{n}").expect("writing to a String");
    }
    w.write_field(cell.as_bytes())
}

/// Writes one number cell (`None`: an empty cell); `cell` is a scratch string.
fn number_cell<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    x: Option<f64>,
    cell: &mut String,
) -> csv::Result<()> {
    cell.clear();
    if let Some(x) = x {
        write_number(x, cell);
    }
    w.write_field(cell.as_bytes())
}

/// Writes the case cells: index, section, speed, the pulse force (boom rows only), then the
/// swept model parameters.
fn write_case_cells<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    c: &RowCase,
    pulse_force_n: Option<f64>,
    cell: &mut String,
) -> csv::Result<()> {
    count_cell(w, Some(c.index), cell)?;
    w.write_field(c.section)?;
    number_cell(w, Some(c.speed_kmh), cell)?;
    if let Some(f) = pulse_force_n {
        number_cell(w, Some(f), cell)?;
    }
    for x in [
        c.length_m,
        c.area_m2,
        c.second_moment_of_area_m4,
        c.fixed_end_mass_kg,
        c.suspension_stiffness_n_per_m,
        c.suspension_damping_n_s_per_m,
    ] {
        number_cell(w, Some(x), cell)?;
    }
    Ok(())
}

/// Appends one closed-form or FE row to `w`; `cell` is a scratch string.
pub fn write_boom_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    row: &BoomRow,
    cell: &mut String,
) -> csv::Result<()> {
    write_case_cells(w, &row.case, Some(row.pulse_force_n), cell)?;
    if let Some(n) = row.elements {
        count_cell(w, Some(n as u64), cell)?;
    }
    let m = row.metrics;
    for x in [
        m.tip_abs.max,
        m.tip_abs.t_max,
        m.tip_abs.min,
        m.tip_abs.t_min,
        m.tip_rel.max,
        m.tip_rel.min,
    ] {
        number_cell(w, Some(x), cell)?;
    }
    number_cell(w, m.period_s, cell)?;
    number_cell(w, m.settling_time_s, cell)?;
    w.write_record(None::<&[u8]>)
}

/// Appends one drive row to `w`; `cell` is a scratch string.
pub fn write_drive_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    row: &DriveRow,
    cell: &mut String,
) -> csv::Result<()> {
    write_case_cells(w, &row.case, None, cell)?;
    count_cell(w, Some(row.elements as u64), cell)?;
    count_cell(w, row.boom_modes.map(|n| n as u64), cell)?;
    for r in row.road {
        w.write_field(r)?;
    }
    w.write_field(row.contact)?;
    w.write_field(row.coupling)?;
    w.write_field(row.roll_suspension)?;
    let m = row.metrics;
    for x in m.tip_left_m.iter().chain(&m.tip_right_m).chain(&m.roll_rad) {
        number_cell(w, Some(*x), cell)?;
    }
    for wheel in &m.wheels {
        number_cell(w, Some(wheel.peak_force_n), cell)?;
        number_cell(w, Some(wheel.airborne_s), cell)?;
    }
    w.write_record(None::<&[u8]>)
}
