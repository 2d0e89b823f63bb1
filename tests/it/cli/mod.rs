//! The binary, run as a process: its outputs and its failures (exit 2, nothing written).

mod compare;
mod fe;
mod hardening;
mod identify_damping;
mod modal;
mod obstacle;
mod run;
