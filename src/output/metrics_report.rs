//! What `boomdyn compare` and `boomdyn identify-damping` print: the metrics with what they
//! were computed from, as JSON (metrics at the top level) or a short text.

use std::fmt::Write;
use std::path::Path;

use serde::Serialize;

use super::{ExcitationSummary, Summary};
use crate::metrics::{Comparison, DampingEstimate, DampingMethod};

/// A simulation compared with a measured tip record.
#[derive(Debug, Clone, Serialize)]
pub struct CompareReport {
    /// The measured record file.
    pub measured_file: String,
    /// Model name.
    pub model: String,
    /// The simulated excitation.
    pub excitation: ExcitationSummary,
    /// Cantilever modes kept.
    pub modes: usize,
    /// The metrics (`correlation`, `max_relative_error`, `max_abs_diff_over_peak`, ...).
    #[serde(flatten)]
    pub comparison: Comparison,
}

impl CompareReport {
    /// The report of `comparison`, for the run summarised by `summary`.
    pub fn new(measured: &Path, summary: &Summary, comparison: Comparison) -> Self {
        Self {
            measured_file: measured.display().to_string(),
            model: summary.model.clone(),
            excitation: summary.excitation.clone(),
            modes: summary.modes.len(),
            comparison,
        }
    }
}

/// A damping identification.
#[derive(Debug, Clone, Serialize)]
pub struct DampingReport {
    /// The free-decay record file.
    pub file: String,
    /// The estimate (`damping_ratio`, `frequency_hz`, method details).
    #[serde(flatten)]
    pub estimate: DampingEstimate,
}

impl DampingReport {
    /// The report of `estimate` identified from `file`.
    pub fn new(file: &Path, estimate: DampingEstimate) -> Self {
        Self {
            file: file.display().to_string(),
            estimate,
        }
    }
}

fn pct(v: Option<f64>) -> String {
    v.map_or_else(|| "n/a".into(), |x| format!("{:.2} %", 100.0 * x))
}

/// Text form of a [`CompareReport`].
pub fn format_compare_text(r: &CompareReport) -> String {
    let c = &r.comparison;
    let e = &c.extreme_values;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "boomdyn compare: {} vs {} ({}, {} mode(s))",
        r.measured_file, r.model, r.excitation.kind, r.modes
    );
    if let Some(v) = r.excitation.speed_kmh {
        let _ = writeln!(out, "  speed {v:.2} km/h");
    }
    let _ = writeln!(
        out,
        "  overlap {:.3} .. {:.3} s, {} samples",
        c.overlap_start_s, c.overlap_end_s, c.samples
    );
    let _ = writeln!(out, "  correlation             {:.4}", c.correlation);
    let _ = writeln!(
        out,
        "  max relative error      {} (extreme values)",
        pct(Some(c.max_relative_error))
    );
    let _ = writeln!(
        out,
        "    up   sim {:+.4} m, measured {:+.4} m, error {:.4} m ({})",
        e.simulated_max,
        e.measured_max,
        e.error_up,
        pct(e.relative_error_up)
    );
    let _ = writeln!(
        out,
        "    down sim {:+.4} m, measured {:+.4} m, error {:.4} m ({})",
        e.simulated_min,
        e.measured_min,
        e.error_down,
        pct(e.relative_error_down)
    );
    let _ = writeln!(
        out,
        "  max |sim - meas| / peak {}",
        pct(Some(c.max_abs_diff_over_peak))
    );
    let _ = writeln!(out, "  rms difference          {:.4} m", c.rms_difference);
    out
}

/// Text form of a [`DampingReport`].
pub fn format_damping_text(r: &DampingReport) -> String {
    let e = &r.estimate;
    let l = &e.log_decrement;
    let mut out = String::new();
    let method = match e.method {
        DampingMethod::LogDecrement => "logarithmic decrement (eq. 50)",
        DampingMethod::Fit => "damped-sinusoid fit",
    };
    let _ = writeln!(out, "boomdyn identify-damping: {} by {method}", r.file);
    let _ = writeln!(out, "  damping ratio   {:.4}", e.damping_ratio);
    let _ = writeln!(
        out,
        "  frequency       {:.4} Hz (undamped), {:.4} Hz (damped)",
        e.frequency_hz, e.damped_frequency_hz
    );
    let _ = writeln!(
        out,
        "  log decrement   delta {:.4} over {} extrema ({:.2} cycles, {:.3} .. {:.3} s): \
         z {:.4} exact, {:.4} small-damping",
        l.logarithmic_decrement,
        l.extrema_used,
        l.cycles_spanned,
        l.first_extremum_time_s,
        l.last_extremum_time_s,
        l.damping_ratio,
        l.damping_ratio_small_damping
    );
    if let Some(f) = &e.fit {
        let _ = writeln!(
            out,
            "  fit             {} samples {:.3} .. {:.3} s, {} iterations, rms residual {:.3e}",
            f.samples, f.t_start_s, f.t_end_s, f.iterations, f.rms_residual
        );
    }
    out
}
