//! Linear solves with the beam's matrices that the eigensolvers use: the clamped
//! cantilever's `K^-1` by statics ([`cantilever_flexibility`]).

pub mod cantilever_flexibility;
