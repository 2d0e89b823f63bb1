//! Damping identification from a free-decay record, by either method: the paper's
//! logarithmic decrement (eq. 50, [`super::log_decrement`]) or a least-squares damped-sinusoid
//! fit ([`super::damped_fit`]) started from it.
//!
//! The record may be a displacement or an acceleration: both decay as the same damped
//! sinusoid. `frequency_hz` is the undamped natural frequency (comparable with a mode's
//! `frequency_hz` in a run summary); the damped one is reported beside it.

use serde::Serialize;

use super::damped_fit::{fit_damped_sinusoid, DampedSinusoidFit};
use super::error::MetricsError;
use super::log_decrement::{identify_by_log_decrement, LogDecrement};

/// Identification method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DampingMethod {
    /// Logarithmic decrement of the extrema (paper eq. 50).
    LogDecrement,
    /// Least-squares damped-sinusoid fit of every sample.
    Fit,
}

/// Identified damping ratio and frequency, with the details of each method run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DampingEstimate {
    /// The method whose result is reported.
    pub method: DampingMethod,
    /// Damping ratio z (dimensionless).
    pub damping_ratio: f64,
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damped frequency, Hz.
    pub damped_frequency_hz: f64,
    /// The logarithmic decrement (always run: it starts the fit).
    pub log_decrement: LogDecrement,
    /// The fit (for [`DampingMethod::Fit`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit: Option<DampedSinusoidFit>,
}

/// Identifies damping ratio and frequency of the free decay `x(t)` by `method`.
pub fn identify_damping(
    t: &[f64],
    x: &[f64],
    method: DampingMethod,
) -> Result<DampingEstimate, MetricsError> {
    let log_decrement = identify_by_log_decrement(t, x)?;
    Ok(match method {
        DampingMethod::LogDecrement => DampingEstimate {
            method,
            damping_ratio: log_decrement.damping_ratio,
            frequency_hz: log_decrement.frequency_hz,
            damped_frequency_hz: log_decrement.damped_frequency_hz,
            log_decrement,
            fit: None,
        },
        DampingMethod::Fit => {
            let fit = fit_damped_sinusoid(t, x, &log_decrement)?;
            DampingEstimate {
                method,
                damping_ratio: fit.damping_ratio,
                frequency_hz: fit.frequency_hz,
                damped_frequency_hz: fit.damped_frequency_hz,
                log_decrement,
                fit: Some(fit),
            }
        }
    })
}
