//! A drive over a road: the multibody world stepped from static equilibrium, sampled every
//! step, with the summary of issue 13 (tips, roll, wheels, layout) and the nozzle heights of
//! the drive contract.

use serde::Serialize;

use super::layout::{Layout, LayoutOptions, WHEEL_NAMES};
use super::road::{BlockRoad, BlockSide, ContactModel, RoadProfile};
use super::world::{AxisSampler, BoomCoupling, DriveWorld, Sample, WorldOptions};
use crate::error::{Error, InputError};
use crate::model::Model;

/// Distance from the front axle at t = 0 to the block's leading face, m: the sprayer stands
/// visibly at rest before the first contact.
pub const BLOCK_LEADING_EDGE_M: f64 = 0.5;

/// Nozzle spacing along the boom when none is given, m (the deposit's default).
pub const DEFAULT_NOZZLE_SPACING_M: f64 = 0.5;

/// Most nozzle displacements a drive keeps, `(steps + 1) x nozzles` (8 bytes each: 480 MB;
/// the default 25 nozzles at the longest drive, [`MAX_DRIVE_STEPS`], fit).
pub const MAX_NOZZLE_VALUES: usize = 60_000_000;

/// Most steps a drive may take (each keeps one sample and one nozzle row in memory).
pub const MAX_DRIVE_STEPS: usize = 2_000_000;

/// Modes per boom of the modal fast path when none is given.
pub const DEFAULT_BOOM_MODES: usize = 8;

/// What a drive simulates.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveOptions {
    /// Layout choices (elements, modes, roll lock).
    pub layout: LayoutOptions,
    /// Integration and excitation.
    pub world: WorldOptions,
    /// Duration, s.
    pub duration: f64,
    /// rapier and boom steps per output step (`world.dt` is the output step).
    pub substeps: usize,
    /// Nozzle spacing along the booms, m: nozzles at the integer multiples of it across the
    /// spray width (the deposit contract).
    pub nozzle_spacing_m: f64,
}

impl DriveOptions {
    /// Issue 13's defaults: 4 km/h, envelope contact, two-way, 40 elements (full FE), dt 1 ms,
    /// 5 s, roll on its spring.
    pub fn defaults() -> Self {
        Self {
            layout: LayoutOptions::default(),
            world: WorldOptions {
                speed: crate::model::ForwardSpeed::from_km_h("drive defaults", "speed", 4.0)
                    .expect("4 km/h is a valid speed"),
                dt: 1e-3,
                contact: ContactModel::Envelope,
                coupling: BoomCoupling::TwoWay,
                initial_heave_velocity: 0.0,
                dampers_off: false,
            },
            duration: 5.0,
            substeps: 1,
            nozzle_spacing_m: DEFAULT_NOZZLE_SPACING_M,
        }
    }

    /// Output steps after t = 0: `round(duration / dt)`.
    pub fn output_steps(&self) -> usize {
        (self.duration / self.world.dt).round() as usize
    }

    /// Checks the numbers (named by request parameter; the speed is valid by its type).
    pub fn validate(&self) -> Result<(), InputError> {
        let src = crate::error::REQUEST;
        crate::model::check_dt(src, "dt", self.world.dt)?;
        crate::model::check_duration(src, "duration", self.duration)?;
        if self.substeps < 1 {
            return Err(InputError::invalid(
                src,
                "substeps",
                self.substeps,
                "must be >= 1",
            ));
        }
        if !(self.nozzle_spacing_m.is_finite() && self.nozzle_spacing_m > 0.0) {
            return Err(InputError::invalid(
                src,
                "nozzle_spacing",
                self.nozzle_spacing_m,
                "the nozzle spacing must be a finite number > 0 m",
            ));
        }
        if self.duration / self.world.dt > MAX_DRIVE_STEPS as f64 {
            return Err(InputError::invalid(
                src,
                "duration",
                self.duration,
                format!("duration / dt must not exceed {} steps", MAX_DRIVE_STEPS),
            ));
        }
        Ok(())
    }
}

/// The paper's block (model file `[obstacle]`) under `side`, validated against the wheel.
pub fn block_road(
    model: &Model,
    layout: &Layout,
    side: BlockSide,
) -> Result<BlockRoad, InputError> {
    let h = model.obstacle.height;
    let front = &layout.wheels[0];
    let clearance = front.hub_m[2];
    if h >= clearance {
        return Err(InputError::invalid(
            &model.source,
            "obstacle.height_m",
            h,
            format!(
                "the block must be lower than the hub at rest ({clearance:.4} m: wheel radius less \
                 the static tyre deflection), or the wheel cannot climb it"
            ),
        ));
    }
    Ok(BlockRoad {
        leading_edge: BLOCK_LEADING_EDGE_M,
        length: model.obstacle.length,
        height: h,
        side,
    })
}

/// Extremes of one series.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extremes {
    /// Largest value.
    pub max: f64,
    /// Smallest value.
    pub min: f64,
    /// Time of the largest, s.
    pub t_max: f64,
    /// Time of the smallest, s.
    pub t_min: f64,
}

impl Extremes {
    fn of(t: &[f64], v: impl Iterator<Item = f64>) -> Self {
        let mut e = Extremes {
            max: f64::NEG_INFINITY,
            min: f64::INFINITY,
            t_max: 0.0,
            t_min: 0.0,
        };
        for (ti, vi) in t.iter().zip(v) {
            if vi > e.max {
                e.max = vi;
                e.t_max = *ti;
            }
            if vi < e.min {
                e.min = vi;
                e.t_min = *ti;
            }
        }
        e
    }
}

/// `tips.left`, `tips.right`.
#[derive(Debug, Clone, Serialize)]
pub struct Tips {
    /// Left tip (absolute).
    pub left: Extremes,
    /// Right tip (absolute).
    pub right: Extremes,
}

/// `roll`.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RollRange {
    /// Largest chassis roll, rad.
    pub max: f64,
    /// Smallest chassis roll, rad.
    pub min: f64,
}

/// One wheel's summary.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct WheelSummary {
    /// Static load, N.
    pub static_load_n: f64,
    /// Peak tyre force, N.
    pub peak_force_n: f64,
    /// Total time without road contact (force zero), s.
    pub airborne_s: f64,
    /// First time the force fell to zero, s (`null` if never).
    pub first_lift_off_s: Option<f64>,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct DriveSummary {
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// Step, s.
    pub dt_s: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Tyre contact (`point` or `envelope`).
    pub contact: String,
    /// Boom coupling (`two-way` or `one-way`).
    pub coupling: String,
    /// Road description.
    pub terrain: String,
    /// Absolute tips.
    pub tips: Tips,
    /// Chassis roll.
    pub roll: RollRange,
    /// Per wheel, by name.
    pub wheels: std::collections::BTreeMap<String, WheelSummary>,
    /// The resolved model.
    pub layout: Layout,
    /// Values of the `[multibody]` section that are assumed or defaulted.
    pub assumptions: Vec<crate::model::Assumption>,
}

/// The result of a drive.
#[derive(Debug, Clone)]
pub struct DriveResult {
    /// One sample per step, the first at t = 0.
    pub samples: Vec<Sample>,
    /// Nozzle positions, m (increasing y).
    pub nozzle_y: Vec<f64>,
    /// Nozzle displacements, `nozzles[step][k]`, m.
    pub nozzles: Vec<Vec<f64>>,
    /// The summary.
    pub summary: DriveSummary,
}

/// Nozzle positions: integer multiples of `options.nozzle_spacing_m` within the reach, the
/// root offset plus the boom length; refused when the drive's nozzle record,
/// `(steps + 1) x nozzles`, would pass [`MAX_NOZZLE_VALUES`].
pub fn nozzle_positions(layout: &Layout, options: &DriveOptions) -> Result<Vec<f64>, InputError> {
    let spacing = options.nozzle_spacing_m;
    let reach = layout.booms.root_offset_m + layout.booms.length_m;
    let half = (reach / spacing + 1e-9).floor();
    let count = 2.0 * half + 1.0;
    let steps = options.output_steps();
    if count * (steps as f64 + 1.0) > MAX_NOZZLE_VALUES as f64 {
        return Err(InputError::invalid(
            crate::error::REQUEST,
            "nozzle_spacing",
            spacing,
            format!(
                "{} nozzles over {} steps would keep more than {MAX_NOZZLE_VALUES} nozzle \
                 displacements ({} MB): use a wider spacing, a coarser parameter `dt` or a \
                 shorter parameter `duration`",
                count,
                steps,
                MAX_NOZZLE_VALUES * 8 / 1_000_000
            ),
        ));
    }
    let n = half as i64;
    Ok((-n..=n).map(|k| k as f64 * spacing).collect())
}

/// Runs a drive of `model` over `road` (`terrain` names it in the summary).
pub fn run_drive(
    model: &Model,
    road: Box<dyn RoadProfile>,
    terrain: &str,
    options: &DriveOptions,
    mut progress: impl FnMut(usize, usize),
) -> Result<DriveResult, Error> {
    options.validate()?;
    let layout = Layout::from_model(model, &options.layout)?;
    run_layout(model, &layout, road, terrain, options, &mut progress)
}

/// As [`run_drive`] with the layout resolved.
pub fn run_layout(
    model: &Model,
    layout: &Layout,
    road: Box<dyn RoadProfile>,
    terrain: &str,
    options: &DriveOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<DriveResult, Error> {
    options.validate()?;
    let mut inner = options.world;
    inner.dt = options.world.dt / options.substeps as f64;
    let mut world = DriveWorld::new(layout, road, &inner)?;
    let steps = options.output_steps();
    let nozzle_y = nozzle_positions(layout, options)?;
    let mut samples = Vec::with_capacity(steps + 1);
    let mut nozzles = Vec::with_capacity(steps + 1);
    let sampler = AxisSampler::new(&world, &nozzle_y);
    let nozzle_row = |w: &DriveWorld| sampler.displacements(w);
    samples.push(world.sample());
    nozzles.push(nozzle_row(&world));
    for k in 0..steps {
        let mut sample = world.step()?;
        for _ in 1..options.substeps {
            sample = world.step()?;
        }
        samples.push(sample);
        nozzles.push(nozzle_row(&world));
        if k % 256 == 0 {
            progress(k, steps);
        }
    }
    progress(steps, steps);
    Ok(summarize(
        model, layout, terrain, options, samples, nozzle_y, nozzles,
    ))
}

/// The summary of sampled histories (any solver).
pub fn summarize(
    model: &Model,
    layout: &Layout,
    terrain: &str,
    options: &DriveOptions,
    samples: Vec<Sample>,
    nozzle_y: Vec<f64>,
    nozzles: Vec<Vec<f64>>,
) -> DriveResult {
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let tips = Tips {
        left: Extremes::of(&t, samples.iter().map(|s| s.tip_abs[0])),
        right: Extremes::of(&t, samples.iter().map(|s| s.tip_abs[1])),
    };
    let roll = Extremes::of(&t, samples.iter().map(|s| s.roll));
    let dt = options.world.dt;
    let wheels = WHEEL_NAMES
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let f = samples.iter().map(|s| s.wheel_force[i]);
            let peak = f.clone().fold(f64::NEG_INFINITY, f64::max);
            let airborne = samples.iter().filter(|s| s.wheel_force[i] <= 0.0).count() as f64 * dt;
            let first = samples
                .iter()
                .find(|s| s.wheel_force[i] <= 0.0)
                .map(|s| s.t);
            (
                name.to_string(),
                WheelSummary {
                    static_load_n: layout.wheels[i].static_load_n,
                    peak_force_n: peak,
                    airborne_s: airborne,
                    first_lift_off_s: first,
                },
            )
        })
        .collect();
    let summary = DriveSummary {
        speed_m_s: options.world.speed.m_per_s(),
        dt_s: dt,
        duration_s: options.duration,
        contact: match options.world.contact {
            ContactModel::Point => "point",
            ContactModel::Envelope => "envelope",
        }
        .into(),
        coupling: match options.world.coupling {
            BoomCoupling::TwoWay => "two-way",
            BoomCoupling::OneWay => "one-way",
        }
        .into(),
        terrain: terrain.into(),
        tips,
        roll: RollRange {
            max: roll.max,
            min: roll.min,
        },
        wheels,
        layout: layout.clone(),
        assumptions: model.multibody.assumptions.clone(),
    };
    DriveResult {
        samples,
        nozzle_y,
        nozzles,
        summary,
    }
}

/// Which model steps a drive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriveSolver {
    /// The nonlinear flexible multibody model on rapier ([`run_layout`]).
    Rapier,
    /// Its exact linearisation about static equilibrium, point contact ([`run_linear`],
    /// breakpoints at the block's edges).
    Linear,
}

/// The whole drive of `boomdyn drive`: the layout of `model`, the road of `terrain`, solved by
/// `solver`; `progress(k, n)` after each output step of the rapier model.
pub fn run_terrain(
    model: &Model,
    terrain: &TerrainChoice,
    options: &DriveOptions,
    solver: DriveSolver,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<DriveResult, Error> {
    // before the layout and the road, so a bad step is named before either is built
    options.validate()?;
    let layout = Layout::from_model(model, &options.layout)?;
    if solver == DriveSolver::Rapier {
        // the refusals; the warnings are `drive_warnings`'
        step_guard(model, &layout, terrain, options)?;
    }
    let (road, name) = build_road(model, &layout, terrain, options)?;
    match solver {
        DriveSolver::Rapier => run_layout(model, &layout, road, &name, options, progress),
        DriveSolver::Linear => {
            let edges = match terrain {
                TerrainChoice::Block(_) => {
                    // the block's edges along x are the same under either track
                    let b = block_road(model, &layout, BlockSide::Both)?;
                    vec![b.leading_edge, b.leading_edge + b.length]
                }
                _ => Vec::new(),
            };
            run_linear(model, &layout, road.as_ref(), &edges, &name, options)
        }
    }
}

/// The step guard's warnings for the drive [`run_terrain`] would run
/// ([`super::guards::step_warnings`]: too few steps per tyre or suspension bounce, per boom
/// mode or per road feature), or its refusal. The linear reference needs none: it is exact
/// for a road linear between its samples, with breakpoints at the block's edges.
pub fn drive_warnings(
    model: &Model,
    terrain: &TerrainChoice,
    options: &DriveOptions,
    solver: DriveSolver,
) -> Result<Vec<String>, Error> {
    options.validate()?;
    if solver == DriveSolver::Linear {
        return Ok(Vec::new());
    }
    let layout = Layout::from_model(model, &options.layout)?;
    Ok(step_guard(model, &layout, terrain, options)?)
}

/// The step guard ([`super::guards::step_warnings`]) of a drive of `layout` over `terrain`:
/// its warnings, or its refusal. The road's shortest feature is the block's length or the
/// ISO 8608 profile's shortest wavelength; a measured file is not checked.
pub fn step_guard(
    model: &Model,
    layout: &Layout,
    terrain: &TerrainChoice,
    options: &DriveOptions,
) -> Result<Vec<String>, InputError> {
    let feature = match terrain {
        TerrainChoice::Block(_) => Some(("the block's length", model.obstacle.length)),
        TerrainChoice::Iso8608 { .. } => Some((
            "the ISO 8608 profile's shortest wavelength",
            1.0 / crate::terrain::N_MAX_CYCLES_PER_M,
        )),
        TerrainChoice::File(_) => None,
    };
    let grid = super::guards::GuardedSteps {
        dt_s: options.world.dt,
        substeps: options.substeps,
        duration_s: options.duration,
        speed: options.world.speed,
    };
    super::guards::step_warnings(layout, grid, feature)
}

/// The linear reference (`super::linear`) on the same grid: point contact only; the nozzle
/// heights are its outputs at the nozzles (rigid frame motion plus the Hermite deflection).
pub fn run_linear(
    model: &Model,
    layout: &Layout,
    road: &dyn RoadProfile,
    breakpoints_x: &[f64],
    terrain: &str,
    options: &DriveOptions,
) -> Result<DriveResult, Error> {
    options.validate()?;
    if options.world.contact != ContactModel::Point {
        return Err(InputError::invalid(
            crate::error::REQUEST,
            "contact",
            "envelope",
            "the linear reference is the point-contact linearisation: use parameter `contact` \
             point",
        )
        .into());
    }
    let steps = options.output_steps();
    let lin = super::linear::LinearModel::from_layout(layout)?;
    let nozzle_y = nozzle_positions(layout, options)?;
    let (samples, nozzles) = lin.respond_with_axis(
        road,
        options.world.speed.m_per_s(),
        options.world.dt,
        steps,
        breakpoints_x,
        &nozzle_y,
    )?;
    let mut options = options.clone();
    options.world.coupling = BoomCoupling::TwoWay;
    Ok(summarize(
        model, layout, terrain, &options, samples, nozzle_y, nozzles,
    ))
}

/// Which road a drive crosses.
#[derive(Debug, Clone, PartialEq)]
pub enum TerrainChoice {
    /// The model's block (`[obstacle]`) under one or both tracks.
    Block(BlockSide),
    /// An ISO 8608 random profile.
    Iso8608 {
        /// Class letter A..H.
        class: crate::terrain::Iso8608Class,
        /// Seed.
        seed: u64,
        /// Right track equal to the left.
        correlated: bool,
    },
    /// A CSV `x_m,left_m,right_m`.
    File(std::path::PathBuf),
}

/// Length over which a generated profile fades in from flat ground, m (the drive starts at
/// static equilibrium on flat ground).
pub const ISO_FADE_IN_M: f64 = 5.0;

/// The road of `choice` and its description.
pub fn build_road(
    model: &Model,
    layout: &Layout,
    choice: &TerrainChoice,
    options: &DriveOptions,
) -> Result<(Box<dyn RoadProfile>, String), InputError> {
    Ok(match choice {
        TerrainChoice::Block(side) => (
            Box::new(block_road(model, layout, *side)?),
            format!(
                "block {} x {} m under {side}",
                model.obstacle.height, model.obstacle.length
            ),
        ),
        TerrainChoice::Iso8608 {
            class,
            seed,
            correlated,
        } => {
            let profile = crate::terrain::Iso8608Profile {
                class: *class,
                seed: *seed,
                correlated: *correlated,
                length_m: options.world.speed.m_per_s() * options.duration + 2.0 * ISO_FADE_IN_M,
            };
            (
                Box::new(crate::terrain::Road::iso8608(&profile, ISO_FADE_IN_M)?),
                format!(
                    "ISO 8608 class {class:?}, seed {seed}{}",
                    if *correlated { ", correlated" } else { "" }
                ),
            )
        }
        TerrainChoice::File(path) => (
            Box::new(crate::terrain::Road::Sampled(
                crate::terrain::read_profile_csv(path)?,
            )),
            format!("file {}", path.display()),
        ),
    })
}
