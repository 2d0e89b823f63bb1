//! `boomdyn obstacle`: the rapier crossing -> axle force histories, summary and `obstacle.csv`.

use crate::cli::{Format, ObstacleArgs};
use boomdyn::Error;

/// The files `obstacle` writes into `--out`.
pub const OUTPUT_FILES: [&str; 2] = ["obstacle.csv", "summary.json"];

/// Runs the command.
pub fn execute(args: &ObstacleArgs) -> Result<(), Error> {
    if let Some(dir) = &args.out {
        boomdyn::output::check_folder(dir, &OUTPUT_FILES)?;
    }
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let config = args.config(&model)?;
    for w in boomdyn::chassis::step_warnings(&model, &config)? {
        crate::cli::warn(&w);
    }
    let crossing = boomdyn::chassis::run_crossing(&model, &config)?;
    let json = serde_json::to_string_pretty(&crossing.summary).expect("summary serialises");
    if let Some(dir) = &args.out {
        let mut csv = Vec::new();
        boomdyn::output::crossing_table(&crossing)
            .write_csv(&mut csv)
            .expect("writing to memory cannot fail");
        boomdyn::output::write_folder(
            dir,
            &[
                (OUTPUT_FILES[0], csv),
                (OUTPUT_FILES[1], json.clone().into_bytes()),
            ],
        )?;
    }
    match args.format {
        Format::Json => super::stdout::line(&json)?,
        Format::Text => {
            super::stdout::emit(&boomdyn::output::format_crossing_text(&crossing.summary))?
        }
    }
    Ok(())
}
