//! Welch's estimate of a one-sided power spectral density.
//!
//! The signal (spacing `d`, in s or m) is cut into segments of `N` samples overlapping by
//! half, each detrended by its mean and multiplied by a Hann window `w_j`; each segment's
//! periodogram `P_k = 2 d |sum_j w_j x_j e^(-2 pi i j k / N)|^2 / sum_j w_j^2` (k = 1..N/2-1;
//! the factor 2 folds negative frequencies) is averaged over segments. Frequencies
//! `f_k = k / (N d)` (Hz, or cycles/m for a road). A white signal of variance `s^2` reads
//! `2 s^2 d` at every k; the integral of the estimate over f is the signal's variance.

use crate::terrain::fft_in_place;

/// A one-sided PSD estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct WelchPsd {
    /// Frequencies `f_k`, cycles per unit of the spacing (Hz or cycles/m).
    pub frequencies: Vec<f64>,
    /// PSD at each frequency, (unit of the signal)^2 per (cycles per unit).
    pub psd: Vec<f64>,
    /// Number of segments averaged.
    pub segments: usize,
}

impl WelchPsd {
    /// Integral of the estimate over `[lo, hi)` (bin sum times the bin width): the signal's
    /// power in that band.
    pub fn band_power(&self, lo: f64, hi: f64) -> f64 {
        let df = self
            .frequencies
            .get(1)
            .map_or(0.0, |f1| f1 - self.frequencies[0]);
        self.frequencies
            .iter()
            .zip(&self.psd)
            .filter(|(f, _)| (lo..hi).contains(*f))
            .map(|(_, p)| p * df)
            .sum()
    }
}

/// Welch PSD of `samples` at `spacing`, segments of `segment_len` samples (a power of two,
/// at most the signal length), half overlap, Hann window. `None` if the signal is shorter than
/// one segment or `segment_len` is not a power of two >= 4.
pub fn welch_psd(samples: &[f64], spacing: f64, segment_len: usize) -> Option<WelchPsd> {
    let n = segment_len;
    if n < 4 || !n.is_power_of_two() || samples.len() < n {
        return None;
    }
    let window: Vec<f64> = (0..n)
        .map(|j| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * j as f64 / n as f64).cos()))
        .collect();
    let norm: f64 = window.iter().map(|w| w * w).sum();
    let hop = n / 2;
    let segments = (samples.len() - n) / hop + 1;
    let mut psd = vec![0.0; n / 2 - 1];
    let (mut re, mut im) = (vec![0.0; n], vec![0.0; n]);
    for s in 0..segments {
        let seg = &samples[s * hop..s * hop + n];
        let mean = seg.iter().sum::<f64>() / n as f64;
        for j in 0..n {
            re[j] = (seg[j] - mean) * window[j];
            im[j] = 0.0;
        }
        fft_in_place(&mut re, &mut im, false);
        for (k, p) in psd.iter_mut().enumerate() {
            let b = k + 1;
            *p += 2.0 * spacing * (re[b] * re[b] + im[b] * im[b]) / norm;
        }
    }
    for p in &mut psd {
        *p /= segments as f64;
    }
    let frequencies = (1..n / 2)
        .map(|k| k as f64 / (n as f64 * spacing))
        .collect();
    Some(WelchPsd {
        frequencies,
        psd,
        segments,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sinusoid_puts_its_power_in_its_band() {
        // amplitude a at 5 Hz, spacing 1 ms: power a^2 / 2 within a few bins of 5 Hz
        let a = 0.3;
        let x: Vec<f64> = (0..16384)
            .map(|j| a * (2.0 * std::f64::consts::PI * 5.0 * j as f64 * 1e-3).sin())
            .collect();
        let p = welch_psd(&x, 1e-3, 2048).unwrap();
        let power = p.band_power(3.0, 7.0);
        // Hann leakage beyond +-2 Hz (4 bins of 0.49 Hz) is below 1e-3 of the power
        assert!((power / (0.5 * a * a) - 1.0).abs() < 1e-3, "{power}");
        assert!(welch_psd(&x, 1e-3, 1000).is_none());
    }
}
