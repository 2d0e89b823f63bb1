//! Newmark (dt = 1e-4) against the adaptive reference (diffsol ESDIRK34, rtol 1e-8) on the
//! one-way FE boom, paper's pulse at 4 km/h. The reference integrates the axle and suspension
//! stages itself, so it shares neither the integrator nor the sampled y2'' with Newmark.

use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::fe::simulate;
use boomdyn::fe::{FeRequest, Solver};
use boomdyn::metrics::agreement as compare;
use boomdyn::model::{load_model, KMH_TO_M_PER_S};

/// Issue 3's limit on max |Newmark - diffsol| over the peak.
const MAX_DIFF_OVER_PEAK: f64 = 5e-4;

/// Simulated time, s (the model default).
const DURATION: f64 = 5.0;

#[test]
fn newmark_matches_diffsol() {
    let model = load_model(None).unwrap();
    let dt = 1e-4;
    let steps = (DURATION / dt).round() as usize;
    let speed = 4.0 * KMH_TO_M_PER_S;
    let excitation = Excitation::Pulse(RectangularPulse {
        amplitude: model.pulse_force_at(crate::support::mps(speed)).unwrap(),
        duration: model.pulse_duration_at(crate::support::mps(speed)),
    });
    let cf = Cascade::new(CascadeParameters::from_model(&model, 1).unwrap())
        .respond(&excitation, dt, steps, PulseEvaluation::Recursion)
        .unwrap();
    let run = |solver| {
        let request = FeRequest {
            solver,
            ..FeRequest::default()
        };
        simulate(&model, &request, &excitation, &cf, dt, steps, 1).unwrap()
    };
    let newmark = run(Solver::Newmark);
    let reference = run(Solver::diffsol());
    let c = compare(&reference.tip_abs, &newmark.tip_abs).unwrap();
    println!("Newmark vs diffsol: {c:?}");
    assert!(c.max_abs_diff_over_peak <= MAX_DIFF_OVER_PEAK, "{c:?}");
    // the reference's own suspension stage agrees with the exact cascade
    let y2 = compare(&cf.y2, &reference.y2).unwrap();
    assert!(y2.max_abs_diff_over_peak <= MAX_DIFF_OVER_PEAK, "{y2:?}");
}
