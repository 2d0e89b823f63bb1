//! `boomdyn identify-damping`: a free-decay record -> damping ratio and frequency.

use crate::cli::{Format, IdentifyDampingArgs};
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &IdentifyDampingArgs) -> Result<(), Error> {
    let record = boomdyn::excitation::PiecewiseLinear::read_csv(&args.record, "x")?;
    let estimate =
        boomdyn::metrics::identify_damping(record.times(), record.values(), args.method.into())
            .map_err(|e| e.into_error(&args.record, "x"))?;
    let report = boomdyn::output::DampingReport::new(&args.record, estimate);
    match args.format {
        Format::Json => {
            super::stdout::line(&serde_json::to_string_pretty(&report).expect("report serialises"))?
        }
        Format::Text => super::stdout::emit(&boomdyn::output::format_damping_text(&report))?,
    }
    Ok(())
}
