//! Cantilever mode shapes (paper eq. 27-48, scaled as in PHYSICS.md): tip value `+-2`, unit
//! mean square `int X^2 = L`, orthogonality, and participation factors `eta_i`, checked by
//! an independent quadrature of the stable shape formula.

use boomdyn::closed_form::{cantilever_root, mode_shape};

/// Quadrature and shape evaluation are accurate to ~1e-13; 1e-8 relative is the bar.
const SHAPE_TOLERANCE: f64 = 1e-8;
/// eta values are tabulated to 7 digits.
const ETA_TOLERANCE: f64 = 1e-6;

const LENGTH: f64 = 5.0;

/// Composite 8-point Gauss-Legendre over [0, L] with `panels` panels.
fn integrate(f: impl Fn(f64) -> f64, panels: usize) -> f64 {
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let h = LENGTH / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for (x, w) in X.iter().zip(W) {
            sum += w * (f(mid - 0.5 * h * x) + f(mid + 0.5 * h * x));
        }
    }
    0.5 * h * sum
}

#[test]
fn tip_value_is_plus_minus_two() {
    for i in 1..=30 {
        let b = cantilever_root(i).unwrap();
        let tip = mode_shape(b, LENGTH, LENGTH);
        let want = if i % 2 == 1 { 2.0 } else { -2.0 };
        assert!(
            (tip - want).abs() < SHAPE_TOLERANCE * 2.0,
            "mode {i}: X(L) = {tip}"
        );
    }
}

#[test]
fn shapes_are_orthonormal_in_the_mean_square_sense() {
    let roots: Vec<f64> = (1..=10).map(|i| cantilever_root(i).unwrap()).collect();
    for (i, &bi) in roots.iter().enumerate() {
        for (j, &bj) in roots.iter().enumerate().skip(i) {
            let v = integrate(
                |x| mode_shape(bi, LENGTH, x) * mode_shape(bj, LENGTH, x),
                64,
            );
            let want = if i == j { LENGTH } else { 0.0 };
            assert!(
                (v - want).abs() < SHAPE_TOLERANCE * LENGTH,
                "modes {}, {}: int X_i X_j = {v}",
                i + 1,
                j + 1
            );
        }
    }
}

#[test]
fn participation_factors() {
    let table = [0.782_991_8, 0.433_935_9, 0.254_425_3];
    let modes = boomdyn::closed_form::cantilever_modes(
        &boomdyn::model::load_model(None).unwrap().boom.section,
        LENGTH,
        10,
        0.12,
    )
    .unwrap();
    for (m, want) in modes.iter().zip(table) {
        assert!(
            (m.participation - want).abs() < ETA_TOLERANCE,
            "eta_{} = {}",
            m.index,
            m.participation
        );
    }
    // the library's closed form 2 s / (bL) against quadrature of int X / int X^2
    for m in &modes {
        let num = integrate(|x| mode_shape(m.beta_l, LENGTH, x), 64);
        let den = integrate(|x| mode_shape(m.beta_l, LENGTH, x).powi(2), 64);
        assert!(
            (num / den - m.participation).abs() < SHAPE_TOLERANCE,
            "eta_{}: quadrature {} vs {}",
            m.index,
            num / den,
            m.participation
        );
    }
}

#[test]
fn type_a_frequencies_match_physics_md() {
    let model = boomdyn::model::load_model(None).unwrap();
    let modes =
        boomdyn::closed_form::cantilever_modes(&model.boom.section, model.boom.length, 3, 0.12)
            .unwrap();
    // PHYSICS.md quotes 4-5 significant figures
    for (m, want) in modes.iter().zip([0.8399, 5.2635, 14.738]) {
        assert!(
            (m.frequency_hz() / want - 1.0).abs() < 1e-4,
            "f{} = {}",
            m.index,
            m.frequency_hz()
        );
    }
}
