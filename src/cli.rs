//! Command-line arguments (clap), turned once into validated library requests.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use boomdyn::chassis::CrossingConfig;
use boomdyn::excitation::PiecewiseLinear;
use boomdyn::model::{Model, KMH_TO_M_PER_S};
use boomdyn::run::{ExcitationRequest, RunRequest};
use boomdyn::InputError;

/// Dynamics of a boom sprayer crossing an obstacle: boom tip motion from the seed paper's
/// closed-form cascade (Yan et al. 2021).
#[derive(Debug, Parser)]
#[command(name = "boomdyn", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Drive the sprayer over the obstacle and report the boom tip's motion.
    Run(RunArgs),
    /// Drive the rigid-body (rapier) sprayer over the obstacle and report the axle forces.
    Obstacle(ObstacleArgs),
}

/// What drives `boomdyn run` when no record is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ExcitationKind {
    /// The paper's rectangular pulse (F0 from the model's table, t0 = length / speed).
    Pulse,
    /// The front-axle dynamic tyre force of the rapier chassis crossing the obstacle.
    Rapier,
}

/// Output format of the summary on stdout.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Short human summary.
    Text,
    /// The summary as JSON (same content as summary.json).
    Json,
}

/// `boomdyn run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Forward speed, km/h; default: the model's default speed.
    #[arg(long, value_name = "KMH")]
    pub speed: Option<f64>,
    /// Pulse amplitude F0, N; default: the model's pulse table at the speed.
    #[arg(long, value_name = "N", conflicts_with_all = ["force", "base_motion"])]
    pub pulse_force: Option<f64>,
    /// Front-axle force record instead of the pulse: CSV `t,force` (s, N), linear between
    /// samples.
    #[arg(long, value_name = "FILE", conflicts_with = "base_motion")]
    pub force: Option<PathBuf>,
    /// Boom-root acceleration record driving the boom alone: CSV `t,accel` (s, m/s^2).
    #[arg(long, value_name = "FILE")]
    pub base_motion: Option<PathBuf>,
    /// Force on the front axle when no record is given: the paper's pulse, or the rapier
    /// chassis' front-axle tyre force at the run's speed.
    #[arg(long, value_enum, default_value_t = ExcitationKind::Pulse,
          conflicts_with_all = ["force", "base_motion", "pulse_force"])]
    pub excitation: ExcitationKind,
    /// Number of cantilever modes kept; default: the model's (1, as the paper).
    #[arg(long, value_name = "N")]
    pub modes: Option<usize>,
    /// Output time step, s; default: the model's (0.001).
    #[arg(long, value_name = "S")]
    pub dt: Option<f64>,
    /// Simulated duration, s; default: the model's (5).
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Folder for timeseries.csv and summary.json (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Summary format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

impl RunArgs {
    /// The validated run request, with the model's defaults where an option is absent.
    pub fn request(&self, model: &Model) -> Result<RunRequest, InputError> {
        let mut r = RunRequest::defaults(model)?;
        if let Some(v) = self.speed {
            r.speed = v * KMH_TO_M_PER_S;
        }
        if let Some(n) = self.modes {
            r.modes = n;
        }
        if let Some(dt) = self.dt {
            r.dt = dt;
        }
        if let Some(d) = self.duration {
            r.duration = d;
        }
        r.excitation = if let Some(path) = &self.force {
            ExcitationRequest::ForceRecord {
                record: PiecewiseLinear::read_csv(path, "force")?,
                path: path.clone(),
            }
        } else if let Some(path) = &self.base_motion {
            ExcitationRequest::BaseAcceleration {
                record: PiecewiseLinear::read_csv(path, "accel")?,
                path: path.clone(),
            }
        } else {
            ExcitationRequest::Pulse {
                force: self.pulse_force,
            }
        };
        boomdyn::run::validate_request(&r)?;
        Ok(r)
    }
}

/// `boomdyn obstacle`.
#[derive(Debug, Args)]
pub struct ObstacleArgs {
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Forward speed, km/h; default: the model's default speed.
    #[arg(long, value_name = "KMH")]
    pub speed: Option<f64>,
    /// rapier time step, s; default 0.001.
    #[arg(long, value_name = "S")]
    pub dt: Option<f64>,
    /// Simulated duration, s; default: until the rear wheels are past the block, plus 1.5 s.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Folder for obstacle.csv and summary.json (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Summary format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

impl ObstacleArgs {
    /// The validated crossing, with the defaults where an option is absent.
    pub fn config(&self, model: &Model) -> Result<CrossingConfig, InputError> {
        let speed = self
            .speed
            .map_or(model.default_speed, |v| v * KMH_TO_M_PER_S);
        if !(speed.is_finite() && speed > 0.0) {
            // checked before the default duration, which divides by it
            return Err(InputError::invalid(
                "command line",
                "--speed",
                speed / KMH_TO_M_PER_S,
                "speed must be a finite number > 0 km/h",
            ));
        }
        let mut c = CrossingConfig::defaults(model, speed);
        if let Some(dt) = self.dt {
            c.dt = dt;
        }
        if let Some(d) = self.duration {
            c.duration = d;
        }
        c.validate()?;
        Ok(c)
    }
}
