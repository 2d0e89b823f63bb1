//! Sweeps: the product of parameter lists, the structured fast stepper (exact, like the
//! general recursion), and the `boomdyn sweep` command.

use boomdyn::closed_form::{Cascade, CascadeParameters};
use boomdyn::excitation::RectangularPulse;
use boomdyn::model::load_model;
use boomdyn::sweep::SweepFile;

/// Both are exact: they differ by rounding only (dropped structural zeros are ~1e-17).
const EXACT_AGREEMENT: f64 = 1e-10;

#[test]
fn structured_stepper_equals_the_general_recursion() {
    let model = load_model(None).unwrap();
    for modes in [1, 10] {
        let cascade = Cascade::new(CascadeParameters::from_model(&model, modes).unwrap());
        let pulse = RectangularPulse {
            amplitude: 5200.0,
            duration: 0.06,
        };
        let fast = cascade
            .pulse_response_on_grid(&pulse, 1e-3, 3000)
            .unwrap()
            .unwrap();
        // the general first-order-hold recursion over the dense propagator
        let rows = cascade
            .force_system()
            .record_response(&pulse.to_record(3.0), 1e-3, 3000)
            .unwrap();
        let col = |i: usize| rows.iter().map(|y| y[i]).collect::<Vec<f64>>();
        // output rows of the force-driven system: y1, y2, y2'', tip_rel, tip_abs
        let general = boomdyn::closed_form::CascadeResponse {
            time: fast.time.clone(),
            input: fast.input.clone(),
            y1: Some(col(0)),
            y2: col(1),
            root_acceleration: col(2),
            tip_rel: col(3),
            tip_abs: col(4),
        };
        let peak = general.tip_abs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (signal, a, b) in [
            ("tip_abs", &fast.tip_abs, &general.tip_abs),
            ("tip_rel", &fast.tip_rel, &general.tip_rel),
            ("y2", &fast.y2, &general.y2),
            (
                "root_acceleration",
                &fast.root_acceleration,
                &general.root_acceleration,
            ),
        ] {
            let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(peak);
            let d = a
                .iter()
                .zip(b)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                d < EXACT_AGREEMENT * scale,
                "{modes} modes, {signal}: {d:e}"
            );
        }
    }
    // off-grid pulse edges are not for the fast path
    let cascade = Cascade::new(CascadeParameters::from_model(&model, 1).unwrap());
    let off = RectangularPulse {
        amplitude: 1.0,
        duration: 0.0505,
    };
    assert!(cascade
        .pulse_response_on_grid(&off, 1e-3, 10)
        .unwrap()
        .is_none());
}

#[test]
fn product_of_lists() {
    let model = load_model(None).unwrap();
    let file: SweepFile = toml::from_str(
        "speeds_kmh = [4.0, 8.0]\nlengths_m = [4.0, 5.0, 6.0]\nsections = [\"A\", \"B\"]\n",
    )
    .unwrap();
    let spec = file.expand(&model, "test").unwrap();
    assert_eq!(spec.len(), 12);
    let cases: Vec<_> = (0..spec.len()).map(|i| spec.case(i)).collect();
    assert!(cases
        .iter()
        .any(|c| c.section == "B" && c.model.boom.section.area == 2.09e-3));
    assert!(cases
        .iter()
        .all(|c| c.model.suspension.fixed_end_mass == 100.0));
}

#[test]
fn bad_lists_are_named() {
    let model = load_model(None).unwrap();
    let file: SweepFile = toml::from_str("lengths_m = [5.0, -1.0]\n").unwrap();
    let e = file.expand(&model, "s.toml").unwrap_err().to_string();
    assert!(
        e.contains("s.toml") && e.contains("lengths_m[1]") && e.contains("> 0"),
        "{e}"
    );
    let file: SweepFile = toml::from_str("sections = [\"Z\"]\n").unwrap();
    let e = file.expand(&model, "s.toml").unwrap_err().to_string();
    assert!(
        e.contains("sections[0]") && e.contains("unknown section"),
        "{e}"
    );
}

#[test]
fn sweep_command_writes_one_row_per_case() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args([
            "sweep",
            "--speeds",
            "4,6,8",
            "--m2",
            "50,100",
            "--threads",
            "2",
            "--out",
            "res",
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut reader = csv::Reader::from_path(dir.path().join("res/sweep.csv")).unwrap();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 6);
    // a bad list exits 2 and writes nothing
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(["sweep", "--m2", "0", "--out", "bad"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("fixed_end_mass_kg[0]"));
    assert!(!dir.path().join("bad").exists());
}
