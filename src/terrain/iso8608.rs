//! Random road profiles of the ISO 8608 classes A..H (a field track is around class D).
//!
//! ISO 8608 describes a road by its one-sided displacement PSD in spatial frequency n
//! (cycles/m): `Gd(n) = Gd(n0) (n / n0)^-2`, `n0 = 0.1` cycles/m. boomdyn takes, for each
//! class, the **geometric mean** of the class's `Gd(n0)` range (the standard's own class
//! value): A 16, B 64, C 256, D 1024, E 4096, F 16384, G 65536, H 262144, all x 1e-6 m^3 (each
//! class spans a factor 4, from half to twice this value).
//!
//! Generator (the standard's sum-of-harmonics, or spectral, method): on a period
//! `L_p = max(length, MIN_PERIOD_M)` sampled at N points (N the power of two that keeps the
//! spacing `dx = L_p / N` at most [`MAX_SAMPLE_SPACING_M`]),
//! `h(x) = sum_k sqrt(2 Gd(n_k) dn) cos(2 pi n_k x + phi_k)`, `n_k = k dn`, `dn = 1 / L_p`,
//! over the harmonics with `N_MIN_CYCLES_PER_M <= n_k <= N_MAX_CYCLES_PER_M`, evaluated at the
//! N samples by one inverse FFT. Every profile up to 1 km long is the same 1 km period (a
//! shorter run drives on its start); a 1 km profile holds whole harmonics, so its spectrum is
//! the target's without the leakage of a partial period. The amplitudes are fixed by the
//! PSD; only the phases are
//! random: `phi_k = 2 pi U_k`, `U_k` uniform on [0, 1) from a ChaCha8 generator seeded with
//! the seed (`seed_from_u64`), stream 0 for the left track and stream 1 for the right (so
//! left and right are independent; correlated tracks reuse the left). Same seed, class and
//! length give the same profile bit for bit (no threads, no platform-dependent draws).

use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};

use super::fft::fft_in_place;
use super::sampled::SampledTracks;
use crate::error::InputError;

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const N0_CYCLES_PER_M: f64 = 0.1;
/// Largest sample spacing of generated profiles, m (Nyquist >= 25 cycles/m).
pub const MAX_SAMPLE_SPACING_M: f64 = 0.02;
/// Shortest period of a generated profile, m.
pub const MIN_PERIOD_M: f64 = 1000.0;
/// Lowest harmonic kept, cycles/m (100 m wavelength; ISO 8608's band starts at 0.011).
pub const N_MIN_CYCLES_PER_M: f64 = 0.01;
/// Highest harmonic kept, cycles/m (ISO 8608's band ends at 2.83; kept to 10 so the 0.05-5
/// cycles/m check band is fully covered).
pub const N_MAX_CYCLES_PER_M: f64 = 10.0;
/// Longest profile generated, m (at most 2^24 samples).
pub const MAX_LENGTH_M: f64 = (1usize << 24) as f64 * MAX_SAMPLE_SPACING_M;

/// An ISO 8608 road class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Iso8608Class {
    /// Very good.
    A,
    /// Good.
    B,
    /// Average.
    C,
    /// Poor (field track).
    D,
    /// Very poor.
    E,
    /// F.
    F,
    /// G.
    G,
    /// H.
    H,
}

impl Iso8608Class {
    /// `Gd(n0)` of the class, m^3: the geometric mean of its range, `16e-6 * 4^k`.
    pub fn gd_n0_m3(self) -> f64 {
        let k = self as i32;
        16e-6 * 4f64.powi(k)
    }

    /// Target one-sided PSD `Gd(n)` at spatial frequency `n` (cycles/m), m^3.
    pub fn target_psd_m3(self, n: f64) -> f64 {
        self.gd_n0_m3() * (n / N0_CYCLES_PER_M).powi(-2)
    }
}

impl std::str::FromStr for Iso8608Class {
    type Err = InputError;

    /// One letter A..H (either case).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        use Iso8608Class::*;
        Ok(match s.to_ascii_uppercase().as_str() {
            "A" => A,
            "B" => B,
            "C" => C,
            "D" => D,
            "E" => E,
            "F" => F,
            "G" => G,
            "H" => H,
            _ => {
                return Err(InputError::invalid(
                    crate::error::REQUEST,
                    "iso_class",
                    s,
                    "must be one of A, B, C, D, E, F, G, H",
                ))
            }
        })
    }
}

/// What defines a generated profile.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Iso8608Profile {
    /// Road class.
    pub class: Iso8608Class,
    /// Seed of the phases.
    pub seed: u64,
    /// Right track equal to the left (otherwise independent).
    pub correlated: bool,
    /// Shortest length to cover from x = 0, m.
    pub length_m: f64,
}

impl Iso8608Profile {
    /// Period of the generated profile, m.
    pub fn period_m(&self) -> f64 {
        self.length_m.max(MIN_PERIOD_M)
    }

    /// Number of samples of the period.
    pub fn samples(&self) -> usize {
        let needed = (self.period_m() / MAX_SAMPLE_SPACING_M).ceil() as usize;
        needed.next_power_of_two()
    }

    /// Sample spacing, m.
    pub fn spacing_m(&self) -> f64 {
        self.period_m() / self.samples() as f64
    }

    /// The profile on `x = j dx`, `j = 0..=N` (the period's first sample repeated at its end,
    /// so linear interpolation covers `[0, L_p]`), left and right tracks.
    pub fn generate(&self) -> Result<SampledTracks, InputError> {
        if !(self.length_m.is_finite() && self.length_m > 0.0 && self.length_m <= MAX_LENGTH_M) {
            return Err(InputError::invalid(
                "terrain",
                "iso8608 length_m",
                self.length_m,
                format!("must be in (0, {MAX_LENGTH_M}] m"),
            ));
        }
        let n = self.samples();
        let left = self.track(n, 0);
        let right = if self.correlated {
            left.clone()
        } else {
            self.track(n, 1)
        };
        let dx = self.spacing_m();
        let x = (0..=n).map(|j| j as f64 * dx).collect();
        SampledTracks::new(x, left, right)
    }

    /// One track's N + 1 samples from phase stream `stream`.
    fn track(&self, n: usize, stream: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(stream);
        let dn = 1.0 / self.period_m();
        let (mut re, mut im) = (vec![0.0; n], vec![0.0; n]);
        for k in 1..n / 2 {
            // draw for every harmonic, kept or not: the phase of harmonic k is fixed by k
            let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
            let nk = k as f64 * dn;
            if !(N_MIN_CYCLES_PER_M..=N_MAX_CYCLES_PER_M).contains(&nk) {
                continue;
            }
            let amplitude = (2.0 * self.class.target_psd_m3(nk) * dn).sqrt();
            let phase = 2.0 * std::f64::consts::PI * u;
            re[k] = amplitude * phase.cos();
            im[k] = amplitude * phase.sin();
        }
        fft_in_place(&mut re, &mut im, true);
        re.push(re[0]);
        re
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::Track;

    /// Parseval over one period is exact: rounding of 2^16-term sums.
    const PARSEVAL_TOL: f64 = 1e-9;

    #[test]
    fn class_values_are_the_geometric_means() {
        assert_eq!(Iso8608Class::A.gd_n0_m3(), 16e-6);
        assert!((Iso8608Class::D.gd_n0_m3() - 1024e-6).abs() < 1e-18);
        assert!((Iso8608Class::H.gd_n0_m3() - 262144e-6).abs() < 1e-15);
        assert!("i".parse::<Iso8608Class>().is_err());
        assert_eq!("d".parse::<Iso8608Class>().unwrap(), Iso8608Class::D);
    }

    #[test]
    fn variance_matches_the_integrated_psd() {
        // mean square of the samples = sum of A_k^2 / 2 = sum of Gd(n_k) dn (Parseval)
        let p = Iso8608Profile {
            class: Iso8608Class::C,
            seed: 3,
            correlated: false,
            length_m: 100.0,
        };
        let tracks = p.generate().unwrap();
        let h = &tracks.heights(Track::Left)[..p.samples()];
        let var = h.iter().map(|v| v * v).sum::<f64>() / h.len() as f64;
        let dn = 1.0 / p.period_m();
        let expect: f64 = (1..p.samples() / 2)
            .map(|k| k as f64 * dn)
            .filter(|nk| (N_MIN_CYCLES_PER_M..=N_MAX_CYCLES_PER_M).contains(nk))
            .map(|nk| p.class.target_psd_m3(nk) * dn)
            .sum();
        assert!(
            (var / expect - 1.0).abs() < PARSEVAL_TOL,
            "var {var} vs {expect}"
        );
    }

    #[test]
    fn correlated_tracks_are_equal_and_independent_differ() {
        let mut p = Iso8608Profile {
            class: Iso8608Class::D,
            seed: 1,
            correlated: true,
            length_m: 10.0,
        };
        let t = p.generate().unwrap();
        assert_eq!(t.heights(Track::Left), t.heights(Track::Right));
        p.correlated = false;
        let t = p.generate().unwrap();
        assert_ne!(t.heights(Track::Left), t.heights(Track::Right));
    }
}
