//! The spray deposit (`src/deposit/`, `boomdyn deposit`) against exact references.
//!
//! Laws tested: the grid conserves the spray (field integral = nozzles x flow x treated time);
//! a static boom's deposit is the periodic sum of its patterns, whose CV follows in closed form
//! (derived below); the pattern law `p(u; h) = f(u/h)/h` under a uniform height change; a
//! rigidly rolled boom's deposit equals the analytic sum of its tilted nozzles' patterns; the
//! grid converges; bad input exits 2 with no output; ground contacts are reported.

mod components;
mod fan_tilt;
mod in_process;

use std::path::Path;
use std::process::{Command, Output};

use boomdyn::deposit::{closed_form_motion, ClosedFormSource};
use boomdyn::deposit::{
    compute_deposit, nozzle_lattice, DepositSettings, NozzleMotion, PatternChoice,
};
use boomdyn::model::{load_model, KMH_TO_M_PER_S};

/// The conservation tolerance (cell averages telescope: rounding is ~1e-14).
const CONSERVATION_TOLERANCE: f64 = 1e-6;
/// A CV that is zero in exact arithmetic, computed from ~1000 cells of ~1e-2 L/m^2.
const CV_ROUNDING: f64 = 1e-12;
/// Roll test: the same cell integrals evaluated independently; the 1e-9.
const ROLL_TOLERANCE: f64 = 1e-9;

fn static_motion(
    positions: Vec<f64>,
    displacement_m: impl Fn(f64) -> f64,
    speed: f64,
    duration: f64,
) -> NozzleMotion {
    let time_s = vec![0.0, duration];
    let displacement_m = positions
        .iter()
        .map(|&y| vec![displacement_m(y); 2])
        .collect();
    NozzleMotion {
        source: "test".into(),
        lateral_positions_m: positions,
        time_s,
        displacement_m,
        speed_m_s: speed,
    }
}

fn closed_form(speed_kmh: f64, spacing: f64) -> NozzleMotion {
    let model = load_model(None).unwrap();
    let mut source = ClosedFormSource::defaults(&model);
    source.speed_m_s = speed_kmh * KMH_TO_M_PER_S;
    closed_form_motion(&model, &source, spacing).unwrap()
}

#[test]
fn conservation_field_integral_equals_flow_times_treated_time() {
    for (motion, pattern) in [
        (closed_form(8.0, 0.5), PatternChoice::Triangular),
        (closed_form(4.0, 0.5), PatternChoice::Elliptic),
    ] {
        let settings = DepositSettings {
            pattern,
            grid_m: 0.02,
            ..DepositSettings::default()
        };
        let d = compute_deposit(&motion, &settings).unwrap();
        let expected = 25.0 * settings.flow_l_per_s() * d.treated.time_s;
        assert!((d.applied_l / expected - 1.0).abs() < 1e-15);
        let rel = (d.field.total_l() / expected - 1.0).abs();
        assert!(rel < CONSERVATION_TOLERANCE, "relative error {rel:e}");
    }
}

#[test]
fn static_triangular_with_half_width_equal_to_spacing_has_zero_cv() {
    // h tan(theta/2) = s: theta = 2 atan(s / h) = 90 deg at s = h = 0.5 m
    let settings = DepositSettings {
        fan_angle_deg: 2.0 * (0.5f64 / 0.5).atan().to_degrees(),
        ..DepositSettings::default()
    };
    let d = compute_deposit(
        &static_motion(nozzle_lattice(0.5, 6.25), |_| 0.0, 2.0, 1.0),
        &settings,
    )
    .unwrap();
    let m = &d.metrics;
    assert!(m.cv_field < CV_ROUNDING, "cv_field {:e}", m.cv_field);
    assert!(m.cv_across.max < CV_ROUNDING && m.cv_along.max < CV_ROUNDING);
    assert!(
        (m.dose_ratio.min - 1.0).abs() < CV_ROUNDING
            && (m.dose_ratio.max - 1.0).abs() < CV_ROUNDING
    );
    assert_eq!(m.within_10_percent, 1.0);
}

/// Triangles of half-width `w = r s` (`1 <= r <= 3/2`) every `s`: with `s = 1`, `f(u) =
/// (1 - |u|/r)/r`, the sum `S(y)` over one period `[0, 1]` is symmetric about 1/2, and on
/// `[0, 1/2]` the nozzles at 0, 1 and (for `y < c = r - 1`) at -1 reach `y`:
///
/// - `y in [0, c]`:   `r S = 3 - (2 + y)/r`,
/// - `y in [c, 1/2]`: `r S = 2 - 1/r`.
///
/// The mean is 1, so the relative deviation is `d(y) = ((r - 1)(2 - r) - y)/r^2` on `[0, c]`
/// and `-(r - 1)^2/r^2` on `[c, 1/2]`, and
///
/// `CV^2 = 2 [ int_0^c d^2 + (1/2 - c) c^4/r^4 ] = (2/r^4) [ c^3 ((2 - r)^3 + c^3)/3 + (1/2 - c) c^4 ]`.
///
/// 110 deg at 0.5 m over 0.5 m: `r = tan 55 deg = 1.428148`, `c = 0.428148`: CV = 6.7082 %.
fn triangular_overlap_cv(r: f64) -> f64 {
    let c = r - 1.0;
    ((2.0 / r.powi(4))
        * (c.powi(3) * ((2.0 - r).powi(3) + c.powi(3)) / 3.0 + (0.5 - c) * c.powi(4)))
    .sqrt()
}

/// Cell averaging at 1 mm: cells holding a footprint end (2 per period; the peaks sit on cell
/// edges) average a kink, so the CV of the cells differs from the continuous CV by
/// `C (dy/s)^2`: (1e-3 / 0.5)^2 = 4e-6 times C of order 1 (measured 7.6e-6 relative).
const CELL_AVERAGE_CV_TOLERANCE: f64 = 1e-5;
/// Second order: halving the cell divides the error by 4; 3 leaves room for rounding.
const SECOND_ORDER_RATIO: f64 = 3.0;

#[test]
fn fan_110_deg_at_half_metre_gives_the_derived_cv() {
    let r = (55.0f64).to_radians().tan();
    let expected = triangular_overlap_cv(r);
    assert!((expected - 0.067082).abs() < 1e-6, "{expected}");
    let error_at = |grid_m: f64| {
        let settings = DepositSettings {
            grid_m,
            ..DepositSettings::default()
        };
        let d = compute_deposit(
            &static_motion(nozzle_lattice(0.5, 6.25), |_| 0.0, 1.0, 0.01),
            &settings,
        )
        .unwrap();
        assert!((d.metrics.cv_field / d.metrics.cv_across.mean - 1.0).abs() < 1e-9);
        (d.metrics.cv_across.mean / expected - 1.0).abs()
    };
    let (at_1mm, at_half_mm) = (error_at(0.001), error_at(0.0005));
    assert!(
        at_1mm < CELL_AVERAGE_CV_TOLERANCE,
        "relative error {at_1mm:e}"
    );
    assert!(
        at_half_mm < at_1mm / SECOND_ORDER_RATIO,
        "{at_half_mm:e} vs {at_1mm:e}"
    );
}

/// Cell averaging of the triangle's peak over `[-dy, dy]`: `(1 - dy/(2 a h)) / (a h)`; at
/// 1 mm the ratio of two heights departs from 1/1.1 by `dy/(2 a h) (1 - 1/1.1)` = 6.4e-5.
const AXIS_CELL_TOLERANCE: f64 = 1e-4;

#[test]
fn height_change_scales_each_pattern_by_the_law() {
    // 2 m apart: footprints (0.71 m, 0.79 m half-width) do not overlap
    let settings = DepositSettings {
        nozzle_spacing_m: 2.0,
        grid_m: 0.001,
        ..DepositSettings::default()
    };
    let a = boomdyn::deposit::FanPattern::half_width_of_fan(110.0);
    let axis_dose = |raise: f64| {
        let motion = static_motion(nozzle_lattice(2.0, 6.0), |_| raise, 1.0, 0.01);
        let d = compute_deposit(&motion, &settings).unwrap();
        let f = &d.field;
        // the nozzle at y = 0 sits on a cell edge: average the two cells beside it
        let j = ((0.0 - f.y0_m) / f.dy_m).round() as usize;
        let axis = 0.5 * (f.row(0)[j - 1] + f.row(0)[j]);
        let h = 0.5 + raise;
        let exact = settings.flow_l_per_s() / 1.0 * (1.0 - f.dy_m / (2.0 * a * h)) / (a * h);
        assert!((axis / exact - 1.0).abs() < 1e-9, "{axis} vs {exact}");
        axis
    };
    let ratio = axis_dose(0.05) / axis_dose(0.0);
    assert!(
        (ratio * 1.1 - 1.0).abs() < AXIS_CELL_TOLERANCE,
        "ratio {ratio}"
    );
    // the law itself, pointwise
    for p in [
        boomdyn::deposit::FanPattern::Triangular { half_width: a },
        boomdyn::deposit::FanPattern::Elliptic { half_width: a },
    ] {
        assert!(
            (p.pattern_at_height(0.0, 0.55) * 1.1 / p.pattern_at_height(0.0, 0.5) - 1.0).abs()
                < 1e-15
        );
    }
}

/// Elliptic cumulative, written out independently of the library.
fn elliptic_cdf(s: f64, a: f64) -> f64 {
    let r = (s / a).clamp(-1.0, 1.0);
    0.5 + (r.asin() + r * (1.0 - r * r).sqrt()) / std::f64::consts::PI
}

#[test]
fn rigid_roll_gives_the_sum_of_the_tilted_patterns() {
    let roll_rad = 2f64.to_radians();
    let settings = DepositSettings {
        pattern: PatternChoice::Elliptic,
        grid_m: 0.005,
        ..DepositSettings::default()
    };
    let positions = nozzle_lattice(0.5, 6.25);
    let (v, q) = (1.5, settings.flow_l_per_s());
    let motion = static_motion(positions.clone(), |y| y * roll_rad.tan(), v, 0.1);
    let d = compute_deposit(&motion, &settings).unwrap();
    let f = &d.field;
    let a = (55f64).to_radians().tan();
    let nominal = q / (v * 0.5);
    for k in [0, f.rows - 1] {
        for j in 0..f.cols {
            let (lo, hi) = (f.y0_m + j as f64 * f.dy_m, f.y0_m + (j + 1) as f64 * f.dy_m);
            let analytic: f64 = positions
                .iter()
                .map(|&y| {
                    let h = 0.5 + y * roll_rad.tan();
                    q / v * (elliptic_cdf((hi - y) / h, a) - elliptic_cdf((lo - y) / h, a)) / f.dy_m
                })
                .sum();
            let got = f.row(k)[j];
            assert!(
                (got - analytic).abs() < ROLL_TOLERANCE * nominal,
                "cell {j}: {got} vs {analytic}"
            );
        }
    }
    // the roll spreads the high side's fans: the dose is not uniform any more
    assert!(d.metrics.cv_across.mean > 0.0);
}

/// The convergence criterion.
const GRID_CONVERGENCE: f64 = 0.01;

#[test]
fn halving_the_grid_changes_cv_field_by_less_than_one_percent() {
    let motion = closed_form(8.0, 0.5);
    let cv = |grid_m| {
        let s = DepositSettings {
            grid_m,
            ..DepositSettings::default()
        };
        compute_deposit(&motion, &s).unwrap().metrics.cv_field
    };
    let (coarse, fine) = (cv(0.02), cv(0.01));
    assert!(
        (coarse / fine - 1.0).abs() < GRID_CONVERGENCE,
        "{coarse} vs {fine}"
    );
}

/// Two exact recursions of the same linear system (the pulse on the grid vs its record).
const TIP_AGREEMENT_M: f64 = 1e-12;

#[test]
fn closed_form_source_at_the_tip_is_runs_tip() {
    // spacing 0.25 m puts a nozzle on each tip (1.25 + 5 = 6.25 m); the centre moves with y2
    let model = load_model(None).unwrap();
    let motion = closed_form(6.0, 0.25);
    let mut request = boomdyn::run::RunRequest::defaults(&model).unwrap();
    request.speed = crate::support::mps(6.0 * KMH_TO_M_PER_S);
    let run = boomdyn::run::run(&model, &request).unwrap();
    let n = motion.lateral_positions_m.len();
    assert_eq!(motion.lateral_positions_m[n - 1], 6.25);
    for k in 0..run.closed_form.time.len() {
        for tip in [motion.displacement_m[0][k], motion.displacement_m[n - 1][k]] {
            assert!((tip - run.closed_form.tip_abs[k]).abs() < TIP_AGREEMENT_M);
        }
        assert!((motion.displacement_m[n / 2][k] - run.closed_form.y2[k]).abs() < TIP_AGREEMENT_M);
    }
}

fn boomdyn(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("binary runs")
}

/// A drive-style folder: nozzles every 0.5 m on -1..1 m, 2 s at 10 ms, 1 m/s; `dip(y, t)`.
fn write_drive_folder(dir: &Path, dip: impl Fn(f64, f64) -> f64) {
    std::fs::create_dir_all(dir).unwrap();
    let ys = nozzle_lattice(0.5, 1.0);
    let mut csv = String::from("t");
    for y in &ys {
        csv.push_str(&format!(",y={y:.3}"));
    }
    csv.push('\n');
    for k in 0..=200 {
        let t = k as f64 * 0.01;
        csv.push_str(&format!("{t}"));
        for &y in &ys {
            csv.push_str(&format!(",{}", dip(y, t)));
        }
        csv.push('\n');
    }
    std::fs::write(dir.join("nozzles.csv"), csv).unwrap();
    std::fs::write(dir.join("summary.json"), "{\"speed_m_s\": 1.0}").unwrap();
}

#[test]
fn cli_writes_every_output_from_a_drive_folder() {
    let dir = tempfile::tempdir().unwrap();
    write_drive_folder(&dir.path().join("drive"), |y, t| 0.02 * y * (3.0 * t).sin());
    let out = boomdyn(
        &[
            "deposit", "--from", "drive", "--out", "dep", "--format", "json",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["cv_across", "cv_along"] {
        for s in ["min", "mean", "max"] {
            assert!(summary[key][s].is_f64(), "{key}.{s}");
        }
    }
    for key in ["cv_field", "within_10_percent", "within_25_percent"] {
        assert!(summary[key].is_f64(), "{key}");
    }
    assert!(summary["dose_ratio"]["min"].is_f64() && summary["nominal_dose"]["l_per_m2"].is_f64());
    assert_eq!(summary["settings"]["fan_angle_deg"], 110.0);
    let on_disk: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("dep/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(on_disk, summary);
    let csv = std::fs::read_to_string(dir.path().join("dep/deposit.csv")).unwrap();
    assert!(csv.starts_with("x_m,y="));
    let png = std::fs::read(dir.path().join("dep/field.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    for svg in ["field.svg", "cv_profile.svg"] {
        let text = std::fs::read_to_string(dir.path().join("dep").join(svg)).unwrap();
        assert!(text.contains("<svg") && text.contains("</svg>"), "{svg}");
    }
    assert!(std::fs::read_to_string(dir.path().join("dep/field.svg"))
        .unwrap()
        .contains("nominal"));
}

#[test]
fn nozzle_touching_the_ground_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    // the right-hand nozzle (y = 1 m) dips 0.6 m below rest (0.5 m) from 0.5 s to 0.8 s
    write_drive_folder(&dir.path().join("drive"), |y, t| {
        if y > 0.9 && (0.5..=0.8).contains(&t) {
            -0.6
        } else {
            0.0
        }
    });
    let out = boomdyn(
        &[
            "deposit", "--from", "drive", "--out", "dep", "--format", "json",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning") && stderr.contains("touched the ground"),
        "{stderr}"
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let contacts = summary["ground_contacts"].as_array().unwrap();
    assert_eq!(contacts.len(), 1);
    assert_eq!(contacts[0]["nozzle_y_m"], 1.0);
    assert!((contacts[0]["from_s"].as_f64().unwrap() - 0.5).abs() < 1e-9);
    assert!((contacts[0]["lowest_height_m"].as_f64().unwrap() + 0.1).abs() < 1e-9);
    // the spray is not lost while the nozzle is down
    assert!(
        summary["conservation"]["relative_error"]
            .as_f64()
            .unwrap()
            .abs()
            < CONSERVATION_TOLERANCE
    );
}

#[test]
fn bad_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad_pattern.csv"),
        "u_over_h,weight\n0.0,1\n-0.5,1\n",
    )
    .unwrap();
    write_drive_folder(&dir.path().join("sunk"), |_, _| -0.6);
    let cases: [&[&str]; 9] = [
        &["--nozzle-spacing", "0"],
        &["--nozzle-spacing", "-0.5"],
        &["--fan-angle", "0"],
        &["--fan-angle", "180"],
        &["--fan-angle", "200"],
        &["--height", "0"],
        &["--height", "-0.2"],
        &["--pattern", "bad_pattern.csv"],
        &["--from", "sunk"],
    ];
    for case in cases {
        let mut args = vec!["deposit", "--out", "res"];
        args.extend_from_slice(case);
        let out = boomdyn(&args, dir.path());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{case:?}: {stderr}");
        assert!(stderr.contains("error"), "{case:?}: {stderr}");
        assert!(!dir.path().join("res").exists(), "{case:?} wrote output");
    }
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains("partial"))
        .collect();
    assert!(leftovers.is_empty());
}
