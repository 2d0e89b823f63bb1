//! The multibody drives behind the report's multibody and deposit sections: `boomdyn drive`'s
//! library path ([`crate::multibody::run_layout`]) on the model's block under one or both
//! tracks and on a class-D field, run once each (in parallel: the runs are independent, so
//! the results do not depend on the thread count) and shared by both sections.

use rayon::prelude::*;

use crate::error::Error;
use crate::model::{Model, KMH_TO_M_PER_S};
use crate::multibody::{
    build_road, run_layout, BlockSide, BoomCoupling, DriveOptions, DriveResult, Layout,
    TerrainChoice, ISO_FADE_IN_M,
};
use crate::terrain::Iso8608Class;

/// Clamped modes per boom of the report's drives (the modal fast path).
pub const BOOM_MODES: usize = 8;

/// Duration of a block drive, s (`boomdyn drive`'s default).
pub const BLOCK_DURATION_S: f64 = 5.0;

/// Road class of the field runs (a field track is around class D, PHYSICS.md).
pub const FIELD_CLASS: Iso8608Class = Iso8608Class::D;

/// Seed of the field profile.
pub const FIELD_SEED: u64 = 1;

/// Travel over which the field figures are taken, m, once both axles are on the full profile:
/// the same stretch of road at every speed (the generated profile's period is at least
/// 1000 m, so the road does not depend on the run's length).
pub const FIELD_WINDOW_M: f64 = 10.0;

/// Which road a report drive crosses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReportRoad {
    /// The model's block under one or both tracks.
    Block(BlockSide),
    /// The class-D field ([`FIELD_CLASS`], [`FIELD_SEED`]), tracks independent.
    Field,
}

/// One report drive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveCase {
    /// The road.
    pub road: ReportRoad,
    /// Forward speed, km/h.
    pub speed_kmh: f64,
    /// Whether the booms act back on the frame.
    pub coupling: BoomCoupling,
    /// Modes per boom; `None` = full FE.
    pub boom_modes: Option<usize>,
}

impl DriveCase {
    /// The block under `side`, two-way, modal booms.
    pub fn block(side: BlockSide, speed_kmh: f64) -> Self {
        Self {
            road: ReportRoad::Block(side),
            speed_kmh,
            coupling: BoomCoupling::TwoWay,
            boom_modes: Some(BOOM_MODES),
        }
    }

    /// The class-D field, two-way, modal booms.
    pub fn field(speed_kmh: f64) -> Self {
        Self {
            road: ReportRoad::Field,
            ..Self::block(BlockSide::Both, speed_kmh)
        }
    }

    /// The same case with the booms driven one way (no reaction on the frame).
    pub fn one_way(self) -> Self {
        Self {
            coupling: BoomCoupling::OneWay,
            ..self
        }
    }

    /// The same case with full FE booms.
    pub fn full_fe(self) -> Self {
        Self {
            boom_modes: None,
            ..self
        }
    }

    /// Forward speed, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_kmh * KMH_TO_M_PER_S
    }

    /// The drive options: `boomdyn drive`'s defaults but for speed, coupling, modes and
    /// duration.
    pub fn options(&self, model: &Model) -> DriveOptions {
        let mut o = DriveOptions::defaults();
        o.world.speed = super::cases::forward(self.speed_m_s()).expect("report speeds are > 0");
        o.world.coupling = self.coupling;
        o.layout.boom_modes = self.boom_modes;
        o.duration = match self.road {
            ReportRoad::Block(_) => BLOCK_DURATION_S,
            ReportRoad::Field => {
                let dt = o.world.dt;
                let end =
                    field_start_s(model, self.speed_m_s()) + FIELD_WINDOW_M / self.speed_m_s();
                (end / dt).ceil() * dt
            }
        };
        o
    }

    /// The terrain as `boomdyn drive` names it.
    pub fn terrain(&self) -> TerrainChoice {
        match self.road {
            ReportRoad::Block(side) => TerrainChoice::Block(side),
            ReportRoad::Field => TerrainChoice::Iso8608 {
                class: FIELD_CLASS,
                seed: FIELD_SEED,
                correlated: false,
            },
        }
    }

    /// The `boomdyn drive` command line that reproduces this case.
    pub fn command(&self, model: &Model) -> String {
        let o = self.options(model);
        let road = match self.road {
            ReportRoad::Block(side) => format!("--terrain block --block-side {side}"),
            ReportRoad::Field => format!(
                "--terrain iso8608 --iso-class {FIELD_CLASS:?} --seed {FIELD_SEED} --duration {}",
                o.duration
            ),
        };
        let coupling = match self.coupling {
            BoomCoupling::TwoWay => "",
            BoomCoupling::OneWay => " --coupling one-way",
        };
        let modes = self
            .boom_modes
            .map_or(String::new(), |m| format!(" --boom-modes {m}"));
        format!(
            "boomdyn drive --speed {} {road}{coupling}{modes}",
            self.speed_kmh
        )
    }
}

/// Time at which both axles are on the full field profile, s: the front axle leaves the
/// fade-in ([`ISO_FADE_IN_M`]) and the rear one follows a wheelbase later.
pub fn field_start_s(model: &Model, speed_m_s: f64) -> f64 {
    (ISO_FADE_IN_M + model.chassis.wheelbase) / speed_m_s
}

/// Runs one case through `boomdyn drive`'s library path.
pub fn run_case(model: &Model, case: &DriveCase) -> Result<DriveResult, Error> {
    let options = case.options(model);
    let layout = Layout::from_model(model, &options.layout)?;
    let (road, name) = build_road(model, &layout, &case.terrain(), &options)?;
    run_layout(model, &layout, road, &name, &options, &mut |_, _| {})
}

/// The drives run so far, shared by the report's sections.
#[derive(Debug, Default)]
pub struct Drives {
    runs: Vec<(DriveCase, DriveResult)>,
}

impl Drives {
    /// Runs those of `cases` not yet run (in parallel) and returns all of them, in order.
    pub fn fetch(
        &mut self,
        model: &Model,
        cases: &[DriveCase],
    ) -> Result<Vec<&DriveResult>, Error> {
        let mut missing: Vec<DriveCase> = Vec::new();
        for c in cases {
            if !self.runs.iter().any(|(r, _)| r == c) && !missing.contains(c) {
                missing.push(*c);
            }
        }
        let results = missing
            .par_iter()
            .map(|c| run_case(model, c))
            .collect::<Result<Vec<_>, _>>()?;
        self.runs.extend(missing.into_iter().zip(results));
        Ok(cases
            .iter()
            .map(|c| {
                &self
                    .runs
                    .iter()
                    .find(|(r, _)| r == c)
                    .expect("every case was run above")
                    .1
            })
            .collect())
    }
}

/// Root mean square of `values` over the samples with `t >= from_s`.
pub fn rms_from(t: &[f64], values: impl Iterator<Item = f64>, from_s: f64) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for (ti, v) in t.iter().zip(values) {
        if *ti >= from_s {
            sum += v * v;
            n += 1;
        }
    }
    (sum / n as f64).sqrt()
}

/// Largest absolute value.
pub fn peak_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, |m, v| m.max(v.abs()))
}

/// A relative change `x` (e.g. 0.12 for +12 %) over several cases as prose: "raises ... by
/// 3.1 to 12.0 %" when every change is positive, "lowers" when every one is negative,
/// "changes ... by -2.0 to +5.0 %" otherwise. Returns (verb, range).
pub fn change_phrase(changes: &[f64]) -> (&'static str, String) {
    let lo = changes.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = changes.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if lo > 0.0 {
        (
            "raises",
            format!("{:.1} to {:.1} %", 100.0 * lo, 100.0 * hi),
        )
    } else if hi < 0.0 {
        (
            "lowers",
            format!("{:.1} to {:.1} %", -100.0 * hi, -100.0 * lo),
        )
    } else {
        (
            "changes",
            format!("{:+.1} to {:+.1} %", 100.0 * lo, 100.0 * hi),
        )
    }
}
