//! `boomdyn identify-damping` reads a free decay and prints damping ratio and frequency; a
//! record without enough oscillations, or with time going backwards, exits 2 naming the file
//! and the rule.

use std::io::Write;
use std::process::Command;

use boomdyn::reference::free_decay::{time_grid, FreeDecay};

/// Clean record, both methods: well inside the library's own 1 % acceptance (see
/// tests/it/metrics/damping_identification.rs), loose enough for decimal CSV round trips.
const CLEAN_TOLERANCE: f64 = 1e-3;

fn write_decay(dir: &std::path::Path) -> (std::path::PathBuf, FreeDecay) {
    let d = FreeDecay {
        amplitude: 2.0,
        damping_ratio: 0.12,
        frequency_hz: 0.84,
        phase: 0.0,
        offset: 0.0,
    };
    let path = dir.join("decay.csv");
    let mut f = std::fs::File::create(&path).unwrap();
    writeln!(f, "t,x").unwrap();
    for t in time_grid(2e-3, 5000) {
        writeln!(f, "{t},{}", d.acceleration(t)).unwrap();
    }
    (path, d)
}

fn identify(path: &std::path::Path, method: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .arg("identify-damping")
        .arg(path)
        .args(["--method", method, "--format", "json"])
        .output()
        .unwrap()
}

#[test]
fn json_reports_damping_and_frequency_for_both_methods() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, d) = write_decay(dir.path());
    for method in ["log-decrement", "fit"] {
        let out = identify(&csv, method);
        let v = crate::support::success_json(&out);
        let z = v["damping_ratio"].as_f64().expect("damping_ratio");
        let f = v["frequency_hz"].as_f64().expect("frequency_hz");
        assert_eq!(v["method"], method);
        assert!((z / d.damping_ratio - 1.0).abs() < CLEAN_TOLERANCE, "{v}");
        assert!((f / d.frequency_hz - 1.0).abs() < CLEAN_TOLERANCE, "{v}");
        assert!(
            v["log_decrement"]["damping_ratio_small_damping"].is_f64(),
            "{v}"
        );
        assert_eq!(v["fit"].is_object(), method == "fit", "{v}");
    }
}

#[test]
fn too_few_oscillations_exit_2_with_the_rule() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("swing.csv");
    let mut text = String::from("t,x\n");
    for k in 0..200 {
        let t = k as f64 * 0.01;
        text += &format!("{t},{}\n", (std::f64::consts::PI * t / 2.0).sin()); // one swing
    }
    std::fs::write(&csv, text).unwrap();
    let out = identify(&csv, "fit");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("swing.csv"), "{err}");
    assert!(err.contains("needs at least 4"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn backwards_time_exits_2_naming_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("back.csv");
    std::fs::write(&csv, "t,x\n0,0\n0.2,1\n0.1,0\n").unwrap();
    let out = identify(&csv, "log-decrement");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("back.csv, line 4"), "{err}");
}
