//! Damped single-degree-of-freedom responses in closed form, paper eq. (1)-(7).
//!
//! `m x'' + c x' + k x = k u(t)`, `w = sqrt(k/m)`, `z = c / (2 sqrt(k m))`, `a = z w`.
//! For a unit step `u = H(t)` from rest (the corrected eq. 7 is `F0/k1 [g(t) - g(t - t0)]`):
//!
//! `g(t) = 1 - e^(-a t) (C(t) + a S(t))`, `g'(t) = w^2 e^(-a t) S(t)`,
//! `g''(t) = w^2 e^(-a t) (C(t) - a S(t))`,
//!
//! with `d = w^2 (1 - z^2)`: `C = cos(sqrt(d) t)`, `S = sin(sqrt(d) t)/sqrt(d)` when
//! underdamped, `C = cosh(sqrt(-d) t)`, `S = sinh(sqrt(-d) t)/sqrt(-d)` when overdamped, and
//! `C = 1`, `S = t` when critically damped. `S` is evaluated as `t sinc`, so the three
//! regimes join continuously and none divides by a vanishing `sqrt(d)`. For
//! `0 < z < 1` this is the paper's `1 - e^(-z w t) cos(w_d t - phi) / sqrt(1 - z^2)`.

use serde::Serialize;

/// A damped oscillator, by natural angular frequency and damping ratio.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sdof {
    /// Undamped natural angular frequency w, rad/s.
    pub angular_frequency: f64,
    /// Damping ratio z, dimensionless.
    pub damping_ratio: f64,
}

/// `C(t)` and `S(t)` of the module doc, continuous across the damping regimes.
fn c_and_s(d: f64, t: f64) -> (f64, f64) {
    let x2 = d * t * t;
    if x2.abs() < 1e-8 {
        // Taylor series: error below 1e-16 relative for |x2| < 1e-8
        (
            1.0 - x2 / 2.0 + x2 * x2 / 24.0,
            t * (1.0 - x2 / 6.0 + x2 * x2 / 120.0),
        )
    } else if d > 0.0 {
        let wd = d.sqrt();
        ((wd * t).cos(), (wd * t).sin() / wd)
    } else {
        let mu = (-d).sqrt();
        ((mu * t).cosh(), (mu * t).sinh() / mu)
    }
}

impl Sdof {
    /// From mass (kg), damping (N s/m) and stiffness (N/m).
    pub fn from_mck(mass: f64, damping: f64, stiffness: f64) -> Self {
        Self {
            angular_frequency: (stiffness / mass).sqrt(),
            damping_ratio: damping / (2.0 * (stiffness * mass).sqrt()),
        }
    }

    fn parts(&self, t: f64) -> (f64, f64, f64) {
        let w = self.angular_frequency;
        let a = self.damping_ratio * w;
        let d = w * w * (1.0 - self.damping_ratio * self.damping_ratio);
        let (c, s) = c_and_s(d, t);
        ((-a * t).exp(), c, s)
    }

    /// Unit-step response `g(t)` (displacement over static deflection); zero for t < 0.
    pub fn step_response(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        let (e, c, s) = self.parts(t);
        1.0 - e * (c + self.damping_ratio * self.angular_frequency * s)
    }

    /// `g'(t)`, 1/s.
    pub fn step_response_rate(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        let (e, _, s) = self.parts(t);
        self.angular_frequency.powi(2) * e * s
    }

    /// `g''(t)`, 1/s^2 (the right limit at t = 0 is `w^2`).
    pub fn step_response_acceleration(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let (e, c, s) = self.parts(t);
        self.angular_frequency.powi(2) * e * (c - self.damping_ratio * self.angular_frequency * s)
    }

    /// Response to a unit rectangular pulse of duration `t0`: `g(t) - g(t - t0)`.
    pub fn pulse_response(&self, t: f64, t0: f64) -> f64 {
        self.step_response(t) - self.step_response(t - t0)
    }

    /// Overshoot of the underdamped step response, `exp(-z pi / sqrt(1 - z^2))`.
    pub fn overshoot(&self) -> Option<f64> {
        let z = self.damping_ratio;
        (z < 1.0).then(|| (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp())
    }
}
