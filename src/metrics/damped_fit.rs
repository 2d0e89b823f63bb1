//! Damping from a free decay by a least-squares fit of a damped sinusoid,
//!
//! `x(t) = exp(-s u) (B cos(w_d u) + C sin(w_d u)) + c`, `u = t - t_start`,
//!
//! i.e. `A exp(-z w u) cos(w_d u + phi) + c` with decay rate `s = z w`, `A = sqrt(B^2 + C^2)`,
//! `phi = atan2(-C, B)`, `w = sqrt(s^2 + w_d^2)`, `z = s / w`. It uses every sample, not
//! only the extrema, so it averages noise that the logarithmic decrement
//! ([`super::log_decrement`]) sees through a few peaks only.
//!
//! Levenberg-Marquardt (Marquardt's diagonal scaling) on the five parameters
//! `(B, C, c, s, w_d)` with the analytic Jacobian, from the logarithmic decrement's `s` and
//! `w_d` with `B, C, c` solved linearly for them. The fit window starts at the first extremum
//! the decrement used (so a record may begin with the tip held still before release) and runs
//! to the end of the record. Amplitude and phase refer to `t_start`.

use serde::Serialize;

use super::error::MetricsError;
use super::log_decrement::LogDecrement;
use super::series::check_series;

/// Largest number of Levenberg-Marquardt iterations; from the decrement's start a clean
/// record converges in about ten.
const MAX_ITERATIONS: usize = 200;
/// Converged when an accepted step lowers the sum of squares by less than this fraction
/// (near the rounding floor of a sum of thousands of squares).
const COST_RELATIVE_TOLERANCE: f64 = 1e-13;
/// Initial Levenberg-Marquardt damping, relative to the diagonal of J^T J.
const INITIAL_LAMBDA: f64 = 1e-3;
/// Beyond this damping the step is negligible: the cost cannot be lowered further.
const MAX_LAMBDA: f64 = 1e16;

/// Result of a damped-sinusoid fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampedSinusoidFit {
    /// Damping ratio z (dimensionless).
    pub damping_ratio: f64,
    /// Undamped natural frequency w / (2 pi), Hz.
    pub frequency_hz: f64,
    /// Damped frequency w_d / (2 pi), Hz.
    pub damped_frequency_hz: f64,
    /// Decay rate z w, 1/s.
    pub decay_rate_per_s: f64,
    /// Amplitude A at `t_start_s`, in the record's unit.
    pub amplitude: f64,
    /// Phase phi at `t_start_s`, rad.
    pub phase_rad: f64,
    /// Offset c, in the record's unit.
    pub offset: f64,
    /// Start of the fit window, s.
    pub t_start_s: f64,
    /// End of the fit window, s.
    pub t_end_s: f64,
    /// Samples fitted.
    pub samples: usize,
    /// Iterations run.
    pub iterations: usize,
    /// Root-mean-square residual, in the record's unit.
    pub rms_residual: f64,
}

/// Fits a damped sinusoid to `x(t)` from the decrement's estimate `start` (see module doc).
pub fn fit_damped_sinusoid(
    t: &[f64],
    x: &[f64],
    start: &LogDecrement,
) -> Result<DampedSinusoidFit, MetricsError> {
    check_series(t, x, 6)?;
    let first = t.partition_point(|&s| s < start.first_extremum_time_s);
    let first = first.saturating_sub(1).min(t.len() - 6);
    let t0 = t[first];
    let u: Vec<f64> = t[first..].iter().map(|&s| s - t0).collect();
    let y = &x[first..];

    let omega_d0 = 2.0 * std::f64::consts::PI * start.damped_frequency_hz;
    let sigma0 = start.damping_ratio * 2.0 * std::f64::consts::PI * start.frequency_hz;
    let (b0, c0, off0) =
        linear_part(&u, y, sigma0, omega_d0).ok_or_else(|| MetricsError::FitNoConvergence {
            iterations: 0,
            detail: "singular linear start".into(),
        })?;
    let mut p = [b0, c0, off0, sigma0, omega_d0];
    let mut cost = cost_of(&u, y, &p);
    let mut lambda = INITIAL_LAMBDA;
    let mut iterations = 0;
    let mut converged = false;
    while iterations < MAX_ITERATIONS {
        iterations += 1;
        let (jtj, jtr) = normal_equations(&u, y, &p);
        let mut stepped = false;
        while lambda <= MAX_LAMBDA {
            let mut a = jtj;
            for i in 0..5 {
                a[(i, i)] += lambda * jtj[(i, i)].max(f64::MIN_POSITIVE);
            }
            let Some(delta) = a.cholesky().map(|c| c.solve(&jtr)) else {
                lambda *= 10.0;
                continue;
            };
            let trial: [f64; 5] = std::array::from_fn(|i| p[i] + delta[i]);
            let trial_cost = cost_of(&u, y, &trial);
            if trial_cost.is_finite() && trial_cost <= cost {
                let decrease = cost - trial_cost;
                p = trial;
                cost = trial_cost;
                lambda = (lambda / 10.0).max(1e-15);
                stepped = true;
                if decrease <= COST_RELATIVE_TOLERANCE * cost {
                    converged = true;
                }
                break;
            }
            lambda *= 10.0;
        }
        if !stepped {
            // no step lowers the cost: a minimum to rounding
            converged = true;
        }
        if converged {
            break;
        }
    }
    if !converged {
        return Err(MetricsError::FitNoConvergence {
            iterations,
            detail: format!("sum of squares still falling ({cost:.3e})"),
        });
    }
    let [b, mut c, offset, sigma, mut omega_d] = p;
    if omega_d < 0.0 {
        omega_d = -omega_d;
        c = -c;
    }
    if sigma.is_nan() || sigma <= 0.0 {
        return Err(MetricsError::NotDecaying { decay_rate: sigma });
    }
    let omega = (sigma * sigma + omega_d * omega_d).sqrt();
    let two_pi = 2.0 * std::f64::consts::PI;
    Ok(DampedSinusoidFit {
        damping_ratio: sigma / omega,
        frequency_hz: omega / two_pi,
        damped_frequency_hz: omega_d / two_pi,
        decay_rate_per_s: sigma,
        amplitude: b.hypot(c),
        phase_rad: (-c).atan2(b),
        offset,
        t_start_s: t0,
        t_end_s: t[t.len() - 1],
        samples: u.len(),
        iterations,
        rms_residual: (2.0 * cost / u.len() as f64).sqrt(),
    })
}

fn model(u: f64, p: &[f64; 5]) -> (f64, f64, f64, f64) {
    let e = (-p[3] * u).exp();
    let (sn, cs) = (p[4] * u).sin_cos();
    (e, cs, sn, e * (p[0] * cs + p[1] * sn) + p[2])
}

fn cost_of(u: &[f64], y: &[f64], p: &[f64; 5]) -> f64 {
    0.5 * u
        .iter()
        .zip(y)
        .map(|(&ui, &yi)| (yi - model(ui, p).3).powi(2))
        .sum::<f64>()
}

/// `J^T J` and `J^T r` for residual `r = y - f`.
fn normal_equations(
    u: &[f64],
    y: &[f64],
    p: &[f64; 5],
) -> (nalgebra::Matrix5<f64>, nalgebra::Vector5<f64>) {
    let mut jtj = nalgebra::Matrix5::zeros();
    let mut jtr = nalgebra::Vector5::zeros();
    for (&ui, &yi) in u.iter().zip(y) {
        let (e, cs, sn, f) = model(ui, p);
        let osc = p[0] * cs + p[1] * sn;
        let j = nalgebra::Vector5::new(
            e * cs,
            e * sn,
            1.0,
            -ui * e * osc,
            ui * e * (-p[0] * sn + p[1] * cs),
        );
        jtj += j * j.transpose();
        jtr += j * (yi - f);
    }
    (jtj, jtr)
}

/// `B, C, c` of the best fit for fixed `s` and `w_d` (linear least squares).
fn linear_part(u: &[f64], y: &[f64], sigma: f64, omega_d: f64) -> Option<(f64, f64, f64)> {
    let mut a = nalgebra::Matrix3::zeros();
    let mut b = nalgebra::Vector3::zeros();
    for (&ui, &yi) in u.iter().zip(y) {
        let e = (-sigma * ui).exp();
        let (sn, cs) = (omega_d * ui).sin_cos();
        let row = nalgebra::Vector3::new(e * cs, e * sn, 1.0);
        a += row * row.transpose();
        b += row * yi;
    }
    let s = a.cholesky()?.solve(&b);
    Some((s[0], s[1], s[2]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::identify_by_log_decrement;
    use crate::reference::free_decay::{time_grid, FreeDecay};

    /// A clean record is fitted by the exact model: the minimum is the true parameters to
    /// near rounding, 1e-8 leaves room for the stopping rule.
    const CLEAN_FIT: f64 = 1e-8;

    #[test]
    fn fits_a_clean_decay_exactly() {
        let d = FreeDecay {
            amplitude: 0.3,
            damping_ratio: 0.08,
            frequency_hz: 1.3,
            phase: -0.7,
            offset: -0.05,
        };
        let t = time_grid(5e-3, 1200);
        let x: Vec<f64> = t.iter().map(|&s| d.displacement(s)).collect();
        let start = identify_by_log_decrement(&t, &x).unwrap();
        let f = fit_damped_sinusoid(&t, &x, &start).unwrap();
        assert!(
            (f.damping_ratio / d.damping_ratio - 1.0).abs() < CLEAN_FIT,
            "{f:?}"
        );
        assert!(
            (f.frequency_hz / d.frequency_hz - 1.0).abs() < CLEAN_FIT,
            "{f:?}"
        );
        assert!((f.offset - d.offset).abs() < CLEAN_FIT, "{f:?}");
        // amplitude referred to the window start
        let a_at_start =
            d.amplitude * (-d.damping_ratio * d.angular_frequency() * f.t_start_s).exp();
        assert!((f.amplitude / a_at_start - 1.0).abs() < CLEAN_FIT, "{f:?}");
    }
}
