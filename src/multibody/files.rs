//! The files of `boomdyn drive --out DIR` (drive contract): `drive.csv`, `nozzles.csv` and
//! `summary.json`, rendered in memory so that nothing is written unless all of them are.

use std::fmt::Write as _;

use super::drive::DriveResult;

/// `drive.csv` columns, in order.
pub const DRIVE_COLUMNS: [&str; 14] = [
    "t",
    "heave",
    "pitch",
    "roll",
    "frame_z",
    "frame_roll",
    "tip_left_abs",
    "tip_right_abs",
    "tip_left_rel",
    "tip_right_rel",
    "force_front_left",
    "force_front_right",
    "force_rear_left",
    "force_rear_right",
];

/// `drive.csv`: one row per step (s, m, rad, N; displacements from static equilibrium).
pub fn drive_csv(r: &DriveResult) -> Vec<u8> {
    let mut s = DRIVE_COLUMNS.join(",");
    s.push('\n');
    for x in &r.samples {
        let v = [
            x.t,
            x.heave,
            x.pitch,
            x.roll,
            x.frame_z,
            x.frame_roll,
            x.tip_abs[0],
            x.tip_abs[1],
            x.tip_rel[0],
            x.tip_rel[1],
            x.wheel_force[0],
            x.wheel_force[1],
            x.wheel_force[2],
            x.wheel_force[3],
        ];
        let row: Vec<String> = v.iter().map(|v| format!("{v:.9e}")).collect();
        s += &row.join(",");
        s.push('\n');
    }
    s.into_bytes()
}

/// `nozzles.csv`: `t` then one column per nozzle, header `y=<m, 3 decimals>`, increasing y.
pub fn nozzles_csv(r: &DriveResult) -> Vec<u8> {
    let mut s = String::from("t");
    for y in &r.nozzle_y {
        let _ = write!(s, ",y={y:.3}");
    }
    s.push('\n');
    for (x, row) in r.samples.iter().zip(&r.nozzles) {
        let _ = write!(s, "{:.9e}", x.t);
        for v in row {
            let _ = write!(s, ",{v:.9e}");
        }
        s.push('\n');
    }
    s.into_bytes()
}

/// `summary.json`.
pub fn summary_json(r: &DriveResult) -> String {
    serde_json::to_string_pretty(&r.summary).expect("the summary serialises")
}

/// A few lines for the terminal.
pub fn summary_text(r: &DriveResult) -> String {
    let s = &r.summary;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "drive: {:.3} km/h, {}, {} contact, {} booms, dt {} s, {} s",
        s.speed_m_s / crate::model::KMH_TO_M_PER_S,
        s.terrain,
        s.contact,
        s.coupling,
        s.dt_s,
        s.duration_s
    );
    for (name, t) in [("left", &s.tips.left), ("right", &s.tips.right)] {
        let _ = writeln!(
            out,
            "tip {name:<5}  max {:+.4} m at {:.3} s, min {:+.4} m at {:.3} s",
            t.max, t.t_max, t.min, t.t_min
        );
    }
    let _ = writeln!(
        out,
        "roll       max {:+.5} rad, min {:+.5} rad",
        s.roll.max, s.roll.min
    );
    for (name, w) in &s.wheels {
        let _ = writeln!(
            out,
            "{name:<12} static {:.1} N, peak {:.1} N, airborne {:.3} s",
            w.static_load_n, w.peak_force_n, w.airborne_s
        );
    }
    out
}
