//! The single-degree-of-freedom closed form (paper eq. 5-7, corrected as in PHYSICS.md):
//! overshoot of the step response, continuity across damping regimes, and the front-axle stage
//! of the cascade against it.

use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation, Sdof};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::model::load_model;

/// Peak of a sampled step response vs the exact overshoot: the peak is located by a fine
/// scan (1e-6 of a period), so the sampled maximum is within ~1e-11 of the true one.
const OVERSHOOT_TOLERANCE: f64 = 1e-9;
/// Two exact evaluations of the same response differ by rounding only.
const EXACT_TOLERANCE: f64 = 1e-10;

#[test]
fn step_overshoot_is_exp_of_minus_z_pi_over_sqrt_one_minus_z2() {
    for z in [0.01, 0.08, 0.3, 0.7] {
        let s = Sdof {
            angular_frequency: 10.0,
            damping_ratio: z,
        };
        let wd = 10.0 * (1.0f64 - z * z).sqrt();
        let t_peak = std::f64::consts::PI / wd;
        let peak = (0..=2000)
            .map(|k| s.step_response(t_peak * (0.999 + 2e-6 * k as f64)))
            .fold(f64::MIN, f64::max);
        let want = s.overshoot().unwrap();
        assert!(
            (peak - 1.0 - want).abs() < OVERSHOOT_TOLERANCE,
            "z = {z}: {} vs {want}",
            peak - 1.0
        );
    }
}

#[test]
fn response_is_continuous_across_critical_damping() {
    for t in [0.01, 0.1, 0.5, 2.0] {
        let at = |z: f64| {
            Sdof {
                angular_frequency: 7.0,
                damping_ratio: z,
            }
            .step_response(t)
        };
        let (below, crit, above) = (at(1.0 - 1e-7), at(1.0), at(1.0 + 1e-7));
        assert!(
            (below - crit).abs() < 1e-6 && (above - crit).abs() < 1e-6,
            "t = {t}"
        );
        // critically damped closed form 1 - e^{-wt}(1 + wt)
        let exact = 1.0 - (-7.0 * t).exp() * (1.0 + 7.0 * t);
        assert!(
            (crit - exact).abs() < EXACT_TOLERANCE,
            "t = {t}: {crit} vs {exact}"
        );
    }
}

#[test]
fn derivatives_are_consistent() {
    for z in [0.08, 1.0, 2.5] {
        let s = Sdof {
            angular_frequency: 12.0,
            damping_ratio: z,
        };
        for t in [0.05, 0.3, 1.0] {
            let h = 1e-5;
            let fd = (s.step_response(t + h) - s.step_response(t - h)) / (2.0 * h);
            assert!((fd - s.step_response_rate(t)).abs() < 1e-6, "z={z} t={t}");
            let fd2 = (s.step_response_rate(t + h) - s.step_response_rate(t - h)) / (2.0 * h);
            assert!(
                (fd2 - s.step_response_acceleration(t)).abs() < 1e-4,
                "z={z} t={t}"
            );
        }
    }
}

#[test]
fn paper_stage_one_figures() {
    let model = load_model(None).unwrap();
    let s = Sdof::from_mck(
        model.sprayer.front_axle_mass,
        model.sprayer.tyre_damping,
        model.sprayer.tyre_stiffness,
    );
    assert!(
        (s.angular_frequency - 34.930).abs() < 1e-3,
        "w1 = {}",
        s.angular_frequency
    );
    assert!(
        (s.damping_ratio - 0.0800).abs() < 1e-4,
        "z1 = {}",
        s.damping_ratio
    );
}

#[test]
fn cascade_axle_stage_equals_the_sdof_pulse_closed_form() {
    let model = load_model(None).unwrap();
    let cascade = Cascade::new(CascadeParameters::from_model(&model, 3).unwrap());
    let (f0, t0) = (4800.0, 0.09);
    let pulse = Excitation::Pulse(RectangularPulse {
        amplitude: f0,
        duration: t0,
    });
    let r = cascade
        .respond(&pulse, 1e-3, 2000, PulseEvaluation::Direct)
        .unwrap();
    let s = Sdof::from_mck(480.0, 2682.6, 585_650.0);
    let y1 = r.y1.unwrap();
    let peak = y1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (t, y) in r.time.iter().zip(&y1) {
        let want = f0 / 585_650.0 * s.pulse_response(*t, t0);
        assert!(
            (y - want).abs() < EXACT_TOLERANCE * peak,
            "t = {t}: {y} vs {want}"
        );
    }
}
