//! `boomdyn modes`: FE natural frequencies beside the closed form's.

use crate::cli::{Format, ModesArgs};
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &ModesArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let table = args.table(&model)?;
    match args.format {
        Format::Json => {
            super::stdout::line(&serde_json::to_string_pretty(&table).expect("table serialises"))?
        }
        Format::Text => super::stdout::emit(&boomdyn::output::format_modes_text(
            &model,
            args.elements,
            &table,
        ))?,
    }
    Ok(())
}
