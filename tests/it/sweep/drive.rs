//! `boomdyn sweep --method drive` (the flexible multibody sprayer per case) and the FE
//! methods' `elements` list: each row against `boomdyn drive` on the same case, case decoding,
//! row order for any thread count, resume, shards merged byte for byte, refusals. Short cases
//! (8 modes per boom, 0.5 s) keep the test time low.

use std::path::Path;
use std::process::Command;

use boomdyn::model::load_model;
use boomdyn::sweep::{
    run_streaming, DriveSweep, MethodFamily, RoadCase, Shard, SweepFile, SweepMethod,
    SweepSettings, SweepSpec, DRIVE_COLUMNS,
};

const DT_S: f64 = 1e-3;

/// serde_json's default float parser (no `float_roundtrip` feature) may miss the nearest
/// double by one unit in the last place.
const JSON_PARSE_ULPS: u64 = 1;
const STEPS: usize = 500;

fn drive_spec(toml_text: &str) -> SweepSpec {
    let file: SweepFile = toml::from_str(toml_text).unwrap();
    file.expand_for(&load_model(None).unwrap(), "test", MethodFamily::Drive)
        .unwrap()
}

fn drive_settings(threads: usize, shard: Shard) -> SweepSettings {
    SweepSettings {
        method: SweepMethod::Drive(DriveSweep::default()),
        modes: 0,
        dt: DT_S,
        steps: STEPS,
        threads,
        progress: false,
        shard,
    }
}

fn rows(spec: &SweepSpec, s: &SweepSettings) -> String {
    let mut out = boomdyn::sweep::header_of(&DRIVE_COLUMNS);
    run_streaming(spec, s, 0, &mut out).unwrap();
    String::from_utf8(out).unwrap()
}

fn records(text: &str) -> Vec<csv::StringRecord> {
    csv::Reader::from_reader(text.as_bytes())
        .records()
        .map(Result::unwrap)
        .collect()
}

fn col(name: &str) -> usize {
    DRIVE_COLUMNS.iter().position(|c| *c == name).unwrap()
}

const SIDES_AND_SPEEDS: &str = "speeds_kmh = [4.0, 6.0]\nblock_sides = [\"left\", \"right\"]\n\
                                boom_modes = [8]\n";

#[test]
fn drive_cases_decode_roads_then_modes_contacts_couplings_rolls() {
    let spec = drive_spec(
        "speeds_kmh = [4.0, 6.0]\nterrains = [\"block\", \"iso8608\"]\n\
         block_sides = [\"left\", \"both\"]\niso_classes = [\"C\", \"D\"]\nseeds = [1, 2, 3]\n\
         boom_modes = [8, \"full\"]\ncouplings = [\"two-way\", \"one-way\"]\n\
         roll_suspensions = [\"spring\", \"locked\"]\nelements = [20, 40]\n",
    );
    // roads: 2 block sides + 2 classes x 3 seeds
    assert_eq!(spec.drive.roads.len(), 8);
    assert_eq!(spec.len(), 2 * 2 * 8 * 2 * 2 * 2);
    let mut i = 0;
    for &roll in &[false, true] {
        for &coupling in &spec.drive.couplings {
            for &contact in &spec.drive.contacts {
                for &modes in &[Some(8), None] {
                    for road in &spec.drive.roads {
                        for elements in [20, 40] {
                            for &(speed, _) in &spec.speeds {
                                let c = spec.case(i);
                                assert_eq!(c.speed, speed);
                                assert_eq!(c.elements, Some(elements));
                                assert_eq!(&c.drive.road, road);
                                assert_eq!(c.drive.boom_modes, modes);
                                assert_eq!(c.drive.contact, contact);
                                assert_eq!(c.drive.coupling, coupling);
                                assert_eq!(c.drive.roll_locked, roll);
                                i += 1;
                            }
                        }
                    }
                }
            }
        }
    }
    assert_eq!(i, spec.len());
    // the ISO roads: class by class, the seed fastest
    assert!(matches!(
        spec.drive.roads[3],
        RoadCase::Iso8608 {
            seed: 2,
            correlated: false,
            ..
        }
    ));
    // ISO lists alone select ISO roads only
    let iso = drive_spec("seeds = [5, 6]\n");
    assert_eq!(iso.drive.roads.len(), 2);
    assert!(iso
        .drive
        .roads
        .iter()
        .all(|r| matches!(r, RoadCase::Iso8608 { .. })));
}

#[test]
fn drive_lists_are_refused_where_they_do_not_apply() {
    let model = load_model(None).unwrap();
    let err = |text: &str, family: MethodFamily| {
        let file: SweepFile = toml::from_str(text).unwrap();
        file.expand_for(&model, "s.toml", family)
            .unwrap_err()
            .to_string()
    };
    let e = err("block_sides = [\"left\"]\n", MethodFamily::ClosedForm);
    assert!(e.contains("s.toml") && e.contains("block_sides"), "{e}");
    let e = err("elements = [8]\n", MethodFamily::ClosedForm);
    assert!(e.contains("elements"), "{e}");
    let e = err("pulse_force_n = 5000.0\n", MethodFamily::Drive);
    assert!(e.contains("pulse_force_n"), "{e}");
    let e = err("block_sides = [\"top\"]\n", MethodFamily::Drive);
    assert!(e.contains("block_sides[0]") && e.contains("top"), "{e}");
    let e = err("iso_classes = [\"Z\"]\n", MethodFamily::Drive);
    assert!(e.contains("iso_classes[0]"), "{e}");
    // 8 elements have 16 degrees of freedom per boom
    let e = err("elements = [8]\nboom_modes = [17]\n", MethodFamily::Drive);
    assert!(e.contains("boom_modes[0]") && e.contains("16"), "{e}");
    let e = err("boom_modes = [\"all\"]\n", MethodFamily::Drive);
    assert!(e.contains("boom_modes[0]") && e.contains("full"), "{e}");
    let e = err(
        "terrains = [\"iso8608\"]\nblock_sides = [\"left\"]\n",
        MethodFamily::Drive,
    );
    assert!(e.contains("block_sides"), "{e}");
    // speeds outside the pulse table need no pulse force for the drive
    let file: SweepFile = toml::from_str("speeds_kmh = [30.0]\n").unwrap();
    assert!(file.expand(&model, "s").is_err());
    assert!(file.expand_for(&model, "s", MethodFamily::Drive).is_ok());
}

#[test]
fn drive_rows_are_the_same_bytes_for_any_thread_count_and_mirror() {
    let spec = drive_spec(SIDES_AND_SPEEDS);
    assert_eq!(spec.len(), 4);
    let one = rows(&spec, &drive_settings(1, Shard::WHOLE));
    for threads in [2, 3] {
        assert_eq!(one, rows(&spec, &drive_settings(threads, Shard::WHOLE)));
    }
    let recs = records(&one);
    assert_eq!(recs.len(), 4);
    for (i, r) in recs.iter().enumerate() {
        assert_eq!(r.len(), DRIVE_COLUMNS.len());
        assert_eq!(r[0].parse::<usize>().unwrap(), i);
    }
    // the left-only and right-only crossings are mirror images (issue 13's mirror check at
    // 1e-9 relative): the row's tips and wheels are assigned to the right columns
    const MIRROR_RELATIVE: f64 = 1e-9;
    let num = |r: &csv::StringRecord, c: &str| r[col(c)].parse::<f64>().unwrap();
    for speed in 0..2 {
        let (left, right) = (&recs[speed], &recs[2 + speed]);
        assert_eq!(&left[col("block_side")], "left");
        assert_eq!(&right[col("block_side")], "right");
        let scale = num(left, "tip_left_abs_max_m").abs();
        for (a, b, sign) in [
            ("tip_left_abs_max_m", "tip_right_abs_max_m", 1.0),
            ("tip_left_abs_min_m", "tip_right_abs_min_m", 1.0),
            ("roll_max_rad", "roll_min_rad", -1.0),
        ] {
            let d = (num(left, a) - sign * num(right, b)).abs();
            let s = if a.starts_with("roll") {
                num(left, a).abs()
            } else {
                scale
            };
            assert!(d <= MIRROR_RELATIVE * s, "{a} vs {b}: {d:e}");
        }
        for (a, b) in [("front_left", "front_right"), ("rear_left", "rear_right")] {
            let (fa, fb) = (
                num(left, &format!("{a}_peak_force_n")),
                num(right, &format!("{b}_peak_force_n")),
            );
            assert!((fa - fb).abs() <= MIRROR_RELATIVE * fa, "{a}: {fa} vs {fb}");
            assert_eq!(
                num(left, &format!("{a}_airborne_s")),
                num(right, &format!("{b}_airborne_s"))
            );
        }
        // the block under the left track lifts the left tip more than the right one
        assert!(num(left, "tip_left_abs_max_m") > num(left, "tip_right_abs_max_m"));
    }
}

fn boomdyn(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn ok(out: std::process::Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// 8 cases: 2 speeds x (block left, block both, ISO class C seeds 1 and 2).
const CLI_DRIVE: [&str; 17] = [
    "sweep",
    "--method",
    "drive",
    "--boom-modes",
    "8",
    "--duration",
    "0.5",
    "--speeds",
    "4,6",
    "--terrains",
    "block,iso8608",
    "--block-sides",
    "left,both",
    "--iso-classes",
    "C",
    "--out",
    "o",
];

#[test]
fn cli_drive_rows_equal_boomdyn_drive_on_each_case() {
    let dir = tempfile::tempdir().unwrap();
    let mut args = CLI_DRIVE.to_vec();
    args.extend(["--seeds", "1,2"]);
    ok(boomdyn(dir.path(), &args));
    let text = std::fs::read_to_string(dir.path().join("o/sweep.csv")).unwrap();
    let recs = records(&text);
    assert_eq!(recs.len(), 8);
    // case 3: 6 km/h, block under both; case 6: 4 km/h, class C seed 2
    for (case, drive_args) in [
        (3usize, vec!["--speed", "6", "--block-side", "both"]),
        (
            6,
            vec![
                "--speed",
                "4",
                "--terrain",
                "iso8608",
                "--iso-class",
                "C",
                "--seed",
                "2",
            ],
        ),
    ] {
        let r = &recs[case];
        let mut a = vec![
            "drive",
            "--boom-modes",
            "8",
            "--duration",
            "0.5",
            "--format",
            "json",
        ];
        a.extend(drive_args);
        let json: serde_json::Value = serde_json::from_str(&ok(boomdyn(dir.path(), &a))).unwrap();
        let num = |c: &str| r[col(c)].parse::<f64>().unwrap();
        let j = |p: &str| json.pointer(p).unwrap().as_f64().unwrap();
        // the same code path: equal to the last bit (the CSV keeps the shortest round trip),
        // read back from JSON within JSON_PARSE_ULPS
        let same = |c: &str, p: &str| {
            let (a, b) = (num(c), j(p));
            let ulps = (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs();
            assert!(ulps <= JSON_PARSE_ULPS, "case {case} {c}: {a:e} vs {b:e}");
        };
        same("tip_left_abs_max_m", "/tips/left/max");
        same("tip_left_abs_min_m", "/tips/left/min");
        same("tip_right_abs_max_m", "/tips/right/max");
        same("tip_right_abs_min_m", "/tips/right/min");
        same("roll_max_rad", "/roll/max");
        same("roll_min_rad", "/roll/min");
        for w in ["front_left", "front_right", "rear_left", "rear_right"] {
            same(
                &format!("{w}_peak_force_n"),
                &format!("/wheels/{w}/peak_force_n"),
            );
            same(
                &format!("{w}_airborne_s"),
                &format!("/wheels/{w}/airborne_s"),
            );
        }
    }
    assert_eq!(&recs[6][col("terrain")], "iso8608");
    assert_eq!(&recs[6][col("iso_class")], "C");
    assert_eq!(&recs[6][col("seed")], "2");
    assert_eq!(&recs[6][col("block_side")], "");
}

#[test]
fn cli_drive_resume_and_shards_merge_to_the_single_run() {
    let dir = tempfile::tempdir().unwrap();
    let said = ok(boomdyn(dir.path(), &CLI_DRIVE));
    assert!(said.starts_with("6 cases"), "{said}");
    let csv = dir.path().join("o/sweep.csv");
    let full = std::fs::read(&csv).unwrap();
    // an interrupted run: 2 complete rows and part of the third
    let text = String::from_utf8(full.clone()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    std::fs::write(&csv, lines[..3].join("\n") + "\n" + &lines[3][..12]).unwrap();
    let said = ok(boomdyn(dir.path(), &CLI_DRIVE));
    assert!(said.starts_with("4 cases, 2 already done"), "{said}");
    assert_eq!(std::fs::read(&csv).unwrap(), full);
    // another drive sweep (other contact) into the folder is refused
    let mut other = CLI_DRIVE.to_vec();
    other.extend(["--contacts", "point"]);
    let out = boomdyn(dir.path(), &other);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("another sweep"));
    // 6 cases over 4 shards (uneven), one thread each, merged
    for k in 0..4 {
        let shard = format!("{k}/4");
        let mut args = CLI_DRIVE.to_vec();
        args[16] = "s";
        args.extend(["--shard", &shard, "--threads", "1"]);
        ok(boomdyn(dir.path(), &args));
    }
    ok(boomdyn(dir.path(), &["sweep", "merge", "s"]));
    for f in ["sweep.csv", "sweep.spec"] {
        assert_eq!(
            std::fs::read(dir.path().join("s").join(f)).unwrap(),
            std::fs::read(dir.path().join("o").join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn cli_drive_bad_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for (args, field) in [
        (
            vec!["sweep", "--block-sides", "left", "--out", "bad"],
            "block_sides",
        ),
        (
            vec![
                "sweep",
                "--method",
                "drive",
                "--pulse-force",
                "5000",
                "--out",
                "bad",
            ],
            "pulse_force_n",
        ),
        (
            vec!["sweep", "--method", "drive", "--modes", "2", "--out", "bad"],
            "--modes",
        ),
        (
            vec![
                "sweep",
                "--method",
                "drive",
                "--boom-modes",
                "0",
                "--out",
                "bad",
            ],
            "boom_modes[0]",
        ),
        (
            vec![
                "sweep",
                "--method",
                "drive",
                "--seeds",
                "1",
                "--terrains",
                "mud",
                "--out",
                "bad",
            ],
            "terrains[0]",
        ),
        (
            vec![
                "sweep", "--method", "drive", "--speeds", "0", "--out", "bad",
            ],
            "speeds_kmh[0]",
        ),
        (
            vec![
                "sweep",
                "--method",
                "drive",
                "--elements",
                "0",
                "--out",
                "bad",
            ],
            "elements[0]",
        ),
        // the drive's step cap (2e6), found on the first case before anything is written
        (
            vec![
                "sweep",
                "--method",
                "drive",
                "--duration",
                "3000",
                "--out",
                "bad",
            ],
            "--duration",
        ),
        (
            vec!["sweep", "--substeps", "2", "--out", "bad"],
            "--substeps",
        ),
    ] {
        let out = boomdyn(dir.path(), &args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(e.contains(field), "{args:?}: {e}");
    }
    assert!(!dir.path().join("bad").exists());
}

/// The FE methods' `elements` list: each row is the single-mesh sweep's row of that mesh, and
/// names its mesh.
#[test]
fn fe_elements_list_sweeps_the_mesh() {
    let model = load_model(None).unwrap();
    let file: SweepFile = toml::from_str("speeds_kmh = [6.0]\nelements = [4, 8]\n").unwrap();
    let spec = file.expand_for(&model, "test", MethodFamily::Fe).unwrap();
    assert_eq!(spec.len(), 2);
    let modal = |elements| {
        SweepMethod::FeModal(boomdyn::fe::FeRequest {
            solver: boomdyn::fe::Solver::Modal,
            elements,
            ..Default::default()
        })
    };
    let single: SweepFile = toml::from_str("speeds_kmh = [6.0]\n").unwrap();
    let single = single.expand(&model, "test").unwrap();
    let mut scratch = boomdyn::sweep::Scratch::default();
    let mut tips = Vec::new();
    for (i, n) in [4usize, 8].into_iter().enumerate() {
        let case = spec.case(i as u64);
        assert_eq!(case.elements, Some(n));
        let got = modal(boomdyn::fe::DEFAULT_ELEMENTS)
            .solve_case(&case, 2, DT_S, 800, &mut scratch)
            .unwrap();
        let want = modal(n)
            .solve_case(&single.case(0), 2, DT_S, 800, &mut scratch)
            .unwrap();
        assert_eq!(got, want, "{n} elements");
        tips.push(got.tip_range().0);
    }
    // the meshes differ, so the list is not ignored
    assert_ne!(tips[0], tips[1]);
    // through the CLI: the elements column
    let dir = tempfile::tempdir().unwrap();
    ok(boomdyn(
        dir.path(),
        &[
            "sweep",
            "--method",
            "fe-modal",
            "--elements",
            "4,8",
            "--duration",
            "0.5",
            "--out",
            "o",
        ],
    ));
    let text = std::fs::read_to_string(dir.path().join("o/sweep.csv")).unwrap();
    let recs = records(&text);
    let e = boomdyn::sweep::FE_COLUMNS
        .iter()
        .position(|c| *c == "elements")
        .unwrap();
    assert_eq!(
        recs.iter().map(|r| r[e].to_string()).collect::<Vec<_>>(),
        ["4", "8"]
    );
}
