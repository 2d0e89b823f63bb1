//! Parameter sweeps: the Cartesian product of parameter lists, enumerated lazily by case index,
//! each case solved by a per-case runner (closed form, FE modal, FE), one summary row each,
//! streamed to CSV in case order; sharded over processes or a Slurm array, resumed, merged.

mod merge;
mod method;
mod output;
mod row;
mod shard;
mod spec;
mod stream;

pub use merge::{merge_shards, MergeReport};
pub use method::{CaseMetrics, Scratch, SweepMethod};
pub use output::{check_existing, open_output, OpenedOutput, SPEC_MAX_BYTES};
pub use row::{header, write_row, COLUMNS};
pub use shard::Shard;
pub use spec::{Case, NamedSection, SweepFile, SweepSpec, MAX_CASES};
pub use stream::{run_streaming, SweepSettings, SweepStats, CHUNK_CASES, WINDOW_CHUNKS_PER_THREAD};
