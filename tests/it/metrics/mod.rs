//! Metrics: damping identification.

mod damping_identification;
