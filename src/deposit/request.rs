//! A deposit request and its solve: nozzle motion (the drive model run in-process, a `drive`
//! output folder, or the 1-D closed form), optionally one component of it -> the deposit grid
//! and its figures.

use std::path::PathBuf;

use crate::deposit::components::{MotionComponent, MotionParts};
use crate::deposit::drive_source::{drive_parts, run_drive_source, DriveSource};
use crate::deposit::one_d::{closed_form_parts, ClosedFormSource};
use crate::deposit::{compute_deposit, Deposit, DepositSettings, DepositSummary, NozzleMotion};
use crate::error::{Error, InputError};
use crate::model::Model;

/// Where the nozzle motion comes from.
#[derive(Debug, Clone)]
pub enum MotionSource {
    /// `boomdyn drive`'s multibody model, run in-process.
    Drive(Box<DriveSource>),
    /// `DIR/nozzles.csv` and `DIR/summary.json` written by `boomdyn drive --out DIR` (and
    /// `DIR/drive.csv` for one component of the motion).
    DriveFolder(PathBuf),
    /// `boomdyn run`'s closed-form boom, mirrored (no roll).
    ClosedForm(Box<Model>, ClosedFormSource),
}

/// A deposit request.
#[derive(Debug, Clone)]
pub struct DepositRequest {
    /// The nozzle motion's source.
    pub source: MotionSource,
    /// Which part of the nozzle motion sprays.
    pub component: MotionComponent,
    /// The settings.
    pub settings: DepositSettings,
}

/// A computed deposit with its summary.
#[derive(Debug, Clone)]
pub struct DepositOutcome {
    /// The motion it was computed from (the component asked for).
    pub motion: NozzleMotion,
    /// The deposit.
    pub deposit: Deposit,
    /// The summary.
    pub summary: DepositSummary,
}

/// The nozzle record of `source` with the frame's heave and roll where it has them.
pub fn load_motion_parts(
    source: &MotionSource,
    component: MotionComponent,
    settings: &DepositSettings,
) -> Result<MotionParts, Error> {
    Ok(match source {
        MotionSource::Drive(drive) => drive_parts(&run_drive_source(drive)?),
        MotionSource::DriveFolder(dir) => {
            crate::deposit::from_dir::read_motion_parts(dir, component != MotionComponent::Full)?
        }
        MotionSource::ClosedForm(model, source) => {
            closed_form_parts(model, source, settings.nozzle_spacing_m)?
        }
    })
}

/// Loads the motion and computes the deposit.
pub fn run_deposit(request: &DepositRequest) -> Result<DepositOutcome, Error> {
    request.settings.validate()?;
    if let MotionSource::Drive(drive) = &request.source {
        let spacing = drive.options.nozzle_spacing_m;
        if request.settings.nozzle_spacing_m != spacing {
            return Err(InputError::invalid(
                crate::deposit::settings::SETTINGS_SOURCE,
                "nozzle_spacing_m",
                request.settings.nozzle_spacing_m,
                format!(
                    "the deposit's nozzle spacing must be the drive's, whose nozzles are \
                     {spacing} m apart (its option `nozzle_spacing_m`)"
                ),
            )
            .into());
        }
        drive.options.validate()?;
    }
    let parts = load_motion_parts(&request.source, request.component, &request.settings)?;
    deposit_of_parts(&parts, request.component, &request.settings)
}

/// The deposit of one component of a loaded record.
pub fn deposit_of_parts(
    parts: &MotionParts,
    component: MotionComponent,
    settings: &DepositSettings,
) -> Result<DepositOutcome, Error> {
    let motion = parts.component(component);
    let deposit = compute_deposit(&motion, settings)?;
    let summary = DepositSummary::new(&motion.source, component, &deposit, settings);
    Ok(DepositOutcome {
        motion,
        deposit,
        summary,
    })
}
