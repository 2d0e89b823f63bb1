//! A viscously damped free vibration with its exact solution, the reference problem for
//! damping identification (the paper's eq. 50 test: release the boom tip and record it).
//!
//! `x(t) = A exp(-z w t) cos(w_d t + phi) + offset`, `w = 2 pi f`, `w_d = w sqrt(1 - z^2)`,
//! which solves `x'' + 2 z w x' + w^2 (x - offset) = 0`. Its acceleration
//! `x''(t) = A w^2 exp(-z w t) [(2 z^2 - 1) cos(w_d t + phi) + 2 z sqrt(1 - z^2) sin(w_d t +
//! phi)]` is a damped sinusoid with the same `z` and `w`, which is why eq. (50) can be applied
//! to acceleration peaks as the paper does.

use super::noise::GaussianNoise;

/// A free decay `A exp(-z w t) cos(w_d t + phi) + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeDecay {
    /// Amplitude A, in the signal's unit.
    pub amplitude: f64,
    /// Damping ratio z (0 < z < 1).
    pub damping_ratio: f64,
    /// Undamped natural frequency f = w / (2 pi), Hz.
    pub frequency_hz: f64,
    /// Phase phi, rad.
    pub phase: f64,
    /// Constant offset, in the signal's unit.
    pub offset: f64,
}

impl FreeDecay {
    /// Undamped angular frequency w, rad/s.
    pub fn angular_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency_hz
    }

    /// Damped angular frequency w_d, rad/s.
    pub fn damped_angular_frequency(&self) -> f64 {
        self.angular_frequency() * (1.0 - self.damping_ratio.powi(2)).sqrt()
    }

    /// Damped frequency f_d = w_d / (2 pi), Hz.
    pub fn damped_frequency_hz(&self) -> f64 {
        self.damped_angular_frequency() / (2.0 * std::f64::consts::PI)
    }

    /// Displacement x(t).
    pub fn displacement(&self, t: f64) -> f64 {
        let w = self.angular_frequency();
        let envelope = self.amplitude * (-self.damping_ratio * w * t).exp();
        envelope * (self.damped_angular_frequency() * t + self.phase).cos() + self.offset
    }

    /// Acceleration x''(t).
    pub fn acceleration(&self, t: f64) -> f64 {
        let (w, z) = (self.angular_frequency(), self.damping_ratio);
        let theta = self.damped_angular_frequency() * t + self.phase;
        let envelope = self.amplitude * w * w * (-z * w * t).exp();
        envelope
            * ((2.0 * z * z - 1.0) * theta.cos() + 2.0 * z * (1.0 - z * z).sqrt() * theta.sin())
    }
}

/// Times `k dt`, k = 0..samples.
pub fn time_grid(dt: f64, samples: usize) -> Vec<f64> {
    (0..samples).map(|k| k as f64 * dt).collect()
}

/// Adds white Gaussian noise of standard deviation `fraction * max|x|` to `x` (seeded).
pub fn add_noise(x: &[f64], fraction: f64, seed: u64) -> Vec<f64> {
    let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut g = GaussianNoise::new(seed);
    x.iter().map(|v| v + fraction * peak * g.sample()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central second difference at h = 1e-4 s: truncation ~h^2 x'''' / 12 and rounding
    /// ~1e-16 / h^2 relative, both well under 1e-6 of w^2 A.
    const FD_TOLERANCE: f64 = 1e-6;

    #[test]
    fn acceleration_is_the_second_derivative() {
        let d = FreeDecay {
            amplitude: 0.4,
            damping_ratio: 0.12,
            frequency_hz: 0.84,
            phase: 0.3,
            offset: 0.1,
        };
        let h = 1e-4;
        let scale = d.amplitude * d.angular_frequency().powi(2);
        for &t in &[0.0, 0.37, 1.9] {
            let fd =
                (d.displacement(t + h) - 2.0 * d.displacement(t) + d.displacement(t - h)) / (h * h);
            assert!((fd - d.acceleration(t)).abs() < FD_TOLERANCE * scale, "{t}");
        }
    }
}
