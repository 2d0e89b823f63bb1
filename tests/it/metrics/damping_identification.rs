//! Damping identification recovers a known free decay (issue 5 acceptance): z = 0.12 and the
//! natural frequency within 1 % from a clean record, within 5 % with 5 % noise, by both the
//! logarithmic decrement (paper eq. 50) and the damped-sinusoid fit.
//!
//! The decay is the paper's boom: first mode of the type A, 5 m boom (0.8399 Hz), z = 0.12,
//! 10 s sampled at 1 kHz (an accelerometer's rate). Noise is white, Gaussian, of standard
//! deviation 5 % of the record's peak, from fixed seeds; every seed must pass. At the paper's
//! displacement-sensor rate, 100 Hz, the same noise leaves a statistical scatter of ~2 % (std)
//! in z for both methods, so a few seeds in a hundred exceed 5 %: `cargo run --example
//! identify_synthetic` measures both rates.

use boomdyn::metrics::{identify_damping, DampingMethod};
use boomdyn::reference::free_decay::{add_noise, time_grid, FreeDecay};

/// Acceptance bound on a clean record (issue 5).
const CLEAN_TOLERANCE: f64 = 0.01;
/// Acceptance bound with 5 % noise (issue 5).
const NOISY_TOLERANCE: f64 = 0.05;
/// Noise standard deviation as a fraction of the record's peak (issue 5: "5 % noise").
const NOISE_FRACTION: f64 = 0.05;
/// 1 kHz sampling.
const SAMPLE_INTERVAL: f64 = 1e-3;
/// 10 s.
const SAMPLES: usize = 10_000;
/// Seeds tried: enough that passing is not luck of one draw.
const SEEDS: std::ops::Range<u64> = 1..21;

fn boom_decay() -> FreeDecay {
    FreeDecay {
        amplitude: 0.3,
        damping_ratio: 0.12,
        frequency_hz: 0.8399,
        phase: 0.0,
        offset: 0.02,
    }
}

fn sampled(acceleration: bool) -> (Vec<f64>, Vec<f64>) {
    let d = boom_decay();
    let t = time_grid(SAMPLE_INTERVAL, SAMPLES);
    let x = t
        .iter()
        .map(|&s| {
            if acceleration {
                d.acceleration(s)
            } else {
                d.displacement(s)
            }
        })
        .collect();
    (t, x)
}

fn relative_errors(t: &[f64], x: &[f64], method: DampingMethod) -> (f64, f64) {
    let d = boom_decay();
    let e = identify_damping(t, x, method).unwrap_or_else(|err| panic!("{method:?}: {err}"));
    (
        (e.damping_ratio / d.damping_ratio - 1.0).abs(),
        (e.frequency_hz / d.frequency_hz - 1.0).abs(),
    )
}

#[test]
fn clean_decay_within_one_percent() {
    for acceleration in [false, true] {
        let (t, x) = sampled(acceleration);
        for method in [DampingMethod::LogDecrement, DampingMethod::Fit] {
            let (ez, ef) = relative_errors(&t, &x, method);
            assert!(
                ez < CLEAN_TOLERANCE && ef < CLEAN_TOLERANCE,
                "{method:?}, acceleration {acceleration}: z error {ez:.2e}, f error {ef:.2e}"
            );
        }
    }
}

#[test]
fn noisy_decay_within_five_percent() {
    for acceleration in [false, true] {
        let (t, clean) = sampled(acceleration);
        for seed in SEEDS {
            let x = add_noise(&clean, NOISE_FRACTION, seed);
            for method in [DampingMethod::LogDecrement, DampingMethod::Fit] {
                let (ez, ef) = relative_errors(&t, &x, method);
                assert!(
                    ez < NOISY_TOLERANCE && ef < NOISY_TOLERANCE,
                    "{method:?}, acceleration {acceleration}, seed {seed}: z error {ez:.3}, \
                     f error {ef:.3}"
                );
            }
        }
    }
}
