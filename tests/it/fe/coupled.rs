//! The coupled FE model (axle, suspension, both booms in one system) in its two limits, each
//! against an exact two-DOF axle-suspension system (matrix exponential, `closed_form::
//! LinearSystem`) in which the suspension loads the axle:
//!
//! - massless booms (density x 1e-9): the root carries m2 alone;
//! - rigid booms (E x 1e6): the root carries m2 plus both booms' mass, 2 rho A L.
//!
//! In both the axle's own mass is `m1 - m2 - 2 rho A L` (PHYSICS.md mass bookkeeping: m1 is
//! the front axle's share of the whole sprayer, booms and m2 included).
//!
//! And, away from the limits, Newmark against the adaptive reference on the same system.

use boomdyn::closed_form::{Cascade, CascadeParameters, LinearSystem, PulseEvaluation};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::fe::simulate;
use boomdyn::fe::{Coupling, FeRequest, Solver};
use boomdyn::metrics::agreement as compare;
use boomdyn::model::{load_model, Model, KMH_TO_M_PER_S};
use nalgebra::{DMatrix, DVector};

/// Newmark at dt = 1e-4 against the exact two-DOF motion: O((w dt)^2) with w ~ 30 rad/s,
/// plus the boom's residual (1e-9 of its mass, or 1e-6 of its compliance).
const LIMIT_TOLERANCE: f64 = 1e-4;

/// Newmark against diffsol (issue 3's figure for the one-way model).
const REFERENCE_TOLERANCE: f64 = 5e-4;

const DT: f64 = 1e-4;
const DURATION: f64 = 2.0;

/// The diffsol comparison covers the first second (both tip peaks, at 0.27 and 0.38 s): the
/// coupled system's dense suspension row makes each adaptive step about 8 times dearer.
const REFERENCE_DURATION: f64 = 1.0;

fn two_dof(p: &CascadeParameters, axle_mass: f64, root_mass: f64) -> LinearSystem {
    let (m1, c1, k1) = (axle_mass, p.axle_damping, p.axle_stiffness);
    let (c2, k2) = (p.suspension_damping, p.suspension_stiffness);
    let m2 = root_mass;
    // states y1, v1, y2, v2
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 1.0, 0.0, 0.0,
        -(k1 + k2) / m1, -(c1 + c2) / m1, k2 / m1, c2 / m1,
        0.0, 0.0, 0.0, 1.0,
        k2 / m2, c2 / m2, -k2 / m2, -c2 / m2,
    ]);
    let b = DVector::from_vec(vec![0.0, 1.0 / m1, 0.0, 0.0]);
    let c = DMatrix::from_row_slice(2, 4, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    LinearSystem {
        a,
        b,
        c,
        d: DVector::zeros(2),
    }
}

fn pulse(model: &Model) -> (Excitation, RectangularPulse) {
    let speed = 4.0 * KMH_TO_M_PER_S;
    let p = RectangularPulse {
        amplitude: model.pulse_force_at(crate::support::mps(speed)).unwrap(),
        duration: model.pulse_duration_at(crate::support::mps(speed)),
    };
    (Excitation::Pulse(p), p)
}

fn coupled(model: &Model, solver: Solver, duration: f64) -> boomdyn::fe::FeResponse {
    let steps = (duration / DT).round() as usize;
    let (excitation, _) = pulse(model);
    let cf = Cascade::new(CascadeParameters::from_model(model, 1).unwrap())
        .respond(&excitation, DT, steps, PulseEvaluation::Recursion)
        .unwrap();
    let request = FeRequest {
        coupling: Coupling::Coupled,
        solver,
        ..FeRequest::default()
    };
    simulate(model, &request, &excitation, &cf, DT, steps, 1).unwrap()
}

fn check_limit(model: &Model, root_mass: f64) {
    let steps = (DURATION / DT).round() as usize;
    let (_, p) = pulse(model);
    let params = CascadeParameters::from_model(model, 1).unwrap();
    let booms = 2.0 * model.boom.section.mass_per_length() * model.boom.length;
    let axle_mass = params.axle_mass - params.root_mass - booms;
    let exact = two_dof(&params, axle_mass, root_mass)
        .pulse_response(p.amplitude, p.duration, DT, steps)
        .unwrap();
    let fe = coupled(model, Solver::Newmark, DURATION);
    let y1: Vec<f64> = exact.iter().map(|y| y[0]).collect();
    let y2: Vec<f64> = exact.iter().map(|y| y[1]).collect();
    let c1 = compare(&y1, fe.y1.as_ref().unwrap()).unwrap();
    let c2 = compare(&y2, &fe.y2).unwrap();
    println!("root mass {root_mass}: y1 {c1:?}, y2 {c2:?}");
    assert!(c1.max_abs_diff_over_peak <= LIMIT_TOLERANCE, "y1: {c1:?}");
    assert!(c2.max_abs_diff_over_peak <= LIMIT_TOLERANCE, "y2: {c2:?}");
}

#[test]
fn massless_booms_leave_a_two_dof_system_with_m2() {
    let mut model = load_model(None).unwrap();
    model.boom.section.density *= 1e-9;
    let m2 = model.suspension.fixed_end_mass;
    check_limit(&model, m2);
}

#[test]
fn rigid_booms_add_their_mass_to_the_root() {
    let mut model = load_model(None).unwrap();
    model.boom.section.youngs_modulus *= 1e6;
    let booms = 2.0 * model.boom.section.mass_per_length() * model.boom.length;
    let m2 = model.suspension.fixed_end_mass + booms;
    check_limit(&model, m2);
}

#[test]
fn coupled_newmark_matches_diffsol() {
    let model = load_model(None).unwrap();
    let newmark = coupled(&model, Solver::Newmark, REFERENCE_DURATION);
    let reference = coupled(&model, Solver::diffsol(), REFERENCE_DURATION);
    let c = compare(&reference.tip_abs, &newmark.tip_abs).unwrap();
    println!("coupled Newmark vs diffsol: {c:?}");
    assert!(c.max_abs_diff_over_peak <= REFERENCE_TOLERANCE, "{c:?}");
}
