//! The drive source: `boomdyn drive`'s flexible multibody model ([`crate::multibody`]) run
//! in-process, its nozzle histories handed to the deposit in memory.
//!
//! The run is the drive command's ([`crate::multibody::run_terrain`]): the layout resolved
//! from the model, the road built from the terrain choice, then the rapier model or its exact
//! linearisation (breakpoints at the block's edges). The nozzle record
//! is [`DriveResult::nozzles`] itself (what `drive --out` writes to `nozzles.csv` at 10
//! significant digits), the frame's heave and roll are the samples' `frame_z`, `frame_roll`.

use crate::error::Error;
use crate::model::Model;
use crate::multibody::{DriveOptions, DriveResult, TerrainChoice};

use super::components::MotionParts;
use super::motion::NozzleMotion;

/// Which drive solver runs (the drive command's).
pub type DriveSolverChoice = crate::multibody::DriveSolver;

/// A drive to run for the deposit.
#[derive(Debug, Clone)]
pub struct DriveSource {
    /// The model.
    pub model: Model,
    /// The drive options (validated by the drive).
    pub options: DriveOptions,
    /// The road.
    pub terrain: TerrainChoice,
    /// The solver.
    pub solver: DriveSolverChoice,
}

/// Runs the drive as `boomdyn drive` does.
pub fn run_drive_source(source: &DriveSource) -> Result<DriveResult, Error> {
    crate::multibody::run_terrain(
        &source.model,
        &source.terrain,
        &source.options,
        source.solver,
        &mut |_, _| {},
    )
}

/// The nozzle record of a drive with the frame's heave and roll.
pub fn drive_parts(result: &DriveResult) -> MotionParts {
    let n = result.nozzle_y.len();
    let displacement_m = (0..n)
        .map(|j| result.nozzles.iter().map(|row| row[j]).collect())
        .collect();
    MotionParts {
        full: NozzleMotion {
            source: format!("drive in-process ({})", result.summary.terrain),
            lateral_positions_m: result.nozzle_y.clone(),
            time_s: result.samples.iter().map(|s| s.t).collect(),
            displacement_m,
            speed_m_s: result.summary.speed_m_s,
        },
        heave_m: Some(result.samples.iter().map(|s| s.frame_z).collect()),
        roll_rad: Some(result.samples.iter().map(|s| s.frame_roll).collect()),
    }
}
