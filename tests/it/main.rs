//! The integration tests, one binary laid out like `src/` (one behaviour per module file). The
//! counting-allocator test has its own binary (`tests/alloc_free_step.rs`): it replaces the
//! global allocator.

mod chassis;
mod cli;
mod closed_form;
mod deposit;
mod fe;
mod hardening;
mod metrics;
mod model;
mod multibody;
#[cfg(feature = "report")]
mod report;
mod support;
mod sweep;
