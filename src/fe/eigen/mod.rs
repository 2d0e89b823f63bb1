//! Eigensolvers for `K phi = w^2 M phi`: shift-invert Lanczos for the lowest modes of any
//! mesh ([`lanczos`]); the dense solver of [`super::modal`] is its oracle.

pub mod lanczos;
