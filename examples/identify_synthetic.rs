//! Measures damping-identification errors on synthetic free decays of the paper's boom
//! (0.8399 Hz, z = 0.12, 10 s at 100 Hz or the rate given), clean and with white noise of 5 % of the peak over
//! 100 seeds, for both methods and for displacement and acceleration records.
//!
//! `cargo run --example identify_synthetic [RATE_HZ]`

use boomdyn::metrics::{identify_damping, DampingMethod};
use boomdyn::reference::free_decay::{add_noise, time_grid, FreeDecay};

fn main() {
    let d = FreeDecay {
        amplitude: 0.3,
        damping_ratio: 0.12,
        frequency_hz: 0.8399,
        phase: 0.0,
        offset: 0.02,
    };
    // sampling rate, Hz (first argument; default 100, the paper's sensor)
    let rate: f64 = std::env::args()
        .nth(1)
        .map_or(100.0, |a| a.parse().expect("sampling rate in Hz"));
    let t = time_grid(1.0 / rate, (10.0 * rate) as usize);
    println!("{rate} Hz, 10 s");
    println!("record        method         noise  z err (max | mean abs)   f err (max | mean abs)");
    for (name, acc) in [("displacement", false), ("acceleration", true)] {
        let clean: Vec<f64> = t
            .iter()
            .map(|&s| {
                if acc {
                    d.acceleration(s)
                } else {
                    d.displacement(s)
                }
            })
            .collect();
        for method in [DampingMethod::LogDecrement, DampingMethod::Fit] {
            for (noise, seeds) in [(0.0, 1u64), (0.05, 100)] {
                let (mut zmax, mut zsum, mut fmax, mut fsum) = (0.0f64, 0.0, 0.0f64, 0.0);
                let mut failures = 0;
                for seed in 0..seeds {
                    let x = if noise > 0.0 {
                        add_noise(&clean, noise, seed + 1)
                    } else {
                        clean.clone()
                    };
                    let e = match identify_damping(&t, &x, method) {
                        Ok(e) => e,
                        Err(err) => {
                            println!("  {name} {method:?} seed {}: {err}", seed + 1);
                            failures += 1;
                            continue;
                        }
                    };
                    let ez = (e.damping_ratio / d.damping_ratio - 1.0).abs();
                    let ef = (e.frequency_hz / d.frequency_hz - 1.0).abs();
                    zmax = zmax.max(ez);
                    fmax = fmax.max(ef);
                    zsum += ez;
                    fsum += ef;
                }
                let n = (seeds - failures) as f64;
                println!(
                    "{name:13} {:14} {:4.0}%  {:9.2e} | {:9.2e}   {:9.2e} | {:9.2e}  ({failures} failed)",
                    format!("{method:?}"),
                    noise * 100.0,
                    zmax,
                    zsum / n,
                    fmax,
                    fsum / n
                );
            }
        }
    }
}
