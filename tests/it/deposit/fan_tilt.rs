//! `--fan-tilt`: a rigidly rolled boom's fans lean with it; the dose is the analytic sum of
//! the tilted fans' patterns.

use boomdyn::deposit::{compute_deposit, nozzle_lattice, DepositSettings, PatternChoice};

use super::{elliptic_cdf, static_motion, CONSERVATION_TOLERANCE, ROLL_TOLERANCE};

#[test]
fn rigid_roll_with_tilt_gives_the_sum_of_the_tilted_fans() {
    let roll_rad = 2f64.to_radians();
    let settings = DepositSettings {
        pattern: PatternChoice::Elliptic,
        grid_m: 0.005,
        fan_tilt: true,
        ..DepositSettings::default()
    };
    let positions = nozzle_lattice(0.5, 6.25);
    let (v, q) = (1.5, settings.flow_l_per_s());
    let motion = static_motion(positions.clone(), |y| y * roll_rad.tan(), v, 0.1);
    let d = compute_deposit(&motion, &settings).unwrap();
    let untilted = compute_deposit(
        &motion,
        &DepositSettings {
            fan_tilt: false,
            ..settings.clone()
        },
    )
    .unwrap();
    let f = &d.field;
    let a = (55f64).to_radians().tan();
    let nominal = q / (v * 0.5);
    // the cumulative of a fan leaning by the roll angle at ground offset u: the share of the
    // rays left of atan(u / h) - roll in the fan's own frame
    let tilted_cdf = |u_over_h: f64| elliptic_cdf((u_over_h.atan() - roll_rad).tan(), a);
    let mut largest_tilt_effect: f64 = 0.0;
    for k in [0, f.rows - 1] {
        for j in 0..f.cols {
            let (lo, hi) = (f.y0_m + j as f64 * f.dy_m, f.y0_m + (j + 1) as f64 * f.dy_m);
            let analytic: f64 = positions
                .iter()
                .map(|&y| {
                    let h = 0.5 + y * roll_rad.tan();
                    q / v * (tilted_cdf((hi - y) / h) - tilted_cdf((lo - y) / h)) / f.dy_m
                })
                .sum();
            let got = f.row(k)[j];
            assert!(
                (got - analytic).abs() < ROLL_TOLERANCE * nominal,
                "cell {j}: {got} vs {analytic}"
            );
            // the same cell of the untilted grid (same cell width, edges on the same zone)
            let u = &untilted.field;
            let ju = j as f64 + (f.y0_m - u.y0_m) / f.dy_m;
            if let Some(&other) = u.row(k).get(ju.round() as usize).filter(|_| ju >= -0.5) {
                largest_tilt_effect = largest_tilt_effect.max((got - other).abs() / nominal);
            }
        }
    }
    // the tilt moves the dose by more than the test's tolerance (it is tested, not idle)
    assert!(
        largest_tilt_effect > 1e3 * ROLL_TOLERANCE,
        "{largest_tilt_effect}"
    );
    let conservation = d.deposited_l / d.applied_l - 1.0;
    assert!(
        conservation.abs() < CONSERVATION_TOLERANCE,
        "{conservation}"
    );
    let summary = boomdyn::deposit::DepositSummary::new(
        "test",
        boomdyn::deposit::MotionComponent::Full,
        &d,
        &settings,
    );
    assert!(summary.settings.fan_tilt);
}

#[test]
fn a_fan_tilted_near_the_horizon_is_refused() {
    let settings = DepositSettings {
        fan_tilt: true,
        grid_m: 0.05,
        ..DepositSettings::default()
    };
    // a slope of 0.9 (42 deg) tilts the 55 deg half-fan to 97 deg from the vertical
    let motion = static_motion(nozzle_lattice(0.5, 0.5), |y| 0.9 * y, 1.0, 1.0);
    let err = compute_deposit(&motion, &settings).unwrap_err().to_string();
    assert!(err.contains("horizon"), "{err}");
}
