//! The FE options of the binary: `modes --format json`, `run --method both --format json`
//! (summary and suffixed time-series columns), and a bad `--elements` (exit 2, no output).

use std::process::Command;

fn boomdyn() -> Command {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
}

/// Issue 3's limit for mode 1 at 40 elements.
const MODE_1_LIMIT: f64 = 5e-8;

#[test]
fn modes_json_lists_fe_beside_closed_form() {
    let out = boomdyn()
        .args(["modes", "--count", "4", "--format", "json"])
        .output()
        .unwrap();
    let v = crate::support::success_json(&out);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 4);
    for (k, m) in modes.iter().enumerate() {
        assert_eq!(m["index"].as_u64().unwrap() as usize, k + 1);
        let (cf, fe) = (
            m["closed_form_hz"].as_f64().unwrap(),
            m["fe_hz"].as_f64().unwrap(),
        );
        let rel = m["rel_error"].as_f64().unwrap();
        assert!(((fe - cf) / cf - rel).abs() <= 1e-12 * (1.0 + rel.abs()));
    }
    // PHYSICS.md: f1 = 0.8399 Hz for type A
    assert!((modes[0]["closed_form_hz"].as_f64().unwrap() - 0.8399).abs() < 1e-4);
    assert!(modes[0]["rel_error"].as_f64().unwrap().abs() <= MODE_1_LIMIT);
}

#[test]
fn run_both_reports_fe_and_the_comparison() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn()
        .args([
            "run",
            "--method",
            "both",
            "--format",
            "json",
            "--duration",
            "2",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    let v = crate::support::success_json(&out);
    for key in [
        "tip_abs",
        "tip_rel",
        "y1",
        "y2",
        "period_s",
        "settling_time_s",
    ] {
        assert!(
            v["methods"]["closed_form"].get(key).is_some(),
            "closed_form.{key}"
        );
        assert!(v["methods"]["fe"].get(key).is_some(), "fe.{key}");
    }
    let c = &v["comparison"];
    for key in ["correlation", "max_abs_diff_over_peak", "peak_rel_error"] {
        assert!(c[key].as_f64().unwrap().is_finite(), "comparison.{key}");
    }
    assert_eq!(v["fe"]["request"]["elements"], 40);
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for col in [
        "t",
        "force",
        "tip_rel_closed_form",
        "tip_abs_closed_form",
        "tip_rel_fe",
        "tip_abs_fe",
        "y2_fe",
    ] {
        assert!(header.contains(&col), "missing column {col} in {header:?}");
    }
    // summary.json on disk is what was printed
    let disk: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(disk, v);
}

#[test]
fn zero_elements_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("out");
    let out = boomdyn()
        .args(["run", "--method", "fe", "--elements", "0", "--out"])
        .arg(&target)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--elements") && err.contains("between 1 and"),
        "{err}"
    );
    assert!(!target.exists(), "no output on bad input");
}

#[test]
fn coupled_with_base_motion_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let rec = dir.path().join("a.csv");
    std::fs::write(&rec, "t,accel\n0,0\n0.1,1\n0.2,0\n").unwrap();
    let out = boomdyn()
        .args([
            "run",
            "--method",
            "fe",
            "--coupling",
            "coupled",
            "--base-motion",
        ])
        .arg(&rec)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--coupling"));
}
