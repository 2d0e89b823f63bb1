//! The structured pulse stepper (`closed_form::PulseStepper`, the sweep's fast path) against
//! the general first-order-hold recursion over the pulse as a record (`LinearSystem::
//! record_response`, which splits the edge's step into two propagators of their own) and
//! against the per-sample closed form, with the trailing edge on the grid, off it, on a
//! sample exactly, within the snap tolerance of one and just outside it.

use boomdyn::closed_form::{
    Cascade, CascadeParameters, CascadeResponse, EdgePlacement, PulseEvaluation,
};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::model::load_model;

/// Stepper vs general recursion: the same exact solution, the edge's input gains
/// `G0(dt) - G0(h2)` from one exponential instead of `e^(A h2) G0(h1)` from two: rounding.
const RECURSION_AGREEMENT: f64 = 1e-12;
/// Stepper vs the per-sample closed form (one exponential of `A t` per sample, up to 5 s):
/// the bar of `cascade_exact.rs` for the same pair of exact evaluations.
const DIRECT_AGREEMENT: f64 = 1e-9;

const DT: f64 = 1e-3;
const STEPS: usize = 5000;

fn max_diff_over_peak(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    d / peak
}

/// The trailing edges checked: the model's pulse at 4, 6, 7 and 8 km/h, a sample exactly,
/// 0.5e-12 s past one (snapped onto it), 2e-12 s either side of one (inside a step, one
/// sub-step of 2e-12 s), and the middle of a step.
fn edges() -> Vec<(String, f64)> {
    let model = load_model(None).unwrap();
    let mut v: Vec<(String, f64)> = [4.0, 6.0, 7.0, 8.0]
        .iter()
        .map(|&kmh| {
            (
                format!("{kmh} km/h"),
                model.pulse_duration_at(crate::support::mps(kmh / 3.6)),
            )
        })
        .collect();
    let on = 51.0 * DT;
    v.extend([
        ("on a sample".to_string(), on),
        ("0.5e-12 s past a sample".to_string(), on + 0.5e-12),
        ("2e-12 s past a sample".to_string(), on + 2e-12),
        ("2e-12 s before a sample".to_string(), on - 2e-12),
        ("mid-step".to_string(), on + 0.5 * DT),
    ]);
    v
}

fn columns(r: &CascadeResponse) -> [(&'static str, &[f64]); 5] {
    [
        ("y1", r.y1.as_deref().unwrap()),
        ("y2", &r.y2),
        ("root acceleration", &r.root_acceleration),
        ("tip_rel", &r.tip_rel),
        ("tip_abs", &r.tip_abs),
    ]
}

#[test]
fn the_edge_is_placed_on_the_grid_or_inside_its_step() {
    let on = 51.0 * DT;
    assert_eq!(EdgePlacement::locate(on, DT), EdgePlacement::OnGrid(51));
    assert_eq!(
        EdgePlacement::locate(on + 0.5e-12, DT),
        EdgePlacement::OnGrid(51)
    );
    match EdgePlacement::locate(on + 2e-12, DT) {
        EdgePlacement::Inside { step: 51, h2 } => assert!((h2 - (DT - 2e-12)).abs() < 1e-15),
        other => panic!("{other:?}"),
    }
    match EdgePlacement::locate(on - 2e-12, DT) {
        EdgePlacement::Inside { step: 50, h2 } => assert!((h2 - 2e-12).abs() < 1e-15),
        other => panic!("{other:?}"),
    }
    match EdgePlacement::locate(0.1 / (7.0 / 3.6), DT) {
        EdgePlacement::Inside { step: 51, h2 } => {
            assert!((h2 - (0.052 - 0.1 / (7.0 / 3.6))).abs() < 1e-15)
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_pulse_stepper_equals_the_general_recursion_on_and_off_the_grid() {
    for modes in [1, 3] {
        let cascade =
            Cascade::new(CascadeParameters::from_model(&load_model(None).unwrap(), modes).unwrap());
        for (label, t0) in edges() {
            let pulse = RectangularPulse {
                amplitude: 5200.0,
                duration: t0,
            };
            let fast = cascade.pulse_response_stepped(&pulse, DT, STEPS).unwrap();
            let record = pulse.to_record(STEPS as f64 * DT);
            let general = cascade
                .force_system()
                .record_response(&record, DT, STEPS)
                .unwrap();
            // output rows of the force-driven system: y1, y2, y2'', w(L), y2 + w(L)
            for (row, (name, got)) in columns(&fast).into_iter().enumerate() {
                let want: Vec<f64> = general.iter().map(|y| y[row]).collect();
                let d = max_diff_over_peak(got, &want);
                assert!(
                    d < RECURSION_AGREEMENT,
                    "{modes} modes, edge {label} (t0 = {t0}): {name} differs by {d:e} of peak"
                );
            }
            // the sampled input is the pulse's value at k dt (the snapped edge: at its sample)
            let snapped = matches!(EdgePlacement::locate(t0, DT), EdgePlacement::OnGrid(_));
            if !snapped {
                for (k, u) in fast.input.iter().enumerate() {
                    assert_eq!(*u, pulse.value(k as f64 * DT), "input at sample {k}");
                }
            }
        }
    }
}

#[test]
fn the_pulse_stepper_equals_the_closed_form_sample_by_sample() {
    let cascade =
        Cascade::new(CascadeParameters::from_model(&load_model(None).unwrap(), 2).unwrap());
    // the edges not within 1e-11 s of a sample (there the snap moves the edge by < 1e-12 s)
    for (label, t0) in edges().into_iter().filter(|(_, t0)| {
        let off = (t0 / DT - (t0 / DT).round()).abs() * DT;
        off == 0.0 || off > 1e-11
    }) {
        let pulse = RectangularPulse {
            amplitude: 5200.0,
            duration: t0,
        };
        let fast = cascade.pulse_response_stepped(&pulse, DT, STEPS).unwrap();
        let direct = cascade
            .respond(
                &Excitation::Pulse(pulse),
                DT,
                STEPS,
                PulseEvaluation::Direct,
            )
            .unwrap();
        for ((name, got), (_, want)) in columns(&fast).into_iter().zip(columns(&direct)) {
            let d = max_diff_over_peak(got, want);
            assert!(
                d < DIRECT_AGREEMENT,
                "edge {label} (t0 = {t0}): {name} differs by {d:e} of peak"
            );
        }
    }
}

#[test]
fn the_recursion_evaluation_is_the_pulse_stepper() {
    // `respond(.., Recursion)` (what `run` and the sweep's general path call) runs the stepper
    let cascade =
        Cascade::new(CascadeParameters::from_model(&load_model(None).unwrap(), 1).unwrap());
    let pulse = RectangularPulse {
        amplitude: 5200.0,
        duration: 0.1 / (7.0 / 3.6),
    };
    let a = cascade
        .respond(
            &Excitation::Pulse(pulse),
            DT,
            STEPS,
            PulseEvaluation::Recursion,
        )
        .unwrap();
    let b = cascade.pulse_response_stepped(&pulse, DT, STEPS).unwrap();
    assert_eq!(a.tip_abs, b.tip_abs);
    assert_eq!(a.input, b.input);
    assert!(cascade
        .pulse_response_on_grid(&pulse, DT, STEPS)
        .unwrap()
        .is_none());
}
