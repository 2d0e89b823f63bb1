//! The library entry point: nozzle motion and settings in, deposit grid and figures out.
//!
//! Steps: check the settings and the motion; at rest (the first sample) every nozzle must be
//! above the ground; find contacts with the ground over the record; size the grid so every
//! footprint lies inside it (the highest height reached sets the widest footprint), its
//! lateral cell edges on the treated zone's edges; lay the deposit; take the figures over the
//! treated area. The applied volume `N q T_treated` and the field integral are both returned:
//! they agree to rounding (the grid conserves the spray).

use super::field::{lay_deposit, DepositField};
use super::ground::{find_ground_contacts, GroundContact};
use super::metrics::{deposit_metrics, DepositMetrics};
use super::motion::NozzleMotion;
use super::settings::{DepositSettings, SETTINGS_SOURCE};
use super::tilt::{tilt_angles, tilted_support};
use super::treated::{treated_nozzles, TreatedArea};
use crate::error::{Error, InputError};

/// Largest number of grid cells accepted (8 bytes each: 400 MB).
pub const MAX_CELLS: usize = 50_000_000;

/// A computed deposit.
#[derive(Debug, Clone)]
pub struct Deposit {
    /// The grid.
    pub field: DepositField,
    /// Where the figures are taken.
    pub treated: TreatedArea,
    /// Lateral cells of the treated zone, `[from, to)`.
    pub treated_cols: (usize, usize),
    /// The figures.
    pub metrics: DepositMetrics,
    /// Nozzles touching the ground.
    pub ground_contacts: Vec<GroundContact>,
    /// Nominal dose `q / (v s)`, L/m^2.
    pub nominal_dose_l_per_m2: f64,
    /// `N q T_treated`, L.
    pub applied_l: f64,
    /// Field integral of the grid, L.
    pub deposited_l: f64,
    /// Number of nozzles.
    pub nozzles: usize,
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// Lowest and highest nozzle height over the record, m.
    pub height_range_m: (f64, f64),
    /// First and last nozzle position, m.
    pub nozzle_span_m: (f64, f64),
}

/// Computes the deposit of `motion` under `settings`.
pub fn compute_deposit(
    motion: &NozzleMotion,
    settings: &DepositSettings,
) -> Result<Deposit, Error> {
    settings.validate()?;
    let s = settings.nozzle_spacing_m;
    motion.validate(s)?;
    let h0 = settings.rest_height_m;
    let y = &motion.lateral_positions_m;
    for (n, d) in motion.displacement_m.iter().enumerate() {
        if h0 + d[0] <= 0.0 {
            return Err(InputError::invalid(
                &motion.source,
                format!("y={:.3}", y[n]),
                h0 + d[0],
                "the nozzle is at or below the ground at rest (first sample): rest height + \
                 displacement must be > 0 m",
            )
            .into());
        }
    }
    let pattern = settings.fan_pattern();
    let (lo, hi) = pattern.support();
    let (a, b) = treated_nozzles(&motion.source, y, s, (lo * h0, hi * h0))?;
    // with the fans tilted, the widest footprint over the record sets the grid
    let (reach_lo, reach_hi) = if settings.fan_tilt {
        tilted_reach(motion, h0, (lo, hi))?
    } else {
        (lo, hi)
    };
    let ground_contacts = find_ground_contacts(y, &motion.time_s, &motion.displacement_m, h0);

    let (mut h_min, mut h_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for d in &motion.displacement_m {
        for &v in d {
            h_min = h_min.min(h0 + v);
            h_max = h_max.max(h0 + v);
        }
    }
    let dx = settings.grid_m;
    let dy = settings.lateral_cell_m();
    let v = motion.speed_m_s;
    // a product within 1e-9 of a whole row count is that count
    let rows = (v * motion.duration_s() / dx + 1e-9).floor() as usize;
    if rows == 0 {
        return Err(InputError::invalid(
            SETTINGS_SOURCE,
            "grid_m",
            dx,
            format!(
                "the record covers {:.4} m of travel: less than one grid row",
                v * motion.duration_s()
            ),
        )
        .into());
    }
    // lateral cell edges on the treated zone's edges; one spare cell beyond each footprint
    let zone_from = y[a] - 0.5 * s;
    let zone_to = y[b] + 0.5 * s;
    let reach = h_max.max(0.0);
    // the grid holds every footprint and the whole treated zone
    let left = (y[0] + (reach_lo * reach).min(0.0)).min(zone_from);
    let right = (y[y.len() - 1] + (reach_hi * reach).max(0.0)).max(zone_to);
    let cells_left = ((zone_from - left) / dy).ceil().max(0.0) as usize + 1;
    let y0 = zone_from - cells_left as f64 * dy;
    let cols = ((right - y0) / dy).ceil() as usize + 1;
    let zone_cells = ((zone_to - zone_from) / dy).round() as usize;
    if rows.saturating_mul(cols) > MAX_CELLS {
        return Err(InputError::invalid(
            SETTINGS_SOURCE,
            "grid_m",
            dx,
            format!("{rows} x {cols} cells exceed the limit of {MAX_CELLS}: choose a coarser grid"),
        )
        .into());
    }
    let flow = settings.flow_l_per_s();
    let field = lay_deposit(
        motion,
        &pattern,
        h0,
        flow,
        dx,
        rows,
        y0,
        dy,
        cols,
        settings.fan_tilt,
    );
    let nominal = flow / (v * s);
    let treated_cols = (cells_left, cells_left + zone_cells);
    let metrics = deposit_metrics(&field, treated_cols, nominal)?;
    let treated = TreatedArea {
        first_nozzle: a,
        last_nozzle: b,
        lateral_from_m: zone_from,
        lateral_to_m: zone_to,
        rows,
        length_m: rows as f64 * dx,
        time_s: rows as f64 * dx / v,
    };
    Ok(Deposit {
        applied_l: y.len() as f64 * flow * treated.time_s,
        deposited_l: field.total_l(),
        field,
        treated,
        treated_cols,
        metrics,
        ground_contacts,
        nominal_dose_l_per_m2: nominal,
        nozzles: y.len(),
        speed_m_s: v,
        height_range_m: (h_min, h_max),
        nozzle_span_m: (y[0], y[y.len() - 1]),
    })
}

/// The footprint `[lo, hi]` (in `u / h`) covering every tilted fan of the record, or the error
/// naming the nozzle and time where a fan tilts too near the horizon.
fn tilted_reach(motion: &NozzleMotion, h0: f64, support: (f64, f64)) -> Result<(f64, f64), Error> {
    let y = &motion.lateral_positions_m;
    let mut heights = vec![0.0; y.len()];
    let mut alpha = vec![0.0; y.len()];
    let (mut lo, mut hi) = support;
    for (k, &t) in motion.time_s.iter().enumerate() {
        for (h, d) in heights.iter_mut().zip(&motion.displacement_m) {
            *h = h0 + d[k];
        }
        tilt_angles(y, &heights, &mut alpha);
        for (n, &a) in alpha.iter().enumerate() {
            let Some((l, r)) = tilted_support(support, a) else {
                return Err(InputError::invalid(
                    &motion.source,
                    format!("y={:.3}", y[n]),
                    format!("{:.3} deg at t = {t} s", a.to_degrees()),
                    "with --fan-tilt a fan tilted this far sprays within 5 deg of the horizon",
                )
                .into());
            };
            lo = lo.min(l);
            hi = hi.max(r);
        }
    }
    Ok((lo, hi))
}
