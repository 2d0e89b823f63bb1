//! Extrema of a sampled signal: its largest and smallest sample, with their times.

use serde::Serialize;

/// Largest and smallest value of a signal, with their times.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extrema {
    /// Largest value.
    pub max: f64,
    /// Time of the largest value, s.
    pub t_max: f64,
    /// Smallest value.
    pub min: f64,
    /// Time of the smallest value, s.
    pub t_min: f64,
}

/// Extrema of `x` sampled at `t` (same length, non-empty).
pub fn extrema(t: &[f64], x: &[f64]) -> Extrema {
    assert!(!x.is_empty() && t.len() == x.len());
    let mut e = Extrema {
        max: x[0],
        t_max: t[0],
        min: x[0],
        t_min: t[0],
    };
    for (&ti, &xi) in t.iter().zip(x) {
        if xi > e.max {
            e.max = xi;
            e.t_max = ti;
        }
        if xi < e.min {
            e.min = xi;
            e.t_min = ti;
        }
    }
    e
}
