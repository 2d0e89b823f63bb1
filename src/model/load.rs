//! Reading a model file from disk or from the embedded defaults. A model file is a few
//! kilobytes of TOML; anything above [`MODEL_FILE_LIMIT_BYTES`] is refused before it is parsed.

use std::path::Path;

use super::{Model, ModelFile};
use crate::error::InputError;

/// Largest model file read, bytes (64 MiB: four orders of magnitude above a real model file,
/// far below the memory budget).
pub const MODEL_FILE_LIMIT_BYTES: u64 = 64 * crate::bounded_read::MIB;

/// The default model (SWAN3WP-500, type A section), embedded in the binary.
pub const DEFAULT_MODEL_TOML: &str = include_str!("../../models/swan3wp500.toml");

/// The type B section variant, embedded as well.
pub const DEFAULT_MODEL_TYPE_B_TOML: &str = include_str!("../../models/swan3wp500-type-b.toml");

/// Parses and validates a model from TOML text; `source` names it in errors.
pub fn parse_model(text: &str, source: &str) -> Result<Model, InputError> {
    let file: ModelFile = toml::from_str(text).map_err(|e| InputError::Parse {
        file: source.to_string(),
        message: e.to_string().trim_end().to_string(),
    })?;
    Model::from_file(&file, source)
}

/// Loads a model: the file at `path`, or the embedded default when `None`.
pub fn load_model(path: Option<&Path>) -> Result<Model, InputError> {
    match path {
        None => parse_model(DEFAULT_MODEL_TOML, "<embedded default model>"),
        Some(p) => {
            let text =
                crate::bounded_read::read_text_capped(p, MODEL_FILE_LIMIT_BYTES, "model file")?;
            parse_model(&text, &p.display().to_string())
        }
    }
}
