//! Parameter sweeps.

mod product_and_fast_path;
mod streaming;
