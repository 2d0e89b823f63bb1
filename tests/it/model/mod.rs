//! Model files: the shipped TOML files parse and validate.

mod model_files;
