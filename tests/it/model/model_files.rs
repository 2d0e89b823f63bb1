//! The model files shipped in `models/`: they load, they carry the paper's values, and every
//! value the paper does not report is flagged as an assumption.

use boomdyn::model::{load_model, parse_model, DEFAULT_MODEL_TYPE_B_TOML};

#[test]
fn shipped_files_match_the_embedded_ones() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    for (file, embedded) in [
        ("swan3wp500.toml", boomdyn::model::DEFAULT_MODEL_TOML),
        ("swan3wp500-type-b.toml", DEFAULT_MODEL_TYPE_B_TOML),
    ] {
        let on_disk = std::fs::read_to_string(dir.join(file)).unwrap();
        assert_eq!(on_disk, embedded);
        load_model(Some(&dir.join(file))).unwrap();
    }
}

#[test]
fn unreported_values_are_flagged() {
    let m = load_model(None).unwrap();
    let flagged: Vec<&str> = m.assumptions.iter().map(|a| a.field.as_str()).collect();
    for field in [
        "suspension.fixed_end_mass_kg",
        "chassis.wheel_radius_m",
        "chassis.wheelbase_m",
        "chassis.track_m",
        "chassis.front_wheel_mass_kg",
        "chassis.rear_wheel_mass_kg",
    ] {
        assert!(flagged.contains(&field), "{field} is not flagged");
    }
    // and nothing from the paper's tables is
    assert!(!flagged
        .iter()
        .any(|f| f.starts_with("sprayer.") || f.starts_with("boom.")));
}

#[test]
fn static_sag_of_both_sections() {
    // PHYSICS.md: 0.544 m (A), 0.266 m (B), rounded to 3 figures and computed with
    // g = 9.81 m/s^2; boomdyn uses standard gravity, so rescale before comparing to the
    // rounding half-interval 5e-4 m
    let a = load_model(None).unwrap();
    let b = parse_model(DEFAULT_MODEL_TYPE_B_TOML, "type B").unwrap();
    let with_9_81 = |sag: f64| sag * 9.81 / boomdyn::model::GRAVITY;
    for (sag, quoted) in [
        (a.boom.static_tip_sag(), 0.544),
        (b.boom.static_tip_sag(), 0.266),
    ] {
        assert!((with_9_81(sag) - quoted).abs() < 5e-4, "{sag} vs {quoted}");
    }
    assert!((a.boom.section.bending_stiffness() - 6120.3).abs() < 0.05);
    assert!((a.boom.section.mass_per_length() - 4.347).abs() < 5e-4);
}

#[test]
fn pulse_table_interpolates_between_speeds() {
    let m = load_model(None).unwrap();
    let kmh = boomdyn::model::KMH_TO_M_PER_S;
    assert_eq!(
        m.pulse_force_at(crate::support::mps(4.0 * kmh)).unwrap(),
        4800.0
    );
    assert_eq!(
        m.pulse_force_at(crate::support::mps(8.0 * kmh)).unwrap(),
        6320.0
    );
    assert!((m.pulse_force_at(crate::support::mps(5.0 * kmh)).unwrap() - 5000.0).abs() < 1e-9);
    assert!(m.pulse_force_at(crate::support::mps(9.0 * kmh)).is_err());
    assert!((m.pulse_duration_at(crate::support::mps(6.0 * kmh)) - 0.06).abs() < 1e-12);
}
