//! The report's multibody and deposit sections: their in-process path (the drive's nozzle
//! rows handed to the deposit in memory) gives what the command line gives through
//! `boomdyn drive --out DIR` and `boomdyn deposit --from DIR`, and their helpers.

use boomdyn::deposit::{compute_deposit, run_deposit, DepositRequest, MotionSource};
use boomdyn::multibody::{nozzles_csv, summary_json, BlockSide};
use boomdyn::report::{change_phrase, rms_from, run_case, DriveCase};
use boomdyn::report::{nozzle_motion, settings};

/// `nozzles.csv` keeps 10 significant digits: the deposit figures read back from it differ
/// from the in-memory ones by rounding of that order.
const CSV_ROUNDING_REL: f64 = 1e-7;

/// A sum of 10^4 squares of a sampled sine: rounding only.
const RMS_TOL: f64 = 1e-12;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= CSV_ROUNDING_REL * a.abs().max(b.abs())
}

#[test]
fn report_deposit_equals_the_command_line_path() {
    let model = boomdyn::model::load_model(None).unwrap();
    let case = DriveCase::block(BlockSide::Left, 8.0);
    let drive = run_case(&model, &case).unwrap();
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("nozzles.csv"), nozzles_csv(&drive)).unwrap();
    std::fs::write(dir.path().join("summary.json"), summary_json(&drive)).unwrap();
    let cli = run_deposit(&DepositRequest {
        source: MotionSource::DriveFolder(dir.path().to_path_buf()),
        component: boomdyn::deposit::MotionComponent::Full,
        settings: settings(),
    })
    .unwrap();
    let mem = compute_deposit(&nozzle_motion(&drive, 0.0, "memory".into()), &settings()).unwrap();
    let (a, b) = (&cli.deposit.metrics, &mem.metrics);
    assert!(b.cv_field > 0.0, "the block moves the nozzles");
    for (x, y, what) in [
        (a.cv_field, b.cv_field, "cv_field"),
        (a.dose_ratio.min, b.dose_ratio.min, "dose ratio min"),
        (a.dose_ratio.max, b.dose_ratio.max, "dose ratio max"),
        (a.within_10_percent, b.within_10_percent, "within 10 %"),
        (a.within_25_percent, b.within_25_percent, "within 25 %"),
    ] {
        assert!(close(x, y), "{what}: command line {x}, in memory {y}");
    }
    // a later start drops the earlier samples and keeps the times
    let late = nozzle_motion(&drive, 1.0, "late".into());
    assert!(late.time_s[0] >= 1.0 && late.time_s[0] < 1.0 + drive.summary.dt_s);
    assert_eq!(late.time_s.len(), late.displacement_m[0].len());
}

#[test]
fn change_phrase_names_the_direction() {
    assert_eq!(
        change_phrase(&[0.02, 0.1]),
        ("raises", "2.0 to 10.0 %".into())
    );
    assert_eq!(
        change_phrase(&[-0.02, -0.1]),
        ("lowers", "2.0 to 10.0 %".into())
    );
    assert_eq!(
        change_phrase(&[-0.02, 0.1]),
        ("changes", "-2.0 to +10.0 %".into())
    );
}

#[test]
fn rms_over_whole_periods_of_a_sine() {
    let n = 10_000;
    let t: Vec<f64> = (0..2 * n).map(|k| k as f64 / n as f64).collect();
    // first half: zero; second half: one period of a unit sine
    let v = t.iter().map(|&x| {
        if x < 1.0 {
            0.0
        } else {
            (2.0 * std::f64::consts::PI * x).sin()
        }
    });
    let rms = rms_from(&t, v, 1.0);
    assert!((rms - 0.5f64.sqrt()).abs() < RMS_TOL, "{rms}");
}
