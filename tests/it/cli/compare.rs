//! `boomdyn compare` runs the simulation and prints the paper's metrics: a measured record that
//! is 0.9 times the simulated tip on the simulation's own grid must give correlation 1 and
//! relative errors of exactly 1/9 (extremes and pointwise); bad input exits 2 naming the file.

use std::io::Write;
use std::process::Command;

use boomdyn::{model, run};

/// The record is written with round-trip decimal formatting and lands on the simulation grid,
/// so only the rounding of 0.9 x and of the sums remains.
const EXACT: f64 = 1e-9;
/// Scale of the synthetic "measurement".
const SCALE: f64 = 0.9;

fn measured_csv(dir: &std::path::Path) -> std::path::PathBuf {
    let m = model::load_model(None).unwrap();
    let mut request = run::RunRequest::defaults(&m).unwrap();
    request.speed = crate::support::mps(6.0 * model::KMH_TO_M_PER_S);
    let r = run::run(&m, &request).unwrap().closed_form;
    let path = dir.join("measured.csv");
    let mut f = std::fs::File::create(&path).unwrap();
    writeln!(f, "t,tip").unwrap();
    for (t, x) in r.time.iter().zip(&r.tip_abs) {
        writeln!(f, "{t},{}", SCALE * x).unwrap();
    }
    path
}

#[test]
fn json_has_the_papers_metrics_with_hand_values() {
    let dir = tempfile::tempdir().unwrap();
    let csv = measured_csv(dir.path());
    let out = Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(["compare", "--measured"])
        .arg(&csv)
        .args(["--speed", "6", "--format", "json"])
        .output()
        .unwrap();
    let v = crate::support::success_json(&out);
    let get = |k: &str| {
        v[k].as_f64()
            .unwrap_or_else(|| panic!("key {k} missing: {v}"))
    };
    let expected = (1.0 - SCALE) / SCALE; // |x - 0.9 x| / |0.9 x|
    assert!((get("correlation") - 1.0).abs() < EXACT, "{v}");
    assert!((get("max_relative_error") - expected).abs() < EXACT, "{v}");
    assert!(
        (get("max_abs_diff_over_peak") - expected).abs() < EXACT,
        "{v}"
    );
}

#[test]
fn malformed_record_exits_2_naming_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("bad.csv");
    std::fs::write(&csv, "t,tip\n0,0\n0.1,oops\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(["compare", "--measured"])
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.csv, line 3"), "{err}");
    assert!(err.contains("not a number"), "{err}");
    assert!(out.stdout.is_empty());
}
