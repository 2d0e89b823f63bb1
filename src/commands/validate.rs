//! `boomdyn validate`: regenerate the validation report (REPORT.md and the plots) into a folder
//! (the committed `validation/` only for the default model).

use crate::cli::ValidateArgs;
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &ValidateArgs) -> Result<(), Error> {
    let out = args.out_dir()?;
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let files = boomdyn::report::generate(&model)?;
    let refs: Vec<(&str, Vec<u8>)> = files.iter().map(|(n, b)| (n.as_str(), b.clone())).collect();
    boomdyn::output::write_folder(&out, &refs)?;
    super::stdout::line(&format!("wrote {} files to {}", files.len(), out.display()))?;
    Ok(())
}
