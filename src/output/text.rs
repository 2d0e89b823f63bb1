//! The short human-readable summary printed by `boomdyn run`.

use std::fmt::Write;

use super::{MethodSummary, Summary};
use crate::fe::{Coupling, Solver};

/// The FE solver in words.
fn solver_words(s: Solver) -> String {
    match s {
        Solver::Newmark => "Newmark average acceleration".into(),
        Solver::Hht { alpha } => format!("HHT-alpha with alpha = {alpha}"),
        Solver::Diffsol { rtol } => format!("diffsol ESDIRK34 at rtol {rtol:e}"),
        Solver::Modal => "modal superposition".into(),
    }
}

/// The FE coupling in words.
fn coupling_words(c: Coupling) -> &'static str {
    match c {
        Coupling::OneWay => "one-way coupling",
        Coupling::Coupled => "coupled",
    }
}

/// How the text names a measure a constant response does not define.
const UNDEFINED: &str = "undefined (constant response)";

fn opt(v: Option<f64>, unit: &str) -> String {
    v.map_or_else(|| "n/a".to_string(), |x| format!("{x:.3} {unit}"))
}

fn method_lines(out: &mut String, label: &str, m: &MethodSummary) {
    let _ = writeln!(out, "  {label}:");
    let _ = writeln!(
        out,
        "    tip (absolute)  up {:+.4} m at {:.3} s, down {:+.4} m at {:.3} s",
        m.tip_abs.max, m.tip_abs.t_max, m.tip_abs.min, m.tip_abs.t_min
    );
    let _ = writeln!(
        out,
        "    tip (rel. root) up {:+.4} m at {:.3} s, down {:+.4} m at {:.3} s",
        m.tip_rel.max, m.tip_rel.t_max, m.tip_rel.min, m.tip_rel.t_min
    );
    let _ = writeln!(
        out,
        "    root y2         up {:+.5} m, down {:+.5} m",
        m.y2.max, m.y2.min
    );
    if let Some(y1) = &m.y1 {
        let _ = writeln!(
            out,
            "    axle y1         up {:+.5} m, down {:+.5} m",
            y1.max, y1.min
        );
    }
    let _ = writeln!(
        out,
        "    dominant period {}, settles within 5 % of peak after {}",
        opt(m.period_s, "s"),
        opt(m.settling_time_s, "s")
    );
}

/// Formats the summary for a terminal.
pub fn format_text(s: &Summary) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "boomdyn: {} ({})", s.model, s.model_source);
    let e = &s.excitation;
    match (e.speed_kmh, e.pulse_force_n, e.pulse_duration_s) {
        (Some(v), Some(f), Some(t0)) => {
            let _ = writeln!(
                out,
                "  excitation: pulse F0 = {f:.1} N for t0 = {t0:.4} s ({v:.2} km/h)"
            );
        }
        _ => {
            let _ = writeln!(
                out,
                "  excitation: {} from {}",
                e.kind,
                e.file.as_deref().unwrap_or("the rapier chassis crossing")
            );
        }
    }
    let freqs: Vec<String> = s
        .modes
        .iter()
        .map(|m| format!("{:.4}", m.frequency_hz))
        .collect();
    let _ = writeln!(
        out,
        "  {} boom mode(s), Hz: {}; dt = {} s over {} s; static self-weight sag {:.3} m (not included)",
        s.modes.len(),
        freqs.join(", "),
        s.dt_s,
        s.duration_s,
        s.static_tip_sag_m
    );
    method_lines(&mut out, "closed form", &s.methods.closed_form);
    if let (Some(fe), Some(report)) = (&s.methods.fe, &s.fe) {
        let r = &report.request;
        let label = format!(
            "FE ({} elements, {}, {}, {} DOFs)",
            r.elements,
            solver_words(r.solver),
            coupling_words(r.coupling),
            report.dofs
        );
        method_lines(&mut out, &label, fe);
        let ratios: Vec<String> = report
            .modes
            .iter()
            .map(|m| {
                format!(
                    "{}: {:.3} Hz z = {:.4}",
                    m.index, m.frequency_hz, m.damping_ratio
                )
            })
            .collect();
        let _ = writeln!(out, "    FE modes {}", ratios.join("; "));
    }
    if let Some(c) = &s.comparison {
        let measure = |v: Option<f64>, f: fn(f64) -> String| v.map_or_else(|| UNDEFINED.into(), f);
        let _ = writeln!(
            out,
            "  FE vs closed form (tip_abs): correlation {}, max |diff| / peak {}, peak rel. error {}",
            measure(c.correlation, |x| format!("{x:.7}")),
            measure(c.max_abs_diff_over_peak, |x| format!("{x:.3e}")),
            measure(c.peak_rel_error, |x| format!("{x:+.3e}")),
        );
    }
    if !s.assumptions.is_empty() {
        let names: Vec<&str> = s.assumptions.iter().map(|a| a.field.as_str()).collect();
        let _ = writeln!(out, "  assumed (not in the paper): {}", names.join(", "));
    }
    out
}
