//! `boomdyn deposit` running the drive model in-process: the same nozzle heights as
//! `drive --out` + `deposit --from`, the drive's flags and checks, and the 1-D source's.

use std::path::Path;

use super::boomdyn;

/// `nozzles.csv` holds 10 significant digits: the figures of a deposit read back from it
/// differ from the in-memory ones by rounding of that order (a dose is a smooth function of
/// the heights), far below 1e-7 relative.
const CSV_ROUNDING_RELATIVE: f64 = 1e-7;
/// The same digits of a ~0.05 m displacement are ~1e-12 m: a figure that is zero in exact
/// arithmetic (the CV along the track where the elastic part vanishes, on the rigid centre)
/// holds rounding of that order over the 0.5 m height, ~1e-11; 1e-9 is far above it and far
/// below every figure that is not zero.
const CSV_ROUNDING_ABSOLUTE: f64 = 1e-9;

/// A short drive (1 s, 4 modes per boom, the block under the left track): fast in tests.
const DRIVE: [&str; 8] = [
    "--duration",
    "1",
    "--boom-modes",
    "4",
    "--block-side",
    "left",
    "--speed",
    "8",
];

fn json(out: &std::process::Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= CSV_ROUNDING_RELATIVE * a.abs().max(b.abs()) + CSV_ROUNDING_ABSOLUTE
}

#[test]
fn in_process_drive_equals_drive_out_then_deposit_from() {
    let dir = tempfile::tempdir().unwrap();
    let mut drive = vec!["drive", "--out", "d", "--format", "json"];
    drive.extend_from_slice(&DRIVE);
    json(&boomdyn(&drive, dir.path()));
    let from = json(&boomdyn(
        &[
            "deposit", "--from", "d", "--grid", "0.05", "--format", "json",
        ],
        dir.path(),
    ));
    let mut inproc = vec![
        "deposit", "--grid", "0.05", "--format", "json", "--out", "p",
    ];
    inproc.extend_from_slice(&DRIVE);
    let mem = json(&boomdyn(&inproc, dir.path()));
    let figures = [
        "/cv_field",
        "/dose_ratio/min",
        "/dose_ratio/max",
        "/within_10_percent",
        "/within_25_percent",
        "/mean_dose_l_per_m2",
        "/cv_across/min",
        "/cv_across/mean",
        "/cv_across/max",
        "/cv_along/min",
        "/cv_along/mean",
        "/cv_along/max",
        "/nozzle_height_range_m/0",
        "/nozzle_height_range_m/1",
        "/speed_m_s",
    ];
    for f in figures {
        let (a, b) = (
            from.pointer(f).unwrap().as_f64().unwrap(),
            mem.pointer(f).unwrap().as_f64().unwrap(),
        );
        assert!(close(a, b), "{f}: from the folder {a}, in-process {b}");
    }
    // one component: from the folder it reads drive.csv's frame_z and frame_roll
    for motion in ["heave", "roll", "elastic"] {
        let from = json(&boomdyn(
            &[
                "deposit", "--from", "d", "--grid", "0.05", "--format", "json", "--motion", motion,
            ],
            dir.path(),
        ));
        let mut inproc = vec![
            "deposit", "--grid", "0.05", "--format", "json", "--motion", motion,
        ];
        inproc.extend_from_slice(&DRIVE);
        let mem = json(&boomdyn(&inproc, dir.path()));
        assert_eq!(mem["motion"], motion);
        for f in figures {
            let (a, b) = (
                from.pointer(f).unwrap().as_f64().unwrap(),
                mem.pointer(f).unwrap().as_f64().unwrap(),
            );
            assert!(
                close(a, b),
                "{motion} {f}: from the folder {a}, in-process {b}"
            );
        }
    }
    // the block under one track moves the deposit: not the static pattern's figures
    let at_rest = json(&boomdyn(
        &[
            "deposit",
            "--source",
            "run",
            "--duration",
            "1",
            "--speed",
            "8",
            "--grid",
            "0.05",
            "--format",
            "json",
            "--motion",
            "roll",
        ],
        dir.path(),
    ));
    let (moving, still) = (
        mem["dose_ratio"]["max"].as_f64().unwrap(),
        at_rest["dose_ratio"]["max"].as_f64().unwrap(),
    );
    assert!(
        moving > still + 1e-3,
        "in-process {moving}, at rest {still}"
    );
    assert_eq!(mem["motion"], "full");
    for f in [
        "deposit.csv",
        "field.svg",
        "field.png",
        "cv_profile.svg",
        "cv_profile.png",
        "summary.json",
    ] {
        assert!(dir.path().join("p").join(f).is_file(), "{f}");
    }
    let png = std::fs::read(dir.path().join("p/cv_profile.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

fn refused(args: &[&str], dir: &Path) {
    let mut all = vec!["deposit", "--out", "res"];
    all.extend_from_slice(args);
    let out = boomdyn(&all, dir);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(stderr.contains("error"), "{args:?}: {stderr}");
    assert!(!dir.join("res").exists(), "{args:?} wrote output");
}

#[test]
fn simulation_flags_conflict_with_from_and_drive_flags_with_source_run() {
    let dir = tempfile::tempdir().unwrap();
    super::write_drive_folder(&dir.path().join("d"), |_, _| 0.0);
    for flag in [
        ["--speed", "6"],
        ["--terrain", "iso8608"],
        ["--block-side", "left"],
        ["--boom-modes", "4"],
        ["--dt", "0.002"],
        ["--model", "m.toml"],
        ["--source", "run"],
        ["--solver", "linear"],
    ] {
        refused(&["--from", "d", flag[0], flag[1]], dir.path());
    }
    // a component needs drive.csv beside nozzles.csv
    refused(&["--from", "d", "--motion", "heave"], dir.path());
    for flag in [
        ["--terrain", "iso8608"],
        ["--iso-class", "C"],
        ["--seed", "2"],
        ["--contact", "point"],
        ["--roll-suspension", "locked"],
        ["--coupling", "one-way"],
        ["--solver", "linear"],
        ["--elements", "20"],
        ["--boom-modes", "4"],
        ["--substeps", "2"],
        ["--block-side", "both"],
    ] {
        refused(&["--source", "run", flag[0], flag[1]], dir.path());
    }
    // the drive's own checks, before anything runs
    refused(&["--speed", "0"], dir.path());
    refused(&["--elements", "0"], dir.path());
    refused(&["--dt", "-1"], dir.path());
    refused(&["--terrain", "file"], dir.path());
    refused(&["--iso-class", "Q", "--terrain", "iso8608"], dir.path());
    // the 1-D source takes the shared options
    let run = json(&boomdyn(
        &[
            "deposit",
            "--source",
            "run",
            "--speed",
            "6",
            "--dt",
            "0.002",
            "--duration",
            "1",
            "--grid",
            "0.05",
            "--format",
            "json",
        ],
        dir.path(),
    ));
    assert!((run["speed_kmh"].as_f64().unwrap() - 6.0).abs() < 1e-12);
    assert!(run["source"].as_str().unwrap().contains("closed form"));
}

#[test]
fn drive_keeps_its_flags() {
    let dir = tempfile::tempdir().unwrap();
    let help = boomdyn(&["drive", "--help"], dir.path());
    let text = String::from_utf8_lossy(&help.stdout);
    for flag in [
        "--model",
        "--speed",
        "--terrain",
        "--block-side",
        "--iso-class",
        "--seed",
        "--correlated",
        "--terrain-file",
        "--contact",
        "--roll-suspension",
        "--coupling",
        "--solver",
        "--elements",
        "--boom-modes",
        "--dt",
        "--duration",
        "--substeps",
        "--out",
        "--format",
    ] {
        assert!(text.contains(flag), "drive --help lacks {flag}");
    }
    let help = boomdyn(&["deposit", "--help"], dir.path());
    let text = String::from_utf8_lossy(&help.stdout);
    for flag in [
        "--source",
        "--motion",
        "--from",
        "--terrain",
        "--boom-modes",
    ] {
        assert!(text.contains(flag), "deposit --help lacks {flag}");
    }
}

/// The drive's nozzle record as columns: header -> values (the CSV's own text).
fn nozzle_columns(path: &Path) -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut columns: Vec<(String, Vec<String>)> =
        header.into_iter().map(|h| (h, Vec::new())).collect();
    for line in lines {
        for (column, cell) in columns.iter_mut().zip(line.split(',')) {
            column.1.push(cell.to_string());
        }
    }
    columns
}

/// `--nozzle-spacing` sets the drive's nozzles: `drive` writes one column per multiple of it
/// across the spray width; the nozzles it shares with the default 0.5 m lattice carry the
/// same heights, to the last digit (the boom's motion does not depend on where it is read);
/// and the in-process deposit at that spacing equals `drive --out` + `deposit --from`.
#[test]
fn the_drive_lays_its_nozzles_at_the_requested_spacing() {
    let dir = tempfile::tempdir().unwrap();
    for (folder, spacing) in [("d50", "0.5"), ("d25", "0.25")] {
        let mut drive = vec![
            "drive",
            "--out",
            folder,
            "--format",
            "json",
            "--nozzle-spacing",
            spacing,
        ];
        drive.extend_from_slice(&DRIVE);
        json(&boomdyn(&drive, dir.path()));
    }
    let coarse = nozzle_columns(&dir.path().join("d50/nozzles.csv"));
    let fine = nozzle_columns(&dir.path().join("d25/nozzles.csv"));
    // |y| <= 1.25 + 5 m: 25 nozzles at 0.5 m, 51 at 0.25 m (and the time column)
    assert_eq!(coarse.len(), 1 + 25);
    assert_eq!(fine.len(), 1 + 51);
    for (name, values) in &coarse {
        let twin = fine.iter().find(|(n, _)| n == name);
        let (_, twin) = twin.unwrap_or_else(|| panic!("{name} missing at 0.25 m"));
        assert_eq!(values, twin, "{name}");
    }
    let settings = [
        "--grid",
        "0.05",
        "--format",
        "json",
        "--nozzle-spacing",
        "0.25",
    ];
    let mut from = vec!["deposit", "--from", "d25"];
    from.extend_from_slice(&settings);
    let from = json(&boomdyn(&from, dir.path()));
    let mut inproc = vec!["deposit"];
    inproc.extend_from_slice(&settings);
    inproc.extend_from_slice(&DRIVE);
    let mem = json(&boomdyn(&inproc, dir.path()));
    assert_eq!(mem["settings"]["nozzle_spacing_m"], 0.25);
    for f in [
        "/cv_field",
        "/dose_ratio/min",
        "/dose_ratio/max",
        "/mean_dose_l_per_m2",
    ] {
        let (a, b) = (
            from.pointer(f).unwrap().as_f64().unwrap(),
            mem.pointer(f).unwrap().as_f64().unwrap(),
        );
        assert!(close(a, b), "{f}: from the folder {a}, in-process {b}");
    }
    // the folder's nozzles are 0.25 m apart: another spacing does not fit them
    refused(&["--from", "d25", "--nozzle-spacing", "0.5"], dir.path());
}

/// A spacing that is not a positive length, or one whose nozzle record would pass the
/// drive's memory bound, is refused before anything runs, by `drive` and by `deposit`.
#[test]
fn a_bad_nozzle_spacing_is_refused_by_drive_and_deposit() {
    let dir = tempfile::tempdir().unwrap();
    for spacing in ["0", "-0.5", "nan", "1e-7"] {
        let out = boomdyn(
            &["drive", "--out", "res", "--nozzle-spacing", spacing],
            dir.path(),
        );
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{spacing}: {stderr}");
        assert!(stderr.contains("--nozzle-spacing"), "{spacing}: {stderr}");
        assert!(!dir.path().join("res").exists(), "{spacing} wrote output");
        refused(&["--nozzle-spacing", spacing, "--grid", "1e-8"], dir.path());
    }
}
