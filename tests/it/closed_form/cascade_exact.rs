//! The exact cascade against independent references.
//!
//! - The pulse evaluated sample by sample from the closed form and by the exact
//!   piecewise-linear recursion agree to rounding (1e-9 relative).
//! - Both agree with a fine fourth-order Runge-Kutta integration of the same ODEs (PHYSICS.md
//!   stages 1-3), for under-, critically and over-damped stages, to 1e-6 in peak and 1e-5 in
//!   max |difference| / peak.

use boomdyn::closed_form::{Cascade, CascadeParameters, CascadeResponse, PulseEvaluation};
use boomdyn::excitation::{Excitation, PiecewiseLinear, RectangularPulse};
use boomdyn::model::load_model;
use boomdyn::reference::rk4;

/// Direct closed form vs recursion: both exact, differing by accumulated rounding.
const EXACT_AGREEMENT: f64 = 1e-9;
/// RK4 at 20 substeps per ms has global error ~ (w h)^4 ~ 1e-12 for w <= 100 rad/s: the
/// issue's bars (1e-6 peak, 1e-5 difference/peak) leave room for nothing else to be wrong.
const RK4_PEAK_TOLERANCE: f64 = 1e-6;
const RK4_DIFF_TOLERANCE: f64 = 1e-5;

const DT: f64 = 1e-3;
const STEPS: usize = 4000;

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

fn max_diff_over_peak(a: &[f64], b: &[f64]) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / peak(b)
}

/// RK4 of the cascade ODEs written out from PHYSICS.md, not from the library's matrices.
/// Returns (tip_abs, tip_rel, y2) on the grid k DT.
fn rk4_cascade(p: &CascadeParameters, force: &dyn Fn(f64) -> f64, breaks: &[f64]) -> [Vec<f64>; 3] {
    let n = p.modes.len();
    let rhs = |t: f64, x: &[f64], dx: &mut [f64]| {
        let (y1, v1, z2, u2) = (x[0], x[1], x[2], x[3]);
        let a1 = (force(t) - p.axle_damping * v1 - p.axle_stiffness * y1) / p.axle_mass;
        let a2rel = -a1 - (p.suspension_damping * u2 + p.suspension_stiffness * z2) / p.root_mass;
        let y2dd = a1 + a2rel;
        dx[0] = v1;
        dx[1] = a1;
        dx[2] = u2;
        dx[3] = a2rel;
        for (i, m) in p.modes.iter().enumerate() {
            let (q, qd) = (x[4 + 2 * i], x[5 + 2 * i]);
            let w = m.angular_frequency;
            dx[4 + 2 * i] = qd;
            dx[5 + 2 * i] = -m.participation * y2dd - 2.0 * m.damping_ratio * w * qd - w * w * q;
        }
    };
    let mut x = vec![0.0; 4 + 2 * n];
    let out = |x: &[f64]| {
        let rel: f64 = p
            .modes
            .iter()
            .enumerate()
            .map(|(i, m)| m.tip_shape * x[4 + 2 * i])
            .sum();
        let y2 = x[0] + x[2];
        (y2 + rel, rel, y2)
    };
    let mut res = [Vec::new(), Vec::new(), Vec::new()];
    let push = |res: &mut [Vec<f64>; 3], x: &[f64]| {
        let (a, r, y) = out(x);
        res[0].push(a);
        res[1].push(r);
        res[2].push(y);
    };
    push(&mut res, &x);
    for k in 0..STEPS {
        let (ta, tb) = (k as f64 * DT, (k + 1) as f64 * DT);
        // split the interval at input discontinuities so RK4 never steps across one
        let mut cuts = vec![ta];
        cuts.extend(
            breaks
                .iter()
                .copied()
                .filter(|&b| b > ta + 1e-15 && b < tb - 1e-15),
        );
        cuts.push(tb);
        for w in cuts.windows(2) {
            let sub = 20;
            let h = (w[1] - w[0]) / sub as f64;
            // evaluate the input strictly inside the interval, so that its value at a
            // discontinuity on either end is the one-sided limit from within
            let eps = 1e-12 * DT;
            let (lo, hi) = (w[0] + eps, w[1] - eps);
            let inside = |t: f64, x: &[f64], dx: &mut [f64]| rhs(t.clamp(lo, hi), x, dx);
            let mut last = x.clone();
            rk4::integrate(inside, w[0], &x, h, sub, |_, s| last.copy_from_slice(s));
            x = last;
        }
        push(&mut res, &x);
    }
    res
}

fn check_against_rk4(r: &CascadeResponse, rk: &[Vec<f64>; 3], label: &str) {
    for (got, want, name) in [
        (&r.tip_abs, &rk[0], "tip_abs"),
        (&r.tip_rel, &rk[1], "tip_rel"),
        (&r.y2, &rk[2], "y2"),
    ] {
        let dp = (peak(got) - peak(want)).abs() / peak(want);
        let dd = max_diff_over_peak(got, want);
        assert!(
            dp < RK4_PEAK_TOLERANCE,
            "{label} {name}: peak rel error {dp:e}"
        );
        assert!(
            dd < RK4_DIFF_TOLERANCE,
            "{label} {name}: max diff / peak {dd:e}"
        );
    }
}

fn parameters(modes: usize) -> CascadeParameters {
    CascadeParameters::from_model(&load_model(None).unwrap(), modes).unwrap()
}

#[test]
fn pulse_direct_and_recursion_agree() {
    for modes in [1, 5] {
        let cascade = Cascade::new(parameters(modes));
        // t0 = 0.1 m / (6 km/h) = 0.06 s lies on the grid; 0.1 / (7 km/h) does not
        for t0 in [0.06, 0.1 / (7.0 / 3.6)] {
            let pulse = Excitation::Pulse(RectangularPulse {
                amplitude: 5200.0,
                duration: t0,
            });
            let a = cascade
                .respond(&pulse, DT, STEPS, PulseEvaluation::Direct)
                .unwrap();
            let b = cascade
                .respond(&pulse, DT, STEPS, PulseEvaluation::Recursion)
                .unwrap();
            for (x, y) in [
                (&a.tip_abs, &b.tip_abs),
                (&a.tip_rel, &b.tip_rel),
                (&a.y2, &b.y2),
            ] {
                let d = max_diff_over_peak(x, y);
                assert!(d < EXACT_AGREEMENT, "{modes} modes, t0 = {t0}: {d:e}");
            }
        }
    }
}

#[test]
fn pulse_matches_rk4_for_all_damping_regimes() {
    let t0 = 0.1 / (4.0 / 3.6);
    for (label, axle_zeta, suspension_zeta) in [
        ("underdamped", None, None),
        ("critical", Some(1.0), Some(1.0)),
        ("overdamped", Some(2.0), Some(3.0)),
    ] {
        let mut p = parameters(3);
        if let Some(z) = axle_zeta {
            p.axle_damping = 2.0 * z * (p.axle_stiffness * p.axle_mass).sqrt();
        }
        if let Some(z) = suspension_zeta {
            p.suspension_damping = 2.0 * z * (p.suspension_stiffness * p.root_mass).sqrt();
        }
        let cascade = Cascade::new(p.clone());
        let pulse = Excitation::Pulse(RectangularPulse {
            amplitude: 4800.0,
            duration: t0,
        });
        let r = cascade
            .respond(&pulse, DT, STEPS, PulseEvaluation::Direct)
            .unwrap();
        let force = |t: f64| if t < t0 { 4800.0 } else { 0.0 };
        let rk = rk4_cascade(&p, &force, &[t0]);
        check_against_rk4(&r, &rk, label);
    }
}

#[test]
fn sampled_force_record_matches_rk4() {
    // a triangular force off the output grid: samples at 0, 0.0337, 0.0791 s
    let record = PiecewiseLinear::new(vec![0.0, 0.0337, 0.0791], vec![0.0, 6000.0, 0.0]).unwrap();
    let p = parameters(2);
    let cascade = Cascade::new(p.clone());
    let r = cascade
        .respond(
            &Excitation::Force(record.clone()),
            DT,
            STEPS,
            PulseEvaluation::Direct,
        )
        .unwrap();
    let force = |t: f64| record.value(t);
    let rk = rk4_cascade(&p, &force, &[0.0337, 0.0791]);
    check_against_rk4(&r, &rk, "triangle record");
}
