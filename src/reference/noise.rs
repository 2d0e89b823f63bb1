//! Seeded Gaussian noise for tests and benches: SplitMix64 (Steele, Lea and Flood 2014) for
//! uniform bits, Box-Muller for normal deviates. Small, dependency-free and identical on every
//! platform, so a test's noisy record is reproducible from its seed.

use std::f64::consts::PI;

/// A reproducible stream of standard normal deviates.
#[derive(Debug, Clone)]
pub struct GaussianNoise {
    state: u64,
    spare: Option<f64>,
}

impl GaussianNoise {
    /// A stream from `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            state: seed,
            spare: None,
        }
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform deviate in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    /// Standard normal deviate (mean 0, standard deviation 1).
    pub fn sample(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let a = 2.0 * PI * self.uniform();
        self.spare = Some(r * a.sin());
        r * a.cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sample mean and variance of 100 000 deviates scatter by ~0.003 and ~0.0045; 0.02 is
    /// four-plus standard errors and still catches a wrong scale or offset.
    const MOMENT_TOLERANCE: f64 = 0.02;

    #[test]
    fn moments_are_standard_normal_and_seeded() {
        let n = 100_000;
        let mut g = GaussianNoise::new(42);
        let xs: Vec<f64> = (0..n).map(|_| g.sample()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < MOMENT_TOLERANCE, "{mean}");
        assert!((var - 1.0).abs() < MOMENT_TOLERANCE, "{var}");
        let mut h = GaussianNoise::new(42);
        assert_eq!(h.sample(), xs[0]);
    }
}
