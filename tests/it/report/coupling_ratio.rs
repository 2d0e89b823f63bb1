//! The report's coupled / one-way (booms in m2) peak ratio at m2 = 25, 100 and 400 kg against
//! an independent route: the one-way side is the closed-form cascade with `m2 + 2 rho A L`
//! (exact, cantilever modes); the coupled side is the coupled equations written in the
//! closed-form cantilever modes and solved by the matrix exponential:
//!
//! - axle: `(m1 - m2 - mb) y1'' + c1 y1' + k1 y1 + c2 (y1' - y2') + k2 (y1 - y2) = F`;
//! - root: `(m2 + mb) y2'' + mb sum_i eta_i q_i'' + c2 (y2' - y1') + k2 (y2 - y1) = 0`;
//! - mode i (both booms alike): `mb (q_i'' + eta_i y2'' + 2 z w_i q_i' + w_i^2 q_i) = 0`;
//!
//! with `mb = 2 rho A L` (kinetic energy of `y2 + sum X_i q_i` with `int X_i = eta_i L`,
//! `int X_i^2 = L`), tip `y2 + sum X_i(L) q_i`. The report's figures are FE (Hermite elements,
//! Newmark): nothing is shared but the model file.

use boomdyn::closed_form::{cantilever_modes, Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::lti::LinearSystem;
use boomdyn::model::{load_model, KMH_TO_M_PER_S};
use boomdyn::report::coupled_and_one_way_with_booms;
use nalgebra::{DMatrix, DVector};

/// Modes of the exact references (with 10 modes the one-way FE matches the series to 1.4e-5
/// of peak: the report's FE-against-series table).
const MODES: usize = 10;
const DT: f64 = 1e-3;
const STEPS: usize = 5000;
/// Newmark at dt = 1 ms misses each peak by ~6e-4 of it (the report's integrator table) on
/// each of the two runs, and the two errors need not cancel.
const RATIO_TOLERANCE: f64 = 2e-3;

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

fn exact_ratio(root_mass: f64) -> f64 {
    let model = load_model(None).unwrap();
    let speed = 4.0 * KMH_TO_M_PER_S;
    let pulse = RectangularPulse {
        amplitude: model.pulse_force_at(crate::support::mps(speed)).unwrap(),
        duration: model.pulse_duration_at(crate::support::mps(speed)),
    };
    let rho_a = model.boom.section.mass_per_length();
    let mb = 2.0 * rho_a * model.boom.length;
    // one-way, booms in m2: the closed-form cascade
    let mut one = model.clone();
    one.suspension.fixed_end_mass = root_mass + mb;
    let cascade = Cascade::new(CascadeParameters::from_model(&one, MODES).unwrap());
    let one_way = cascade
        .respond(
            &Excitation::Pulse(pulse),
            DT,
            STEPS,
            PulseEvaluation::Direct,
        )
        .unwrap();
    // coupled, in modal coordinates
    let modes = cantilever_modes(
        &model.boom.section,
        model.boom.length,
        MODES,
        model.boom.damping_ratio,
    )
    .unwrap();
    let n = 2 + MODES; // y1, y2, q_i
    let (m1, c1, k1) = (
        model.sprayer.front_axle_mass,
        model.sprayer.tyre_damping,
        model.sprayer.tyre_stiffness,
    );
    let (c2, k2) = (model.suspension.damping, model.suspension.stiffness);
    let (mut mm, mut cc, mut kk) = (
        DMatrix::<f64>::zeros(n, n),
        DMatrix::<f64>::zeros(n, n),
        DMatrix::<f64>::zeros(n, n),
    );
    mm[(0, 0)] = m1 - root_mass - mb;
    mm[(1, 1)] = root_mass + mb;
    kk[(0, 0)] = k1 + k2;
    kk[(0, 1)] = -k2;
    kk[(1, 0)] = -k2;
    kk[(1, 1)] = k2;
    cc[(0, 0)] = c1 + c2;
    cc[(0, 1)] = -c2;
    cc[(1, 0)] = -c2;
    cc[(1, 1)] = c2;
    for (i, m) in modes.iter().enumerate() {
        let q = 2 + i;
        mm[(1, q)] = mb * m.participation;
        mm[(q, 1)] = mb * m.participation;
        mm[(q, q)] = mb;
        let w = m.angular_frequency;
        cc[(q, q)] = mb * 2.0 * m.damping_ratio * w;
        kk[(q, q)] = mb * w * w;
    }
    let minv = mm.try_inverse().unwrap();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &kk));
    a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &cc));
    let mut b = DVector::zeros(2 * n);
    b.rows_mut(n, n).copy_from(&minv.column(0));
    let mut c = DMatrix::zeros(1, 2 * n);
    c[(0, 1)] = 1.0;
    for (i, m) in modes.iter().enumerate() {
        c[(0, 2 + i)] = m.tip_shape;
    }
    let system = LinearSystem {
        a,
        b,
        c,
        d: DVector::zeros(1),
    };
    let coupled: Vec<f64> = system
        .pulse_response(pulse.amplitude, pulse.duration, DT, STEPS)
        .unwrap()
        .iter()
        .map(|y| y[0])
        .collect();
    peak(&coupled) / peak(&one_way.tip_abs)
}

fn check(root_mass: f64) {
    let model = load_model(None).unwrap();
    let (one, two) = coupled_and_one_way_with_booms(&model, root_mass).unwrap();
    let peak = |m: &boomdyn::report::TipMetrics| m.up.0.max(-m.down.0);
    let fe = peak(&two) / peak(&one);
    let exact = exact_ratio(root_mass);
    println!("m2 = {root_mass} kg: FE ratio {fe:.5}, exact {exact:.5}");
    assert!(
        (fe - exact).abs() <= RATIO_TOLERANCE * exact,
        "m2 = {root_mass}: FE {fe} vs exact {exact}"
    );
}

#[test]
fn coupled_over_one_way_with_booms_at_25_kg() {
    check(25.0);
}

#[test]
fn coupled_over_one_way_with_booms_at_100_kg() {
    check(100.0);
}

#[test]
fn coupled_over_one_way_with_booms_at_400_kg() {
    check(400.0);
}
