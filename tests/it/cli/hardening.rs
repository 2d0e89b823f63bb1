//! Issue 11, second round: what a user meets at the command line. Each test runs the binary
//! on a case that crashed, took unbounded memory or answered silently wrong before.

use std::path::Path;
use std::process::{Command, Output};

fn boomdyn(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn assert_refused(out: &Output, words: &[&str]) {
    assert_eq!(out.status.code(), Some(2), "{}", stderr(out));
    let e = stderr(out);
    for w in words {
        assert!(e.contains(w), "`{w}` missing from: {e}");
    }
}

#[test]
fn item1_both_methods_on_a_constant_response_report_undefined_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(
        &[
            "run",
            "--method",
            "both",
            "--pulse-force",
            "0",
            "--format",
            "json",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(json["comparison"]["correlation"].is_null(), "{json}");
    assert!(json["comparison"]["peak_rel_error"].is_null(), "{json}");
    let text = boomdyn(
        &["run", "--method", "both", "--pulse-force", "0"],
        dir.path(),
    );
    assert_eq!(text.status.code(), Some(0), "{}", stderr(&text));
    assert!(String::from_utf8_lossy(&text.stdout).contains("undefined"));
    // a huge speed: the pulse table refuses it (exit 2), and with a force the pulse is short
    let fast = boomdyn(
        &[
            "run",
            "--method",
            "both",
            "--speed",
            "1e9",
            "--pulse-force",
            "0",
        ],
        dir.path(),
    );
    assert!(
        matches!(fast.status.code(), Some(0..=2)),
        "{}",
        stderr(&fast)
    );
}

#[test]
fn item2_a_run_over_the_memory_budget_is_refused_naming_the_memory() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(&["run", "--duration", "50000"], dir.path());
    assert_refused(&out, &["--duration", "MiB", "budget"]);
    // the crossing's histories count too: obstacle, and run's rapier excitation
    let out = boomdyn(&["obstacle", "--duration", "40000"], dir.path());
    assert_refused(&out, &["--duration", "MiB", "budget"]);
    let out = boomdyn(
        &["run", "--excitation", "rapier", "--duration", "25000"],
        dir.path(),
    );
    assert_refused(&out, &["--duration", "MiB", "budget"]);
    // compare: the record's end sets the span; the error names the record and --dt
    std::fs::write(dir.path().join("m.csv"), "t,tip\n0,0\n40000,0.1\n").unwrap();
    let out = boomdyn(&["compare", "--measured", "m.csv"], dir.path());
    assert_refused(&out, &["m.csv", "--dt", "MiB"]);
    assert!(!stderr(&out).contains("`--dt`"), "{}", stderr(&out));
    let coarse = boomdyn(
        &["compare", "--measured", "m.csv", "--dt", "0.05"],
        dir.path(),
    );
    assert_eq!(coarse.status.code(), Some(0), "{}", stderr(&coarse));
}

/// Item 2, time: the diffsol reference on 5000 elements (the case; its adaptive steps
/// shorten with the mesh) is stopped as soon as its projected work passes 4 budgets (after 2 %
/// of the budget: about 2.5 s in a release build), exit 1, with the steps, the estimate and
/// what to do instead; no output folder is written.
#[test]
fn item2_a_diffsol_run_that_cannot_finish_is_stopped_early_with_its_estimate() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(
        &[
            "run",
            "--method",
            "fe",
            "--solver",
            "diffsol",
            "--elements",
            "5000",
            "--out",
            "o",
        ],
        dir.path(),
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    for needle in [
        "stopped at its work budget",
        "steps at t =",
        "would need about",
        "more than 4 times the budget",
        "fewer elements",
    ] {
        assert!(err.contains(needle), "{needle:?} not in {err}");
    }
    assert!(!dir.path().join("o").exists(), "no partial output");
}

#[test]
fn item4_a_record_outside_the_window_is_refused_and_record_start_zero_shifts_it() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("late.csv"),
        "t,force\n1000,0\n1000.05,4800\n1000.1,0\n",
    )
    .unwrap();
    let out = boomdyn(&["run", "--force", "late.csv", "--out", "o"], dir.path());
    assert_refused(&out, &["late.csv", "1000", "zero throughout"]);
    assert!(!dir.path().join("o").exists());
    let out = boomdyn(
        &[
            "run",
            "--force",
            "late.csv",
            "--record-start",
            "zero",
            "--format",
            "json",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let peak = json["methods"]["closed_form"]["tip_abs"]["max"]
        .as_f64()
        .unwrap();
    assert!(peak > 0.0, "the shifted record drives the boom: {json}");
}

#[test]
fn item5_coarse_steps_are_refused_or_warned() {
    let dir = tempfile::tempdir().unwrap();
    assert_refused(
        &boomdyn(&["run", "--dt", "1"], dir.path()),
        &["--dt", "per period"],
    );
    assert_refused(
        &boomdyn(&["run", "--dt", "10", "--duration", "5"], dir.path()),
        &["--dt", "duration"],
    );
    assert_refused(
        &boomdyn(&["obstacle", "--dt", "0.1"], dir.path()),
        &["--dt", "bounce"],
    );
    let warned = boomdyn(&["obstacle", "--dt", "0.01"], dir.path());
    assert_eq!(warned.status.code(), Some(0), "{}", stderr(&warned));
    assert!(stderr(&warned).contains("warning"), "{}", stderr(&warned));
    let warned = boomdyn(&["run", "--dt", "0.02"], dir.path());
    assert_eq!(warned.status.code(), Some(0), "{}", stderr(&warned));
    assert!(
        stderr(&warned).contains("samples per period"),
        "{}",
        stderr(&warned)
    );
    let quiet = boomdyn(&["run"], dir.path());
    assert!(!stderr(&quiet).contains("warning"), "{}", stderr(&quiet));
}

/// The rapier crossing's guard covers the block passing under the tyre at the forward speed
/// as well as the tyre's bounce: at 200 km/h and a 1 ms step the 0.1 m block gets 1.8 steps
/// and is refused (it had been crossed silently, rc 0), from `obstacle` and from `run
/// --excitation rapier`; 30 km/h (12 steps) warns; the default speed does neither.
#[test]
fn item5_the_block_passing_under_the_tyre_is_guarded_too() {
    let dir = tempfile::tempdir().unwrap();
    for command in [&["obstacle"][..], &["run", "--excitation", "rapier"]] {
        let with = |speed: &str| {
            let mut args = command.to_vec();
            args.extend_from_slice(&["--speed", speed]);
            boomdyn(&args, dir.path())
        };
        assert_refused(&with("200"), &["--speed", "block"]);
        assert_refused(&with("1e9"), &["--speed", "block"]);
        let warned = with("30");
        assert_eq!(warned.status.code(), Some(0), "{}", stderr(&warned));
        assert!(
            stderr(&warned).contains("warning") && stderr(&warned).contains("block"),
            "{}",
            stderr(&warned)
        );
        let quiet = with("4");
        assert_eq!(quiet.status.code(), Some(0), "{}", stderr(&quiet));
        assert!(!stderr(&quiet).contains("warning"), "{}", stderr(&quiet));
    }
}

#[test]
fn item7a_hht_alpha_with_another_solver_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(
        &["run", "--method", "fe", "--hht-alpha", "-0.2"],
        dir.path(),
    );
    assert_refused(&out, &["--hht-alpha", "hht"]);
    let ok = boomdyn(
        &[
            "run",
            "--method",
            "fe",
            "--solver",
            "hht",
            "--hht-alpha",
            "-0.2",
        ],
        dir.path(),
    );
    assert_eq!(ok.status.code(), Some(0), "{}", stderr(&ok));
}

#[test]
fn item8_output_folders_hold_one_run_and_one_command() {
    let dir = tempfile::tempdir().unwrap();
    // a stale temporary sibling of a killed write is removed by the next write
    std::fs::create_dir(dir.path().join(".o.partial-4000000")).unwrap();
    let first = boomdyn(&["run", "--out", "o"], dir.path());
    assert_eq!(first.status.code(), Some(0), "{}", stderr(&first));
    let second = boomdyn(&["run", "--out", "o", "--duration", "2"], dir.path());
    assert_eq!(second.status.code(), Some(0), "{}", stderr(&second));
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["o"], "no temporary folder left");
    let rows = std::fs::read_to_string(dir.path().join("o/timeseries.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(
        rows, 2002,
        "the second run's series (header + 0..2 s at 1 ms)"
    );
    // obstacle refuses the folder holding run's outputs; run refuses obstacle's
    let out = boomdyn(&["obstacle", "--out", "o"], dir.path());
    assert_refused(&out, &["timeseries.csv", "--out"]);
    let obstacle = boomdyn(&["obstacle", "--out", "p"], dir.path());
    assert_eq!(obstacle.status.code(), Some(0), "{}", stderr(&obstacle));
    assert_refused(
        &boomdyn(&["run", "--out", "p"], dir.path()),
        &["obstacle.csv"],
    );
    // validate with another model needs an explicit --out
    std::fs::write(
        dir.path().join("m.toml"),
        boomdyn::model::DEFAULT_MODEL_TOML,
    )
    .unwrap();
    let out = boomdyn(&["validate", "--model", "m.toml"], dir.path());
    assert_refused(&out, &["--out"]);
    assert!(!dir.path().join("validation").exists());
}

#[test]
fn item10_messages_name_the_right_thing_in_human_words() {
    let dir = tempfile::tempdir().unwrap();
    let text = boomdyn(
        &[
            "run",
            "--method",
            "fe",
            "--solver",
            "hht",
            "--rayleigh-modes",
            "1,2",
        ],
        dir.path(),
    );
    assert_eq!(text.status.code(), Some(0), "{}", stderr(&text));
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(t.contains("HHT-alpha with alpha = -0.1"), "{t}");
    assert!(t.contains("one-way coupling"), "{t}");
    assert!(!t.contains("Hht {") && !t.contains("OneWay"), "{t}");
    // times are written on the grid: 469 ms is 0.469, not 0.46900000000000003
    let json = boomdyn(&["run", "--method", "both", "--format", "json"], dir.path());
    let j = String::from_utf8_lossy(&json.stdout);
    for line in j.lines().filter(|l| l.contains("\"t_m")) {
        assert!(!line.contains("00000000"), "float noise in a time: {line}");
    }
    assert!(j.contains("\"t_max\": 0.469"), "{j}");
    // an overflowing mass blames the mass, not the tyre
    let heavy =
        boomdyn::model::DEFAULT_MODEL_TOML.replacen("mass_kg = 1250.0", "mass_kg = 1e308", 1);
    assert_ne!(heavy, boomdyn::model::DEFAULT_MODEL_TOML);
    std::fs::write(dir.path().join("heavy.toml"), heavy).unwrap();
    let out = boomdyn(&["obstacle", "--model", "heavy.toml"], dir.path());
    assert_refused(&out, &["sprayer.mass_kg"]);
}

/// A reader that goes away (`boomdyn run --format json | head -1`) ends the output quietly
/// with exit 0, every command's way; `println!` panicked there with exit 101. Standard output
/// that cannot be written for another reason (a full disk: `/dev/full`) is exit 1 with a
/// message naming it.
#[test]
fn item1_a_closed_pipe_ends_the_output_quietly_and_a_full_disk_is_an_error() {
    use std::process::Stdio;
    let dir = tempfile::tempdir().unwrap();
    for args in [
        &["run", "--format", "json"][..],
        &["modes", "--count", "3"],
        &[
            "drive",
            "--duration",
            "0.2",
            "--boom-modes",
            "2",
            "--format",
            "json",
        ],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_boomdyn"))
            .args(args)
            .current_dir(dir.path())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("binary runs");
        // the reader hangs up before the command has printed anything
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let e = stderr(&out);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {e}");
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        let full = std::fs::File::create("/dev/full").unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_boomdyn"))
            .args(args)
            .current_dir(dir.path())
            .stdout(full)
            .output()
            .unwrap();
        let e = stderr(&out);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {e}");
        assert!(e.contains("cannot write standard output"), "{args:?}: {e}");
    }
}
