//! The driven crossing: the sprayer at constant speed over the block, sampled every step into
//! the front- and rear-axle tyre force histories.
//!
//! The output force is the vertical component of the sum of an axle's two tyre forces (the
//! force the road pushes the axle up with); its dynamic part is that less the axle's static
//! load, the input the paper's eq. (1) takes as `F(t)`. The axle displacement is the mean hub
//! height above its static height. Sample `k` is the state at `t = k dt` and the tyre force
//! acting from it over the next step.

use super::contact::TyreModel;
use super::history::AxleHistory;
use super::summary::{AxleSummary, CrossingSummary};
use super::world::{ChassisWorld, WorldOptions};
use crate::error::{Error, InputError};
use crate::excitation::PiecewiseLinear;
use crate::grid::TimeGrid;
use crate::model::{self, ForwardSpeed, Model};

/// Default rapier step, s.
///
/// The fastest motion is the front axle's bounce on its tyres, `sqrt(k1 / m1)` = 34.9 rad/s
/// (5.56 Hz; the wheels are rigid on the axles, so there is no wheel-hop mode): 1 ms is 180
/// steps a period (symplectic Euler's phase error `(w dt)^2 / 24` ~ 5e-5). The climb over the
/// block's edge, the shortest contact feature, lasts `sqrt(R^2 - (R - h)^2) / v` = 0.13 s at
/// 8 km/h for R = 0.45 m: over a hundred steps. Halving it moves the peak force and impulse by
/// well under 1 % (tests/it/chassis/convergence.rs).
pub const DEFAULT_DT: f64 = 1e-3;

/// Memory of a crossing's histories per sample, bytes: the time and four histories per axle
/// (total, dynamic and longitudinal force, axle height), one `f64` each.
pub const CROSSING_BYTES_PER_SAMPLE: u64 = 9 * 8;

/// Time added after the rear wheels leave the block for the bounce to decay, s: about four
/// decay time constants `1 / (z1 w1)` = 0.36 s of the front axle.
pub const SETTLE_TIME: f64 = 1.5;

/// What to simulate. SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossingConfig {
    /// Forward speed, m/s.
    pub speed: ForwardSpeed,
    /// rapier step, s.
    pub dt: f64,
    /// Simulated duration, s.
    pub duration: f64,
    /// `false` runs on flat ground (no block).
    pub with_obstacle: bool,
    /// The tyre model (default: envelope contact, immediate damper).
    pub tyre: TyreModel,
}

impl CrossingConfig {
    /// The default step and a duration covering both axles' crossings and their decay.
    pub fn defaults(model: &Model, speed: ForwardSpeed) -> Self {
        Self {
            speed,
            dt: DEFAULT_DT,
            duration: default_duration(model, speed),
            with_obstacle: true,
            tyre: TyreModel::default(),
        }
    }

    /// Number of steps (the samples are `k dt`, k = 0..=steps).
    pub fn steps(&self) -> usize {
        TimeGrid::covering(self.dt, self.duration).steps
    }

    /// Checks the numbers (named by CLI option).
    pub fn validate(&self) -> Result<(), InputError> {
        super::world::validate_options(&self.world_options())?;
        model::check_duration(crate::error::REQUEST, "duration", self.duration)?;
        TimeGrid::check_samples(crate::error::REQUEST, "dt", self.dt, self.duration)?;
        let samples = (self.duration / self.dt).ceil() + 1.0;
        let needed = samples * CROSSING_BYTES_PER_SAMPLE as f64;
        if needed > crate::grid::MEMORY_BUDGET_BYTES as f64 {
            return Err(InputError::invalid(
                crate::error::REQUEST,
                "duration",
                self.duration,
                format!(
                    "duration / dt = {samples:.0} samples of {CROSSING_BYTES_PER_SAMPLE} bytes \
                     would need {:.0} MiB, above the {} MiB memory budget (at dt = {} s): use a \
                     larger dt or a shorter duration",
                    needed / 1048576.0,
                    crate::grid::MEMORY_BUDGET_BYTES >> 20,
                    self.dt
                ),
            ));
        }
        Ok(())
    }

    fn world_options(&self) -> WorldOptions {
        WorldOptions {
            speed: self.speed,
            dt: self.dt,
            with_obstacle: self.with_obstacle,
        }
    }
}

/// Fewest steps per period of an axle's bounce for it to count as resolved: the FE step
/// guard's rule ([`crate::fe::guards::MIN_STEPS_PER_PERIOD`]).
pub const MIN_STEPS_PER_BOUNCE: f64 = crate::fe::guards::MIN_STEPS_PER_PERIOD;

/// Fewest steps per period of an axle's bounce below which the explicit contact step cannot
/// follow it at all (it then launches the axle: 28 m at dt = 0.1 s).
pub const MIN_STABLE_STEPS_PER_BOUNCE: f64 = 2.0;

/// The guard on the rapier step against each axle's bounce on its tyres,
/// `f = sqrt(k / m) / (2 pi)` with the axle's static load as mass, and against the block
/// passing under the tyre (its length over the distance travelled per step, `v dt`): a
/// warning below `MIN_STEPS_PER_BOUNCE` steps a period (or a block), refused below
/// `MIN_STABLE_STEPS_PER_BOUNCE` (and a step longer than the duration is refused).
pub fn step_warnings(model: &Model, config: &CrossingConfig) -> Result<Vec<String>, InputError> {
    config.validate()?;
    let src = crate::error::REQUEST;
    crate::model::check_dt_within_duration(src, "dt", config.dt, config.duration)?;
    let layout = super::MassLayout::from_model(model)?;
    let g = crate::model::GRAVITY;
    let mut out = Vec::new();
    for (name, load, k) in [
        (
            "front axle",
            layout.front_static_load(),
            model.sprayer.tyre_stiffness,
        ),
        (
            "rear axle",
            layout.rear_static_load(),
            model.chassis.rear_tyre_stiffness,
        ),
    ] {
        let f = (k * g / load).sqrt() / (2.0 * std::f64::consts::PI);
        let what = format!("the {name}'s bounce on its tyres");
        out.extend(bounce_guard(&what, f, config.dt, config.dt)?);
    }
    if config.with_obstacle {
        // the block passing under the tyre at the forward speed: its length in steps
        out.extend(road_feature_guard(
            "the block's length",
            model.obstacle.length,
            config.speed,
            config.dt,
        )?);
    }
    Ok(out)
}

/// The guard on a bounce of frequency `f` (Hz; `what` names it) stepped at `step` (s): a
/// warning below [`MIN_STEPS_PER_BOUNCE`] steps a period, and the refusal below
/// [`MIN_STABLE_STEPS_PER_BOUNCE`], where the explicit contact step cannot follow it, naming
/// parameter `dt` with the value `dt` (the output step, of which `step` may be a substep).
pub fn bounce_guard(what: &str, f: f64, step: f64, dt: f64) -> Result<Option<String>, InputError> {
    let steps = 1.0 / (f * step);
    if steps < MIN_STABLE_STEPS_PER_BOUNCE {
        return Err(InputError::invalid(
            crate::error::REQUEST,
            "dt",
            dt,
            format!(
                "{steps:.2} steps per period of {what} ({f:.3} Hz), fewer than \
                 {MIN_STABLE_STEPS_PER_BOUNCE}: the contact cannot follow it (use a step of at \
                 most {:.3e} s)",
                1.0 / (MIN_STEPS_PER_BOUNCE * f)
            ),
        ));
    }
    Ok((steps < MIN_STEPS_PER_BOUNCE).then(|| {
        format!(
            "a step of {step} s gives {steps:.1} steps per period of {what} ({f:.3} Hz), fewer \
             than {MIN_STEPS_PER_BOUNCE}: the forces are poorly resolved"
        )
    }))
}

/// The guard on a road feature of `length` (m; `name` says what it is) passed at `speed`
/// with step `dt`: its steps, `length / (v dt)`, give a warning below
/// [`MIN_STEPS_PER_BOUNCE`] and the refusal (naming parameter `speed`) below
/// [`MIN_STABLE_STEPS_PER_BOUNCE`], where a tyre could pass over it between two steps.
pub fn road_feature_guard(
    name: &str,
    length: f64,
    speed: ForwardSpeed,
    dt: f64,
) -> Result<Option<String>, InputError> {
    let v = speed.m_per_s();
    let steps = length / (v * dt);
    if steps < MIN_STABLE_STEPS_PER_BOUNCE {
        return Err(InputError::invalid(
            crate::error::REQUEST,
            "speed",
            speed.km_h(),
            format!(
                "at {:.4} m per step the road's shortest feature, {name} ({length} m), gets \
                 {steps:.2} steps, fewer than {MIN_STABLE_STEPS_PER_BOUNCE}: the tyres would \
                 pass over it unseen (use a step of at most {:.3e} s, or a lower speed)",
                v * dt,
                length / (MIN_STEPS_PER_BOUNCE * v)
            ),
        ));
    }
    Ok((steps < MIN_STEPS_PER_BOUNCE).then(|| {
        format!(
            "at {:.4} m per step the road's shortest feature, {name} ({length} m), gets \
             {steps:.1} steps, fewer than {MIN_STEPS_PER_BOUNCE}: the tyre forces are poorly \
             resolved",
            v * dt
        )
    }))
}

/// Time for the rear wheels to clear the block plus [`SETTLE_TIME`], s.
pub fn default_duration(model: &Model, speed: ForwardSpeed) -> f64 {
    let r = model.chassis.wheel_radius;
    let h = model.obstacle.height.min(r);
    let climb = (r * r - (r - h) * (r - h)).sqrt();
    (model.chassis.wheelbase + 2.0 * climb + model.obstacle.length) / speed.m_per_s() + SETTLE_TIME
}

/// A crossing's histories and summary.
#[derive(Debug, Clone)]
pub struct Crossing {
    /// Sample times, s.
    pub time: Vec<f64>,
    /// Front axle.
    pub front: AxleHistory,
    /// Rear axle.
    pub rear: AxleHistory,
    /// Summary.
    pub summary: CrossingSummary,
}

impl Crossing {
    /// The front-axle dynamic tyre force as a record (`t, force`).
    pub fn front_dynamic_record(&self) -> PiecewiseLinear {
        PiecewiseLinear::new(self.time.clone(), self.front.force_dynamic.clone())
            .expect("sampled times increase and values are finite")
    }

    /// The road-equivalent front-axle force `F_eq = F_dyn + k1 y1 + c1 y1'` as a record.
    ///
    /// The cascade's axle stage is `m1 y1'' + c1 y1' + k1 y1 = F` (paper eq. 1-3): its `F`
    /// is the road's action *before* the tyre, `k1 r + c1 r'` for a road profile `r`, not the
    /// force through the tyre. The tyre force already is the axle's response, `F_dyn =
    /// m1 y1''` when the axle's motion is independent of the rear one (the chassis' pitch
    /// inertia makes it so), so the force that makes the cascade's `y1` equal rapier's axle
    /// motion is `F_dyn + k1 y1 + c1 y1'`, airborne phases included. `y1'` is the central
    /// difference of the sampled axle height (second order; one-sided at the ends).
    pub fn front_road_equivalent_record(&self, model: &Model) -> PiecewiseLinear {
        let (k1, c1) = (model.sprayer.tyre_stiffness, model.sprayer.tyre_damping);
        let (t, y) = (&self.time, &self.front.axle_y);
        let n = y.len();
        let rate = |k: usize| -> f64 {
            if n < 3 {
                0.0
            } else if k == 0 {
                (-3.0 * y[0] + 4.0 * y[1] - y[2]) / (t[2] - t[0])
            } else if k == n - 1 {
                (3.0 * y[n - 1] - 4.0 * y[n - 2] + y[n - 3]) / (t[n - 1] - t[n - 3])
            } else {
                (y[k + 1] - y[k - 1]) / (t[k + 1] - t[k - 1])
            }
        };
        let force = (0..n)
            .map(|k| self.front.force_dynamic[k] + k1 * y[k] + c1 * rate(k))
            .collect();
        PiecewiseLinear::new(t.clone(), force)
            .expect("sampled times increase and values are finite")
    }
}

/// Runs the crossing.
pub fn run_crossing(model: &Model, config: &CrossingConfig) -> Result<Crossing, Error> {
    config.validate()?;
    let mut world = ChassisWorld::with_tyre(model, &config.world_options(), config.tyre)?;
    let steps = config.steps();
    let layout = *world.layout();
    let mut time = Vec::with_capacity(steps + 1);
    let mut front = AxleHistory::new(layout.front_static_load(), steps + 1);
    let mut rear = AxleHistory::new(layout.rear_static_load(), steps + 1);
    for k in 0..=steps {
        let (yf, yr) = (
            world.front_axle_displacement(),
            world.rear_axle_displacement(),
        );
        let forces = if k < steps {
            world.step()?
        } else {
            world.axle_forces()?
        };
        time.push(crate::grid::sample_time(config.dt, k));
        front.push(forces.front, yf);
        rear.push(forces.rear, yr);
    }
    let summary = CrossingSummary {
        model: model.name.clone(),
        model_source: model.source.clone(),
        speed_kmh: config.speed.km_h(),
        dt_s: config.dt,
        duration_s: steps as f64 * config.dt,
        with_obstacle: config.with_obstacle,
        contact: config.tyre.contact.name().to_string(),
        radial_springs: match config.tyre.contact {
            super::TyreContact::RadialSprings(s) => Some(s.count),
            _ => None,
        },
        damper_onset: config.tyre.damper_onset.name().to_string(),
        wheel_radius_m: model.chassis.wheel_radius,
        obstacle_height_m: model.obstacle.height,
        obstacle_length_m: model.obstacle.length,
        geometric_contact_time_s: world.terrain().block.map(|b| {
            let r = model.chassis.wheel_radius;
            let climb = (r * r - (r - b.height).powi(2)).sqrt();
            (2.0 * climb + b.length) / config.speed.m_per_s()
        }),
        paper_pulse_duration_s: model.pulse_duration_at(config.speed),
        front: AxleSummary::from_history(&time, &front),
        rear: AxleSummary::from_history(&time, &rear),
        assumptions: model.assumptions.clone(),
    };
    Ok(Crossing {
        time,
        front,
        rear,
        summary,
    })
}
