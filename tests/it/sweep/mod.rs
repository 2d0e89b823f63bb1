//! Parameter sweeps.

mod drive;
mod product_and_fast_path;
mod streaming;
