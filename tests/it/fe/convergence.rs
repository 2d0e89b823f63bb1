//! Convergence of the FE cantilever's frequencies to the closed form (`cos bL cosh bL = -1`).
//!
//! Consistent-mass Hermite elements converge as `h^4` in frequency, from above. At 40
//! elements the relative errors of modes 1-3 are about 2e-9, 3e-8, 4e-7 (the limits
//! 5e-8, 2e-7, 2e-6 leave room for rounding, not for a bug); between N and 2N elements the
//! observed order `log2(e_N / e_2N)` must be at least 3.5 for N = 5..40. The inverted-pencil
//! reduction (see `fe::modal`) keeps the low modes at rounding level even at 80 elements.

use boomdyn::fe::{beam_modes, BeamMesh, MassKind};
use boomdyn::model::{parse_model, DEFAULT_MODEL_TOML, DEFAULT_MODEL_TYPE_B_TOML};
use boomdyn::reference::UniformCantilever;

/// Issue 3's limits at 40 elements for modes 1, 2, 3.
const LIMITS_AT_40: [f64; 3] = [5e-8, 2e-7, 2e-6];

/// Observed order required (asymptotic order 4, pre-asymptotic drift allowed).
const MIN_ORDER: f64 = 3.5;

fn cantilevers() -> Vec<(&'static str, UniformCantilever)> {
    let mut v = Vec::new();
    for (name, text) in [
        ("type A", DEFAULT_MODEL_TOML),
        ("type B", DEFAULT_MODEL_TYPE_B_TOML),
    ] {
        let m = parse_model(text, name).unwrap();
        v.push((
            name,
            UniformCantilever {
                section: m.boom.section,
                length: m.boom.length,
            },
        ));
    }
    v
}

fn relative_errors(beam: &UniformCantilever, elements: usize) -> Vec<f64> {
    let mesh = BeamMesh {
        mass_kind: MassKind::Consistent,
        ..beam.mesh(elements)
    };
    let modes = beam_modes(&mesh.assemble()).unwrap();
    (1..=3)
        .map(|i| {
            let exact = beam.angular_frequency(i);
            (modes.modes[i - 1].angular_frequency - exact) / exact
        })
        .collect()
}

#[test]
fn frequencies_at_40_elements_match_the_closed_form() {
    for (name, beam) in cantilevers() {
        let e = relative_errors(&beam, 40);
        for (i, (&err, &limit)) in e.iter().zip(&LIMITS_AT_40).enumerate() {
            assert!(
                err >= 0.0,
                "{name} mode {}: consistent mass converges from above",
                i + 1
            );
            assert!(
                err <= limit,
                "{name} mode {}: rel. error {err:e} > {limit:e}",
                i + 1
            );
        }
    }
}

#[test]
fn observed_order_is_at_least_3_5() {
    for (name, beam) in cantilevers() {
        let mut n = 5;
        let mut coarse = relative_errors(&beam, n);
        while n <= 40 {
            let fine = relative_errors(&beam, 2 * n);
            for i in 0..3 {
                let order = (coarse[i] / fine[i]).log2();
                assert!(
                    order >= MIN_ORDER,
                    "{name} mode {}: order {order:.3} between {n} and {} elements ({:e} -> {:e})",
                    i + 1,
                    2 * n,
                    coarse[i],
                    fine[i]
                );
            }
            coarse = fine;
            n *= 2;
        }
    }
}
