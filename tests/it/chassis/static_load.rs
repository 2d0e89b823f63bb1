//! Static check of the rigid chassis: at rest on flat ground the tyres carry the sprayer's
//! weight, the front axle `m1 g` (paper Table 1) and the whole sprayer `M1 g`, measured from
//! the tyre forces after the rapier world has run for a while.

use boomdyn::chassis::{ChassisWorld, WorldOptions, DEFAULT_DT};
use boomdyn::model::{load_model, GRAVITY};

/// Acceptance tolerance of the issue (front-axle and total load at rest).
const STATIC_LOAD_TOL: f64 = 0.005;
/// rapier's summed mass properties of frame and wheel colliders: rounding only.
const MASS_SUM_TOL: f64 = 1e-12;

#[test]
fn tyres_carry_m1_g_at_the_front_and_m1_total_g_overall() {
    let model = load_model(None).unwrap();
    let options = WorldOptions {
        speed: crate::support::mps(4.0 / 3.6),
        dt: DEFAULT_DT,
        with_obstacle: false,
    };
    let mut world = ChassisWorld::new(&model, &options).unwrap();
    let body = world.body();
    let total = model.sprayer.total_mass;
    assert!((body.mass() - total).abs() < MASS_SUM_TOL * total);
    // one second at rest (vertically), then the loads
    for _ in 0..1000 {
        world.step().unwrap();
    }
    let f = world.axle_forces().unwrap();
    let front_expected = model.sprayer.front_axle_mass * GRAVITY;
    let total_expected = total * GRAVITY;
    let front = f.front[1];
    let all = f.front[1] + f.rear[1];
    assert!(
        (front - front_expected).abs() < STATIC_LOAD_TOL * front_expected,
        "front {front} N vs m1 g = {front_expected} N"
    );
    assert!(
        (all - total_expected).abs() < STATIC_LOAD_TOL * total_expected,
        "total {all} N vs M1 g = {total_expected} N"
    );
}
