//! The drive holds the forward speed: the body's forward translation is locked with its
//! velocity set, so its centre of mass advances by exactly `v t` even while the block's edge
//! pushes the front hubs back during the climb.

use boomdyn::chassis::{ChassisWorld, WorldOptions};
use boomdyn::model::load_model;

/// x advances by v dt per step in floating point: rounding accumulated over 2000 steps.
const POSITION_TOL: f64 = 1e-9;

#[test]
fn centre_of_mass_advances_at_the_set_speed() {
    let model = load_model(None).unwrap();
    let speed = 8.0 / 3.6;
    let options = WorldOptions {
        speed: crate::support::mps(speed),
        dt: 1e-3,
        with_obstacle: true,
    };
    let mut world = ChassisWorld::new(&model, &options).unwrap();
    let x0 = world.body().translation().x;
    let mut climbed = false;
    for _ in 0..2000 {
        let f = world.step().unwrap();
        climbed |= f.front[0] < -1000.0;
    }
    assert!(climbed, "the edge must push the front axle back");
    let advanced = world.body().translation().x - x0;
    let expected = speed * world.time();
    assert!(
        (advanced - expected).abs() < POSITION_TOL,
        "centre of mass advanced {advanced} m, expected {expected} m"
    );
}
