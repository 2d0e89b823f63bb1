//! The bordered-band step kernels (`L D L^T`, fused `C v + K u`) give the same trajectory
//! as the general profile kernels, one-way (pure band) and coupled (band + 2 dense rows),
//! Newmark and HHT.

use boomdyn::closed_form::CascadeParameters;
use boomdyn::fe::coupled_system;
use boomdyn::fe::one_way_system;
use boomdyn::fe::DampedBoom;
use boomdyn::fe::{DampingModel, LinearDynamics, NewmarkParameters, NewmarkStepper};
use boomdyn::model::load_model;
use boomdyn::reference::UniformCantilever;

/// Two factorisations of the same SPD matrix and two summation orders: rounding only,
/// amplified by the conditioning of the effective matrix (about 1e4 at dt = 1 ms); 1e-10 of
/// the largest displacement is far above that and far below any algorithmic difference.
const KERNEL_TOLERANCE: f64 = 1e-10;

fn compare(system: LinearDynamics, parameters: NewmarkParameters, scale: f64) {
    let mut fast = NewmarkStepper::new(system.clone(), parameters, 1e-3, 0.0).unwrap();
    let mut slow = NewmarkStepper::new_profile(system, parameters, 1e-3, 0.0).unwrap();
    assert!(fast.uses_banded_kernels() && !slow.uses_banded_kernels());
    let mut largest = 0.0f64;
    let mut worst = 0.0f64;
    for k in 1..=1500 {
        let s = if k < 90 { scale } else { 0.0 };
        fast.step(s);
        slow.step(s);
        for (a, b) in fast.displacement().iter().zip(slow.displacement()) {
            largest = largest.max(b.abs());
            worst = worst.max((a - b).abs());
        }
    }
    assert!(largest > 0.0);
    assert!(
        worst <= KERNEL_TOLERANCE * largest,
        "banded vs profile: {worst} (largest {largest})"
    );
}

#[test]
fn banded_kernels_match_profile_kernels() {
    let boom = DampedBoom::new(
        UniformCantilever::type_a().mesh(30),
        DampingModel::default(),
        0.12,
    )
    .unwrap();
    let model = load_model(None).unwrap();
    let parameters = CascadeParameters::from_model(&model, 1).unwrap();
    for p in [
        NewmarkParameters::average_acceleration(),
        NewmarkParameters::hht(-0.1).unwrap(),
    ] {
        compare(one_way_system(&boom), p, 10.0);
        compare(coupled_system(&boom, &parameters).unwrap().0, p, 4800.0);
    }
}
