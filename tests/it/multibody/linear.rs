//! The multibody model's road and its exact linear reference (issue 13).
//!
//! Linear reference (`boomdyn::multibody::linear`): static consistency (the layout's tyre
//! loads balance the weights; a uniform road lift is a rigid heave of the whole sprayer), its
//! symmetric limit equals the coupled 1-D FE model of `boomdyn run --coupling coupled` with the
//! corrected axle mass, the mirror property, and the rapier model against it on a small bump.
//!
//! Terrain: an ISO 8608 profile's Welch PSD follows `Gd(n0) (n / n0)^-2` octave by octave;
//! the same seed gives the same profile bit for bit; the block's heights; a terrain file's
//! errors name the file, the line, the value and the rule.

use std::path::Path;

use boomdyn::excitation::PiecewiseLinear;
use boomdyn::metrics::welch_psd;
use boomdyn::model::Model;
use boomdyn::multibody::ContactModel;
use boomdyn::multibody::{BoomCoupling, DriveWorld, Sample, WorldOptions};
use boomdyn::multibody::{HalfSineBump, RoadProfile};
use boomdyn::multibody::{Layout, LayoutOptions};
use boomdyn::multibody::{LinearModel, HEAVE};
use boomdyn::terrain::{
    parse_profile_csv, Iso8608Class, Iso8608Profile, Road, RoadFeature, Side, Track,
};
use boomdyn::InputError;

/// Issue 13's bound on each octave's power of a generated profile against the target.
const PSD_OCTAVE_TOL: f64 = 0.15;

/// Welch segment: 2^13 of the 2^16 samples of a 1 km profile (125 m), so the lowest octave
/// (0.05-0.1 cycles/m) holds 6 bins; 15 half-overlapping segments.
const WELCH_SEGMENT: usize = 1 << 13;

/// The octave bands of the check, cycles/m: 0.05 * 2^k up to 5 (the last one clipped at 5).
fn octaves() -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut lo: f64 = 0.05;
    while lo < 5.0 - 1e-12 {
        out.push((lo, (2.0 * lo).min(5.0)));
        lo *= 2.0;
    }
    out
}

/// Relative error of each octave's power, measured against the integral of the target PSD
/// over the same Welch bins.
fn octave_errors(class: Iso8608Class, seed: u64, track: Track) -> Vec<((f64, f64), f64)> {
    let profile = Iso8608Profile {
        class,
        seed,
        correlated: false,
        length_m: 1000.0,
    };
    let tracks = profile.generate().unwrap();
    let h = &tracks.heights(track)[..profile.samples()];
    let psd = welch_psd(h, profile.spacing_m(), WELCH_SEGMENT).unwrap();
    let df = psd.frequencies[1] - psd.frequencies[0];
    octaves()
        .into_iter()
        .map(|(lo, hi)| {
            let measured = psd.band_power(lo, hi);
            let target: f64 = psd
                .frequencies
                .iter()
                .filter(|f| (lo..hi).contains(*f))
                .map(|&f| class.target_psd_m3(f) * df)
                .sum();
            ((lo, hi), measured / target - 1.0)
        })
        .collect()
}

#[test]
fn iso8608_profile_psd_follows_the_class_in_every_octave() {
    // three classes and seeds in the test; PSD_SEED_SCAN=N widens it to seeds 0..N of class D
    let scan: u64 = std::env::var("PSD_SEED_SCAN")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let mut cases = vec![
        (Iso8608Class::D, 1),
        (Iso8608Class::A, 42),
        (Iso8608Class::F, 7),
    ];
    cases.extend((0..scan).map(|s| (Iso8608Class::D, s)));
    let mut worst = vec![0.0f64; octaves().len()];
    for (class, seed) in cases {
        for track in [Track::Left, Track::Right] {
            for (i, ((lo, hi), err)) in octave_errors(class, seed, track).into_iter().enumerate() {
                worst[i] = worst[i].max(err.abs());
                assert!(
                    err.abs() < PSD_OCTAVE_TOL,
                    "class {class:?} seed {seed} {track:?} octave {lo}-{hi}: {err}"
                );
            }
        }
    }
    for ((lo, hi), w) in octaves().into_iter().zip(&worst) {
        println!(
            "octave {lo:.3}-{hi:.3} cycles/m: worst |error| {:.2} %",
            100.0 * w
        );
    }
}

#[test]
fn iso8608_same_seed_same_profile_bit_for_bit() {
    let p = Iso8608Profile {
        class: Iso8608Class::D,
        seed: 2024,
        correlated: false,
        length_m: 1000.0,
    };
    let a = p.generate().unwrap();
    // generated on another thread: no dependence on the thread that draws it
    let b = std::thread::spawn(move || p.generate().unwrap())
        .join()
        .unwrap();
    for track in [Track::Left, Track::Right] {
        let (ha, hb) = (a.heights(track), b.heights(track));
        assert!(ha.iter().zip(hb).all(|(x, y)| x.to_bits() == y.to_bits()));
    }
    let other = Iso8608Profile { seed: 2025, ..p }.generate().unwrap();
    assert_ne!(other.heights(Track::Left), a.heights(Track::Left));
}

#[test]
fn block_heights_under_each_side() {
    for side in [Side::Left, Side::Right, Side::Both] {
        let road = Road::Feature(RoadFeature::paper_block(3.0, side).unwrap());
        for track in [Track::Left, Track::Right] {
            let on = road.height(track, 3.05);
            assert_eq!(on, if side.covers(track) { 0.1 } else { 0.0 });
            assert_eq!(road.height(track, 2.95), 0.0);
            assert_eq!(road.height(track, 3.15), 0.0);
        }
    }
}

fn record_error(text: &str) -> (usize, String) {
    match parse_profile_csv(text, Path::new("road.csv")) {
        Err(InputError::Record {
            file,
            line,
            message,
        }) => {
            assert_eq!(file, Path::new("road.csv"));
            (line, message)
        }
        other => panic!("expected a record error, got {other:?}"),
    }
}

#[test]
fn terrain_file_reads_and_names_its_errors() {
    let ok = "x_m,left_m,right_m\n0,0,0\n1,0.02,-0.01\n\n# a comment\n2, 0.02 ,0\n";
    let tracks = parse_profile_csv(ok, Path::new("road.csv")).unwrap();
    let road = Road::Sampled(tracks);
    assert!((road.height(Track::Left, 0.5) - 0.01).abs() < 1e-15);
    assert_eq!(road.height(Track::Right, 10.0), 0.0);
    assert_eq!(road.height(Track::Left, -1.0), 0.0);

    let (line, msg) = record_error("x,left,right\n0,0,0\n");
    assert_eq!(line, 1);
    assert!(msg.contains("x_m,left_m,right_m"), "{msg}");
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0,0\n1,abc,0\n");
    assert_eq!(line, 3);
    assert!(
        msg.contains("left_m") && msg.contains("abc") && msg.contains("number"),
        "{msg}"
    );
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0,0\n1,0,inf\n");
    assert_eq!(line, 3);
    assert!(msg.contains("right_m") && msg.contains("finite"), "{msg}");
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0,0\n2,0,0\n1.5,0,0\n");
    assert_eq!(line, 4);
    assert!(
        msg.contains("x_m") && msg.contains("1.5") && msg.contains("decrease"),
        "{msg}"
    );
    let (line, msg) = record_error("x_m,left_m,right_m\n0,0\n");
    assert_eq!(line, 2);
    assert!(
        msg.contains("3 fields") || msg.contains("must have 3"),
        "{msg}"
    );
    let (_, msg) = record_error("x_m,left_m,right_m\n");
    assert!(msg.contains("no samples"), "{msg}");
}

// ---------------------------------------------------------------------------------------
// linear reference

/// Exact algebra on forces of order 1e4 N: rounding.
const STATIC_TOL: f64 = 1e-9;
/// Two exact solvers of the same linear model (FOH matrix exponential vs diffsol at rtol
/// 1e-8), their inputs sampled at 1 ms: the FOH input error `u'' dt^2 / 8` is ~4e-6 of the
/// bump; issue 13's bound.
const SYMMETRIC_LIMIT_TOL: f64 = 1e-3;
/// Mirror images computed by the same arithmetic on mirrored matrices: rounding only
/// (issue 13's bound).
const MIRROR_TOL: f64 = 1e-9;
/// Left and right tips under a symmetric input with 40-element booms: the rounding of
/// `M^-1` (condition ~1e7 with the FE boom) reaches 2e-9 of the tip; measured 2.3e-9.
const SYMMETRIC_TIPS_TOL: f64 = 1e-8;
/// Chain steps per 1 ms output step in the rapier-vs-linear check: none (the default step).
const RAPIER_SUBSTEPS: usize = 1;
/// Second order: the change of the tip histories from 1 to 0.5 ms over that from 0.5 to
/// 0.25 ms must exceed 3 (about 4 for a second-order step, 2 for a first-order one).
const RAPIER_ORDER_RATIO: f64 = 3.0;
/// Issue 13's bound for rapier against the linear reference on the 1 mm bump.
const RAPIER_LINEAR_TOL: f64 = 1e-3;

const SPEED_6_KMH: f64 = 6.0 / 3.6;
const BUMP_START_M: f64 = 0.5;
const BUMP_LENGTH_M: f64 = 1.0;

fn model() -> Model {
    boomdyn::model::load_model(None).unwrap()
}

fn layout_of(model: &Model, elements: usize, modes: Option<usize>, roll_locked: bool) -> Layout {
    let options = LayoutOptions {
        elements,
        boom_modes: modes,
        roll_locked,
    };
    Layout::from_model(model, &options).unwrap()
}

fn bump(height: f64, side: Side) -> HalfSineBump {
    HalfSineBump {
        start: BUMP_START_M,
        length: BUMP_LENGTH_M,
        height,
        side,
    }
}

fn bump_edges() -> [f64; 2] {
    [BUMP_START_M, BUMP_START_M + BUMP_LENGTH_M]
}

fn peak(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// max |a - b| / max |b|.
fn error_over_peak(a: &[f64], b: &[f64]) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / peak(b)
}

#[test]
fn linear_static_consistency() {
    let model = model();
    for locked in [false, true] {
        let layout = layout_of(&model, 10, None, locked);
        // the tyre loads balance every weight in heave, pitch and roll at q = 0
        let r = LinearModel::static_residual(&layout);
        let w = layout.total_mass_kg() * layout.gravity_m_s2;
        for v in r {
            assert!(v.abs() <= STATIC_TOL * w, "static residual {r:?}");
        }
        // a uniform lift h of the road: K q = K_u u is solved by a rigid heave h
        let lin = LinearModel::from_layout(&layout).unwrap();
        let n = lin.dofs();
        let h = 0.01;
        for i in 0..n {
            let kq = lin.stiffness[(i, HEAVE)] * h;
            let ku: f64 = (0..4).map(|w| lin.road_stiffness[(i, w)] * h).sum();
            assert!(
                (kq - ku).abs() <= STATIC_TOL * w * h,
                "row {i}: {kq} vs {ku}"
            );
        }
    }
}

/// The model of the symmetric limit: chassis pitch index 1, centre of mass and mount at hub
/// height, mount above the front axle, frame centre of mass at the mount, no frame pitch
/// inertia.
fn symmetric_limit_model() -> Model {
    let mut m = model();
    let mb = &mut m.multibody;
    mb.chassis_pitch_dynamic_index = 1.0;
    mb.chassis_com_height_above_hubs = 0.0;
    mb.mount_height_above_hubs = 0.0;
    mb.mount_x = 0.0;
    mb.frame_com_ahead_of_mount = 0.0;
    mb.frame_com_above_mount = 0.0;
    mb.frame_inertia[1] = 0.0;
    m
}

#[test]
fn linear_symmetric_limit_is_the_coupled_run() {
    use boomdyn::fe::{Coupling, FeRequest, Solver};
    use boomdyn::run::{ExcitationRequest, Method, RunRequest};
    let model = symmetric_limit_model();
    let elements = 40;
    let layout = layout_of(&model, elements, None, true);
    let lin = LinearModel::from_layout(&layout).unwrap();
    let (dt, duration): (f64, f64) = (1e-3, 3.0);
    let steps = (duration / dt).round() as usize;
    let road = bump(1e-3, Side::Both);
    let samples = lin
        .respond(&road, SPEED_6_KMH, dt, steps, &bump_edges())
        .unwrap();
    // the coupled run, driven by F = k1 u + c1 u' of the front road
    let (k1, c1) = (model.sprayer.tyre_stiffness, model.sprayer.tyre_damping);
    let mut times: Vec<f64> = (0..=steps).map(|k| k as f64 * dt).collect();
    times.extend(bump_edges().iter().map(|x| x / SPEED_6_KMH));
    times.sort_by(f64::total_cmp);
    times.dedup_by(|b, a| (*b - *a).abs() < 1e-12);
    let force: Vec<f64> = times
        .iter()
        .map(|&t| {
            let x = SPEED_6_KMH * t;
            let u = road.height(Track::Left, x);
            let s = BUMP_START_M;
            let rate = if (s..=s + BUMP_LENGTH_M).contains(&x) {
                let k = std::f64::consts::PI / BUMP_LENGTH_M;
                1e-3 * k * (k * (x - s)).cos() * SPEED_6_KMH
            } else {
                0.0
            };
            k1 * u + c1 * rate
        })
        .collect();
    let record = PiecewiseLinear::new(times, force).unwrap();
    let mut request = RunRequest::defaults(&model).unwrap();
    request.speed = crate::support::mps(SPEED_6_KMH);
    request.dt = dt;
    request.duration = duration;
    request.method = Method::Fe;
    request.fe = FeRequest {
        elements,
        coupling: Coupling::Coupled,
        solver: Solver::diffsol(),
        ..FeRequest::default()
    };
    request.excitation = ExcitationRequest::ForceRecord {
        path: "k1 u + c1 u'".into(),
        record,
    };
    let run = boomdyn::run::run(&model, &request).unwrap();
    let fe = run.fe.unwrap();
    let y1_run = fe.y1.unwrap();
    let x_front = layout.wheels[0].hub_m[0];
    let x_c = layout.chassis.com_m[0];
    let y1: Vec<f64> = samples
        .iter()
        .map(|s| s.heave - (x_front - x_c) * s.pitch)
        .collect();
    let y2: Vec<f64> = samples.iter().map(|s| s.frame_z).collect();
    let tip: Vec<f64> = samples.iter().map(|s| s.tip_abs[0]).collect();
    let n = y1_run.len().min(y1.len());
    let errors = [
        ("y1", error_over_peak(&y1[..n], &y1_run[..n])),
        ("y2", error_over_peak(&y2[..n], &fe.y2[..n])),
        ("tip_abs", error_over_peak(&tip[..n], &fe.tip_abs[..n])),
    ];
    println!("symmetric limit vs coupled run (max |diff| / peak): {errors:?}");
    for (name, e) in errors {
        assert!(e < SYMMETRIC_LIMIT_TOL, "{name}: {e}");
    }
    // both tips alike, no roll
    for s in &samples {
        assert!(s.roll.abs() < MIRROR_TOL, "roll {} at {}", s.roll, s.t);
        let d = (s.tip_abs[0] - s.tip_abs[1]).abs();
        assert!(
            d <= SYMMETRIC_TIPS_TOL * peak(&tip),
            "tips differ by {d} at {}",
            s.t
        );
    }
}

#[test]
fn linear_mirror_property() {
    let model = model();
    let layout = layout_of(&model, 8, None, false);
    let lin = LinearModel::from_layout(&layout).unwrap();
    let (dt, steps) = (1e-3, 3000);
    let run = |side| {
        lin.respond(&bump(1e-3, side), SPEED_6_KMH, dt, steps, &bump_edges())
            .unwrap()
    };
    let (left, right, both) = (run(Side::Left), run(Side::Right), run(Side::Both));
    let scale = |f: &dyn Fn(&Sample) -> f64| left.iter().map(f).fold(0.0f64, |a, x| a.max(x.abs()));
    let s_tip = scale(&|s| s.tip_abs[0]);
    let s_roll = scale(&|s| s.roll);
    let s_heave = scale(&|s| s.heave);
    for ((l, r), b) in left.iter().zip(&right).zip(&both) {
        assert!((l.tip_abs[0] - r.tip_abs[1]).abs() <= MIRROR_TOL * s_tip);
        assert!((l.tip_abs[1] - r.tip_abs[0]).abs() <= MIRROR_TOL * s_tip);
        assert!((l.roll + r.roll).abs() <= MIRROR_TOL * s_roll);
        assert!((l.frame_roll + r.frame_roll).abs() <= MIRROR_TOL * s_roll);
        assert!((l.heave - r.heave).abs() <= MIRROR_TOL * s_heave);
        assert!((l.pitch - r.pitch).abs() <= MIRROR_TOL * scale(&|s| s.pitch));
        assert!(b.roll.abs() < MIRROR_TOL);
        assert!((b.tip_abs[0] - b.tip_abs[1]).abs() <= MIRROR_TOL * s_tip);
    }
}

/// rapier (point contact, two-way) against the linear reference on a half-sine bump of
/// `height` under the left track at 6 km/h: error over peak of tip_left_abs, tip_right_abs
/// and roll, output every 1 ms, rapier stepped `substeps` times per output step.
fn rapier_vs_linear(height: f64, substeps: usize, duration: f64) -> [f64; 3] {
    rapier_and_linear(height, substeps, duration).0
}

/// As [`rapier_vs_linear`], with the rapier histories of the three series.
fn rapier_and_linear(height: f64, substeps: usize, duration: f64) -> ([f64; 3], [Vec<f64>; 3]) {
    let model = model();
    // 10 elements keep the test fast; RAPIER_ELEMENTS=40 runs the default mesh
    let elements = std::env::var("RAPIER_ELEMENTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let layout = layout_of(&model, elements, None, false);
    let out_dt = 1e-3;
    let steps = (duration / out_dt).round() as usize;
    let road = bump(height, Side::Left);
    let lin = LinearModel::from_layout(&layout)
        .unwrap()
        .respond(&road, SPEED_6_KMH, out_dt, steps, &bump_edges())
        .unwrap();
    let options = WorldOptions {
        speed: crate::support::mps(SPEED_6_KMH),
        dt: out_dt / substeps as f64,
        contact: ContactModel::Point,
        coupling: BoomCoupling::TwoWay,
        initial_heave_velocity: 0.0,
        dampers_off: false,
    };
    let mut world = DriveWorld::new(&layout, Box::new(road), &options).unwrap();
    let mut rapier = vec![world.sample()];
    for _ in 0..steps {
        let mut s = world.sample();
        for _ in 0..substeps {
            s = world.step().unwrap();
        }
        rapier.push(s);
    }
    let pick = |v: &[Sample], f: fn(&Sample) -> f64| v.iter().map(f).collect::<Vec<f64>>();
    let fs: [fn(&Sample) -> f64; 3] = [|s| s.tip_abs[0], |s| s.tip_abs[1], |s| s.roll];
    (
        fs.map(|f| error_over_peak(&pick(&rapier, f), &pick(&lin, f))),
        fs.map(|f| pick(&rapier, f)),
    )
}

/// The step's order on the 1 mm bump: the histories at 1, 0.5 and 0.25 ms (output every
/// 1 ms) converge with ratio about 4 (their distance from the linear reference is the
/// model's own nonlinearity at 1 mm, a floor near 1e-4 of peak that does not fall with dt).
#[test]
fn rapier_step_is_second_order_on_the_small_bump() {
    let runs = [1, 2, 4].map(|n| rapier_and_linear(1e-3, n, 4.0));
    let names = ["tip_left_abs", "tip_right_abs", "roll"];
    for (n, (e, _)) in [1, 2, 4].iter().zip(&runs) {
        println!(
            "1 mm bump, dt {} ms: vs linear {names:?} {}",
            1.0 / *n as f64,
            fmt3(e)
        );
    }
    for (i, name) in names.iter().enumerate() {
        let scale = peak(&runs[2].1[i]);
        let diff = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
                / scale
        };
        let d12 = diff(&runs[0].1[i], &runs[1].1[i]);
        let d24 = diff(&runs[1].1[i], &runs[2].1[i]);
        println!(
            "{name}: change 1 -> 0.5 ms {d12:.3e}, 0.5 -> 0.25 ms {d24:.3e} of peak, ratio {:.2}",
            d12 / d24
        );
        // roll keeps a first-order share here (measured ratio 2.2, change 1.2e-4 of peak from
        // 1 to 0.5 ms): the tyre dampers' force jumps with the half-sine's slope at its ends;
        // on a bump with a continuous slope roll is second order too, asserted in
        // `rapier_step_is_second_order_in_roll_on_a_smooth_bump`
        if i < 2 {
            assert!(
                d12 / d24 > RAPIER_ORDER_RATIO,
                "{}: {d12} / {d24}",
                names[i]
            );
        }
    }
}

fn fmt3(e: &[f64; 3]) -> String {
    format!("[{:.3e}, {:.3e}, {:.3e}]", e[0], e[1], e[2])
}

fn env_substeps(default: usize) -> usize {
    std::env::var("RAPIER_SUBSTEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// Issue 13's headline check: rapier (point contact, two-way, stepped at the 1 ms output
/// step) against the linear reference on the 1 mm, 1 m half-sine bump under the left
/// track at 6 km/h: tip_left_abs, tip_right_abs and roll to 1e-3 of their peaks. The error
/// with one step per output (the default) is printed again for the record.
/// `RAPIER_BUMP_MM=1,4,16` prints larger bumps (the model's own nonlinearity), and
/// `RAPIER_SUBSTEPS=N` another substep count.
#[test]
fn rapier_matches_linear_reference_on_a_small_one_sided_bump() {
    let substeps = env_substeps(RAPIER_SUBSTEPS);
    let heights: Vec<f64> = std::env::var("RAPIER_BUMP_MM")
        .ok()
        .map(|s| {
            s.split(',')
                .map(|v| v.parse::<f64>().unwrap() * 1e-3)
                .collect()
        })
        .unwrap_or(vec![1e-3]);
    let names = ["tip_left_abs", "tip_right_abs", "roll"];
    let e1 = rapier_vs_linear(1e-3, 1, 4.0);
    println!("bump 1 mm, no substeps: {names:?} {}", fmt3(&e1));
    for h in heights {
        let e = rapier_vs_linear(h, substeps, 4.0);
        println!(
            "bump {:.0} mm, {substeps} substeps: {names:?} {}",
            h * 1e3,
            fmt3(&e)
        );
        if h <= 1e-3 {
            for (name, v) in names.iter().zip(e) {
                assert!(v < RAPIER_LINEAR_TOL, "{name}: {v}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// the coupled 1-D run's mass bookkeeping

/// `run --coupling coupled` with rapier's literal tyre force would count the booms' and m2's
/// inertia twice: refused with exit 2, naming the option, writing nothing.
#[test]
fn coupled_run_refuses_the_double_counting_excitation() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_boomdyn"))
        .args(["run", "--method", "fe", "--coupling", "coupled"])
        .args(["--excitation", "rapier-tyre-force", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let err = String::from_utf8_lossy(&output.stderr);
    assert!(
        err.contains("--excitation") && err.contains("twice"),
        "{err}"
    );
    assert!(!out.exists());
}

/// A model whose boom frame and booms outweigh the front axle's share cannot be laid out as
/// the coupled chain: an input error naming the field.
#[test]
fn coupled_axle_mass_must_stay_positive() {
    use boomdyn::closed_form::CascadeParameters;
    use boomdyn::fe::DampedBoom;
    use boomdyn::fe::{coupled_axle_mass, coupled_system};
    use boomdyn::fe::{BeamMesh, DampingModel, MassKind};
    let mut model = model();
    let mesh = BeamMesh {
        length: model.boom.length,
        elements: 10,
        section: model.boom.section,
        mass_kind: MassKind::Consistent,
    };
    let boom = DampedBoom::new(mesh, DampingModel::default(), model.boom.damping_ratio).unwrap();
    let p = CascadeParameters::from_model(&model, 1).unwrap();
    let booms = 2.0 * model.boom.section.mass_per_length() * model.boom.length;
    let m = coupled_axle_mass(&boom, &p).unwrap();
    assert!((m - (p.axle_mass - p.root_mass - booms)).abs() < 1e-9);
    model.suspension.fixed_end_mass = p.axle_mass;
    let p = CascadeParameters::from_model(&model, 1).unwrap();
    let e = coupled_system(&boom, &p).unwrap_err().to_string();
    assert!(e.contains("sprayer.front_axle_mass_kg"), "{e}");
}

/// A `h (1 - cos(2 pi u)) / 2` bump, `u = (x - start) / length` in [0, 1], under the left
/// track: the half-sine's length and height, with a continuous slope at both ends.
struct SmoothBump {
    height: f64,
}

impl RoadProfile for SmoothBump {
    fn height(&self, track: boomdyn::multibody::Track, x: f64) -> f64 {
        let u = (x - BUMP_START_M) / BUMP_LENGTH_M;
        if track == boomdyn::multibody::Track::Left && (0.0..=1.0).contains(&u) {
            0.5 * self.height * (1.0 - (2.0 * std::f64::consts::PI * u).cos())
        } else {
            0.0
        }
    }
}

/// The self-convergence of tip_left_abs, tip_right_abs and roll on `road` (1, 0.5 and 0.25
/// ms, output every 1 ms, 4 s): the changes from 1 to 0.5 ms and from 0.5 to 0.25 ms, as
/// shares of the finest run's peak.
fn self_convergence(
    model: &Model,
    dampers_off: bool,
    road: impl Fn() -> Box<dyn RoadProfile>,
) -> [(f64, f64); 3] {
    let layout = layout_of(model, 10, None, false);
    let runs = [1usize, 2, 4].map(|substeps| {
        let options = WorldOptions {
            speed: crate::support::mps(SPEED_6_KMH),
            dt: 1e-3 / substeps as f64,
            contact: ContactModel::Point,
            coupling: BoomCoupling::TwoWay,
            initial_heave_velocity: 0.0,
            dampers_off,
        };
        let mut world = DriveWorld::new(&layout, road(), &options).unwrap();
        let mut out = [vec![], vec![], vec![]];
        for _ in 0..4000 {
            let mut s = world.sample();
            for _ in 0..substeps {
                s = world.step().unwrap();
            }
            out[0].push(s.tip_abs[0]);
            out[1].push(s.tip_abs[1]);
            out[2].push(s.roll);
        }
        out
    });
    std::array::from_fn(|i| {
        let scale = peak(&runs[2][i]);
        let diff = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
                / scale
        };
        (
            diff(&runs[0][i], &runs[1][i]),
            diff(&runs[1][i], &runs[2][i]),
        )
    })
}

/// The step is second order in roll too, once the road's slope is continuous: on the
/// `1 - cos` bump, every damper on, the three series converge with ratio about 4 (measured
/// 4.00 for roll). On the half-sine bump roll's ratio is about 2.2 (reported, not asserted,
/// in `rapier_step_is_second_order_on_the_small_bump`): the tyre dampers' force jumps with
/// the half-sine's slope at its ends, an impulse that a fixed step places only to within dt
/// (`diagnose_the_roll_order_with_and_without_dampers`).
#[test]
fn rapier_step_is_second_order_in_roll_on_a_smooth_bump() {
    let changes = self_convergence(&model(), false, || Box::new(SmoothBump { height: 1e-3 }));
    for (name, (d12, d24)) in ["tip_left_abs", "tip_right_abs", "roll"]
        .iter()
        .zip(changes)
    {
        println!(
            "1 - cos bump: {name}: {d12:.3e}, {d24:.3e}, ratio {:.2}",
            d12 / d24
        );
        assert!(d12 / d24 > RAPIER_ORDER_RATIO, "{name}: {d12} / {d24}");
    }
}

/// Diagnostic (run with `--ignored --nocapture`): roll's self-convergence on the 1 mm
/// half-sine bump with each damper on and off, and on the `1 - cos` bump. The first-order
/// share leaves with the tyre dampers, and with the half-sine's slope jumps.
#[test]
#[ignore = "diagnostic table, asserts nothing"]
fn diagnose_the_roll_order_with_and_without_dampers() {
    for (label, which) in [
        ("all dampers", 0),
        ("no dampers", 1),
        ("no tyre dampers", 2),
        ("no suspension damper", 3),
        ("no roll damper", 4),
        ("all dampers, 1 - cos bump (continuous slope)", 5),
    ] {
        let mut model = model();
        match which {
            2 => {
                model.sprayer.tyre_damping = 0.0;
                model.chassis.rear_tyre_damping = 0.0;
            }
            3 => model.suspension.damping = 0.0,
            4 => model.multibody.roll_damping = 0.0,
            _ => {}
        }
        let changes = self_convergence(&model, which == 1, || -> Box<dyn RoadProfile> {
            if which == 5 {
                Box::new(SmoothBump { height: 1e-3 })
            } else {
                Box::new(bump(1e-3, Side::Left))
            }
        });
        let (d12, d24) = changes[2];
        println!(
            "{label}: roll: 1 -> 0.5 ms {d12:.3e}, 0.5 -> 0.25 ms {d24:.3e}, ratio {:.2}",
            d12 / d24
        );
    }
}
