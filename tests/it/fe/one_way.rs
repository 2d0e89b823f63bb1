//! Verification: the one-way FE boom (40 elements, Newmark, dt = 1e-4) against the exact
//! closed-form modal series with the same modes (10) and the same per-mode damping (each
//! closed-form mode gets the Rayleigh ratio of the FE damping at its frequency), for the
//! paper's pulse at 4, 6 and 8 km/h. Both are driven by the same root motion (the cascade's
//! suspension stage); they differ by the FE discretisation (about 1e-9 in mode 1), Newmark's
//! O(dt^2) error, the sampled y2'' and the modes above 10 that the series drops.

use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::fe::simulate;
use boomdyn::fe::FeRequest;
use boomdyn::metrics::agreement as compare;
use boomdyn::model::{load_model, KMH_TO_M_PER_S};

/// Issue 3's limits.
const MIN_CORRELATION: f64 = 0.99999;
const MAX_DIFF_OVER_PEAK: f64 = 1e-3;

/// Closed-form modes kept (issue 3: at least 10).
const MODES: usize = 10;

#[test]
fn one_way_fe_matches_the_closed_form_series() {
    let model = load_model(None).unwrap();
    let dt = 1e-4;
    let steps = (model.simulation.duration / dt).round() as usize;
    let request = FeRequest::default();
    for speed_kmh in [4.0, 6.0, 8.0] {
        let speed = speed_kmh * KMH_TO_M_PER_S;
        let pulse = RectangularPulse {
            amplitude: model.pulse_force_at(crate::support::mps(speed)).unwrap(),
            duration: model.pulse_duration_at(crate::support::mps(speed)),
        };
        let excitation = Excitation::Pulse(pulse);
        // first the FE run (it reports its Rayleigh fit), with the closed form as its driver
        let mut params = CascadeParameters::from_model(&model, MODES).unwrap();
        let driver = Cascade::new(params.clone())
            .respond(&excitation, dt, steps, PulseEvaluation::Recursion)
            .unwrap();
        let fe = simulate(&model, &request, &excitation, &driver, dt, steps, MODES).unwrap();
        let rayleigh = fe.report.rayleigh.expect("default damping is Rayleigh");
        for m in &mut params.modes {
            m.damping_ratio = rayleigh.ratio_at(m.angular_frequency);
        }
        let cf = Cascade::new(params)
            .respond(&excitation, dt, steps, PulseEvaluation::Recursion)
            .unwrap();
        let c = compare(&cf.tip_abs, &fe.tip_abs).unwrap();
        println!("{speed_kmh} km/h: {c:?}");
        assert!(c.correlation >= MIN_CORRELATION, "{speed_kmh} km/h: {c:?}");
        assert!(
            c.max_abs_diff_over_peak <= MAX_DIFF_OVER_PEAK,
            "{speed_kmh} km/h: {c:?}"
        );
    }
}
