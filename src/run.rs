//! One simulation run: a validated request in, responses and their summary out.
//!
//! This is what `boomdyn run` does, as a library call: choose the excitation (the paper's
//! pulse at a speed, a force record, the rapier crossing turned into a force record, or a
//! base-acceleration record), solve the closed-form cascade (and the FE model) on the output
//! grid, and summarise. The cascade is solved by its exact recursion
//! (the matrix exponential of one step), which equals the per-sample closed form to rounding
//! (`tests/it/closed_form/cascade_exact.rs`) at a fraction of its cost.

use std::path::PathBuf;

use crate::chassis::{run_crossing, CrossingConfig};
use crate::closed_form::{Cascade, CascadeParameters, CascadeResponse, PulseEvaluation};
use crate::error::{Error, InputError};
use crate::excitation::{Excitation, PiecewiseLinear, RectangularPulse};
use crate::fe::{FeRequest, FeResponse};
use crate::grid::{TimeGrid, MEMORY_BUDGET_BYTES};
use crate::model::{self, ForwardSpeed, Model};
use crate::output::{
    ExcitationSummary, MethodSummary, Methods, ModeSummary, RunColumns, Summary, Table, TableView,
};

/// The excitation a run asks for.
#[derive(Debug, Clone)]
pub enum ExcitationRequest {
    /// The paper's pulse at the run's speed; `force` (N) overrides the model's pulse table.
    Pulse {
        /// Explicit amplitude F0, N.
        force: Option<f64>,
    },
    /// The paper's eq. (6) reading: the pulse at the run's speed (the model's F0) plus the
    /// block's own displacement `Y0 = h` on the axle for `0 <= t < t0`
    /// ([`Cascade::block_displacement_response`]); closed form only.
    PaperY0,
    /// A front-axle force record (`t,force`).
    ForceRecord {
        /// Where it was read from.
        path: PathBuf,
        /// The record.
        record: PiecewiseLinear,
    },
    /// A front-axle force of the rapier chassis crossing the obstacle ([`crate::chassis`]) at
    /// the run's speed, over the run's duration, at the chassis' default step: the run turns
    /// the [`crate::chassis::Crossing`] into a force record ([`rapier_record`]).
    Rapier {
        /// Which force of the crossing drives the cascade.
        input: RapierInput,
    },
    /// A boom-root acceleration record (`t,accel`).
    BaseAcceleration {
        /// Where it was read from.
        path: PathBuf,
        /// The record.
        record: PiecewiseLinear,
    },
}

/// Which rapier force drives the cascade.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RapierInput {
    /// `F_dyn + k1 y1 + c1 y1'`: the cascade's axle then moves as rapier's does
    /// ([`crate::chassis::Crossing::front_road_equivalent_record`]).
    RoadEquivalent,
    /// The dynamic tyre force itself, as PHYSICS.md words it (it passes the tyre twice).
    TyreForce,
}

/// The force record of the rapier chassis crossing at `speed` (m/s) over `duration` (s, plus
/// one step so that the record covers the run's last sample), at the chassis' default step.
pub fn rapier_record(
    model: &Model,
    speed: ForwardSpeed,
    duration: f64,
    input: RapierInput,
) -> Result<PiecewiseLinear, Error> {
    let crossing = run_crossing(model, &rapier_config(model, speed, duration))?;
    Ok(match input {
        RapierInput::RoadEquivalent => crossing.front_road_equivalent_record(model),
        RapierInput::TyreForce => crossing.front_dynamic_record(),
    })
}

/// The crossing [`rapier_record`] runs: the chassis' defaults over `duration` plus one step.
fn rapier_config(model: &Model, speed: ForwardSpeed, duration: f64) -> CrossingConfig {
    let mut config = CrossingConfig::defaults(model, speed);
    config.duration = duration + config.dt;
    config
}

/// Which models a run solves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The closed-form cascade only (the default).
    #[default]
    ClosedForm,
    /// The FE model (the closed form is still computed: it drives the one-way FE model).
    Fe,
    /// Both, with their comparison.
    Both,
}

/// A validated run request. Speeds in m/s, times in s.
#[derive(Debug, Clone)]
pub struct RunRequest {
    /// Forward speed.
    pub speed: ForwardSpeed,
    /// Excitation.
    pub excitation: ExcitationRequest,
    /// Number of cantilever modes.
    pub modes: usize,
    /// Output step, s.
    pub dt: f64,
    /// Duration, s.
    pub duration: f64,
    /// Which models to solve.
    pub method: Method,
    /// The FE model's set-up (used with `Method::Fe` or `Both`).
    pub fe: FeRequest,
}

impl RunRequest {
    /// The model's defaults: its default speed, the pulse, its modes and time grid.
    pub fn defaults(model: &Model) -> Result<Self, InputError> {
        Ok(Self {
            speed: model.default_speed,
            excitation: ExcitationRequest::Pulse { force: None },
            modes: model.simulation.modes,
            dt: model.simulation.dt,
            duration: model.simulation.duration,
            method: Method::ClosedForm,
            fe: FeRequest::default(),
        })
    }

    /// Number of output steps (the grid is `k dt`, k = 0..=steps, covering the duration).
    pub fn steps(&self) -> usize {
        self.grid().steps
    }

    /// The output grid.
    pub fn grid(&self) -> TimeGrid {
        TimeGrid::covering(self.dt, self.duration)
    }
}

/// Memory of the closed-form response per output sample, bytes: time, input, y1, y2, tip_rel
/// and tip_abs, one `f64` each.
pub const CLOSED_FORM_BYTES_PER_SAMPLE: u64 = 6 * 8;

/// Memory of the FE response per output sample, bytes: its time, tip_abs, tip_rel, y1, y2 and
/// the watched degrees of freedom while stepping (three), one `f64` each.
pub const FE_BYTES_PER_SAMPLE: u64 = 8 * 8;

/// Extra memory per sample of `compare`: the measured record aligned onto the grid (time,
/// simulated, measured), bytes.
pub const COMPARE_BYTES_PER_SAMPLE: u64 = 3 * 8;

/// Checks that the request's histories (plus `extra_bytes_per_sample` of the caller's) fit in
/// [`MEMORY_BUDGET_BYTES`]; the error is the rule broken, with the memory needed.
pub fn check_memory(request: &RunRequest, extra_bytes_per_sample: u64) -> Result<(), String> {
    let samples = (request.duration / request.dt).ceil() + 1.0;
    let per_sample = CLOSED_FORM_BYTES_PER_SAMPLE
        + extra_bytes_per_sample
        + match request.method {
            Method::ClosedForm => 0,
            Method::Fe | Method::Both => FE_BYTES_PER_SAMPLE,
        };
    let mut needed = samples * per_sample as f64;
    if let ExcitationRequest::Rapier { .. } = request.excitation {
        // the crossing at its own step, and its force record (time, force)
        let crossing_samples = (request.duration / crate::chassis::DEFAULT_DT).ceil() + 2.0;
        needed += crossing_samples * (crate::chassis::CROSSING_BYTES_PER_SAMPLE + 16) as f64;
    }
    if needed.is_nan() || needed > MEMORY_BUDGET_BYTES as f64 {
        return Err(format!(
            "duration / dt = {samples:.0} samples of {per_sample} bytes would need {:.0} MiB, \
             above the {} MiB memory budget",
            needed / MIB,
            MEMORY_BUDGET_BYTES as f64 / MIB
        ));
    }
    Ok(())
}

const MIB: f64 = 1048576.0;

/// Checks the request's numbers against the rules (named by request parameter; the binary
/// maps them to its flags).
pub fn validate_request(request: &RunRequest) -> Result<(), InputError> {
    let src = crate::error::REQUEST;
    model::check_dt(src, "dt", request.dt)?;
    model::check_duration(src, "duration", request.duration)?;
    model::check_dt_within_duration(src, "dt", request.dt, request.duration)?;
    if let Err(rule) = check_memory(request, 0) {
        return Err(InputError::invalid(
            src,
            "duration",
            request.duration,
            format!(
                "{rule} (at dt = {} s): use a larger dt or a shorter duration",
                request.dt
            ),
        ));
    }
    if let ExcitationRequest::ForceRecord { path, record }
    | ExcitationRequest::BaseAcceleration { path, record } = &request.excitation
    {
        record
            .check_overlap(request.grid().end_time())
            .map_err(|e| {
                InputError::invalid(
                    path.display().to_string(),
                    "t",
                    record.start_time(),
                    e.to_string(),
                )
            })?;
    }
    if request.method != Method::ClosedForm && request.fe.coupling == crate::fe::Coupling::Coupled {
        if request.fe.solver == crate::fe::Solver::Modal {
            return Err(InputError::invalid(
                src,
                "solver",
                "modal",
                "modal superposition runs the one-way boom only (coupling one-way)",
            ));
        }
        if let ExcitationRequest::BaseAcceleration { .. } = request.excitation {
            return Err(InputError::invalid(
                src,
                "coupling",
                "coupled",
                "a base-motion record prescribes the root's motion: it drives the one-way \
                 model only (coupling one-way)",
            ));
        }
    }
    model::check_modes(src, "modes", request.modes)?;
    if let ExcitationRequest::Pulse { force: Some(f) } = request.excitation {
        if !f.is_finite() {
            return Err(InputError::invalid(
                src,
                "pulse_force",
                f,
                "must be a finite number of N",
            ));
        }
    }
    check_mass_bookkeeping(request)?;
    if matches!(request.excitation, ExcitationRequest::PaperY0)
        && request.method != Method::ClosedForm
    {
        return Err(InputError::invalid(
            src,
            "method",
            "fe",
            "the eq. (6) reading prescribes the axle's displacement step; the FE models are \
             driven by the axle force only (use the closed-form method)",
        ));
    }
    crate::fe::check_elements(src, "elements", request.fe.elements)?;
    if let crate::fe::Solver::Hht { alpha } = request.fe.solver {
        crate::fe::NewmarkParameters::hht(alpha)?;
    }
    if let crate::fe::DampingModel::Rayleigh {
        first_mode,
        second_mode,
    } = request.fe.damping
    {
        if first_mode == second_mode || first_mode == 0 || second_mode == 0 {
            return Err(InputError::invalid(
                src,
                "rayleigh_modes",
                format!("{first_mode},{second_mode}"),
                "two distinct mode indices >= 1",
            ));
        }
    }
    TimeGrid::check_samples(src, "dt", request.dt, request.duration)
}

/// Refuses the combinations that would count a mass twice (PHYSICS.md, mass bookkeeping).
///
/// The coupled FE model holds the axle (`m1 - m2 - 2 rho A L`), the boom frame and both booms
/// as separate, dynamically coupled masses, and takes a force on the axle. rapier's literal
/// dynamic tyre force (`--excitation rapier-tyre-force`) is the force that accelerated
/// rapier's rigid front-axle share m1, the booms and m2 riding on it rigidly: it already holds
/// their rigid inertia (and is a tyre force, which the coupled model's own tyre would pass a
/// second time). Driving the coupled model with it counts the booms' and m2's inertia twice.
/// The road-equivalent force `F_dyn + k1 y1 + c1 y1'` (`--excitation rapier`) is the road's
/// input through the tyre, `k1 u + c1 u'` in contact, free of any mass, and the paper's pulse
/// is an external force on a chain whose total mass is m1 after the fix: both are accepted.
pub fn check_mass_bookkeeping(request: &RunRequest) -> Result<(), InputError> {
    let fe_runs = matches!(request.method, Method::Fe | Method::Both);
    if fe_runs && request.fe.coupling == crate::fe::Coupling::Coupled {
        if let ExcitationRequest::Rapier {
            input: RapierInput::TyreForce,
            ..
        } = request.excitation
        {
            return Err(InputError::invalid(
                crate::error::REQUEST,
                "excitation",
                "rapier-tyre-force",
                "with parameter `coupling` coupled this counts the booms' and m2's inertia \
                 twice: rapier's tyre force already accelerated them rigidly with the axle, and \
                 the coupled model adds them again as its own masses (use parameter \
                 `excitation` rapier, the road-equivalent force, or parameter `coupling` \
                 one-way)",
            ));
        }
    }
    Ok(())
}

/// A run's responses and summary.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The closed-form response.
    pub closed_form: CascadeResponse,
    /// The FE response (`Method::Fe` or `Both`).
    pub fe: Option<FeResponse>,
    /// Which models the run solved.
    pub method: Method,
    /// The summary.
    pub summary: Summary,
    /// Warnings on the result (a coarse output step), for the user to read.
    pub warnings: Vec<String>,
}

/// Fewest output samples per period of a stage for its motion to count as resolved: the FE
/// step guard's rule ([`crate::fe::guards::MIN_STEPS_PER_PERIOD`]).
pub const MIN_SAMPLES_PER_PERIOD: f64 = crate::fe::guards::MIN_STEPS_PER_PERIOD;

/// Fewest output samples per period below which a stage cannot be represented at all
/// (Nyquist: two samples a period).
pub const NYQUIST_SAMPLES_PER_PERIOD: f64 = 2.0;

/// The closed form is exact at its samples, but a stage sampled fewer than
/// [`MIN_SAMPLES_PER_PERIOD`] times a period has its peaks missed: a warning for each such
/// stage (axle, suspension, every retained mode). The axle, the suspension and the first boom
/// mode carry the response: below [`NYQUIST_SAMPLES_PER_PERIOD`] for one of them the run is
/// refused.
pub fn sampling_warnings(
    parameters: &CascadeParameters,
    dt: f64,
) -> Result<Vec<String>, InputError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut stages = vec![
        (
            "front axle on its tyres".to_string(),
            (parameters.axle_stiffness / parameters.axle_mass).sqrt() / two_pi,
            true,
        ),
        (
            "boom root on its suspension".to_string(),
            (parameters.suspension_stiffness / parameters.root_mass).sqrt() / two_pi,
            true,
        ),
    ];
    for (i, m) in parameters.modes.iter().enumerate() {
        stages.push((format!("boom mode {}", m.index), m.frequency_hz(), i == 0));
    }
    let mut out = Vec::new();
    for (name, f, carries) in stages {
        let samples = 1.0 / (f * dt);
        if carries && samples < NYQUIST_SAMPLES_PER_PERIOD {
            return Err(InputError::invalid(
                crate::error::REQUEST,
                "dt",
                dt,
                format!(
                    "{samples:.2} samples per period of the {name} ({f:.3} Hz), fewer than \
                     {NYQUIST_SAMPLES_PER_PERIOD}: the output cannot represent it (at most \
                     {:.3e} s)",
                    1.0 / (NYQUIST_SAMPLES_PER_PERIOD * f)
                ),
            ));
        }
        if samples < MIN_SAMPLES_PER_PERIOD {
            out.push(format!(
                "dt = {dt} s gives {samples:.1} samples per period of the {name} ({f:.3} Hz), \
                 fewer than {MIN_SAMPLES_PER_PERIOD}: its peaks are missed"
            ));
        }
    }
    Ok(out)
}

/// The excitation and its summary entry for a request.
pub fn build_excitation(
    model: &Model,
    request: &RunRequest,
) -> Result<(Excitation, ExcitationSummary), Error> {
    Ok(match &request.excitation {
        ExcitationRequest::Pulse { .. } | ExcitationRequest::PaperY0 => {
            let amplitude = match request.excitation {
                ExcitationRequest::Pulse { force: Some(f) } => f,
                _ => model.pulse_force_at(request.speed)?,
            };
            let pulse = RectangularPulse {
                amplitude,
                duration: model.pulse_duration_at(request.speed),
            };
            (
                Excitation::Pulse(pulse),
                ExcitationSummary {
                    kind: match request.excitation {
                        ExcitationRequest::PaperY0 => "paper_y0".into(),
                        _ => "pulse".into(),
                    },
                    speed_kmh: Some(request.speed.km_h()),
                    pulse_force_n: Some(pulse.amplitude),
                    pulse_duration_s: Some(pulse.duration),
                    file: None,
                },
            )
        }
        ExcitationRequest::ForceRecord { path, record } => (
            Excitation::Force(record.clone()),
            record_summary("force_record", path),
        ),
        ExcitationRequest::Rapier { input } => (
            Excitation::Force(rapier_record(
                model,
                request.speed,
                request.duration,
                *input,
            )?),
            ExcitationSummary {
                kind: match input {
                    RapierInput::RoadEquivalent => "rapier".into(),
                    RapierInput::TyreForce => "rapier_tyre_force".into(),
                },
                speed_kmh: Some(request.speed.km_h()),
                pulse_force_n: None,
                pulse_duration_s: None,
                file: None,
            },
        ),
        ExcitationRequest::BaseAcceleration { path, record } => (
            Excitation::BaseAcceleration(record.clone()),
            record_summary("base_acceleration", path),
        ),
    })
}

fn record_summary(kind: &str, path: &std::path::Path) -> ExcitationSummary {
    ExcitationSummary {
        kind: kind.into(),
        speed_kmh: None,
        pulse_force_n: None,
        pulse_duration_s: None,
        file: Some(path.display().to_string()),
    }
}

/// Runs the closed-form cascade for a request.
pub fn run(model: &Model, request: &RunRequest) -> Result<RunResult, Error> {
    validate_request(request)?;
    // the crossing's own step guard first: its refusals stop the run before anything is built
    let crossing_warnings = match &request.excitation {
        ExcitationRequest::Rapier { .. } => crate::chassis::step_warnings(
            model,
            &rapier_config(model, request.speed, request.duration),
        )?,
        _ => Vec::new(),
    };
    let (excitation, excitation_summary) = build_excitation(model, request)?;
    let parameters = CascadeParameters::from_model(model, request.modes)?;
    let mut warnings = sampling_warnings(&parameters, request.dt)?;
    warnings.extend(crossing_warnings);
    let cascade = Cascade::new(parameters);
    let mut response = cascade.respond(
        &excitation,
        request.dt,
        request.steps(),
        PulseEvaluation::Recursion,
    )?;
    if let (ExcitationRequest::PaperY0, Excitation::Pulse(p)) = (&request.excitation, &excitation) {
        response.add(&cascade.block_displacement_response(
            model.obstacle.height,
            p.duration,
            request.dt,
            request.steps(),
        )?);
    }
    let closed_form = summarise(&response);
    let fe = match request.method {
        Method::ClosedForm => None,
        Method::Fe | Method::Both => Some(crate::fe::simulate::simulate(
            model,
            &request.fe,
            &excitation,
            &response,
            request.dt,
            request.steps(),
            request.modes,
        )?),
    };
    let comparison = match (&fe, request.method) {
        (Some(f), Method::Both) => Some(
            crate::metrics::response_agreement(&response.tip_abs, &f.tip_abs)
                .expect("the FE response is sampled on the closed form's grid"),
        ),
        _ => None,
    };
    let summary = Summary {
        model: model.name.clone(),
        model_source: model.source.clone(),
        excitation: excitation_summary,
        dt_s: request.dt,
        duration_s: request.steps() as f64 * request.dt,
        static_tip_sag_m: model.boom.static_tip_sag(),
        modes: cascade
            .parameters
            .modes
            .iter()
            .map(|m| ModeSummary {
                index: m.index,
                frequency_hz: m.frequency_hz(),
                damping_ratio: m.damping_ratio,
                participation: m.participation,
            })
            .collect(),
        methods: Methods {
            closed_form,
            fe: fe.as_ref().map(|f| {
                MethodSummary::from_histories(
                    &f.time,
                    &f.tip_abs,
                    &f.tip_rel,
                    f.y1.as_deref(),
                    &f.y2,
                )
            }),
        },
        fe: fe.as_ref().map(|f| f.report.clone()),
        comparison,
        assumptions: model.assumptions.clone(),
    };
    Ok(RunResult {
        closed_form: response,
        fe,
        method: request.method,
        summary,
        warnings,
    })
}

/// Metrics of a cascade response.
pub fn summarise(r: &CascadeResponse) -> MethodSummary {
    MethodSummary::from_histories(&r.time, &r.tip_abs, &r.tip_rel, r.y1.as_deref(), &r.y2)
}

/// The `timeseries.csv` table of a run: `t, force|accel, y1, y2, tip_rel, tip_abs` of the
/// method run; with `Method::Both`, each method's columns with its suffix (`y1_closed_form`,
/// ..., `tip_abs_fe`).
pub fn timeseries_table(result: &RunResult) -> Table {
    timeseries_view(result).to_table()
}

/// [`timeseries_table`] borrowed from the result, to write without copying (the columns
/// are laid out by [`crate::output::run_timeseries_view`]).
pub fn timeseries_view(result: &RunResult) -> TableView<'_> {
    let r = &result.closed_form;
    crate::output::run_timeseries_view(match (result.method, &result.fe) {
        (Method::Fe, Some(f)) => RunColumns::Fe(r, f),
        (Method::Both, Some(f)) => RunColumns::Both(r, f),
        _ => RunColumns::ClosedForm(r),
    })
}
