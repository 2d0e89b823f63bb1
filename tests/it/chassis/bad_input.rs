//! Bad input to the chassis is an input error naming the field, the value and the rule: an
//! obstacle the wheel cannot climb, a speed or step that is not positive, a centre of mass
//! outside the wheelbase, too few radial springs.

use boomdyn::chassis::{run_crossing, ChassisWorld, CrossingConfig, WorldOptions};
use boomdyn::model::{load_model, parse_model, DEFAULT_MODEL_TOML};
use boomdyn::{Error, InputError};

fn options() -> WorldOptions {
    WorldOptions {
        speed: crate::support::mps(1.0),
        dt: 1e-3,
        with_obstacle: true,
    }
}

#[test]
fn obstacle_taller_than_the_wheel_radius() {
    let mut model = load_model(None).unwrap();
    model.obstacle.height = 0.5;
    let e = ChassisWorld::new(&model, &options()).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, InputError::Invalid { .. }), "{msg}");
    assert!(
        msg.contains("obstacle.height_m") && msg.contains("0.5"),
        "{msg}"
    );
    assert!(msg.contains("chassis.wheel_radius_m"), "{msg}");
}

#[test]
fn speed_and_step_must_be_positive() {
    let model = load_model(None).unwrap();
    // a speed that is not finite and > 0 cannot be built (the type holds only valid speeds)
    for speed in [0.0, -1.0, f64::NAN] {
        let e = boomdyn::model::ForwardSpeed::from_m_per_s("request", "speed", speed).unwrap_err();
        assert!(e.to_string().contains("field `speed`"), "{e}");
    }
    for (dt, option) in [(0.0, "dt"), (-1e-3, "dt"), (f64::NAN, "dt")] {
        let mut config = CrossingConfig::defaults(&model, crate::support::mps(1.0));
        config.dt = dt;
        let e = run_crossing(&model, &config).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, Error::Input(_)), "{msg}");
        assert!(msg.contains(&format!("field `{option}`")), "{msg}");
    }
}

#[test]
fn centre_of_mass_outside_the_wheelbase() {
    // m1 >= M1 puts the centre of mass on or ahead of the front axle: the model file rejects it
    let text =
        DEFAULT_MODEL_TOML.replace("front_axle_mass_kg = 480.0", "front_axle_mass_kg = 1300.0");
    let e = parse_model(&text, "bad.toml").unwrap_err().to_string();
    assert!(
        e.contains("bad.toml") && e.contains("sprayer.front_axle_mass_kg") && e.contains("1300"),
        "{e}"
    );
    // wheels heavier than their axle's share leave the frame's centre of mass outside too
    let mut model = load_model(None).unwrap();
    model.chassis.rear_wheel_mass = 400.0;
    let e = ChassisWorld::new(&model, &options())
        .unwrap_err()
        .to_string();
    assert!(e.contains("chassis.rear_wheel_mass_kg"), "{e}");
}

#[test]
fn too_few_radial_springs() {
    use boomdyn::chassis::{DamperOnset, RadialSprings, TyreContact, TyreModel};
    let model = load_model(None).unwrap();
    let tyre = TyreModel {
        contact: TyreContact::RadialSprings(RadialSprings { count: 3 }),
        damper_onset: DamperOnset::Immediate,
    };
    let e = ChassisWorld::with_tyre(&model, &options(), tyre).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, InputError::Invalid { .. }), "{msg}");
    assert!(msg.contains("radial_springs") && msg.contains('3'), "{msg}");
}
