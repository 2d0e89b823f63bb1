//! Noise level of a sampled signal, estimated from its second differences.
//!
//! For white noise of standard deviation `s` on a smooth signal sampled finely, the second
//! difference `d_k = x_{k+1} - 2 x_k + x_{k-1}` is dominated by the noise, with variance
//! `6 s^2` (coefficients 1, -2, 1). The median absolute value, scaled by 1.4826 (the
//! normal distribution's MAD-to-std factor), is robust to the few large `d_k` of real
//! features: `s ~ 1.4826 median|d_k| / sqrt(6)`. On a clean signal this returns the small
//! curvature term instead, an upper bound on the noise.

/// MAD-to-standard-deviation factor of the normal distribution, 1 / Phi^-1(3/4).
const MAD_TO_STD: f64 = 1.482_602_218_505_602;

/// Estimated noise standard deviation of `x`, in its unit (0 with fewer than 3 samples).
pub fn noise_std(x: &[f64]) -> f64 {
    if x.len() < 3 {
        return 0.0;
    }
    let mut d: Vec<f64> = x
        .windows(3)
        .map(|w| (w[2] - 2.0 * w[1] + w[0]).abs())
        .collect();
    let mid = d.len() / 2;
    let (_, median, _) = d.select_nth_unstable_by(mid, f64::total_cmp);
    MAD_TO_STD * *median / 6f64.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::noise::GaussianNoise;

    /// The estimate from 20 000 samples scatters by about 1 % (MAD efficiency ~37 %); 5 %
    /// is a wide but still failing margin.
    const ESTIMATE_TOLERANCE: f64 = 0.05;

    #[test]
    fn recovers_white_noise_level_on_a_smooth_signal() {
        let mut noise = GaussianNoise::new(7);
        let s = 0.03;
        let x: Vec<f64> = (0..20_000)
            .map(|k| (k as f64 * 1e-3).sin() + s * noise.sample())
            .collect();
        let est = noise_std(&x);
        assert!((est / s - 1.0).abs() < ESTIMATE_TOLERANCE, "{est}");
    }
}
