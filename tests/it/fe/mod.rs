//! The FE boom: element, statics, modes, integrators (Newmark, HHT, diffsol, modal), one-way and coupled.

mod banded_kernels;
mod base_motion;
mod cantilever_flexibility;
mod convergence;
mod coupled;
mod diffsol;
mod diffsol_cost;
mod drive;
mod element;
mod hht;
mod lanczos;
mod large_mesh;
mod modal_superposition;
mod newmark_energy;
mod one_way;
mod peer_problem;
mod peers;
mod sampled_input;
mod static_deflection;
