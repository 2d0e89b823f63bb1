//! Euler-Bernoulli cantilever modes, paper eq. (9)-(48) with the slips fixed (PHYSICS.md).
//!
//! Clamped at x = 0, free at x = L. The roots `beta_i L` solve `cos(bL) cosh(bL) = -1` (the
//! paper prints `= 1`). Mode shapes, scaled so that `int_0^L X_i^2 dx = L` and
//! `X_i(L) = 2 (-1)^(i+1)`:
//!
//! `X_i(x) = cosh(b x) - cos(b x) - s_i (sinh(b x) - sin(b x))`,
//! `s_i = (cosh bL + cos bL) / (sinh bL + sin bL)`.
//!
//! The cosh/sinh form cancels catastrophically for high modes (`cosh u - s sinh u` with
//! `u ~ 30`); here it is rewritten with decaying exponentials only (see [`mode_shape`]).
//! Natural frequencies `w_i = (beta_i L / L)^2 sqrt(E I / (rho A))`; participation of a rigid
//! root motion `eta_i = int X_i dx / int X_i^2 dx = 2 s_i / (beta_i L)`.

use serde::Serialize;

use crate::error::NumericalError;
use crate::model::BeamSection;

/// Newton tolerance on the root `beta L`: a few ulps of a number of order 1..100.
const ROOT_TOLERANCE: f64 = 1e-14;

/// The frequency function `cos x + 1 / cosh x`, zero at the roots (stable for large x).
fn frequency_function(x: f64) -> f64 {
    x.cos() + 1.0 / x.cosh()
}

fn frequency_function_derivative(x: f64) -> f64 {
    -x.sin() - x.tanh() / x.cosh()
}

/// The i-th root (`i >= 1`) of `cos(x) cosh(x) = -1`.
///
/// It lies in `((i - 1) pi, i pi)`, where `cos x + 1/cosh x` changes sign: safeguarded Newton
/// from `(i - 1/2) pi` inside that bracket.
pub fn cantilever_root(i: usize) -> Result<f64, NumericalError> {
    assert!(i >= 1, "mode indices start at 1");
    let pi = std::f64::consts::PI;
    let (mut lo, mut hi) = ((i as f64 - 1.0) * pi, i as f64 * pi);
    let f_lo = frequency_function(lo);
    let mut x = (i as f64 - 0.5) * pi;
    for _ in 0..200 {
        let f = frequency_function(x);
        if f == 0.0 {
            return Ok(x);
        }
        if (f > 0.0) == (f_lo > 0.0) {
            lo = x;
        } else {
            hi = x;
        }
        let step = f / frequency_function_derivative(x);
        if step.abs() <= ROOT_TOLERANCE * x.abs() {
            // Newton converges quadratically: this last step takes the root to rounding
            return Ok(x - step);
        }
        let mut next = x - step;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if hi - lo <= ROOT_TOLERANCE * hi {
            return Ok(next);
        }
        x = next;
    }
    Err(NumericalError::NoConvergence {
        what: format!("cantilever root {i}"),
        detail: format!("bracket [{lo}, {hi}] after 200 iterations"),
    })
}

/// Shape constant `s_i = (cosh bL + cos bL) / (sinh bL + sin bL)`, in decaying-exponential form.
pub fn shape_constant(beta_l: f64) -> f64 {
    let e = (-beta_l).exp();
    (1.0 + e * e + 2.0 * beta_l.cos() * e) / (1.0 - e * e + 2.0 * beta_l.sin() * e)
}

/// Mode shape `X(x)` for root `beta_l` on a beam of length `length`, at `x` in [0, L].
///
/// With `u = b x`, `cosh u - s sinh u = e^u (1 - s)/2 + e^-u (1 + s)/2` and
/// `e^u (1 - s)/2 = e^(u - bL) N / D` where `N = sin bL - cos bL - e^-bL` and
/// `D = 1 - e^-2bL + 2 sin bL e^-bL`: no term grows, so no cancellation.
pub fn mode_shape(beta_l: f64, length: f64, x: f64) -> f64 {
    let u = beta_l * x / length;
    let s = shape_constant(beta_l);
    let e = (-beta_l).exp();
    let n = beta_l.sin() - beta_l.cos() - e;
    let d = 1.0 - e * e + 2.0 * beta_l.sin() * e;
    (u - beta_l).exp() * n / d + 0.5 * (1.0 + s) * (-u).exp() - u.cos() + s * u.sin()
}

/// One cantilever mode with the quantities the cascade needs.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CantileverMode {
    /// Mode index, from 1.
    pub index: usize,
    /// Root `beta_i L`, dimensionless.
    pub beta_l: f64,
    /// Natural angular frequency `w_i`, rad/s.
    pub angular_frequency: f64,
    /// Participation factor `eta_i` of a rigid root motion, dimensionless.
    pub participation: f64,
    /// `X_i(L)`, the shape at the tip (+-2).
    pub tip_shape: f64,
    /// Modal damping ratio, dimensionless.
    pub damping_ratio: f64,
}

impl CantileverMode {
    /// Natural frequency in Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.angular_frequency / (2.0 * std::f64::consts::PI)
    }
}

/// The first `count` modes of a uniform cantilever of `length` (m) and `section`, each with
/// modal damping ratio `damping_ratio`.
pub fn cantilever_modes(
    section: &BeamSection,
    length: f64,
    count: usize,
    damping_ratio: f64,
) -> Result<Vec<CantileverMode>, NumericalError> {
    let c = section.wave_constant();
    (1..=count)
        .map(|index| {
            let beta_l = cantilever_root(index)?;
            Ok(CantileverMode {
                index,
                beta_l,
                angular_frequency: (beta_l / length).powi(2) * c,
                participation: 2.0 * shape_constant(beta_l) / beta_l,
                tip_shape: mode_shape(beta_l, length, length),
                damping_ratio,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_root() {
        assert!((cantilever_root(1).unwrap() - 1.875_104_07).abs() < 1e-8);
    }

    #[test]
    fn shape_constants() {
        let s: Vec<f64> = (1..=3)
            .map(|i| shape_constant(cantilever_root(i).unwrap()))
            .collect();
        for (got, want) in s.iter().zip([0.734_095_51, 1.018_467_32, 0.999_224_50]) {
            assert!((got - want).abs() < 1e-8, "{got} vs {want}");
        }
    }
}
