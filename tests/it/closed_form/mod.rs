//! The closed form: cantilever roots and modes, the SDOF stage and the exact cascade.

mod cantilever_modes;
mod cantilever_roots;
mod cascade_exact;
mod paper_y0;
mod pulse_stepper;
mod sdof_closed_form;
