//! `boomdyn deposit`: nozzle motion (the drive model run in-process, a `drive` output folder,
//! or the 1-D closed form; whole or one component) -> the deposit grid and its figures ([`boomdyn::deposit::run_deposit`]) -> `deposit.csv`, the
//! pictures and `summary.json` ([`boomdyn::output::deposit`]).

use crate::cli::{DepositCommand, Format};
use boomdyn::Error;

/// Runs the command.
pub fn execute(command: &DepositCommand) -> Result<(), Error> {
    let args = &command.args;
    let request = args.request()?;
    if let boomdyn::deposit::MotionSource::Drive(d) = &request.source {
        for w in boomdyn::multibody::drive_warnings(&d.model, &d.terrain, &d.options, d.solver)? {
            crate::cli::warn(&w);
        }
    }
    let outcome = boomdyn::deposit::run_deposit(&request)?;
    for w in &outcome.summary.warnings {
        crate::cli::warn(w);
    }
    if let Some(dir) = &args.out {
        let files = boomdyn::output::deposit::deposit_files(&outcome.deposit, &outcome.summary)?;
        boomdyn::output::write_folder(dir, &files)?;
    }
    match args.format {
        Format::Json => super::stdout::line(
            &serde_json::to_string_pretty(&outcome.summary).expect("summary serialises"),
        )?,
        Format::Text => super::stdout::emit(&boomdyn::output::deposit::format_deposit_text(
            &outcome.summary,
        ))?,
    }
    Ok(())
}
