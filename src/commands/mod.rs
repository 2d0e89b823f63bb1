//! One file per command: its validated request (from [`crate::cli`]) -> the library's solve ->
//! the output writers of [`boomdyn::output`]. The only place that knows more than one
//! subsystem.

pub mod compare;
pub mod deposit;
pub mod drive;
pub mod identify_damping;
pub mod modes;
pub mod obstacle;
pub mod run;
pub mod stdout;
pub mod sweep;
#[cfg(feature = "report")]
pub mod validate;
