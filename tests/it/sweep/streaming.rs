//! Streaming sweeps: lazy case decoding, row order for any thread count, shards and merge
//! (byte for byte), resume, refusals, the sample cap, CSV quoting, and each method against
//! `run`.

use std::path::Path;
use std::process::Command;

use boomdyn::model::load_model;
use boomdyn::sweep::{
    merge_shards, run_streaming, Shard, SweepFile, SweepMethod, SweepSettings, SweepSpec,
};

fn spec(toml_text: &str) -> SweepSpec {
    let file: SweepFile = toml::from_str(toml_text).unwrap();
    file.expand(&load_model(None).unwrap(), "test").unwrap()
}

const SMALL: &str = "speeds_kmh = [4.0, 6.0, 8.0]\nlengths_m = [4.0, 5.0]\n\
                     fixed_end_mass_kg = [50.0, 100.0, 150.0]\n";

fn settings(threads: usize, shard: Shard) -> SweepSettings {
    SweepSettings {
        method: SweepMethod::ClosedForm,
        modes: 1,
        dt: 1e-3,
        steps: 800,
        threads,
        progress: false,
        shard,
    }
}

fn rows(spec: &SweepSpec, s: &SweepSettings) -> Vec<u8> {
    let mut out = boomdyn::sweep::header();
    run_streaming(spec, s, 0, &mut out).unwrap();
    out
}

#[test]
fn case_index_decodes_the_nested_product() {
    let spec = spec(
        "speeds_kmh = [4.0, 8.0]\nlengths_m = [4.0, 5.0, 6.0]\nsections = [\"A\", \"B\"]\n\
         suspension_damping_n_s_per_m = [100.0, 200.0]\n",
    );
    assert_eq!(spec.len(), 24);
    let mut i = 0;
    for &(speed, _) in &spec.speeds {
        for section in &spec.sections {
            for &length in &spec.lengths {
                for &c2 in &spec.dampings {
                    let c = spec.case(i);
                    assert_eq!(c.index, i);
                    assert_eq!(
                        (c.speed, c.section.as_str(), c.model.boom.length),
                        (speed, section.name.as_str(), length)
                    );
                    assert_eq!(c.model.suspension.damping, c2);
                    assert_eq!(c.model.boom.section.area, section.area_m2);
                    i += 1;
                }
            }
        }
    }
}

#[test]
fn a_huge_product_is_not_built() {
    // 200 x 200 x 200 = 8e6 cases: formerly 8 GB of models before the first case ran
    let list = |a: f64| {
        (1..=200)
            .map(|k| format!("{}", a * k as f64))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let spec = spec(&format!(
        "lengths_m = [{}]\nfixed_end_mass_kg = [{}]\nsuspension_stiffness_n_per_m = [{}]\n",
        list(0.05),
        list(1.0),
        list(1000.0)
    ));
    assert_eq!(spec.len(), 8_000_000);
    let last = spec.case(7_999_999);
    assert_eq!(last.model.boom.length, 0.05 * 200.0);
    assert_eq!(last.model.suspension.stiffness, 200_000.0);
    // product beyond 2^53 cases is refused by name
    let big = (0..70_000)
        .map(|k| format!("{}.5", k + 1))
        .collect::<Vec<_>>()
        .join(",");
    let file: SweepFile = toml::from_str(&format!(
        "lengths_m = [{big}]\nfixed_end_mass_kg = [{big}]\nsuspension_stiffness_n_per_m = [{big}]\nsuspension_damping_n_s_per_m = [{big}]\n"
    ))
    .unwrap();
    let e = file
        .expand(&load_model(None).unwrap(), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("s.toml") && e.contains("lists"), "{e}");
}

#[test]
fn rows_are_the_same_bytes_for_any_thread_count() {
    let spec = spec(SMALL);
    let one = rows(&spec, &settings(1, Shard::WHOLE));
    for threads in [2, 3, 7] {
        assert_eq!(
            one,
            rows(&spec, &settings(threads, Shard::WHOLE)),
            "{threads}"
        );
    }
    let text = String::from_utf8(one).unwrap();
    let cases: Vec<u64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(cases, (0..18).collect::<Vec<_>>());
}

/// Writes the shards of `n` through the library, as `--shard K/N --out dir` does.
fn write_shards(dir: &Path, spec: &SweepSpec, n: u64, spec_text: &str) {
    for k in 0..n {
        let shard = Shard { index: k, count: n };
        let s = settings(2, shard);
        let header = boomdyn::sweep::header();
        let opened = boomdyn::sweep::open_output(
            dir,
            shard,
            true,
            spec_text,
            &header,
            shard.cases_of(spec.len()),
        )
        .unwrap();
        let mut f = opened.file;
        run_streaming(spec, &s, opened.done, &mut f).unwrap();
    }
}

#[test]
fn merged_shards_equal_the_single_run_byte_for_byte() {
    let spec = spec(SMALL);
    let whole = rows(&spec, &settings(2, Shard::WHOLE));
    // 18 cases: even and uneven splits, and more shards than cases
    for n in [1, 2, 4, 5, 18, 25] {
        let dir = tempfile::tempdir().unwrap();
        write_shards(dir.path(), &spec, n, "spec text\ncases = 18\n");
        let r = merge_shards(dir.path()).unwrap();
        assert_eq!((r.shards, r.rows), (n, 18));
        assert_eq!(
            std::fs::read(dir.path().join("sweep.csv")).unwrap(),
            whole,
            "{n}"
        );
    }
}

#[test]
fn merge_refuses_missing_duplicated_and_mismatched_shards() {
    let spec = spec(SMALL);
    let merge_err = |dir: &Path| merge_shards(dir).unwrap_err().to_string();
    let fresh = || {
        let dir = tempfile::tempdir().unwrap();
        write_shards(dir.path(), &spec, 3, "spec text\ncases = 18\n");
        dir
    };
    let d = fresh();
    std::fs::remove_file(d.path().join("sweep.1-of-3.csv")).unwrap();
    assert!(merge_err(d.path()).contains("shard 1 of 3 is missing"));
    assert!(!d.path().join("sweep.csv").exists());

    let d = fresh();
    std::fs::copy(
        d.path().join("sweep.1-of-3.csv"),
        d.path().join("sweep.01-of-3.csv"),
    )
    .unwrap();
    assert!(merge_err(d.path()).contains("duplicate"));

    let d = fresh();
    std::fs::write(d.path().join("sweep.2-of-3.spec"), "other\ncases = 18\n").unwrap();
    assert!(merge_err(d.path()).contains("another sweep"));

    let d = fresh();
    std::fs::copy(
        d.path().join("sweep.0-of-3.csv"),
        d.path().join("sweep.0-of-4.csv"),
    )
    .unwrap();
    assert!(merge_err(d.path()).contains("number of shards"));

    // a shard still running (its last rows missing)
    let d = fresh();
    let p = d.path().join("sweep.2-of-3.csv");
    let text = std::fs::read_to_string(&p).unwrap();
    let cut: Vec<&str> = text.lines().collect();
    std::fs::write(&p, cut[..cut.len() - 2].join("\n") + "\n").unwrap();
    assert!(merge_err(d.path()).contains("still running"));
    assert!(!d.path().join("sweep.csv").exists());
}

fn boomdyn(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

const CLI_SWEEP: [&str; 9] = [
    "sweep",
    "--speeds",
    "4,6,8",
    "--m2",
    "50,100,150",
    "--duration",
    "1",
    "--out",
    "o",
];

#[test]
fn cli_resume_skips_done_cases_and_refuses_another_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let ok = |out: std::process::Output| {
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    ok(boomdyn(dir.path(), &CLI_SWEEP));
    let csv = dir.path().join("o/sweep.csv");
    let full = std::fs::read(&csv).unwrap();
    // an interrupted run: 4 complete rows and half of the fifth
    let text = String::from_utf8(full.clone()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let cut = lines[..5].join("\n") + "\n" + &lines[5][..10];
    std::fs::write(&csv, cut).unwrap();
    let said = ok(boomdyn(dir.path(), &CLI_SWEEP));
    assert!(said.starts_with("5 cases, 4 already done"), "{said}");
    assert_eq!(std::fs::read(&csv).unwrap(), full);
    // nothing left
    assert!(ok(boomdyn(dir.path(), &CLI_SWEEP)).contains("nothing left"));
    // another sweep into the same folder is refused and leaves the file alone
    let mut other = CLI_SWEEP.to_vec();
    other[4] = "50,100";
    let out = boomdyn(dir.path(), &other);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("another sweep"));
    assert_eq!(std::fs::read(&csv).unwrap(), full);
    // rows out of order are not resumed
    let swapped = [lines[0], lines[2], lines[1]].join("\n") + "\n";
    std::fs::write(&csv, swapped).unwrap();
    let out = boomdyn(dir.path(), &CLI_SWEEP);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("expected case 0"));
}

#[test]
fn cli_shards_merge_to_the_single_run() {
    let dir = tempfile::tempdir().unwrap();
    assert!(boomdyn(dir.path(), &CLI_SWEEP).status.success());
    for k in 0..4 {
        let shard = format!("{k}/4");
        let mut args = CLI_SWEEP.to_vec();
        args[8] = "s";
        args.extend(["--shard", &shard, "--threads", "1"]);
        let out = boomdyn(dir.path(), &args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    assert!(boomdyn(dir.path(), &["sweep", "merge", "s"])
        .status
        .success());
    for f in ["sweep.csv", "sweep.spec"] {
        assert_eq!(
            std::fs::read(dir.path().join("s").join(f)).unwrap(),
            std::fs::read(dir.path().join("o").join(f)).unwrap(),
            "{f}"
        );
    }
    // bad shards exit 2 and write nothing
    for bad in ["4/4", "1/0", "-1/4", "01/4", "a/b"] {
        let out = boomdyn(dir.path(), &["sweep", "--shard", bad, "--out", "bad"]);
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("--shard"));
    }
    assert!(!dir.path().join("bad").exists());
}

#[test]
fn cli_sample_cap_applies() {
    let dir = tempfile::tempdir().unwrap();
    let out = boomdyn(
        dir.path(),
        &["sweep", "--dt", "1e-9", "--duration", "100", "--out", "o"],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("samples"));
    assert!(!dir.path().join("o").exists());
}

#[test]
fn section_names_with_commas_and_quotes_are_quoted() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("s.toml"),
        "sections = ['C, \"wide\"', \"A\"]\n[[custom_sections]]\nname = 'C, \"wide\"'\n\
         area_m2 = 1.8e-3\nsecond_moment_of_area_m4 = 1.5e-7\n",
    )
    .unwrap();
    let out = boomdyn(
        dir.path(),
        &["sweep", "--file", "s.toml", "--duration", "1", "--out", "o"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut r = csv::Reader::from_path(dir.path().join("o/sweep.csv")).unwrap();
    let recs: Vec<csv::StringRecord> = r.records().map(Result::unwrap).collect();
    assert_eq!(recs.len(), 2);
    assert_eq!(&recs[0][1], "C, \"wide\"");
    assert_eq!(recs[0].len(), boomdyn::sweep::COLUMNS.len());
    assert_eq!(&recs[0][5], "0.0018");
}

/// Each method's row carries the metrics `run` reports for the same case (same code path and
/// arithmetic: equal to the last bit).
#[test]
fn each_method_matches_run() {
    use boomdyn::run::{run, ExcitationRequest, Method, RunRequest};
    let model = load_model(None).unwrap();
    // 6 km/h: pulse edge on the 1 ms grid; 7 km/h: off it (the general recursion)
    let spec = spec("speeds_kmh = [6.0, 7.0]\npulse_force_n = 5000.0\n");
    let fe = boomdyn::fe::FeRequest {
        elements: 8,
        ..Default::default()
    };
    for method in [
        SweepMethod::ClosedForm,
        SweepMethod::FeModal(boomdyn::fe::FeRequest {
            solver: boomdyn::fe::Solver::Modal,
            ..fe
        }),
        SweepMethod::Fe(fe),
    ] {
        for i in 0..spec.len() {
            let case = spec.case(i);
            let mut scratch = boomdyn::sweep::Scratch::default();
            let m = method.solve(&case, 2, 1e-3, 1500, &mut scratch).unwrap();
            let mut req = RunRequest::defaults(&model).unwrap();
            req.speed = case.speed;
            req.excitation = ExcitationRequest::Pulse {
                force: Some(5000.0),
            };
            req.modes = 2;
            req.dt = 1e-3;
            req.duration = 1.5;
            let want = match method {
                SweepMethod::ClosedForm => run(&model, &req).unwrap().summary.methods.closed_form,
                SweepMethod::FeModal(f) | SweepMethod::Fe(f) => {
                    req.method = Method::Fe;
                    req.fe = f;
                    run(&model, &req).unwrap().summary.methods.fe.unwrap()
                }
                SweepMethod::Drive(_) => unreachable!("not in the list"),
            };
            assert_eq!(m.tip_abs, want.tip_abs, "{} case {i}", method.name());
            assert_eq!(m.tip_rel, want.tip_rel, "{} case {i}", method.name());
            assert_eq!(m.period_s, want.period_s);
            assert_eq!(m.settling_time_s, want.settling_time_s);
        }
    }
}
