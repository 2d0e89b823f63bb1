//! `boomdyn run`: the validated run request -> closed form (and FE) -> summary, time series.
//! The time series is streamed row by row into the output folder (never whole in memory).

use crate::cli::{Format, RunArgs};
use boomdyn::output::FileContents;
use boomdyn::Error;

/// The files `run` writes into `--out`.
pub const OUTPUT_FILES: [&str; 2] = ["timeseries.csv", "summary.json"];

/// Runs the command.
pub fn execute(args: &RunArgs) -> Result<(), Error> {
    if let Some(dir) = &args.out {
        // refuse a folder of another command before computing
        boomdyn::output::check_folder(dir, &OUTPUT_FILES)?;
    }
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let request = args.request(&model)?;
    let result = boomdyn::run::run(&model, &request)?;
    for w in &result.warnings {
        crate::cli::warn(w);
    }
    if let Some(report) = &result.summary.fe {
        for w in &report.warnings {
            crate::cli::warn(w);
        }
    }
    let json = serde_json::to_string_pretty(&result.summary).expect("summary serialises");
    if let Some(dir) = &args.out {
        let view = boomdyn::run::timeseries_view(&result);
        let csv = |w: &mut dyn std::io::Write| view.write_csv(w);
        boomdyn::output::write_folder_with(
            dir,
            &[
                (OUTPUT_FILES[0], FileContents::Stream(&csv)),
                (OUTPUT_FILES[1], FileContents::Bytes(json.as_bytes())),
            ],
        )?;
    }
    match args.format {
        Format::Json => super::stdout::line(&json)?,
        Format::Text => super::stdout::emit(&boomdyn::output::format_text(&result.summary))?,
    }
    Ok(())
}
