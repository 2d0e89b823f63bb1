//! Output: every table and text the commands print or write: CSV time series, the sweep's
//! table, the JSON summaries, the terminal texts of `run`, `compare`, `identify-damping`, `modes` and
//! `obstacle`, and writing them to a folder safely (atomically).

mod crossing;
pub mod deposit;
mod folder;
mod metrics_report;
mod modes;
mod run_table;
mod summary;
mod sweep_table;
mod text;
mod timeseries;

pub use crossing::{crossing_table, format_crossing_text};
pub use folder::{check_folder, write_folder, write_folder_with, write_outputs, FileContents};
pub use metrics_report::{format_compare_text, format_damping_text, CompareReport, DampingReport};
pub use modes::format_modes_text;
pub use run_table::{run_timeseries_view, RunColumns};
pub use summary::*;
pub use sweep_table::{
    columns_of, csv_writer, header, header_of, write_boom_row, write_drive_row, BoomRow,
    CaseMetrics, DriveMetrics, DriveRow, RowCase, WheelMetrics, COLUMNS, DRIVE_COLUMNS, FE_COLUMNS,
    WHEELS,
};
pub use text::format_text;
pub use timeseries::{
    write_number, Table, TableView, MAX_NUMBER_CHARS, POSITIONAL_MAX, POSITIONAL_MIN,
};
