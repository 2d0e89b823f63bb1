//! One component of the nozzle motion (`--motion heave|roll|elastic`): the parts sum to the
//! whole record, the heave is the mount's (the centre nozzle's) motion, and the elastic part
//! vanishes on the rigid centre section (exactly for the linear model, to second order in the
//! angles for rapier's exact rigid pose).

use boomdyn::deposit::{closed_form_parts, ClosedFormSource};
use boomdyn::deposit::{
    deposit_of_parts, drive_parts, run_drive_source, DepositSettings, DriveSolverChoice,
    DriveSource, MotionComponent, MotionParts,
};
use boomdyn::model::{load_model, KMH_TO_M_PER_S};
use boomdyn::multibody::{BlockSide, ContactModel};
use boomdyn::multibody::{DriveOptions, DriveResult, TerrainChoice};

/// The parts are sums of the same doubles in another order: rounding of ~1e-16 x 0.1 m.
const SUM_TOLERANCE_M: f64 = 1e-12;

fn drive(solver: DriveSolverChoice, side: BlockSide) -> (DriveResult, MotionParts) {
    let mut options = DriveOptions::defaults();
    options.duration = 1.0;
    options.world.speed = crate::support::mps(8.0 * KMH_TO_M_PER_S);
    options.layout.boom_modes = Some(4);
    if solver == DriveSolverChoice::Linear {
        options.world.contact = ContactModel::Point;
    }
    let source = DriveSource {
        model: load_model(None).unwrap(),
        options,
        terrain: TerrainChoice::Block(side),
        solver,
    };
    let result = run_drive_source(&source).unwrap();
    let parts = drive_parts(&result);
    (result, parts)
}

/// Largest |heave + roll + elastic - full| over every nozzle and sample.
fn sum_error(parts: &MotionParts) -> f64 {
    let c = |m| parts.component(m).displacement_m;
    let (full, heave, roll, elastic) = (
        c(MotionComponent::Full),
        c(MotionComponent::Heave),
        c(MotionComponent::Roll),
        c(MotionComponent::Elastic),
    );
    let mut worst: f64 = 0.0;
    for n in 0..full.len() {
        for k in 0..full[n].len() {
            let sum = heave[n][k] + roll[n][k] + elastic[n][k];
            worst = worst.max((sum - full[n][k]).abs());
        }
    }
    worst
}

#[test]
fn components_sum_to_the_full_nozzle_displacement() {
    for solver in [DriveSolverChoice::Rapier, DriveSolverChoice::Linear] {
        let (result, parts) = drive(solver, BlockSide::Left);
        assert!(sum_error(&parts) <= SUM_TOLERANCE_M, "{solver:?}");
        let y = &parts.full.lateral_positions_m;
        let centre = y.iter().position(|&y| y == 0.0).unwrap();
        let heave = parts.heave_m.as_ref().unwrap();
        let roll = parts.roll_rad.as_ref().unwrap();
        // the mount heave (a sample's frame_z) is the centre nozzle's motion: two outputs of
        // the drive computed apart
        for (k, h) in heave.iter().enumerate() {
            assert!(
                (h - parts.full.displacement_m[centre][k]).abs() <= SUM_TOLERANCE_M,
                "{solver:?} t = {}",
                parts.full.time_s[k]
            );
        }
        // the block under one track rolls the frame
        let roll_peak = roll.iter().fold(0.0f64, |m, r| m.max(r.abs()));
        assert!(roll_peak > 1e-3, "{solver:?}: roll {roll_peak}");
        // the centre section (|y| < 1.25 m) is rigid: no elastic part
        let elastic = parts.component(MotionComponent::Elastic).displacement_m;
        let mut worst_ratio: f64 = 0.0;
        for (n, &yn) in y.iter().enumerate().filter(|(_, y)| y.abs() < 1.25) {
            for (k, &e) in elastic[n].iter().enumerate() {
                let bound = match solver {
                    DriveSolverChoice::Linear => SUM_TOLERANCE_M,
                    // rapier's pose is exact: for a rotation R_y(theta) R_x(phi) (either order)
                    // the z row at y, y cos(theta) sin(phi) or y sin(phi), differs from the
                    // small angle y phi by at most |y| |phi| (phi^2/6 + theta^2/2), since
                    // sin(phi) >= phi - phi^3/6 and cos(theta) >= 1 - theta^2/2 (it is the
                    // leading term: the measured ratio reaches 1.000)
                    DriveSolverChoice::Rapier => {
                        let phi = roll[k].abs();
                        let theta = result.samples[k].pitch;
                        yn.abs() * phi * (phi * phi / 6.0 + 0.5 * theta * theta) + SUM_TOLERANCE_M
                    }
                };
                assert!(
                    e.abs() <= bound,
                    "{solver:?} y = {yn} k = {k}: {e} > {bound}"
                );
                worst_ratio = worst_ratio.max(e.abs() / bound);
            }
        }
        eprintln!("{solver:?}: centre elastic / bound at most {worst_ratio:.3e}");
        // the booms flex: the tips' elastic part is not small
        let tip = elastic[y.len() - 1]
            .iter()
            .fold(0.0f64, |m, e| m.max(e.abs()));
        assert!(tip > 1e-3, "{solver:?}: tip elastic {tip}");
    }
}

#[test]
fn one_d_components_are_the_root_and_the_modes() {
    let model = load_model(None).unwrap();
    let mut source = ClosedFormSource::defaults(&model);
    source.duration_s = 1.0;
    let parts = closed_form_parts(&model, &source, 0.5).unwrap();
    assert!(parts.roll_rad.is_none());
    assert!(sum_error(&parts) <= SUM_TOLERANCE_M);
    // no roll: the roll component sprays the static pattern (its dose ratio range is the
    // still boom's), and the heave component moves the centre like the full record
    let settings = DepositSettings {
        grid_m: 0.05,
        ..DepositSettings::default()
    };
    let roll = deposit_of_parts(&parts, MotionComponent::Roll, &settings).unwrap();
    assert_eq!(roll.summary.nozzle_height_range_m, [0.5, 0.5]);
    assert_eq!(roll.summary.motion, "roll");
    let heave = parts.component(MotionComponent::Heave).displacement_m;
    let full = &parts.full.displacement_m;
    let centre = full.len() / 2;
    assert_eq!(heave[centre], full[centre]);
}
