//! A deposit request and its solve: nozzle motion (from a `drive` output folder, or the 1-D
//! closed form) -> the deposit grid and its figures.

use std::path::PathBuf;

use crate::deposit::one_d::{closed_form_motion, ClosedFormSource};
use crate::deposit::{compute_deposit, Deposit, DepositSettings, DepositSummary, NozzleMotion};
use crate::error::Error;
use crate::model::Model;

/// Where the nozzle motion comes from.
#[derive(Debug, Clone)]
pub enum MotionSource {
    /// `DIR/nozzles.csv` and `DIR/summary.json` written by `boomdyn drive --out DIR`.
    DriveFolder(PathBuf),
    /// `boomdyn run`'s closed-form boom, mirrored (no roll).
    ClosedForm(Box<Model>, ClosedFormSource),
}

/// A deposit request.
#[derive(Debug, Clone)]
pub struct DepositRequest {
    /// The nozzle motion's source.
    pub source: MotionSource,
    /// The settings.
    pub settings: DepositSettings,
}

/// A computed deposit with its summary.
#[derive(Debug, Clone)]
pub struct DepositOutcome {
    /// The motion it was computed from.
    pub motion: NozzleMotion,
    /// The deposit.
    pub deposit: Deposit,
    /// The summary.
    pub summary: DepositSummary,
}

/// Loads the motion and computes the deposit.
pub fn run_deposit(request: &DepositRequest) -> Result<DepositOutcome, Error> {
    request.settings.validate()?;
    let motion = match &request.source {
        MotionSource::DriveFolder(dir) => crate::deposit::from_dir::read_nozzle_motion(dir)?,
        MotionSource::ClosedForm(model, source) => {
            closed_form_motion(model, source, request.settings.nozzle_spacing_m)?
        }
    };
    let deposit = compute_deposit(&motion, &request.settings)?;
    let summary = DepositSummary::new(&motion.source, &deposit, &request.settings);
    Ok(DepositOutcome {
        motion,
        deposit,
        summary,
    })
}
