//! `boomdyn compare`: a measured tip record beside the closed-form run -> the paper's metrics.

use crate::cli::{CompareArgs, Format};
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &CompareArgs) -> Result<(), Error> {
    let measured = args.measured()?;
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let request = args.request(&model, measured.end_time())?;
    let result = boomdyn::run::run(&model, &request)?;
    for w in &result.warnings {
        crate::cli::warn(w);
    }
    let response = &result.closed_form;
    let comparison =
        boomdyn::metrics::compare_with_record(&response.time, &response.tip_abs, &measured)
            .map_err(|e| e.into_error(&args.measured, "tip"))?;
    let report = boomdyn::output::CompareReport::new(&args.measured, &result.summary, comparison);
    match args.format {
        Format::Json => {
            super::stdout::line(&serde_json::to_string_pretty(&report).expect("report serialises"))?
        }
        Format::Text => super::stdout::emit(&boomdyn::output::format_compare_text(&report))?,
    }
    Ok(())
}
