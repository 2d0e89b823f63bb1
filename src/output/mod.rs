//! Output: CSV time series, the JSON summary, and writing them to a folder safely.

pub mod deposit;
mod metrics_report;
mod summary;
mod text;
mod timeseries;
mod write;

pub use metrics_report::{format_compare_text, format_damping_text, CompareReport, DampingReport};
pub use summary::*;
pub use text::format_text;
pub use timeseries::Table;
pub use write::write_outputs;
