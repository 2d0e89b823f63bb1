//! `summary.json` of `boomdyn deposit`: the figures, the nominal dose and units, the treated
//! span, the conservation check, ground contacts and the settings used.

use serde::Serialize;

use super::components::MotionComponent;
use super::compute::Deposit;
use super::ground::GroundContact;
use super::metrics::{Range, Spread};
use super::settings::{DepositSettings, SettingsEcho};

/// How the treated span is defined (echoed in the summary).
pub const TREATED_SPAN_DEFINITION: &str = "along the track: the whole rows every nozzle has \
passed during the record (x from 0 to v T, rounded down to whole rows); across: the swaths \
[y_n - s/2, y_n + s/2] of the nozzles whose swath is fully overlapped at rest (every lattice \
position whose rest footprint reaches it carries a nozzle)";

/// The nominal dose in two units.
#[derive(Debug, Clone, Serialize)]
pub struct NominalDose {
    /// `q / (v s)`, L/m^2.
    pub l_per_m2: f64,
    /// The same, L/ha.
    pub l_per_ha: f64,
}

/// The grid.
#[derive(Debug, Clone, Serialize)]
pub struct GridEcho {
    /// Row length along the track, m.
    pub dx_m: f64,
    /// Cell width across, m (the spacing over a whole number).
    pub dy_m: f64,
    /// Rows.
    pub rows: usize,
    /// Cells across.
    pub cols: usize,
    /// Lateral extent of the grid, m.
    pub y_from_m: f64,
    /// Lateral extent of the grid, m.
    pub y_to_m: f64,
}

/// The treated span.
#[derive(Debug, Clone, Serialize)]
pub struct TreatedEcho {
    /// The definition.
    pub definition: &'static str,
    /// Lateral zone start, m.
    pub lateral_from_m: f64,
    /// Lateral zone end, m.
    pub lateral_to_m: f64,
    /// Treated nozzle swaths.
    pub swaths: usize,
    /// Length along the track, m.
    pub length_m: f64,
    /// Time over the treated length, s.
    pub time_s: f64,
    /// Area, m^2.
    pub area_m2: f64,
}

/// Applied against deposited volume.
#[derive(Debug, Clone, Serialize)]
pub struct Conservation {
    /// Nozzle count x flow x treated time, L.
    pub applied_l: f64,
    /// Field integral of the grid, L.
    pub deposited_l: f64,
    /// `deposited / applied - 1`.
    pub relative_error: f64,
}

/// Units of the figures.
#[derive(Debug, Clone, Serialize)]
pub struct Units {
    /// Dose.
    pub dose: &'static str,
    /// CV.
    pub cv: &'static str,
    /// Dose ratio.
    pub dose_ratio: &'static str,
    /// Shares.
    pub shares: &'static str,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct DepositSummary {
    /// Where the nozzle motion came from.
    pub source: String,
    /// The part of the nozzle motion that sprayed: `full`, `heave`, `roll` or `elastic`.
    pub motion: &'static str,
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// Forward speed, km/h.
    pub speed_kmh: f64,
    /// Number of nozzles.
    pub nozzles: usize,
    /// First and last nozzle position, m.
    pub nozzle_span_m: [f64; 2],
    /// Lowest and highest nozzle height over the record, m.
    pub nozzle_height_range_m: [f64; 2],
    /// The settings used.
    pub settings: SettingsEcho,
    /// The grid.
    pub grid: GridEcho,
    /// The treated span.
    pub treated_span: TreatedEcho,
    /// Nominal dose.
    pub nominal_dose: NominalDose,
    /// Mean dose over the treated area, L/m^2.
    pub mean_dose_l_per_m2: f64,
    /// Units.
    pub units: Units,
    /// CV across the track per row.
    pub cv_across: Spread,
    /// CV along the track per lateral cell.
    pub cv_along: Spread,
    /// CV over the treated area.
    pub cv_field: f64,
    /// Local over nominal dose.
    pub dose_ratio: Range,
    /// Share of the treated area within +-10 % of nominal.
    pub within_10_percent: f64,
    /// Share of the treated area within +-25 % of nominal.
    pub within_25_percent: f64,
    /// Applied against deposited.
    pub conservation: Conservation,
    /// Nozzles touching the ground.
    pub ground_contacts: Vec<GroundContact>,
    /// Warnings (also printed on stderr).
    pub warnings: Vec<String>,
}

impl DepositSummary {
    /// The summary of a deposit computed under `settings` from `source`.
    pub fn new(
        source: &str,
        motion: MotionComponent,
        deposit: &Deposit,
        settings: &DepositSettings,
    ) -> Self {
        let d = deposit;
        let m = &d.metrics;
        let f = &d.field;
        let warnings = d
            .ground_contacts
            .iter()
            .map(|c| {
                format!(
                    "nozzle at y = {:.3} m touched the ground from t = {:.4} s to {:.4} s \
                     (lowest height {:.4} m): its spray is laid in the cell under it there",
                    c.nozzle_y_m, c.from_s, c.to_s, c.lowest_height_m
                )
            })
            .collect();
        Self {
            source: source.to_string(),
            motion: motion.name(),
            speed_m_s: d.speed_m_s,
            speed_kmh: d.speed_m_s * 3.6,
            nozzles: d.nozzles,
            nozzle_span_m: [d.nozzle_span_m.0, d.nozzle_span_m.1],
            nozzle_height_range_m: [d.height_range_m.0, d.height_range_m.1],
            settings: settings.echo(),
            grid: GridEcho {
                dx_m: f.dx_m,
                dy_m: f.dy_m,
                rows: f.rows,
                cols: f.cols,
                y_from_m: f.y0_m,
                y_to_m: f.y0_m + f.cols as f64 * f.dy_m,
            },
            treated_span: TreatedEcho {
                definition: TREATED_SPAN_DEFINITION,
                lateral_from_m: d.treated.lateral_from_m,
                lateral_to_m: d.treated.lateral_to_m,
                swaths: d.treated.last_nozzle + 1 - d.treated.first_nozzle,
                length_m: d.treated.length_m,
                time_s: d.treated.time_s,
                area_m2: d.treated.length_m * (d.treated.lateral_to_m - d.treated.lateral_from_m),
            },
            nominal_dose: NominalDose {
                l_per_m2: d.nominal_dose_l_per_m2,
                l_per_ha: d.nominal_dose_l_per_m2 * 1e4,
            },
            mean_dose_l_per_m2: m.mean_dose_l_per_m2,
            units: Units {
                dose: "L/m^2",
                cv: "dimensionless: population standard deviation / mean",
                dose_ratio: "local dose / nominal dose",
                shares: "fraction of the treated area, 0..1",
            },
            cv_across: m.cv_across,
            cv_along: m.cv_along,
            cv_field: m.cv_field,
            dose_ratio: m.dose_ratio,
            within_10_percent: m.within_10_percent,
            within_25_percent: m.within_25_percent,
            conservation: Conservation {
                applied_l: d.applied_l,
                deposited_l: d.deposited_l,
                relative_error: d.deposited_l / d.applied_l - 1.0,
            },
            ground_contacts: d.ground_contacts.clone(),
            warnings,
        }
    }
}
