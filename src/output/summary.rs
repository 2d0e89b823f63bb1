//! The run summary (`summary.json`): what was run and the metrics of each method's response.

use serde::Serialize;

use crate::metrics::{self, Extrema};
use crate::model::Assumption;

/// Metrics of one method's response. SI units.
#[derive(Debug, Clone, Serialize)]
pub struct MethodSummary {
    /// Absolute tip displacement y2 + w(L), m.
    pub tip_abs: Extrema,
    /// Tip deflection relative to the root w(L), m.
    pub tip_rel: Extrema,
    /// Front-axle displacement y1, m (absent for a base-acceleration input).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub y1: Option<Extrema>,
    /// Boom root displacement y2, m.
    pub y2: Extrema,
    /// Dominant period of the absolute tip motion, s (`null` if it does not oscillate).
    pub period_s: Option<f64>,
    /// Time after which the absolute tip stays within 5 % of its peak, s (`null` if not
    /// within the simulated duration).
    pub settling_time_s: Option<f64>,
}

impl MethodSummary {
    /// Metrics of the given histories, sampled at `time`.
    pub fn from_histories(
        time: &[f64],
        tip_abs: &[f64],
        tip_rel: &[f64],
        y1: Option<&[f64]>,
        y2: &[f64],
    ) -> Self {
        Self {
            tip_abs: metrics::extrema(time, tip_abs),
            tip_rel: metrics::extrema(time, tip_rel),
            y1: y1.map(|y| metrics::extrema(time, y)),
            y2: metrics::extrema(time, y2),
            period_s: metrics::dominant_period(time, tip_abs),
            settling_time_s: metrics::settling_time(time, tip_abs, metrics::SETTLING_FRACTION),
        }
    }
}

/// Methods that produced a response.
#[derive(Debug, Clone, Serialize)]
pub struct Methods {
    /// The closed-form cascade (always computed: it is the reference, and the one-way FE
    /// model's driver).
    pub closed_form: MethodSummary,
    /// The FE model (`--method fe|both`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fe: Option<MethodSummary>,
}

/// A retained cantilever mode, as reported.
#[derive(Debug, Clone, Serialize)]
pub struct ModeSummary {
    /// Index from 1.
    pub index: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// Participation factor eta_i.
    pub participation: f64,
}

/// The excitation, as reported.
#[derive(Debug, Clone, Serialize)]
pub struct ExcitationSummary {
    /// `pulse`, `force_record` or `base_acceleration`.
    pub kind: String,
    /// Forward speed, km/h (pulse only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    /// Pulse amplitude F0, N (pulse only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pulse_force_n: Option<f64>,
    /// Pulse duration t0, s (pulse only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pulse_duration_s: Option<f64>,
    /// The record file (records only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
}

/// Everything `summary.json` holds.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Model name.
    pub model: String,
    /// Model source (path or embedded default).
    pub model_source: String,
    /// The excitation.
    pub excitation: ExcitationSummary,
    /// Output step, s.
    pub dt_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Static tip sag under self-weight (not part of the dynamic response), m.
    pub static_tip_sag_m: f64,
    /// Retained modes.
    pub modes: Vec<ModeSummary>,
    /// Per-method metrics.
    pub methods: Methods,
    /// The FE model's set-up, modes, damping ratios and step warnings (`--method fe|both`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fe: Option<crate::fe::simulate::FeReport>,
    /// FE against closed form, of `tip_abs` (`--method both`); a measure a constant
    /// response does not define is `null`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub comparison: Option<crate::metrics::ResponseAgreement>,
    /// Values of the model that are assumptions.
    pub assumptions: Vec<Assumption>,
}
