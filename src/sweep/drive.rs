//! The per-case runner of `--method drive`: the flexible multibody sprayer of issue 13
//! (PHYSICS.md, "The flexible multibody model"; the chassis on four tyres, the boom frame on
//! the suspension k2, c2 of the paper's eq. 2 and both FE booms, acting on each other) run
//! through the drive's public entry ([`crate::multibody::drive::run_layout`], with its
//! [`DriveOptions`] and [`crate::multibody::drive::DriveResult`]), reduced to the summary
//! `boomdyn drive` reports: the absolute tips' extremes, the chassis roll's, each wheel's peak
//! tyre force and airborne time.

use super::drive_axes::RoadCase;
use super::spec::Case;
use crate::error::{Error, NumericalError};
use crate::multibody::drive::{self, DriveOptions, TerrainChoice};
use crate::multibody::{Layout, LayoutOptions};
use crate::output::{DriveMetrics, WheelMetrics, WHEELS};

/// Settings of a drive sweep that no list varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DriveSweep {
    /// rapier and boom steps per output step (`boomdyn drive --substeps`).
    pub substeps: usize,
}

impl Default for DriveSweep {
    fn default() -> Self {
        Self {
            substeps: DriveOptions::defaults().substeps,
        }
    }
}

/// The drive's options for `case` on the grid `k dt`, `k = 0..=steps`.
pub fn drive_options(case: &Case, settings: &DriveSweep, dt: f64, steps: usize) -> DriveOptions {
    let mut o = DriveOptions::defaults();
    o.world.speed = case.speed;
    o.world.dt = dt;
    o.world.contact = case.drive.contact;
    o.world.coupling = case.drive.coupling;
    o.duration = steps as f64 * dt;
    o.substeps = settings.substeps;
    o.layout = LayoutOptions {
        elements: case.elements.unwrap_or(o.layout.elements),
        boom_modes: case.drive.boom_modes,
        roll_locked: case.drive.roll_locked,
    };
    o
}

/// Checks one case's options, layout and road without running it (a sweep checks its first
/// case before it writes anything).
pub fn check_drive_case(
    case: &Case,
    settings: &DriveSweep,
    dt: f64,
    steps: usize,
) -> Result<(), Error> {
    let options = drive_options(case, settings, dt, steps);
    options.validate()?;
    let layout = Layout::from_model(&case.model, &options.layout)?;
    let choice = terrain_choice(&case.drive.road);
    drive::step_guard(&case.model, &layout, &choice, &options)?;
    drive::build_road(&case.model, &layout, &choice, &options)?;
    Ok(())
}

fn terrain_choice(road: &RoadCase) -> TerrainChoice {
    match *road {
        RoadCase::Block(side) => TerrainChoice::Block(side),
        RoadCase::Iso8608 {
            class,
            seed,
            correlated,
        } => TerrainChoice::Iso8608 {
            class,
            seed,
            correlated,
        },
    }
}

/// Runs one drive case.
pub fn solve_drive(
    case: &Case,
    settings: &DriveSweep,
    dt: f64,
    steps: usize,
) -> Result<DriveMetrics, Error> {
    let options = drive_options(case, settings, dt, steps);
    options.validate()?;
    let model = &case.model;
    let layout = Layout::from_model(model, &options.layout)?;
    let choice = terrain_choice(&case.drive.road);
    // the step guard's refusals (a sweep prints no per-case warnings)
    drive::step_guard(model, &layout, &choice, &options)?;
    let (road, name) = drive::build_road(model, &layout, &choice, &options)?;
    let r = drive::run_layout(model, &layout, road, &name, &options, &mut |_, _| {})?;
    let s = &r.summary;
    let mut wheels = [WheelMetrics {
        peak_force_n: 0.0,
        airborne_s: 0.0,
    }; 4];
    for (w, name) in wheels.iter_mut().zip(WHEELS) {
        let found = s
            .wheels
            .get(name)
            .ok_or_else(|| NumericalError::NoConvergence {
                what: "drive summary".into(),
                detail: format!("no wheel {name}"),
            })?;
        *w = WheelMetrics {
            peak_force_n: found.peak_force_n,
            airborne_s: found.airborne_s,
        };
    }
    let m = DriveMetrics {
        tip_left_m: [s.tips.left.max, s.tips.left.min],
        tip_right_m: [s.tips.right.max, s.tips.right.min],
        roll_rad: [s.roll.max, s.roll.min],
        wheels,
    };
    let all = m
        .tip_left_m
        .iter()
        .chain(&m.tip_right_m)
        .chain(&m.roll_rad)
        .chain(
            m.wheels
                .iter()
                .flat_map(|w| [&w.peak_force_n, &w.airborne_s]),
        );
    if let Some(bad) = all.copied().find(|x| !x.is_finite()) {
        return Err(NumericalError::Diverged {
            time: options.duration,
            step: steps,
            detail: format!("drive case {}: a summary value is {bad}", case.index),
        }
        .into());
    }
    Ok(m)
}
