//! `boomdyn run` as a user meets it: the default run, its files, and every class of bad input
//! (exit code 2, a message naming the source, field or line, and the rule; no output files).

use std::path::Path;
use std::process::{Command, Output};

fn boomdyn(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("binary runs")
}

fn default_model_text() -> String {
    boomdyn::model::DEFAULT_MODEL_TOML.to_string()
}

#[test]
fn default_run_succeeds_from_any_folder_and_writes_parseable_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(&["run", "--out", "res"], dir.path());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("tip (absolute)"), "{text}");

    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("res/summary.json")).unwrap(),
    )
    .unwrap();
    let cf = &summary["methods"]["closed_form"];
    for signal in ["tip_abs", "tip_rel", "y1", "y2"] {
        for key in ["max", "min", "t_max", "t_min"] {
            assert!(cf[signal][key].is_f64(), "{signal}.{key} missing");
        }
    }
    assert!(cf["period_s"].is_f64());

    let mut reader = csv::Reader::from_path(dir.path().join("res/timeseries.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header, ["t", "force", "y1", "y2", "tip_rel", "tip_abs"]);
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 5001, "0..5 s at 1 ms");
    // the CSV's tip_abs maximum is the summary's
    let max = rows
        .iter()
        .map(|r| r[5].parse::<f64>().unwrap())
        .fold(f64::MIN, f64::max);
    assert_eq!(max, cf["tip_abs"]["max"].as_f64().unwrap());
}

#[test]
fn json_format_prints_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(
        &["run", "--format", "json", "--speed", "8", "--modes", "3"],
        dir.path(),
    );
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["modes"].as_array().unwrap().len(), 3);
    assert_eq!(v["excitation"]["pulse_force_n"].as_f64(), Some(6320.0));
    assert!(
        std::fs::read_dir(dir.path()).unwrap().next().is_none(),
        "no files without --out"
    );
}

#[test]
fn force_record_drives_the_cascade() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("f.csv"),
        "t,force\n0,0\n0.02,5000\n0.08,5000\n0.1,0\n",
    )
    .unwrap();
    let out = boomdyn(&["run", "--force", "f.csv", "--format", "json"], dir.path());
    let v = crate::support::success_json(&out);
    assert_eq!(v["excitation"]["kind"], "force_record");
    assert!(
        v["methods"]["closed_form"]["tip_abs"]["max"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

/// Runs a failing case: exit code 2, stderr holds every expected fragment, no output folder.
fn assert_bad_input(args: &[&str], files: &[(&str, &str)], expected: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let mut all = args.to_vec();
    all.extend(["--out", "res"]);
    let out = boomdyn(&all, dir.path());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    for e in expected {
        assert!(stderr.contains(e), "{args:?}: `{e}` not in: {stderr}");
    }
    assert!(
        !dir.path().join("res").exists(),
        "{args:?}: output folder was created"
    );
}

fn model_with(from: &str, to: &str) -> String {
    let text = default_model_text();
    assert!(
        text.contains(from),
        "fixture: `{from}` not in the default model"
    );
    text.replacen(from, to, 1)
}

#[test]
fn missing_field() {
    let m = model_with("mass_kg = 1250.0", "");
    assert_bad_input(
        &["run", "--model", "m.toml"],
        &[("m.toml", &m)],
        &["m.toml", "missing field `mass_kg`"],
    );
}

#[test]
fn unknown_field() {
    let m = model_with("mass_kg = 1250.0", "mass_kg = 1250.0\nmas_kg = 3.0");
    assert_bad_input(
        &["run", "--model", "m.toml"],
        &[("m.toml", &m)],
        &["m.toml", "unknown field `mas_kg`"],
    );
}

#[test]
fn non_positive_mass_stiffness_length() {
    for (from, to, field) in [
        (
            "front_axle_mass_kg = 480.0",
            "front_axle_mass_kg = 0.0",
            "sprayer.front_axle_mass_kg",
        ),
        (
            "stiffness_n_per_m = 84000.0",
            "stiffness_n_per_m = -1.0",
            "suspension.stiffness_n_per_m",
        ),
        ("length_m = 5.0", "length_m = 0", "boom.length_m"),
    ] {
        let m = model_with(from, to);
        assert_bad_input(
            &["run", "--model", "m.toml"],
            &[("m.toml", &m)],
            &["m.toml", field, "must be > 0"],
        );
    }
}

#[test]
fn negative_damping() {
    let m = model_with("damping_ratio = 0.12", "damping_ratio = -0.1");
    assert_bad_input(
        &["run", "--model", "m.toml"],
        &[("m.toml", &m)],
        &["boom.damping_ratio", "-0.1", "must be >= 0"],
    );
}

#[test]
fn non_finite_value() {
    let m = model_with(
        "tyre_damping_n_s_per_m = 2682.6",
        "tyre_damping_n_s_per_m = nan",
    );
    assert_bad_input(
        &["run", "--model", "m.toml"],
        &[("m.toml", &m)],
        &["sprayer.tyre_damping_n_s_per_m", "finite"],
    );
    let m = model_with("area_m2 = 1.61e-3", "area_m2 = inf");
    assert_bad_input(
        &["run", "--model", "m.toml"],
        &[("m.toml", &m)],
        &["boom.area_m2", "finite"],
    );
}

#[test]
fn bad_time_grid() {
    assert_bad_input(&["run", "--dt", "0"], &[], &["--dt", "> 0"]);
    assert_bad_input(&["run", "--dt", "-1e-3"], &[], &["--dt", "> 0"]);
    assert_bad_input(&["run", "--duration", "0"], &[], &["--duration", "> 0"]);
    assert_bad_input(&["run", "--duration", "-2"], &[], &["--duration", "> 0"]);
}

#[test]
fn malformed_force_csv() {
    assert_bad_input(
        &["run", "--force", "f.csv"],
        &[("f.csv", "t,force\n0,1\n0.1,abc\n")],
        &["f.csv, line 3", "not a number"],
    );
    assert_bad_input(
        &["run", "--force", "f.csv"],
        &[("f.csv", "time,F\n0,1\n")],
        &["f.csv, line 1", "header"],
    );
    assert_bad_input(
        &["run", "--force", "f.csv"],
        &[("f.csv", "t,force\n0,1,2\n")],
        &["f.csv, line 2"],
    );
    assert_bad_input(
        &["run", "--force", "missing.csv"],
        &[],
        &["missing.csv", "cannot read"],
    );
}

#[test]
fn non_monotonic_force_csv() {
    assert_bad_input(
        &["run", "--force", "f.csv"],
        &[("f.csv", "t,force\n0,0\n0.2,100\n0.1,0\n")],
        &["f.csv, line 4", "times must not decrease"],
    );
}

#[test]
fn speed_outside_the_pulse_table() {
    assert_bad_input(
        &["run", "--speed", "12"],
        &[],
        &["speed", "4.0000..8.0000 km/h", "--pulse-force"],
    );
    assert_bad_input(
        &["run", "--speed", "0", "--pulse-force", "5000"],
        &[],
        &["--speed", "> 0"],
    );
}

#[test]
fn paper_y0_runs_the_closed_form_and_refuses_fe() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(
        &["run", "--excitation", "paper-y0", "--format", "json"],
        dir.path(),
    );
    let v = crate::support::success_json(&out);
    assert_eq!(v["excitation"]["kind"], "paper_y0");
    assert_bad_input(
        &["run", "--excitation", "paper-y0", "--method", "fe"],
        &[],
        &["--method", "eq. (6)", "closed-form"],
    );
}
