//! One sweep row: the case's parameters then its metrics, SI (speed in km/h), written by the
//! `csv` crate (a section name holding a comma, a quote or a line break is quoted), numbers in
//! the tables' shortest round-trip form ([`crate::output::write_number`]).

use super::method::CaseMetrics;
use super::spec::Case;

/// The columns of `sweep.csv`, in order.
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

/// A CSV writer with the sweep's dialect (comma, `\n`, quotes only where needed).
pub fn csv_writer<W: std::io::Write>(w: W) -> csv::Writer<W> {
    csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .quote_style(csv::QuoteStyle::Necessary)
        .from_writer(w)
}

/// The header line.
pub fn header() -> Vec<u8> {
    let mut w = csv_writer(Vec::new());
    w.write_record(COLUMNS).expect("writing to memory");
    w.into_inner().expect("writing to memory")
}

/// Appends one row for `case` and its metrics to `w`; `cell` is a scratch string.
pub fn write_row<W: std::io::Write>(
    w: &mut csv::Writer<W>,
    case: &Case,
    m: &CaseMetrics,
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
