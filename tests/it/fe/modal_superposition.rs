//! The modal-superposition fast path (exact per-mode recursion over the modes the accuracy
//! rule retains, with the static correction of the rest) reproduces the full FE solution of
//! the one-way boom: Newmark on all DOFs with the same Rayleigh damping, at a step fine
//! enough that Newmark's own error is negligible.

use boomdyn::fe::integrate_newmark as integrate;
use boomdyn::fe::one_way_system;
use boomdyn::fe::DampedBoom;
use boomdyn::fe::{integrate_modal, retained_modes};
use boomdyn::fe::{DampingModel, NewmarkParameters, SampledInput};
use boomdyn::reference::UniformCantilever;

/// Step of both runs, s.
const DT: f64 = 2e-4;
/// Steps (1.5 s: the pulse, the peak and two periods of mode 1).
const STEPS: usize = 7500;

/// Full FE vs modal, relative to the peak tip. Newmark's period error at mode 2 is
/// `(w dt)^2 / 12 ~ 4e-6` relative, and the truncated modes (above 1 / (20 dt), heavily
/// Rayleigh-damped) differ from their static correction only by their small dynamic part:
/// measured 1.3e-6 of the peak in all. 1e-5 bounds it; a wrong modal scaling, sign, damping
/// or a missing mode shows at percent level (one mode alone: 6e-2).
const MODAL_VS_FE_TOLERANCE: f64 = 1e-5;

#[test]
fn modal_superposition_matches_the_full_fe_solution() {
    let boom = DampedBoom::new(
        UniformCantilever::type_a().mesh(40),
        DampingModel::default(),
        0.12,
    )
    .unwrap();
    // a root-acceleration pulse with a smooth-ish ramp: 10 m/s^2 for 0.09 s
    let input: Vec<f64> = (0..=STEPS)
        .map(|k| if (1..450).contains(&k) { 10.0 } else { 0.0 })
        .collect();
    let sampled = SampledInput::continuous(DT, input);
    let modes = retained_modes(&boom, DT);
    assert!((2..80).contains(&modes), "rule retained {modes} modes");
    let modal = integrate_modal(&boom, modes, &sampled).unwrap();
    let tip = boom.beam.mesh.tip_dof();
    let mut fe = Vec::new();
    integrate(
        one_way_system(&boom),
        NewmarkParameters::average_acceleration(),
        &sampled,
        tip,
        |_, s| fe.push(s.displacement()[tip]),
    )
    .unwrap();
    let peak = fe.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = fe
        .iter()
        .zip(&modal)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(peak > 0.1, "peak tip {peak}");
    assert!(
        worst <= MODAL_VS_FE_TOLERANCE * peak,
        "{modes} modes: worst {worst} vs peak {peak}"
    );
    // one mode alone is visibly worse: the test can tell
    let one = integrate_modal(&boom, 1, &sampled).unwrap();
    let worst_one = fe
        .iter()
        .zip(&one)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(worst_one > 5.0 * worst, "1 mode {worst_one} vs {worst}");
    println!("modes {modes}: worst {worst:.3e} (1 mode {worst_one:.3e}), peak {peak:.4}");
}
