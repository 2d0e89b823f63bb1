//! Parameter sweeps: many cases of the closed-form cascade, in parallel, one summary row each.

mod runner;
mod spec;

pub use runner::{run_sweep, solve_case, sweep_table, CaseResult, SweepSettings};
pub use spec::{Case, NamedSection, SweepFile, SweepSpec};
