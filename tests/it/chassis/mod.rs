//! The rapier chassis: statics, flat ground, speed, convergence, the front-axle reference and bad input.

mod bad_input;
mod cascade_input;
mod convergence;
mod flat_ground;
mod forward_speed;
mod front_axle_reference;
mod radial_springs;
mod static_load;
