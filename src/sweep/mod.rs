//! Parameter sweeps: the Cartesian product of parameter lists, enumerated lazily by case index,
//! each case solved by a per-case runner (closed form, FE modal, FE, multibody drive), one
//! summary row each,
//! streamed to CSV in case order; sharded over processes or a Slurm array, resumed, merged.

mod drive;
mod drive_axes;
mod merge;
mod method;
mod output;
mod row;
mod shard;
mod spec;
mod stream;

pub use drive::{check_drive_case, drive_options, solve_drive, DriveSweep};
pub use drive_axes::{
    BoomModesEntry, DriveAxes, DriveCase, RoadCase, DEFAULT_ISO_CLASS, DEFAULT_SEED,
};
pub use merge::{merge_shards, MergeReport};
pub use method::{CaseOutcome, Scratch, SweepMethod};
pub use output::{check_existing, open_output, OpenedOutput, SPEC_MAX_BYTES};
pub use row::{write_outcome, write_row};
// the sweep's table and its metrics rows live with the other tables in `output`
pub use crate::output::{
    columns_of, csv_writer, header, header_of, CaseMetrics, DriveMetrics, WheelMetrics, COLUMNS,
    DRIVE_COLUMNS, FE_COLUMNS, WHEELS,
};
pub use shard::Shard;
pub use spec::{Case, MethodFamily, NamedSection, SweepFile, SweepSpec, MAX_CASES};
pub use stream::{
    run_streaming, SweepSettings, SweepStats, CHUNK_CASES, CHUNK_CASES_COSTLY,
    WINDOW_CHUNKS_PER_THREAD,
};
