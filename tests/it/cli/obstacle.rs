//! `boomdyn obstacle` and `boomdyn run --excitation rapier`, run as the binary: outputs,
//! their shape, and the failures (exit code 2, a message naming the field, no output files).

use std::path::Path;
use std::process::Command;

fn boomdyn() -> Command {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn writes_the_force_history_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let run = boomdyn()
        .args([
            "obstacle",
            "--speed",
            "6",
            "--duration",
            "1",
            "--format",
            "json",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let csv = std::fs::read_to_string(out.join("obstacle.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,force_total,force_dynamic,axle_y"));
    // 1 s at the default 1 ms step: samples 0..=1000
    assert_eq!(lines.count(), 1001);
    let s = summary(&out);
    let stdout: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(s, stdout);
    for axle in ["front", "rear"] {
        for key in ["static_load_n", "peak_force_n", "impulse_n_s", "duration_s"] {
            assert!(s[axle][key].is_number(), "{axle}.{key} in {s}");
        }
    }
    assert!(s["front"]["peak_force_n"].as_f64().unwrap() > 0.0);
    assert_eq!(s["speed_kmh"].as_f64().unwrap(), 6.0);
}

#[test]
fn bad_input_exits_2_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("tall.toml");
    std::fs::write(
        &model,
        boomdyn::model::DEFAULT_MODEL_TOML.replace("height_m = 0.1 ", "height_m = 0.6 "),
    )
    .unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["--speed".into(), "0".into()], "--speed"),
        (vec!["--speed=-4".into()], "--speed"),
        (vec!["--dt".into(), "0".into()], "--dt"),
        (
            vec!["--model".into(), model.display().to_string()],
            "obstacle.height_m",
        ),
    ];
    for (args, field) in cases {
        let out = dir.path().join("out");
        let run = boomdyn()
            .arg("obstacle")
            .args(&args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(field), "{args:?}: {stderr}");
        assert!(!out.exists(), "{args:?} left output behind");
    }
}

#[test]
fn run_takes_the_rapier_force() {
    let dir = tempfile::tempdir().unwrap();
    let run = boomdyn()
        .args([
            "run",
            "--excitation",
            "rapier",
            "--speed",
            "8",
            "--duration",
            "2",
        ])
        .args(["--format", "json", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let s = summary(dir.path());
    assert_eq!(s["excitation"]["kind"], "rapier");
    let up = s["methods"]["closed_form"]["tip_abs"]["max"]
        .as_f64()
        .unwrap();
    assert!(up > 0.0, "{s}");
    // a record cannot be combined with the rapier force
    let clash = boomdyn()
        .args(["run", "--excitation", "rapier", "--pulse-force", "100"])
        .output()
        .unwrap();
    assert_eq!(clash.status.code(), Some(2));
}
