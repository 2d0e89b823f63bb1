//! Reference solutions for tests and benches: independent numerical integrations of the same
//! equations, with no shared code path with the exact solvers they check.

pub mod free_decay;
pub mod noise;
pub mod rk4;
