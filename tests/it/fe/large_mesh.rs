//! Large meshes: the Lanczos path's lowest modes agree with the
//! dense eigensolver, and a 4000-element boom builds (Rayleigh fit from its lowest modes)
//! and steps.

use boomdyn::fe::one_way_system;
use boomdyn::fe::DampedBoom;
use boomdyn::fe::{beam_modes, beam_modes_lowest, DampingModel, NewmarkParameters, NewmarkStepper};
use boomdyn::reference::UniformCantilever;

/// Both refine each frequency by the same Rayleigh quotient from shapes converged to
/// about 1e-6 or better: the quotient's error is quadratic in the shapes' error.
const FREQUENCY_TOLERANCE: f64 = 1e-10;
/// Tip shapes from two eigensolvers (mass-normalised, same sign convention): the shapes'
/// own convergence, 1e-6 relative, far below the FE discretisation error.
const SHAPE_TOLERANCE: f64 = 1e-6;
/// The 4000-element mesh's mode 1 against the exact cantilever (FE error ~ (h/L)^4, tiny;
/// the bound is the rounding of K, amplified by (L/h)^4).
const LARGE_MESH_FREQUENCY_TOLERANCE: f64 = 1e-6;

#[test]
fn lowest_modes_match_dense_modes() {
    let beam = UniformCantilever::type_a().mesh(120).assemble();
    let dense = beam_modes(&beam).unwrap();
    let low = beam_modes_lowest(&beam, 12).unwrap();
    assert_eq!(low.modes.len(), 12);
    for (a, b) in low.modes.iter().zip(&dense.modes) {
        let rel = (a.angular_frequency - b.angular_frequency).abs() / b.angular_frequency;
        assert!(rel < FREQUENCY_TOLERANCE, "mode {}: {rel}", a.index);
        assert!(
            (a.tip_shape - b.tip_shape).abs() < SHAPE_TOLERANCE * b.tip_shape.abs(),
            "mode {}: tip {} vs {}",
            a.index,
            a.tip_shape,
            b.tip_shape
        );
    }
}

#[test]
fn a_4000_element_boom_builds_and_steps() {
    let cantilever = UniformCantilever::type_a();
    let boom = DampedBoom::new(cantilever.mesh(4000), DampingModel::default(), 0.12).unwrap();
    let w1 = boom.modes.modes[0].angular_frequency;
    let exact = cantilever.angular_frequency(1);
    assert!(((w1 - exact) / exact).abs() < LARGE_MESH_FREQUENCY_TOLERANCE);
    assert!((boom.mode_damping_ratios[1] - 0.12).abs() < 1e-12);
    let mut stepper = NewmarkStepper::new(
        one_way_system(&boom),
        NewmarkParameters::average_acceleration(),
        1e-3,
        0.0,
    )
    .unwrap();
    for _ in 0..50 {
        stepper.step(10.0);
    }
    assert!(stepper.displacement()[boom.beam.mesh.tip_dof()] < 0.0);
    let modal = DampedBoom::new(cantilever.mesh(4000), DampingModel::Modal, 0.12);
    assert!(modal.is_err(), "modal damping needs every mode");
}
