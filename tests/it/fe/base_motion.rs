//! `--base-motion` drives the FE boom too: a measured root acceleration record (linear
//! between samples) in, the tip relative to the root out, matching the closed form's exact
//! response to the same record with the same per-mode damping.

use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::excitation::{Excitation, PiecewiseLinear};
use boomdyn::fe::simulate;
use boomdyn::fe::FeRequest;
use boomdyn::metrics::agreement as compare;
use boomdyn::model::load_model;

/// Same limit as the pulse verification (issue 3).
const MAX_DIFF_OVER_PEAK: f64 = 1e-3;

#[test]
fn fe_follows_a_base_acceleration_record() {
    let model = load_model(None).unwrap();
    // a 4.5 Hz burst of root acceleration with a jump at its end
    let times: Vec<f64> = (0..=60).map(|k| k as f64 * 0.005).collect();
    let values: Vec<f64> = times
        .iter()
        .map(|&t| 3.0 * (2.0 * std::f64::consts::PI * 4.5 * t).sin())
        .collect();
    let record = PiecewiseLinear::new(times, values).unwrap();
    let excitation = Excitation::BaseAcceleration(record);
    let (dt, steps) = (1e-4, 20_000);
    let mut params = CascadeParameters::from_model(&model, 10).unwrap();
    let driver = Cascade::new(params.clone())
        .respond(&excitation, dt, steps, PulseEvaluation::Recursion)
        .unwrap();
    let fe = simulate(
        &model,
        &FeRequest::default(),
        &excitation,
        &driver,
        dt,
        steps,
        10,
    )
    .unwrap();
    let r = fe.report.rayleigh.unwrap();
    for m in &mut params.modes {
        m.damping_ratio = r.ratio_at(m.angular_frequency);
    }
    let cf = Cascade::new(params)
        .respond(&excitation, dt, steps, PulseEvaluation::Recursion)
        .unwrap();
    assert!(fe.y1.is_none(), "no axle with a base-motion input");
    let c = compare(&cf.tip_rel, &fe.tip_rel).unwrap();
    println!("base motion: {c:?}");
    assert!(c.max_abs_diff_over_peak <= MAX_DIFF_OVER_PEAK, "{c:?}");
}
