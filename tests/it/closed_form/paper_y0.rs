//! The paper's eq. (6) reading (`--excitation paper-y0`): `Y1 = Z + Y0`, the pulse response
//! plus the block's own height `h` on the axle for `0 <= t < t0`.
//!
//! - The axle equals the pulse response plus `h` on `[0, t0)` and the pulse response after.
//! - The root's extra motion is the suspension's response to the axle's two displacement
//!   steps, written out independently: for `m2 y2'' + c2 y2' + k2 y2 = c2 u' + k2 u` with
//!   `u = h H(t)`, `y2 = h [1 - e^(-z w t) (cos wd t - (z w / wd) sin wd t)]`, minus the same
//!   shifted by `t0`. Checked on the grid (t0 = 0.09 s at 4 km/h) and off it (7 km/h).

use boomdyn::model::{load_model, KMH_TO_M_PER_S};
use boomdyn::run::{run, ExcitationRequest, RunRequest};

/// The axle's `h` is added to the same samples: only rounding separates them.
const AXLE_TOLERANCE: f64 = 1e-12;
/// Matrix-exponential recursion over 5000 steps against the closed form: accumulated
/// rounding, far below any modelling difference.
const ROOT_TOLERANCE: f64 = 1e-9;

fn base_step(t: f64, h: f64, m: f64, c: f64, k: f64) -> f64 {
    if t < 0.0 {
        return 0.0;
    }
    let w = (k / m).sqrt();
    let z = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - z * z).sqrt();
    h * (1.0 - (-z * w * t).exp() * ((wd * t).cos() - (z * w / wd) * (wd * t).sin()))
}

fn check(speed_kmh: f64) {
    let model = load_model(None).unwrap();
    let mut request = RunRequest::defaults(&model).unwrap();
    request.speed = crate::support::mps(speed_kmh * KMH_TO_M_PER_S);
    request.modes = 3;
    let pulse = run(&model, &request).unwrap().closed_form;
    request.excitation = ExcitationRequest::PaperY0;
    let paper = run(&model, &request).unwrap().closed_form;
    let h = model.obstacle.height;
    let t0 = model.pulse_duration_at(request.speed);
    let (m2, c2, k2) = (
        model.suspension.fixed_end_mass,
        model.suspension.damping,
        model.suspension.stiffness,
    );
    let (y1p, y1) = (pulse.y1.unwrap(), paper.y1.unwrap());
    let mut on_block = 0;
    for (k, &t) in paper.time.iter().enumerate() {
        let y0 = if t < t0 { h } else { 0.0 };
        on_block += usize::from(t < t0);
        let d = y1[k] - y1p[k] - y0;
        assert!(
            d.abs() <= AXLE_TOLERANCE * h,
            "{speed_kmh} km/h, t = {t}: axle off by {d}"
        );
        let root = base_step(t, h, m2, c2, k2) - base_step(t - t0, h, m2, c2, k2);
        let e = paper.y2[k] - pulse.y2[k] - root;
        assert!(
            e.abs() <= ROOT_TOLERANCE * h,
            "{speed_kmh} km/h, t = {t}: root off by {e}"
        );
    }
    assert!(on_block > 10, "the block must cover samples");
}

#[test]
fn eq6_axle_is_the_pulse_response_plus_h_on_the_block_on_grid() {
    check(4.0);
}

#[test]
fn eq6_axle_is_the_pulse_response_plus_h_on_the_block_off_grid() {
    check(7.0);
}
