//! The flexible multibody sprayer (`boomdyn drive`): the rapier model and its exact linear
//! reference, terrain profiles.

mod drive;
mod linear;
