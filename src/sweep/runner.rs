//! Runs a sweep's cases in parallel (rayon), one summary row per case.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use super::spec::{Case, SweepSpec};
use crate::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use crate::error::{Error, NumericalError};
use crate::excitation::{Excitation, RectangularPulse};
use crate::model::KMH_TO_M_PER_S;
use crate::output::{MethodSummary, Table};

/// How each case is solved.
#[derive(Debug, Clone, Copy)]
pub struct SweepSettings {
    /// Cantilever modes.
    pub modes: usize,
    /// Output step, s.
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Worker threads (0: rayon's default, one per core).
    pub threads: usize,
    /// Show a progress bar (only drawn on a terminal).
    pub progress: bool,
}

/// One case's result.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// Its metrics.
    pub summary: MethodSummary,
}

/// Solves one case by the closed form (structured exact stepper when the pulse edges lie on
/// the grid, the general exact recursion otherwise).
pub fn solve_case(case: &Case, s: &SweepSettings) -> Result<MethodSummary, NumericalError> {
    let cascade = Cascade::new(CascadeParameters::from_model(&case.model, s.modes)?);
    let pulse = RectangularPulse {
        amplitude: case.pulse_force,
        duration: case.model.pulse_duration_at(case.speed),
    };
    let r = match cascade.pulse_response_on_grid(&pulse, s.dt, s.steps)? {
        Some(r) => r,
        None => cascade.respond(
            &Excitation::Pulse(pulse),
            s.dt,
            s.steps,
            PulseEvaluation::Recursion,
        )?,
    };
    Ok(crate::run::summarise(&r))
}

/// Runs every case; results in case order.
pub fn run_sweep(spec: &SweepSpec, s: &SweepSettings) -> Result<Vec<CaseResult>, Error> {
    let bar = if s.progress && std::io::stderr().is_terminal() {
        let b = ProgressBar::new(spec.cases.len() as u64);
        b.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {per_sec}, eta {eta}")
                .expect("valid template"),
        );
        b
    } else {
        ProgressBar::hidden()
    };
    let work = || {
        spec.cases
            .par_iter()
            .map(|case| {
                let r = solve_case(case, s).map(|summary| CaseResult {
                    case: case.clone(),
                    summary,
                });
                bar.inc(1);
                r
            })
            .collect::<Result<Vec<_>, _>>()
    };
    let results = if s.threads > 0 {
        rayon::ThreadPoolBuilder::new()
            .num_threads(s.threads)
            .build()
            .map_err(|e| NumericalError::NoConvergence {
                what: "thread pool".into(),
                detail: e.to_string(),
            })?
            .install(work)
    } else {
        work()
    }?;
    bar.finish_and_clear();
    Ok(results)
}

/// The sweep's CSV: one row per case, parameters then metrics, SI (speed in km/h).
pub fn sweep_table(results: &[CaseResult]) -> Table {
    let mut t = Table::new();
    let col = |f: &dyn Fn(&CaseResult) -> f64| results.iter().map(f).collect::<Vec<f64>>();
    t.push("case", col(&|r| r.case.index as f64));
    t.push_text(
        "section",
        results.iter().map(|r| r.case.section.clone()).collect(),
    );
    t.push("speed_kmh", col(&|r| r.case.speed / KMH_TO_M_PER_S));
    t.push("pulse_force_n", col(&|r| r.case.pulse_force));
    t.push("length_m", col(&|r| r.case.model.boom.length));
    t.push("area_m2", col(&|r| r.case.model.boom.section.area));
    t.push(
        "second_moment_of_area_m4",
        col(&|r| r.case.model.boom.section.second_moment_of_area),
    );
    t.push(
        "fixed_end_mass_kg",
        col(&|r| r.case.model.suspension.fixed_end_mass),
    );
    t.push(
        "suspension_stiffness_n_per_m",
        col(&|r| r.case.model.suspension.stiffness),
    );
    t.push(
        "suspension_damping_n_s_per_m",
        col(&|r| r.case.model.suspension.damping),
    );
    t.push("tip_abs_max_m", col(&|r| r.summary.tip_abs.max));
    t.push("tip_abs_t_max_s", col(&|r| r.summary.tip_abs.t_max));
    t.push("tip_abs_min_m", col(&|r| r.summary.tip_abs.min));
    t.push("tip_abs_t_min_s", col(&|r| r.summary.tip_abs.t_min));
    t.push("tip_rel_max_m", col(&|r| r.summary.tip_rel.max));
    t.push("tip_rel_min_m", col(&|r| r.summary.tip_rel.min));
    t.push_optional(
        "period_s",
        results.iter().map(|r| r.summary.period_s).collect(),
    );
    t.push_optional(
        "settling_time_s",
        results.iter().map(|r| r.summary.settling_time_s).collect(),
    );
    t
}
