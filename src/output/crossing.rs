//! The obstacle crossing's outputs: the `obstacle.csv` table (front axle) and the terminal
//! text of its summary ([`crate::chassis::CrossingSummary`]).

use std::fmt::Write;

use super::timeseries::Table;
use crate::chassis::{AxleSummary, Crossing, CrossingSummary};

/// The `obstacle.csv` table: `t, force_total, force_dynamic, axle_y` of the front axle.
pub fn crossing_table(crossing: &Crossing) -> Table {
    let mut t = Table::new();
    t.push("t", crossing.time.clone());
    t.push("force_total", crossing.front.force_total.clone());
    t.push("force_dynamic", crossing.front.force_dynamic.clone());
    t.push("axle_y", crossing.front.axle_y.clone());
    t
}

fn axle_lines(out: &mut String, label: &str, a: &AxleSummary) {
    let _ = writeln!(
        out,
        "  {label}: static {:.1} N; dynamic peak {:+.1} N at {:.3} s, min {:+.1} N at {:.3} s",
        a.static_load_n, a.peak_force_n, a.t_peak_s, a.min_force_n, a.t_min_s
    );
    let _ = writeln!(
        out,
        "    first lobe {:.3}..{:.3} s: peak {:+.1} N at {:.3} s, impulse {:.2} N s",
        a.first_lobe_start_s,
        a.first_lobe_end_s,
        a.first_lobe_peak_n,
        a.first_lobe_t_peak_s,
        a.impulse_n_s
    );
    let _ = writeln!(
        out,
        "    above 5 % of peak for {:.3} s; airborne {:.3} s; axle rise {:.4} m",
        a.duration_s, a.airborne_s, a.axle_rise_m
    );
}

/// Formats the crossing summary for a terminal.
pub fn format_crossing_text(s: &CrossingSummary) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "boomdyn obstacle: {} ({}) at {:.2} km/h, dt = {} s over {:.3} s",
        s.model, s.model_source, s.speed_kmh, s.dt_s, s.duration_s
    );
    let _ = writeln!(
        out,
        "  block {} x {} m, wheel radius {} m; contact of the rigid circle {}, paper's t0 {:.4} s",
        s.obstacle_height_m,
        s.obstacle_length_m,
        s.wheel_radius_m,
        s.geometric_contact_time_s
            .map_or_else(|| "n/a (no block)".into(), |t| format!("{t:.4} s")),
        s.paper_pulse_duration_s
    );
    axle_lines(&mut out, "front axle", &s.front);
    axle_lines(&mut out, "rear axle", &s.rear);
    out
}
