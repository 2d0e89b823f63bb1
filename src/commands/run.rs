//! `boomdyn run`: the validated run request -> closed form (and FE) -> summary, time series.

use crate::cli::{Format, RunArgs};
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &RunArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let request = args.request(&model)?;
    let result = boomdyn::run::run(&model, &request)?;
    if let Some(report) = &result.summary.fe {
        for w in &report.warnings {
            eprintln!("warning: {w}");
        }
    }
    let json = serde_json::to_string_pretty(&result.summary).expect("summary serialises");
    if let Some(dir) = &args.out {
        let mut csv = Vec::new();
        boomdyn::run::timeseries_table(&result)
            .write_csv(&mut csv)
            .expect("writing to memory cannot fail");
        boomdyn::output::write_outputs(
            dir,
            &[
                ("timeseries.csv", csv),
                ("summary.json", json.clone().into_bytes()),
            ],
        )?;
    }
    match args.format {
        Format::Json => println!("{json}"),
        Format::Text => print!("{}", boomdyn::output::format_text(&result.summary)),
    }
    Ok(())
}
