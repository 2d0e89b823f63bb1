//! Without the obstacle the sprayer starts at its static equilibrium and stays there while it
//! drives: the dynamic tyre force of either axle stays below 1 % of its static load.

use boomdyn::chassis::{run_crossing, CrossingConfig};
use boomdyn::model::load_model;

/// Acceptance tolerance of the issue (no settling transient without the obstacle).
const FLAT_FORCE_FRACTION: f64 = 0.01;

#[test]
fn no_obstacle_no_dynamic_force() {
    let model = load_model(None).unwrap();
    for kmh in [4.0, 8.0] {
        let mut config = CrossingConfig::defaults(&model, crate::support::mps(kmh / 3.6));
        config.with_obstacle = false;
        let c = run_crossing(&model, &config).unwrap();
        for (name, axle) in [("front", &c.front), ("rear", &c.rear)] {
            let worst = axle
                .force_dynamic
                .iter()
                .fold(0.0f64, |m, f| m.max(f.abs()));
            assert!(
                worst < FLAT_FORCE_FRACTION * axle.static_load,
                "{name} at {kmh} km/h: |dynamic| up to {worst} N, static {} N",
                axle.static_load
            );
        }
    }
}
