//! Reference solutions for tests and benches: independent numerical integrations of the same
//! equations, with no shared code path with the exact solvers they check, and problems with
//! exact answers.

pub mod cantilever;
pub mod free_decay;
pub mod noise;
pub mod peer_problem;
pub mod rk4;

pub use cantilever::UniformCantilever;
pub use peer_problem::{PeerProblem, PeerStart};
