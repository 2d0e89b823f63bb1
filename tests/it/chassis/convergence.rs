//! Convergence of the force history: the tyre compliance is in the model, so the front-axle
//! force converges as the rapier step shrinks (a rigid contact's impulse would not). Halving
//! the default step changes the peak dynamic force by less than 2 % and the impulse by less
//! than 1 % (issue acceptance), at each of the paper's speeds.

use boomdyn::chassis::{run_crossing, CrossingConfig, DEFAULT_DT};
use boomdyn::model::load_model;

/// Acceptance: relative change of the peak dynamic force when dt is halved.
const PEAK_CHANGE_TOL: f64 = 0.02;
/// Acceptance: relative change of the impulse when dt is halved.
const IMPULSE_CHANGE_TOL: f64 = 0.01;

#[test]
fn halving_dt_moves_peak_and_impulse_little() {
    let model = load_model(None).unwrap();
    for kmh in [4.0, 6.0, 8.0] {
        let coarse_config = CrossingConfig::defaults(&model, crate::support::mps(kmh / 3.6));
        let mut fine_config = coarse_config;
        fine_config.dt = 0.5 * DEFAULT_DT;
        let coarse = run_crossing(&model, &coarse_config).unwrap().summary;
        let fine = run_crossing(&model, &fine_config).unwrap().summary;
        for (name, c, f) in [
            ("front", coarse.front, fine.front),
            ("rear", coarse.rear, fine.rear),
        ] {
            let dp = (c.peak_force_n - f.peak_force_n).abs() / f.peak_force_n;
            let di = (c.impulse_n_s - f.impulse_n_s).abs() / f.impulse_n_s;
            assert!(
                dp < PEAK_CHANGE_TOL,
                "{name} at {kmh} km/h: peak {} vs {} N",
                c.peak_force_n,
                f.peak_force_n
            );
            assert!(
                di < IMPULSE_CHANGE_TOL,
                "{name} at {kmh} km/h: impulse {} vs {} N s",
                c.impulse_n_s,
                f.impulse_n_s
            );
        }
    }
}
