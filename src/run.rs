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
use crate::grid::TimeGrid;
use crate::model::{self, Model, KMH_TO_M_PER_S};
use crate::output::{ExcitationSummary, MethodSummary, Methods, ModeSummary, Summary, Table};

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
    speed: f64,
    duration: f64,
    input: RapierInput,
) -> Result<PiecewiseLinear, Error> {
    let mut config = CrossingConfig::defaults(model, speed);
    config.duration = duration + config.dt;
    let crossing = run_crossing(model, &config)?;
    Ok(match input {
        RapierInput::RoadEquivalent => crossing.front_road_equivalent_record(model),
        RapierInput::TyreForce => crossing.front_dynamic_record(),
    })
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
    /// Forward speed, m/s.
    pub speed: f64,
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

/// Checks the request's numbers against the rules (named by CLI option).
pub fn validate_request(request: &RunRequest) -> Result<(), InputError> {
    let src = crate::error::REQUEST;
    model::check_dt(src, "dt", request.dt)?;
    model::check_duration(src, "duration", request.duration)?;
    model::check_modes(src, "modes", request.modes)?;
    if !(request.speed.is_finite() && request.speed > 0.0) {
        return Err(InputError::invalid(
            src,
            "speed",
            request.speed / KMH_TO_M_PER_S,
            "speed must be a finite number > 0 km/h",
        ));
    }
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
    let max_elements = crate::fe::boom::MAX_ELEMENTS;
    if !(1..=max_elements).contains(&request.fe.elements) {
        return Err(InputError::invalid(
            src,
            "elements",
            request.fe.elements,
            format!("the number of elements must be between 1 and {max_elements}"),
        ));
    }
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
                "command line",
                "--excitation",
                "rapier-tyre-force",
                "with --coupling coupled this counts the booms' and m2's inertia twice: rapier's \
                 tyre force already accelerated them rigidly with the axle, and the coupled \
                 model adds them again as its own masses (use --excitation rapier, the \
                 road-equivalent force, or --coupling one-way)",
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
                    speed_kmh: Some(request.speed / KMH_TO_M_PER_S),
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
                speed_kmh: Some(request.speed / KMH_TO_M_PER_S),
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
    let (excitation, excitation_summary) = build_excitation(model, request)?;
    let parameters = CascadeParameters::from_model(model, request.modes)?;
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
        (Some(f), Method::Both) => Some(crate::metrics::agreement(&response.tip_abs, &f.tip_abs)),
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
    let r = &result.closed_form;
    let mut t = Table::new();
    t.push("t", r.time.clone());
    let input_name = if r.y1.is_some() { "force" } else { "accel" };
    t.push(input_name, r.input.clone());
    let mut push_method =
        |suffix: &str, y1: &Option<Vec<f64>>, y2: &[f64], rel: &[f64], abs: &[f64]| {
            if let Some(y1) = y1 {
                t.push(format!("y1{suffix}"), y1.clone());
            }
            t.push(format!("y2{suffix}"), y2.to_vec());
            t.push(format!("tip_rel{suffix}"), rel.to_vec());
            t.push(format!("tip_abs{suffix}"), abs.to_vec());
        };
    match (result.method, &result.fe) {
        (Method::Fe, Some(f)) => push_method("", &f.y1, &f.y2, &f.tip_rel, &f.tip_abs),
        (Method::Both, Some(f)) => {
            push_method("_closed_form", &r.y1, &r.y2, &r.tip_rel, &r.tip_abs);
            push_method("_fe", &f.y1, &f.y2, &f.tip_rel, &f.tip_abs);
        }
        _ => push_method("", &r.y1, &r.y2, &r.tip_rel, &r.tip_abs),
    }
    t
}
