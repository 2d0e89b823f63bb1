//! The flexible multibody sprayer (`boomdyn drive`, issue 13): static state and loads, boom
//! sag, mirror symmetry, convergence in dt on the block, modal against full FE, energy with
//! the dampers off, and the CLI.

use std::process::Command;

use boomdyn::model::load_model;
use boomdyn::multibody::DriveWorld;
use boomdyn::multibody::Layout;
use boomdyn::multibody::{block_road, run_drive, DriveOptions, DriveResult, DEFAULT_BOOM_MODES};
use boomdyn::multibody::{BlockSide, FlatRoad, RoadProfile};

fn drive(road: Box<dyn RoadProfile>, options: &DriveOptions) -> DriveResult {
    let model = load_model(None).unwrap();
    run_drive(&model, road, "test", options, |_, _| {}).unwrap()
}

fn block(side: BlockSide, options: &DriveOptions) -> DriveResult {
    let model = load_model(None).unwrap();
    let layout = Layout::from_model(&model, &options.layout).unwrap();
    let road = block_road(&model, &layout, side).unwrap();
    drive(Box::new(road), options)
}

fn peak(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// Issue 13: the four static wheel loads sum to M1 g within 0.1 %.
const TOTAL_LOAD_TOL: f64 = 1e-3;
/// Issue 13: the front pair carries m1 g within 0.5 %.
const FRONT_LOAD_TOL: f64 = 5e-3;
/// A flat-road drive from equilibrium stays at rest to rounding: displacements of order
/// 1 m carried through 2000 steps.
const AT_REST_TOL_M: f64 = 1e-10;

#[test]
fn static_wheel_loads_and_rest_on_flat_ground() {
    let model = load_model(None).unwrap();
    let mut o = DriveOptions::defaults();
    o.duration = 2.0;
    let r = drive(Box::new(FlatRoad), &o);
    let g = boomdyn::model::GRAVITY;
    let first = r.samples[0];
    let total: f64 = first.wheel_force.iter().sum();
    let whole = model.sprayer.total_mass * g;
    assert!(
        (total - whole).abs() <= TOTAL_LOAD_TOL * whole,
        "{total} vs {whole}"
    );
    let front = first.wheel_force[0] + first.wheel_force[1];
    let m1g = model.sprayer.front_axle_mass * g;
    assert!(
        (front - m1g).abs() <= FRONT_LOAD_TOL * m1g,
        "{front} vs {m1g}"
    );
    for s in &r.samples {
        for v in [s.heave, s.frame_z, s.tip_abs[0], s.tip_abs[1], s.tip_rel[0]] {
            assert!(v.abs() < AT_REST_TOL_M, "t = {}: {s:?}", s.t);
        }
        assert!(s.pitch.abs() < AT_REST_TOL_M && s.roll.abs() < AT_REST_TOL_M);
    }
}

/// The static sag of the FE boom against the closed form rho A g L^4 / (8 E I): Hermite
/// elements reproduce the uniform-load cantilever's nodal deflections to rounding.
const SAG_TOL: f64 = 1e-9;

#[test]
fn booms_start_in_their_self_weight_sag() {
    let model = load_model(None).unwrap();
    for modes in [None, Some(DEFAULT_BOOM_MODES)] {
        let mut o = DriveOptions::defaults();
        o.layout.boom_modes = modes;
        let layout = Layout::from_model(&model, &o.layout).unwrap();
        let w = DriveWorld::new(&layout, Box::new(FlatRoad), &o.world).unwrap();
        let sag = -w.boom().static_tip();
        let exact = model.boom.static_tip_sag();
        // modal: truncation of the static load over the retained modes
        let tol = if modes.is_none() {
            SAG_TOL
        } else {
            MODAL_SAG_TOL
        };
        assert!(
            (sag - exact).abs() <= tol * exact,
            "{modes:?}: {sag} vs {exact}"
        );
    }
}

/// Static sag of the 8-mode boom: the modes above 8 carry about 1e-5 of the uniform load's
/// static tip deflection.
const MODAL_SAG_TOL: f64 = 1e-4;

/// Mirror and symmetry hold to rounding of the same arithmetic on mirrored data.
const MIRROR_TOL: f64 = 1e-9;
/// Symmetric input: roll stays below 1e-9 rad (issue 13).
const SYMMETRIC_ROLL_TOL: f64 = 1e-9;

#[test]
fn left_and_right_blocks_mirror_and_both_keep_roll_zero() {
    let mut o = DriveOptions::defaults();
    o.duration = 3.0;
    o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
    let l = block(BlockSide::Left, &o);
    let r = block(BlockSide::Right, &o);
    let scale = peak(l.samples.iter().map(|s| s.tip_abs[0]));
    let roll_scale = peak(l.samples.iter().map(|s| s.roll));
    for (a, b) in l.samples.iter().zip(&r.samples) {
        assert!(
            (a.tip_abs[0] - b.tip_abs[1]).abs() <= MIRROR_TOL * scale,
            "{}",
            a.t
        );
        assert!(
            (a.tip_abs[1] - b.tip_abs[0]).abs() <= MIRROR_TOL * scale,
            "{}",
            a.t
        );
        assert!(
            (a.roll + b.roll).abs() <= MIRROR_TOL * roll_scale,
            "{}",
            a.t
        );
        assert!((a.heave - b.heave).abs() <= MIRROR_TOL * scale, "{}", a.t);
    }
    let both = block(BlockSide::Both, &o);
    for s in &both.samples {
        assert!(s.roll.abs() < SYMMETRIC_ROLL_TOL, "{s:?}");
        assert!(
            (s.tip_abs[0] - s.tip_abs[1]).abs() <= MIRROR_TOL * scale,
            "{s:?}"
        );
    }
}

/// Issue 13: halving dt changes each tip peak by less than 1 %.
const DT_CONVERGENCE_TOL: f64 = 0.01;

#[test]
fn halving_dt_changes_tip_peaks_by_less_than_one_percent() {
    for side in [BlockSide::Left, BlockSide::Both] {
        let mut peaks = Vec::new();
        for dt in [1e-3, 5e-4] {
            let mut o = DriveOptions::defaults();
            o.duration = 3.0;
            o.world.dt = dt;
            let r = block(side, &o);
            peaks.push([
                r.summary.tips.left.max,
                r.summary.tips.left.min,
                r.summary.tips.right.max,
                r.summary.tips.right.min,
            ]);
        }
        for (k, (coarse, fine)) in peaks[0].iter().zip(&peaks[1]).enumerate() {
            let change = (coarse - fine).abs() / fine.abs();
            eprintln!("{side:?} peak {k}: {coarse:.6} -> {fine:.6} ({change:.2e})");
            assert!(change < DT_CONVERGENCE_TOL, "{side:?} {k}: {change}");
        }
    }
}

/// Issue 13: modal booms with the default mode count against full FE, < 1e-3 of peak.
const MODAL_VS_FE_TOL: f64 = 1e-3;

#[test]
fn modal_booms_match_full_fe() {
    let mut o = DriveOptions::defaults();
    o.duration = 3.0;
    let full = block(BlockSide::Left, &o);
    o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
    let modal = block(BlockSide::Left, &o);
    for i in 0..2 {
        let scale = peak(full.samples.iter().map(|s| s.tip_abs[i]));
        let err = peak(
            full.samples
                .iter()
                .zip(&modal.samples)
                .map(|(a, b)| a.tip_abs[i] - b.tip_abs[i]),
        );
        eprintln!("tip {i}: modal vs FE {:.2e} of peak", err / scale);
        assert!(err <= MODAL_VS_FE_TOL * scale, "tip {i}: {}", err / scale);
    }
}

/// Issue 13: with every damper off the total energy stays within 0.5 % over 10 s.
const ENERGY_TOL: f64 = 5e-3;

/// The energy check runs at the drive's default step (1 ms).
const ENERGY_DT_S: f64 = 1e-3;

/// The step's share of the energy error is second order: the change of the relative energy
/// history from dt to dt/2 over that from dt/2 to dt/4 (about 4 for a second-order scheme, 2
/// for a first-order one) must exceed 3. (The error does not vanish with dt: a floor near
/// 1e-4 of E0 is the floating-frame model's own, see the report.)
const ENERGY_ORDER_RATIO: f64 = 3.0;

/// `(E - E0) / E0` every 1 ms over `seconds`, stepped at `dt` (a divisor of 1 ms), from the
/// state after the first step.
fn energy_history(dt: f64, seconds: f64) -> Vec<f64> {
    let model = load_model(None).unwrap();
    let mut o = DriveOptions::defaults();
    o.world.dt = dt;
    o.world.dampers_off = true;
    o.world.initial_heave_velocity = 0.1;
    o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
    let layout = Layout::from_model(&model, &o.layout).unwrap();
    let mut w = DriveWorld::new(&layout, Box::new(FlatRoad), &o.world).unwrap();
    let per_ms = (1e-3 / dt).round() as usize;
    for _ in 0..per_ms {
        w.step().unwrap();
    }
    let e0 = w.energy();
    let mut out = Vec::new();
    for _ in 0..(seconds / 1e-3).round() as usize {
        for _ in 0..per_ms {
            w.step().unwrap();
        }
        out.push((w.energy() - e0) / e0);
    }
    out
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0, |m: f64, (x, y)| m.max((x - y).abs()))
}

#[test]
fn energy_is_conserved_with_the_dampers_off() {
    let [e1, e2, e4] = [1.0, 0.5, 0.25].map(|f| energy_history(f * ENERGY_DT_S, 10.0));
    let drift = |e: &[f64]| peak(e.iter().copied());
    eprintln!(
        "energy, largest |E - E0| / E0 over 10 s: dt 1 ms {:.3e}, 0.5 ms {:.3e}, 0.25 ms {:.3e}; \
         at 10 s {:.3e} {:.3e} {:.3e}",
        drift(&e1),
        drift(&e2),
        drift(&e4),
        e1.last().unwrap(),
        e2.last().unwrap(),
        e4.last().unwrap()
    );
    assert!(drift(&e1) < ENERGY_TOL, "{}", drift(&e1));
    let (d12, d24) = (largest_difference(&e1, &e2), largest_difference(&e2, &e4));
    eprintln!(
        "energy history change 1 -> 0.5 ms {d12:.3e}, 0.5 -> 0.25 ms {d24:.3e}: ratio {:.2}",
        d12 / d24
    );
    assert!(d12 / d24 > ENERGY_ORDER_RATIO, "{d12} / {d24}");
}

fn boomdyn() -> Command {
    Command::new(env!("CARGO_BIN_EXE_boomdyn"))
}

#[test]
fn cli_writes_the_three_files_with_their_columns() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let status = boomdyn()
        .args([
            "drive",
            "--duration",
            "0.5",
            "--boom-modes",
            "4",
            "--block-side",
            "left",
        ])
        .arg("--out")
        .arg(&out)
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let csv = std::fs::read_to_string(out.join("drive.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(header, boomdyn::multibody::DRIVE_COLUMNS.join(","));
    assert_eq!(csv.lines().count(), 1 + 501);
    let nozzles = std::fs::read_to_string(out.join("nozzles.csv")).unwrap();
    let h = nozzles.lines().next().unwrap();
    assert!(
        h.starts_with("t,y=-6.000,y=-5.500") && h.ends_with("y=6.000"),
        "{h}"
    );
    assert_eq!(h.split(',').count(), 26);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "tips",
        "roll",
        "wheels",
        "layout",
        "speed_m_s",
        "dt_s",
        "duration_s",
    ] {
        assert!(summary.get(key).is_some(), "{key}");
    }
    assert!(summary["wheels"]["rear_right"]["airborne_s"].is_number());
    assert!(summary["layout"]["frame"]["roll_stiffness_n_m_per_rad"].is_number());
    let stdout: serde_json::Value = serde_json::from_slice(&status.stdout).unwrap();
    assert_eq!(stdout, summary);
}

#[test]
fn cli_bad_input_exits_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [&[&str]; 7] = [
        &["--speed", "0"],
        &["--dt", "-1"],
        &["--duration", "0"],
        &["--elements", "0"],
        &["--block-side", "middle"],
        &["--terrain", "iso8608", "--iso-class", "Z"],
        &[
            "--terrain",
            "file",
            "--terrain-file",
            "/nonexistent/road.csv",
        ],
    ];
    for (i, args) in cases.iter().enumerate() {
        let out = dir.path().join(format!("case{i}"));
        let o = boomdyn()
            .arg("drive")
            .args(*args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        assert!(!out.exists(), "{args:?} wrote {out:?}");
    }
    // a block taller than the wheel
    let model = dir.path().join("tall.toml");
    let text = boomdyn::model::DEFAULT_MODEL_TOML.replace("height_m = 0.1 ", "height_m = 0.6 ");
    assert_ne!(text, boomdyn::model::DEFAULT_MODEL_TOML);
    std::fs::write(&model, text).unwrap();
    let out = dir.path().join("tall");
    let o = boomdyn()
        .arg("drive")
        .arg("--model")
        .arg(&model)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("obstacle.height_m"), "{err}");
    assert!(!out.exists());
}

fn linear_vs_rapier(height: f64, substeps: usize, modes: Option<usize>) -> [f64; 3] {
    use boomdyn::multibody::HalfSineBump;
    let model = load_model(None).unwrap();
    let mut o = DriveOptions::defaults();
    o.world.speed = crate::support::mps(6.0 / 3.6);
    o.world.contact = boomdyn::multibody::ContactModel::Point;
    o.substeps = substeps;
    o.duration = 4.0;
    o.layout.boom_modes = modes;
    let layout = Layout::from_model(&model, &o.layout).unwrap();
    let bump = HalfSineBump {
        start: 0.5,
        length: 1.0,
        height,
        side: BlockSide::Left,
    };
    let rapier = run_drive(&model, Box::new(bump), "bump", &o, |_, _| {}).unwrap();
    let lin =
        boomdyn::multibody::run_linear(&model, &layout, &bump, &[0.5, 1.5], "bump", &o).unwrap();
    let series: [fn(&boomdyn::multibody::Sample) -> f64; 3] =
        [|s| s.tip_abs[0], |s| s.tip_abs[1], |s| s.roll];
    series.map(|f| {
        let scale = peak(lin.samples.iter().map(f));
        let err = peak(
            lin.samples
                .iter()
                .zip(&rapier.samples)
                .map(|(a, b)| f(a) - f(b)),
        );
        err / scale
    })
}

/// Issue 13: rapier against the exact linear reference on the 1 mm half-sine bump, 1e-3 of
/// each peak.
const LINEAR_AGREEMENT_TOL: f64 = 1e-3;

/// The chain's step at the drive's default output step (1 ms, issue 13): no substeps.
const LINEAR_CHECK_SUBSTEPS: usize = 1;

#[test]
fn rapier_agrees_with_the_linear_reference_on_a_small_bump() {
    let e = linear_vs_rapier(1e-3, LINEAR_CHECK_SUBSTEPS, Some(DEFAULT_BOOM_MODES));
    eprintln!(
        "tip_left {:.2e}, tip_right {:.2e}, roll {:.2e}",
        e[0], e[1], e[2]
    );
    for v in e {
        assert!(v < LINEAR_AGREEMENT_TOL, "{e:?}");
    }
}

/// The nozzle at y = 0 is the mount itself: the same arithmetic as `frame_z`.
const NOZZLE_MOUNT_TOL_M: f64 = 1e-12;

#[test]
fn nozzles_move_with_the_frame_and_mirror_on_a_symmetric_road() {
    let mut o = DriveOptions::defaults();
    o.duration = 2.0;
    o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
    let r = block(BlockSide::Both, &o);
    assert_eq!(r.nozzle_y.len(), 25);
    let centre = r.nozzle_y.iter().position(|&y| y == 0.0).unwrap();
    let scale = peak(r.samples.iter().map(|s| s.tip_abs[0]));
    for (s, row) in r.samples.iter().zip(&r.nozzles) {
        assert!(
            (row[centre] - s.frame_z).abs() < NOZZLE_MOUNT_TOL_M,
            "{}",
            s.t
        );
        for k in 0..row.len() / 2 {
            let (a, b) = (row[k], row[row.len() - 1 - k]);
            assert!((a - b).abs() <= MIRROR_TOL * scale, "{}: {a} {b}", s.t);
        }
    }
}

/// The chain's mass matrix assembled from rapier's body Jacobians equals rapier's own
/// (factorised by rapier, inverted back): rounding of a 5 x 5 inverse of condition ~1e4.
const MASS_MATRIX_TOL: f64 = 1e-9;

#[test]
fn chain_mass_matrix_is_rapiers() {
    let model = load_model(None).unwrap();
    let mut o = DriveOptions::defaults();
    o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
    let layout = Layout::from_model(&model, &o.layout).unwrap();
    let road = block_road(&model, &layout, BlockSide::Left).unwrap();
    let mut w = DriveWorld::new(&layout, Box::new(road), &o.world).unwrap();
    // onto the block: pitch, roll and frame roll away from zero
    for _ in 0..700 {
        w.step().unwrap();
    }
    let q = *w.chain().coordinates();
    assert!(q[1].abs() > 1e-4 && q[2].abs() > 1e-4, "{q:?}");
    let ours = w.chain().mass_matrix();
    let theirs = w.rapier_mass_matrix();
    let scale = ours.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    for (a, b) in ours.iter().flatten().zip(theirs.iter().flatten()) {
        assert!(
            (a - b).abs() <= MASS_MATRIX_TOL * scale,
            "{ours:?}\n{theirs:?}"
        );
    }
}

/// The analytic bias accelerations against the directional difference of rapier's kinematics
/// (`BIAS_STEP_S` = 1e-6 s): its truncation is `eps |v|` relative (below 1e-6 here) and its
/// rounding near 1e-10 relative, so 1e-5 of the largest bias leaves a factor 10.
const BIAS_FD_TOL: f64 = 1e-5;
/// The states' velocities (0.2 to 1 m/s and rad/s) give bias accelerations of this order at
/// least (m/s^2, rad/s^2): the comparison is not of two zeros.
const BIAS_SCALE_MIN: f64 = 1e-2;

/// Deterministic draws in `[0, 1)` (splitmix64).
fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

/// A magnitude in `[lo, hi)` with a random sign.
fn signed(state: &mut u64, lo: f64, hi: f64) -> f64 {
    let m = lo + (hi - lo) * uniform(state);
    if uniform(state) < 0.5 {
        -m
    } else {
        m
    }
}

#[test]
fn analytic_bias_accelerations_match_the_difference_of_rapiers_kinematics() {
    let model = load_model(None).unwrap();
    let mut rng = 0x5eed_u64;
    for roll_locked in [false, true] {
        let mut o = DriveOptions::defaults();
        o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
        o.layout.roll_locked = roll_locked;
        let layout = Layout::from_model(&model, &o.layout).unwrap();
        let road = block_road(&model, &layout, BlockSide::Left).unwrap();
        let mut chain = DriveWorld::new(&layout, Box::new(road), &o.world)
            .unwrap()
            .into_chain();
        let n = chain.ndofs();
        assert_eq!(n, if roll_locked { 4 } else { 5 });
        for _ in 0..20 {
            let mut q = [0.0; 5];
            let mut v = [0.0; 5];
            for k in 0..n {
                q[k] = signed(&mut rng, 0.02, 0.1);
                v[k] = signed(&mut rng, 0.2, 1.0);
            }
            chain.set_coordinates(&q);
            let ours = chain.bias_accelerations(&v);
            let fd = chain.bias_accelerations_by_difference(&q, &v);
            assert_eq!(chain.coordinates(), &q);
            let scale = fd
                .iter()
                .flat_map(|(a, b)| [a.length(), b.length()])
                .fold(0.0f64, f64::max);
            assert!(scale > BIAS_SCALE_MIN, "{fd:?}");
            for (i, ((a, b), (fa, fb))) in ours.iter().zip(&fd).enumerate() {
                let (da, db) = ((*a - *fa).length(), (*b - *fb).length());
                assert!(
                    da <= BIAS_FD_TOL * scale && db <= BIAS_FD_TOL * scale,
                    "link {i}, roll locked {roll_locked}, q {q:?}, v {v:?}: \
                     analytic {ours:?}\ndifference {fd:?}"
                );
            }
        }
    }
}

/// Issue 11's step guard on the drive: a step at which a wheel's bounce on its tyre, or the
/// block passing under the tyres, cannot be followed is refused (exit 2, the parameter named,
/// nothing written); one that resolves them poorly warns, from `drive` and from `deposit`'s
/// in-process drive; the defaults and a coarse step divided into substeps do neither.
#[test]
fn cli_step_guard_refuses_warns_and_keeps_quiet_at_the_defaults() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let out = boomdyn()
            .args(args)
            .current_dir(dir.path())
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let refused: [(&[&str], &[&str]); 4] = [
        // 0.1 s: 1.8 steps per period of a front wheel's 5.6 Hz bounce
        (&["--dt", "0.1"], &["--dt", "bounce"]),
        // 1e9 km/h: the block passes between two steps
        (&["--speed", "1e9"], &["--speed", "block"]),
        // 200 km/h: 5.6 cm per step over the 0.1 m block, 1.8 steps
        (&["--speed", "200"], &["--speed", "block"]),
        (&["--dt", "6", "--duration", "5"], &["--dt", "duration"]),
    ];
    for (args, words) in refused {
        let mut all = vec!["drive", "--out", "res"];
        all.extend_from_slice(args);
        let (code, e) = run(&all);
        assert_eq!(code, Some(2), "{args:?}: {e}");
        for w in words {
            assert!(e.contains(w), "{args:?}: `{w}` missing from {e}");
        }
        assert!(!dir.path().join("res").exists(), "{args:?} wrote output");
    }
    let short = ["--duration", "1", "--boom-modes", "2"];
    let warned: [(&[&str], &str); 2] = [
        // 9 steps per period of the bounce (and of boom mode 2)
        (&["--dt", "0.02"], "bounce"),
        // 30 km/h: 12 steps over the block
        (&["--speed", "30"], "block"),
    ];
    for command in ["drive", "deposit"] {
        for (args, word) in warned {
            let mut all = vec![command];
            all.extend_from_slice(args);
            all.extend_from_slice(&short);
            if command == "deposit" {
                all.extend_from_slice(&["--grid", "0.05"]);
            }
            let (code, e) = run(&all);
            assert_eq!(code, Some(0), "{all:?}: {e}");
            assert!(e.contains("warning") && e.contains(word), "{all:?}: {e}");
        }
    }
    // a sweep checks every case before it writes: the second speed is refused
    let (code, e) = run(&[
        "sweep",
        "--method",
        "drive",
        "--speeds",
        "4,200",
        "--duration",
        "0.5",
        "--out",
        "res",
    ]);
    assert_eq!(code, Some(2), "{e}");
    assert!(e.contains("--speed") && e.contains("block"), "{e}");
    assert!(!dir.path().join("res").exists(), "the sweep wrote output");
    for args in [
        &short[..],
        &["--dt", "0.01", "--substeps", "10", "--duration", "1"],
    ] {
        let mut all = vec!["drive"];
        all.extend_from_slice(args);
        let (code, e) = run(&all);
        assert_eq!(code, Some(0), "{args:?}: {e}");
        assert!(!e.contains("warning"), "{args:?}: {e}");
    }
}

/// Diagnostic (run with `--ignored --nocapture`): the energy error's floor against the size
/// of the motion. A floor from the step would not depend on the amplitude once the motion
/// is linear; one from terms the model drops that are a product of velocities grows with it.
#[test]
#[ignore = "diagnostic table, asserts nothing"]
fn diagnose_the_energy_floor_against_the_amplitude() {
    let model = load_model(None).unwrap();
    for v0 in [0.025, 0.05, 0.1, 0.2, 0.4] {
        for dt in [1e-3, 2.5e-4] {
            let mut o = DriveOptions::defaults();
            o.world.dt = dt;
            o.world.dampers_off = true;
            o.world.initial_heave_velocity = v0;
            o.layout.boom_modes = Some(DEFAULT_BOOM_MODES);
            let layout = Layout::from_model(&model, &o.layout).unwrap();
            let mut w = DriveWorld::new(&layout, Box::new(FlatRoad), &o.world).unwrap();
            w.step().unwrap();
            let e0 = w.energy();
            let mut worst: f64 = 0.0;
            for _ in 0..(10.0 / dt) as usize {
                w.step().unwrap();
                worst = worst.max(((w.energy() - e0) / e0).abs());
            }
            println!("v0 {v0} m/s, dt {dt}: max |E - E0| / E0 = {worst:.3e}");
        }
    }
}

/// The guard's frame bounce is the suspension on the frame's mass and both booms', `f =
/// sqrt(k2 / (m2 + 2 rho A L)) / (2 pi)`, computed here from the model (it had counted one
/// boom): a 0.02 s step warns with that frequency.
#[test]
fn step_guard_frame_bounce_carries_both_booms() {
    let model = load_model(None).unwrap();
    let o = DriveOptions::defaults();
    let layout = Layout::from_model(&model, &o.layout).unwrap();
    let s = &model.boom.section;
    let booms = 2.0 * s.density * s.area * model.boom.length;
    let f = (model.suspension.stiffness / (model.suspension.fixed_end_mass + booms)).sqrt()
        / (2.0 * std::f64::consts::PI);
    let grid = boomdyn::multibody::GuardedSteps {
        dt_s: 0.02,
        substeps: 1,
        duration_s: 1.0,
        speed: o.world.speed,
    };
    let warnings = boomdyn::multibody::step_warnings(&layout, grid, None).unwrap();
    let frame = warnings
        .iter()
        .find(|w| w.contains("frame's bounce"))
        .expect("a 0.02 s step warns on the frame's bounce");
    assert!(
        frame.contains(&format!("({f:.3} Hz)")),
        "{frame} (expected {f:.3} Hz)"
    );
}
