//! The drive source: `boomdyn drive`'s flexible multibody model ([`crate::multibody`]) run
//! in-process, its nozzle histories handed to the deposit in memory.
//!
//! The run is the drive command's: the layout resolved from the model, the road built from
//! the terrain choice, then the rapier model ([`drive::run_layout`]) or its exact
//! linearisation ([`drive::run_linear`], breakpoints at the block's edges). The nozzle record
//! is [`DriveResult::nozzles`] itself (what `drive --out` writes to `nozzles.csv` at 10
//! significant digits), the frame's heave and roll are the samples' `frame_z`, `frame_roll`.

use crate::error::Error;
use crate::model::Model;
use crate::multibody::drive::{self, DriveOptions, DriveResult, TerrainChoice};
use crate::multibody::road::BlockSide;
use crate::multibody::Layout;

use super::components::MotionParts;
use super::motion::NozzleMotion;

/// Which drive solver runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriveSolverChoice {
    /// The nonlinear flexible multibody model on rapier.
    Rapier,
    /// Its exact linearisation about static equilibrium (point contact).
    Linear,
}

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
    let (model, options) = (&source.model, &source.options);
    options.validate()?;
    let layout = Layout::from_model(model, &options.layout)?;
    let (road, name) = drive::build_road(model, &layout, &source.terrain, options)?;
    match source.solver {
        DriveSolverChoice::Rapier => {
            drive::run_layout(model, &layout, road, &name, options, &mut |_, _| {})
        }
        DriveSolverChoice::Linear => {
            let edges = match &source.terrain {
                TerrainChoice::Block(_) => {
                    let b = drive::block_road(model, &layout, BlockSide::Both)?;
                    vec![b.leading_edge, b.leading_edge + b.length]
                }
                _ => Vec::new(),
            };
            drive::run_linear(model, &layout, road.as_ref(), &edges, &name, options)
        }
    }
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
