//! Commands that join several subsystems (request -> solve -> output).

pub mod deposit;
