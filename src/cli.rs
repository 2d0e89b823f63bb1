//! Command-line arguments (clap), turned once into validated library requests.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use boomdyn::chassis::CrossingConfig;
use boomdyn::excitation::{PiecewiseLinear, RecordStart};
use boomdyn::fe::{Coupling, DampingModel, FeRequest, FrequencyTable, MassKind, Solver};
use boomdyn::model::{ForwardSpeed, Model, KMH_TO_M_PER_S};
use boomdyn::run::{ExcitationRequest, Method, RapierInput, RunRequest};
use boomdyn::{Error, InputError};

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
    /// Regenerate the validation report (REPORT.md and SVG plots) from the code.
    #[cfg(feature = "report")]
    Validate(ValidateArgs),
    /// Run many cases (speed, length, section, m2, k2, c2; elements; the drive's road, modes,
    /// contact, coupling, roll) in parallel, one summary row each.
    Sweep(Box<SweepArgs>),
    /// Compare a measured boom-tip record with the closed-form simulation (the paper's
    /// correlation and maximum relative error).
    Compare(CompareArgs),
    /// Identify the damping ratio and frequency of a free-decay record.
    IdentifyDamping(IdentifyDampingArgs),
    /// The boom's natural frequencies: FE beside the closed form, with relative errors.
    Modes(ModesArgs),
    /// Drive the rigid-body (rapier) sprayer over the obstacle and report the axle forces.
    Obstacle(ObstacleArgs),
    /// The spray deposit on the ground from the nozzles' height histories: dose map, CV.
    Deposit(DepositCommand),
    /// Flexible multibody sprayer: rapier chassis (heave, pitch, roll) on four tyres, boom
    /// frame on its suspension, both FE booms two-way coupled.
    Drive(DriveArgs),
}

/// What drives `boomdyn run` when no record is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ExcitationKind {
    /// The paper's rectangular pulse (F0 from the model's table, t0 = length / speed).
    Pulse,
    /// The rapier chassis crossing the obstacle at the run's speed: its road-equivalent
    /// front-axle force F_dyn + k1 y1 + c1 y1', so the cascade's axle moves as rapier's.
    Rapier,
    /// The rapier front-axle dynamic tyre force itself (passes through the tyre twice).
    RapierTyreForce,
    /// The paper's eq. (6) reading `Y1 = Z + Y0`: the pulse plus the block's own height on the
    /// axle for 0 <= t < t0, the axle motion (steps included) driving the suspension.
    PaperY0,
}

/// `boomdyn sweep`: lists on the command line extend those of the sweep file. Rows are
/// streamed to `--out DIR/sweep.csv` in case order; a rerun with the same sweep resumes.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct SweepArgs {
    /// `merge DIR`: join the shards of a split sweep.
    #[command(subcommand)]
    pub action: Option<SweepAction>,
    /// Base model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Sweep file (TOML lists: speeds_kmh, lengths_m, fixed_end_mass_kg, ...).
    #[arg(long, value_name = "FILE")]
    pub file: Option<PathBuf>,
    /// Speeds, km/h (comma-separated).
    #[arg(
        long,
        value_name = "KMH,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub speeds: Vec<f64>,
    /// One-side boom lengths, m.
    #[arg(
        long,
        value_name = "M,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub lengths: Vec<f64>,
    /// Fixed-end masses m2, kg.
    #[arg(
        long,
        value_name = "KG,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub m2: Vec<f64>,
    /// Suspension stiffnesses k2, N/m.
    #[arg(
        long,
        value_name = "N/M,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub k2: Vec<f64>,
    /// Suspension dampings c2, N s/m.
    #[arg(
        long,
        value_name = "NS/M,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub c2: Vec<f64>,
    /// Sections: A, B (paper Table 2) or names from the sweep file's custom_sections.
    #[arg(long, value_name = "NAME,...", value_delimiter = ',')]
    pub sections: Vec<String>,
    /// Pulse force for every case, N; default: the model's table at each speed.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub pulse_force: Option<f64>,
    /// Cantilever modes per case; default: the model's.
    #[arg(long, value_name = "N")]
    pub modes: Option<usize>,
    /// Output step, s; default: the model's.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Duration, s; default: the model's.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Worker threads; default: one per core.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub threads: usize,
    /// Folder for sweep.csv (and sweep.spec); an unfinished sweep there of the same lists,
    /// model, method and grid is resumed, another sweep's is refused.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// How each case is solved.
    #[arg(long, value_enum, default_value_t = SweepMethodArg::ClosedForm)]
    pub method: SweepMethodArg,
    /// FE elements per boom (--method fe, fe-modal, drive); default 40.
    #[arg(long, value_name = "N,...", value_delimiter = ',')]
    pub elements: Vec<usize>,
    /// Roads (--method drive): block, iso8608; default: block, or iso8608 when only
    /// --iso-classes or --seeds are given.
    #[arg(
        long,
        alias = "terrain",
        value_name = "KIND,...",
        value_delimiter = ','
    )]
    pub terrains: Vec<String>,
    /// Tracks the block lies under (--method drive): left, right, both; default both.
    #[arg(
        long,
        alias = "block-side",
        value_name = "SIDE,...",
        value_delimiter = ','
    )]
    pub block_sides: Vec<String>,
    /// ISO 8608 classes A..H (--method drive); default D.
    #[arg(long, alias = "iso-class", value_name = "C,...", value_delimiter = ',')]
    pub iso_classes: Vec<String>,
    /// ISO 8608 seeds (--method drive); default 1.
    #[arg(long, alias = "seed", value_name = "N,...", value_delimiter = ',')]
    pub seeds: Vec<u64>,
    /// ISO 8608 right track equal to the left (--method drive).
    #[arg(long)]
    pub correlated: bool,
    /// Modes per boom (--method drive): counts, or `full` for the full FE booms; default full.
    #[arg(long, value_name = "N|full,...", value_delimiter = ',')]
    pub boom_modes: Vec<String>,
    /// Tyre contacts (--method drive): point, envelope; default envelope.
    #[arg(long, alias = "contact", value_name = "C,...", value_delimiter = ',')]
    pub contacts: Vec<String>,
    /// Boom couplings (--method drive): two-way, one-way; default two-way.
    #[arg(long, alias = "coupling", value_name = "C,...", value_delimiter = ',')]
    pub couplings: Vec<String>,
    /// Frame roll suspensions (--method drive): spring, locked; default spring.
    #[arg(
        long,
        alias = "roll-suspension",
        value_name = "R,...",
        value_delimiter = ','
    )]
    pub roll_suspensions: Vec<String>,
    /// rapier and boom steps per output step (--method drive).
    #[arg(long, value_name = "N")]
    pub substeps: Option<usize>,
    /// Run only shard K of N (K from 0): the cases whose index i has i mod N == K, into
    /// DIR/sweep.K-of-N.csv (needs --out); join them with `boomdyn sweep merge DIR`.
    #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
    pub shard: Option<String>,
}

/// Subcommands of `boomdyn sweep`.
#[derive(Debug, Subcommand)]
pub enum SweepAction {
    /// Join DIR/sweep.K-of-N.csv (K = 0..N-1) into DIR/sweep.csv, byte for byte the file one
    /// process writes; refuses missing, duplicated, unfinished or mismatched shards.
    Merge {
        /// The folder holding the shards.
        dir: PathBuf,
    },
}

/// How `boomdyn sweep` solves each case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SweepMethodArg {
    /// The closed-form cascade (exact recursion).
    ClosedForm,
    /// The FE boom (one-way, --elements) by modal superposition.
    FeModal,
    /// The FE boom (one-way, --elements) by Newmark average acceleration at --dt.
    Fe,
    /// The flexible multibody sprayer of `boomdyn drive` (--elements, --boom-modes, the
    /// roads, contacts, couplings, roll suspensions).
    Drive,
}

impl SweepArgs {
    /// The per-case runner the options ask for.
    pub fn method(&self) -> boomdyn::sweep::SweepMethod {
        let fe = FeRequest::default();
        match self.method {
            SweepMethodArg::Drive => {
                let mut d = boomdyn::sweep::DriveSweep::default();
                if let Some(n) = self.substeps {
                    d.substeps = n;
                }
                boomdyn::sweep::SweepMethod::Drive(d)
            }
            SweepMethodArg::ClosedForm => boomdyn::sweep::SweepMethod::ClosedForm,
            SweepMethodArg::FeModal => boomdyn::sweep::SweepMethod::FeModal(FeRequest {
                solver: Solver::Modal,
                ..fe
            }),
            SweepMethodArg::Fe => boomdyn::sweep::SweepMethod::Fe(fe),
        }
    }
}

/// `boomdyn validate`.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Folder for REPORT.md and the plots; default `validation` (the committed report), which
    /// only the default model may write: with --model, --out is required.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

impl ValidateArgs {
    /// The output folder: `--out`, or the committed `validation/` for the default model.
    pub fn out_dir(&self) -> Result<PathBuf, InputError> {
        match (&self.out, &self.model) {
            (Some(out), _) => Ok(out.clone()),
            (None, None) => Ok(PathBuf::from("validation")),
            (None, Some(model)) => Err(InputError::invalid(
                "command line",
                "--model",
                model.display().to_string(),
                "the committed validation/ folder holds the default model's report: give --out \
                 for another model's",
            )),
        }
    }
}

/// Which models `run` solves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// The closed-form cascade (the paper's model, solved exactly).
    ClosedForm,
    /// The FE boom (the closed form is still computed for summary.json).
    Fe,
    /// Both, with their comparison in summary.json.
    Both,
}

/// FE time integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolverArg {
    /// Newmark average acceleration, step = --dt.
    Newmark,
    /// HHT-alpha (see --hht-alpha), step = --dt.
    Hht,
    /// diffsol ESDIRK34, adaptive, rtol 1e-9 (output sampled every --dt).
    Diffsol,
    /// Modal superposition, exact per mode (one-way only; the sweep fast path).
    Modal,
}

/// FE coupling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CouplingArg {
    /// The paper's cascade: the suspension's root motion drives the boom.
    OneWay,
    /// One system: axle, suspension and both booms load each other.
    Coupled,
}

/// FE damping model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DampingArg {
    /// Rayleigh C = a M + b K at the model's ratio on two modes (see --rayleigh-modes).
    Rayleigh,
    /// The model's ratio on every mode.
    Modal,
}

/// FE mass matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MassArg {
    /// Consistent mass.
    Consistent,
    /// HRZ-lumped diagonal mass.
    Lumped,
}

impl MassArg {
    fn kind(self) -> MassKind {
        match self {
            MassArg::Consistent => MassKind::Consistent,
            MassArg::Lumped => MassKind::Lumped,
        }
    }
}

/// `boomdyn modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Number of FE elements.
    #[arg(long, value_name = "N", default_value_t = boomdyn::fe::DEFAULT_ELEMENTS)]
    pub elements: usize,
    /// Number of modes listed.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub count: usize,
    /// FE mass matrix.
    #[arg(long, value_enum, default_value_t = MassArg::Consistent)]
    pub mass: MassArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

impl ModesArgs {
    /// The table of FE and closed-form frequencies.
    pub fn table(&self, model: &Model) -> Result<FrequencyTable, Error> {
        boomdyn::fe::frequency_table(model, self.elements, self.mass.kind(), self.count)
    }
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
    #[arg(long, value_name = "KMH", allow_hyphen_values = true)]
    pub speed: Option<f64>,
    /// Pulse amplitude F0, N; default: the model's pulse table at the speed.
    #[arg(long, value_name = "N", allow_hyphen_values = true, conflicts_with_all = ["force", "base_motion"])]
    pub pulse_force: Option<f64>,
    /// Front-axle force record instead of the pulse: CSV `t,force` (s, N), linear between
    /// samples.
    #[arg(long, value_name = "FILE", conflicts_with = "base_motion")]
    pub force: Option<PathBuf>,
    /// Boom-root acceleration record driving the boom alone: CSV `t,accel` (s, m/s^2).
    #[arg(long, value_name = "FILE")]
    pub base_motion: Option<PathBuf>,
    /// Force on the front axle when no record is given: the paper's pulse, or the rapier
    /// chassis crossing the obstacle at the run's speed.
    #[arg(long, value_enum, default_value_t = ExcitationKind::Pulse,
          conflicts_with_all = ["force", "base_motion", "pulse_force"])]
    pub excitation: ExcitationKind,
    /// Number of cantilever modes kept; default: the model's (1, as the paper).
    #[arg(long, value_name = "N")]
    pub modes: Option<usize>,
    /// Output time step, s; default: the model's (0.001).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Simulated duration, s; default: the model's (5).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Folder for timeseries.csv and summary.json (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Summary format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Which models to solve (default: closed-form only, the behaviour before the FE model).
    #[arg(long, value_enum, default_value_t = MethodArg::ClosedForm)]
    pub method: MethodArg,
    /// FE time integrator.
    #[arg(long, value_enum, default_value_t = SolverArg::Newmark)]
    pub solver: SolverArg,
    /// HHT alpha, in [-1/3, 0]; default -0.1. Only with --solver hht: given with another
    /// solver it is refused (exit 2), since no other solver has it.
    #[arg(long, value_name = "ALPHA", allow_negative_numbers = true)]
    pub hht_alpha: Option<f64>,
    /// FE elements per boom.
    #[arg(long, value_name = "N", default_value_t = boomdyn::fe::DEFAULT_ELEMENTS)]
    pub elements: usize,
    /// FE coupling to the sprayer.
    #[arg(long, value_enum, default_value_t = CouplingArg::OneWay)]
    pub coupling: CouplingArg,
    /// FE damping model (at the model's boom damping ratio).
    #[arg(long, value_enum, default_value_t = DampingArg::Rayleigh)]
    pub damping: DampingArg,
    /// The two modes a Rayleigh fit matches, e.g. `1,2`.
    #[arg(long, value_name = "I,J", value_delimiter = ',', default_values_t = [1, 2])]
    pub rayleigh_modes: Vec<usize>,
    /// FE mass matrix.
    #[arg(long, value_enum, default_value_t = MassArg::Consistent)]
    pub mass: MassArg,
    /// Time axis of a --force or --base-motion record: as written, or shifted so that its first
    /// sample is at t = 0 (logger timestamps). A record that starts after the simulated window
    /// is refused (exit 2).
    #[arg(long, value_enum, default_value_t = RecordStartArg::AsIs)]
    pub record_start: RecordStartArg,
}

/// Where a record's time axis starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RecordStartArg {
    /// Times as written in the file.
    AsIs,
    /// Shifted so that the first sample is at t = 0.
    Zero,
}

impl RecordStartArg {
    fn start(self) -> RecordStart {
        match self {
            RecordStartArg::AsIs => RecordStart::AsIs,
            RecordStartArg::Zero => RecordStart::Zero,
        }
    }
}

/// Reads a record and sets its time axis as `start` says.
fn read_record(
    path: &std::path::Path,
    column: &str,
    start: RecordStartArg,
) -> Result<PiecewiseLinear, InputError> {
    PiecewiseLinear::read_csv(path, column)?
        .with_start(start.start())
        .map_err(|e| InputError::invalid(path.display().to_string(), "t", "", e.to_string()))
}

impl RunArgs {
    fn fe_request(&self) -> Result<FeRequest, InputError> {
        if self.rayleigh_modes.len() != 2 {
            return Err(InputError::invalid(
                "command line",
                "--rayleigh-modes",
                format!("{:?}", self.rayleigh_modes),
                "two mode indices, e.g. `1,2`",
            ));
        }
        if let (Some(alpha), false) = (self.hht_alpha, self.solver == SolverArg::Hht) {
            return Err(InputError::invalid(
                "command line",
                "--hht-alpha",
                alpha,
                "only the hht solver has alpha: add --solver hht or drop --hht-alpha",
            ));
        }
        Ok(FeRequest {
            elements: self.elements,
            mass_kind: self.mass.kind(),
            damping: match self.damping {
                DampingArg::Rayleigh => DampingModel::Rayleigh {
                    first_mode: self.rayleigh_modes[0],
                    second_mode: self.rayleigh_modes[1],
                },
                DampingArg::Modal => DampingModel::Modal,
            },
            solver: match self.solver {
                SolverArg::Newmark => Solver::Newmark,
                SolverArg::Hht => Solver::Hht {
                    alpha: self
                        .hht_alpha
                        .unwrap_or(boomdyn::fe::integrate::DEFAULT_HHT_ALPHA),
                },
                SolverArg::Diffsol => Solver::diffsol(),
                SolverArg::Modal => Solver::Modal,
            },
            coupling: match self.coupling {
                CouplingArg::OneWay => Coupling::OneWay,
                CouplingArg::Coupled => Coupling::Coupled,
            },
        })
    }

    /// The validated run request, with the model's defaults where an option is absent.
    pub fn request(&self, model: &Model) -> Result<RunRequest, InputError> {
        let mut r = RunRequest::defaults(model)?;
        if let Some(v) = self.speed {
            r.speed = ForwardSpeed::from_km_h("command line", "--speed", v)?;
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
                record: read_record(path, "force", self.record_start)?,
                path: path.clone(),
            }
        } else if let Some(path) = &self.base_motion {
            ExcitationRequest::BaseAcceleration {
                record: read_record(path, "accel", self.record_start)?,
                path: path.clone(),
            }
        } else {
            ExcitationRequest::Pulse {
                force: self.pulse_force,
            }
        };
        r.method = match self.method {
            MethodArg::ClosedForm => Method::ClosedForm,
            MethodArg::Fe => Method::Fe,
            MethodArg::Both => Method::Both,
        };
        r.fe = self.fe_request()?;
        if self.excitation == ExcitationKind::PaperY0 {
            r.excitation = ExcitationRequest::PaperY0;
        }
        boomdyn::run::validate_request(&r)?;
        let rapier_input = match self.excitation {
            ExcitationKind::Pulse | ExcitationKind::PaperY0 => None,
            ExcitationKind::Rapier => Some(RapierInput::RoadEquivalent),
            ExcitationKind::RapierTyreForce => Some(RapierInput::TyreForce),
        };
        if let Some(input) = rapier_input {
            // replaces the pulse only after the pulse force (if any) passed its check
            r.excitation = ExcitationRequest::Rapier { input };
        }
        Ok(r)
    }
}

/// `boomdyn compare`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Measured absolute tip displacement: CSV `t,tip` (s, m), from static equilibrium,
    /// upward positive. The simulation covers the record's time span.
    #[arg(long, value_name = "FILE.csv")]
    pub measured: PathBuf,
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Forward speed, km/h; default: the model's default speed.
    #[arg(long, value_name = "KMH")]
    pub speed: Option<f64>,
    /// Number of cantilever modes kept; default: the model's.
    #[arg(long, value_name = "N")]
    pub modes: Option<usize>,
    /// Simulation output step, s; default: the model's (0.001).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Time axis of the measured record: as written, or shifted to start at t = 0.
    #[arg(long, value_enum, default_value_t = RecordStartArg::AsIs)]
    pub record_start: RecordStartArg,
    /// Output format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

impl CompareArgs {
    /// The measured record, with its time axis as --record-start says.
    pub fn measured(&self) -> Result<PiecewiseLinear, InputError> {
        read_record(&self.measured, "tip", self.record_start)
    }

    /// The validated run request: the model's pulse at the speed, over the measured span.
    pub fn request(&self, model: &Model, measured_end: f64) -> Result<RunRequest, InputError> {
        let mut r = RunRequest::defaults(model)?;
        if let Some(v) = self.speed {
            r.speed = ForwardSpeed::from_km_h("command line", "--speed", v)?;
        }
        if let Some(n) = self.modes {
            r.modes = n;
        }
        if measured_end.is_nan() || measured_end <= 0.0 {
            return Err(InputError::invalid(
                self.measured.display().to_string(),
                "t",
                measured_end,
                "the measured record must extend beyond t = 0 s",
            ));
        }
        r.duration = measured_end;
        if let Some(dt) = self.dt {
            r.dt = dt;
        }
        if let Err(rule) = boomdyn::run::check_memory(&r, boomdyn::run::COMPARE_BYTES_PER_SAMPLE) {
            return Err(InputError::invalid(
                self.measured.display().to_string(),
                "t",
                measured_end,
                format!(
                    "the simulation covers the measured span: {rule} (use a larger --dt or a \
                     shorter record)"
                ),
            ));
        }
        boomdyn::run::validate_request(&r)?;
        Ok(r)
    }
}

/// Damping identification method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DampingMethodArg {
    /// Logarithmic decrement of the peaks (paper eq. 50).
    LogDecrement,
    /// Least-squares damped-sinusoid fit of every sample.
    Fit,
}

impl From<DampingMethodArg> for boomdyn::metrics::DampingMethod {
    fn from(m: DampingMethodArg) -> Self {
        match m {
            DampingMethodArg::LogDecrement => Self::LogDecrement,
            DampingMethodArg::Fit => Self::Fit,
        }
    }
}

/// `boomdyn identify-damping`.
#[derive(Debug, Args)]
pub struct IdentifyDampingArgs {
    /// Free decay: CSV `t,x` (s, and m or m/s^2: displacement or acceleration).
    #[arg(value_name = "FILE.csv")]
    pub record: PathBuf,
    /// Identification method.
    #[arg(long, value_enum, default_value_t = DampingMethodArg::Fit)]
    pub method: DampingMethodArg,
    /// Output format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// `boomdyn obstacle`.
#[derive(Debug, Args)]
pub struct ObstacleArgs {
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Forward speed, km/h; default: the model's default speed.
    #[arg(long, value_name = "KMH", allow_hyphen_values = true)]
    pub speed: Option<f64>,
    /// rapier time step, s; default 0.001.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Simulated duration, s; default: until the rear wheels are past the block, plus 1.5 s.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Tyre contact over the block.
    #[arg(long, value_enum, default_value_t = TyreContactArg::Envelope)]
    pub contact: TyreContactArg,
    /// Number of springs of `--contact radial-springs` over the lower half circle.
    #[arg(long, value_name = "N", default_value_t = boomdyn::chassis::DEFAULT_RADIAL_SPRINGS)]
    pub radial_springs: usize,
    /// How the tyre's damper comes in: in full from first contact, or ramped from zero over
    /// the static deflection.
    #[arg(long, value_enum, default_value_t = DamperOnsetArg::Immediate)]
    pub damper_onset: DamperOnsetArg,
    /// Folder for obstacle.csv and summary.json (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Summary format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// `boomdyn obstacle --damper-onset`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DamperOnsetArg {
    /// The damper acts in full from the first contact.
    Immediate,
    /// The damper grows from zero with penetration up to the static deflection.
    Ramped,
}

impl ObstacleArgs {
    /// The validated crossing, with the defaults where an option is absent.
    pub fn config(&self, model: &Model) -> Result<CrossingConfig, InputError> {
        let speed = match self.speed {
            Some(v) => ForwardSpeed::from_km_h("command line", "--speed", v)?,
            None => model.default_speed,
        };
        let mut c = CrossingConfig::defaults(model, speed);
        if let Some(dt) = self.dt {
            c.dt = dt;
        }
        if let Some(d) = self.duration {
            c.duration = d;
        }
        use boomdyn::chassis::{DamperOnset, RadialSprings, TyreContact};
        c.tyre.contact = match self.contact {
            TyreContactArg::Point => TyreContact::Point,
            TyreContactArg::Envelope => TyreContact::Envelope,
            TyreContactArg::RadialSprings => {
                let min = boomdyn::chassis::MIN_RADIAL_SPRINGS;
                if self.radial_springs < min {
                    return Err(InputError::invalid(
                        "command line",
                        "--radial-springs",
                        self.radial_springs as f64,
                        format!("at least {min} springs over the lower half circle"),
                    ));
                }
                TyreContact::RadialSprings(RadialSprings {
                    count: self.radial_springs,
                })
            }
        };
        c.tyre.damper_onset = match self.damper_onset {
            DamperOnsetArg::Immediate => DamperOnset::Immediate,
            DamperOnsetArg::Ramped => DamperOnset::Ramped,
        };
        c.validate()?;
        Ok(c)
    }
}

/// Names a library request's parameter by its flag: an [`InputError::Invalid`] from
/// [`boomdyn::error::REQUEST`] with field `hht_alpha` becomes `command line`, `--hht-alpha`.
/// Every other error passes unchanged.
pub fn with_flag_names(e: Error) -> Error {
    match e {
        Error::Input(InputError::Invalid {
            source_name,
            field,
            value,
            rule,
        }) => {
            let rule = parameters_as_flags(&rule);
            if source_name == boomdyn::error::REQUEST {
                Error::Input(InputError::Invalid {
                    source_name: "command line".into(),
                    field: flag_name(&field),
                    value,
                    rule,
                })
            } else {
                Error::Input(InputError::Invalid {
                    source_name,
                    field,
                    value,
                    rule,
                })
            }
        }
        other => other,
    }
}

/// Prints a library warning on stderr, its parameter names as flags.
pub fn warn(warning: &str) {
    eprintln!("warning: {}", parameters_as_flags(warning));
}

/// The flag of a request parameter: `pulse_force` -> `--pulse-force`.
fn flag_name(parameter: &str) -> String {
    format!("--{}", parameter.replace('_', "-"))
}

/// A library text names another request parameter as ``parameter `name` ``; on the command
/// line that is the flag `--name`.
pub fn parameters_as_flags(text: &str) -> String {
    const MARK: &str = "parameter `";
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find(MARK) {
        out += &rest[..i];
        let after = &rest[i + MARK.len()..];
        match after.find('`') {
            Some(j) => {
                out += &flag_name(&after[..j]);
                rest = &after[j + 1..];
            }
            None => {
                out += &rest[i..];
                rest = "";
            }
        }
    }
    out + rest
}

/// `boomdyn deposit --source`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DepositSourceArg {
    /// `boomdyn drive`'s multibody model, run in-process with the drive options.
    Drive,
    /// `boomdyn run`'s 1-D closed-form boom (one boom's deflected shape mirrored, no roll) on
    /// --model at --speed, --dt, --duration; the drive-only options are refused.
    Run,
}

/// `boomdyn deposit --motion`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MotionArg {
    /// The whole nozzle displacement.
    Full,
    /// The frame's heave at the mount alone (the same at every nozzle).
    Heave,
    /// The frame's roll alone, y x roll.
    Roll,
    /// The booms' elastic deflection alone (the whole displacement less heave and y x roll).
    Elastic,
}

impl From<MotionArg> for boomdyn::deposit::MotionComponent {
    fn from(m: MotionArg) -> Self {
        match m {
            MotionArg::Full => Self::Full,
            MotionArg::Heave => Self::Heave,
            MotionArg::Roll => Self::Roll,
            MotionArg::Elastic => Self::Elastic,
        }
    }
}

/// The drive options shared with the 1-D source (`--source run`); every other drive option
/// is refused with it.
pub const DEPOSIT_RUN_SHARED: [&str; 4] = ["model", "speed", "dt", "duration"];

/// `boomdyn deposit` (parsed through [`DepositCommand`], which refuses drive-only options with
/// `--source run`).
#[derive(Debug, Args)]
pub struct DepositArgs {
    /// Folder written by `boomdyn drive --out DIR`: reads nozzles.csv and summary.json's
    /// speed_m_s (and drive.csv's frame_z, frame_roll for --motion heave|roll|elastic). Without
    /// it the drive runs in-process with the options below (--source).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["DriveSimArgs", "source"])]
    pub from: Option<PathBuf>,
    /// Where the nozzle heights come from without --from: `drive` (the multibody model, the
    /// same run as `boomdyn drive` with the same options) or `run` (the 1-D closed-form boom,
    /// mirrored, no roll; takes only --model, --speed, --dt, --duration).
    #[arg(long, value_enum, default_value_t = DepositSourceArg::Drive)]
    pub source: DepositSourceArg,
    /// Which part of the nozzle motion sprays: the whole, or the frame's heave, its roll
    /// (y x roll) or the booms' elastic deflection alone (full = their sum).
    #[arg(long, value_enum, default_value_t = MotionArg::Full)]
    pub motion: MotionArg,
    /// The drive model (as `boomdyn drive`).
    #[command(flatten)]
    pub sim: DriveSimArgs,
    /// Distance between nozzles, m (the drive model's are 0.5 m apart).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.5,
        allow_hyphen_values = true
    )]
    pub nozzle_spacing: f64,
    /// Nozzle height above the ground at rest (static equilibrium), m.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.5,
        allow_hyphen_values = true
    )]
    pub height: f64,
    /// Flat-fan angle, degrees, in (0, 180).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 110.0,
        allow_hyphen_values = true
    )]
    pub fan_angle: f64,
    /// Lateral pattern: triangular, elliptic, or a CSV file `u_over_h,weight` (normalised on
    /// load; it sets its own footprint, --fan-angle is then not used).
    #[arg(
        long,
        value_name = "triangular|elliptic|FILE",
        default_value = "triangular"
    )]
    pub pattern: String,
    /// Flow of one nozzle, L/min.
    #[arg(
        long,
        value_name = "L_PER_MIN",
        default_value_t = 1.2,
        allow_hyphen_values = true
    )]
    pub flow: f64,
    /// Grid cell, m (rows along the track; across, the spacing over a whole number of cells).
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.01,
        allow_hyphen_values = true
    )]
    pub grid: f64,
    /// Tilt each fan with the boom's slope at its nozzle (the slope from the nozzle heights'
    /// differences; summary.json's settings.fan_tilt).
    #[arg(long)]
    pub fan_tilt: bool,
    /// Folder for deposit.csv, field.svg, field.png, cv_profile.svg, cv_profile.png,
    /// summary.json.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Summary format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// `boomdyn deposit`'s arguments, with the check clap cannot state: a drive-only option given
/// with `--source run` is a usage error (exit 2), not silently ignored.
#[derive(Debug)]
pub struct DepositCommand {
    /// The arguments.
    pub args: DepositArgs,
}

impl DepositCommand {
    fn check(args: &DepositArgs, matches: &clap::ArgMatches) -> Result<(), clap::Error> {
        if args.source != DepositSourceArg::Run {
            return Ok(());
        }
        let cmd = DriveSimArgs::augment_args(clap::Command::new("drive"));
        for arg in cmd.get_arguments() {
            let id = arg.get_id().as_str();
            if DEPOSIT_RUN_SHARED.contains(&id) {
                continue;
            }
            if matches.value_source(id) == Some(clap::parser::ValueSource::CommandLine) {
                return Err(clap::Error::raw(
                    clap::error::ErrorKind::ArgumentConflict,
                    format!(
                        "--{} applies to the drive model only, not to --source run (which \
                         takes --model, --speed, --dt, --duration)\n",
                        arg.get_long().unwrap_or(id)
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl clap::FromArgMatches for DepositCommand {
    fn from_arg_matches(matches: &clap::ArgMatches) -> Result<Self, clap::Error> {
        let args = DepositArgs::from_arg_matches(matches)?;
        Self::check(&args, matches)?;
        Ok(Self { args })
    }

    fn update_from_arg_matches(&mut self, matches: &clap::ArgMatches) -> Result<(), clap::Error> {
        self.args.update_from_arg_matches(matches)?;
        Self::check(&self.args, matches)
    }
}

impl Args for DepositCommand {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        DepositArgs::augment_args(cmd)
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        DepositArgs::augment_args_for_update(cmd)
    }
}

impl DepositArgs {
    /// The validated deposit request; settings errors name the option.
    pub fn request(&self) -> Result<boomdyn::deposit::DepositRequest, Error> {
        use boomdyn::deposit::{DepositRequest, DriveSolverChoice, DriveSource, MotionSource};
        use boomdyn::deposit::{DepositSettings, MeasuredPattern, PatternChoice};
        let pattern = match self.pattern.as_str() {
            "triangular" => PatternChoice::Triangular,
            "elliptic" => PatternChoice::Elliptic,
            file => PatternChoice::Measured(MeasuredPattern::read_csv(std::path::Path::new(file))?),
        };
        let settings = DepositSettings {
            nozzle_spacing_m: self.nozzle_spacing,
            rest_height_m: self.height,
            fan_angle_deg: self.fan_angle,
            pattern,
            flow_l_per_min: self.flow,
            grid_m: self.grid,
            fan_tilt: self.fan_tilt,
        };
        let flag_of = |field: &str| -> String {
            match field {
                "nozzle_spacing_m" => "--nozzle-spacing",
                "rest_height_m" => "--height",
                "fan_angle_deg" => "--fan-angle",
                "flow_l_per_min" => "--flow",
                "grid_m" => "--grid",
                other => other,
            }
            .into()
        };
        let with_flag = |e: InputError| match e {
            InputError::Invalid {
                source_name,
                field,
                value,
                rule,
            } if source_name == boomdyn::deposit::SETTINGS_SOURCE => InputError::Invalid {
                source_name: "command line".into(),
                field: flag_of(&field),
                value,
                rule,
            },
            other => other,
        };
        settings.validate().map_err(with_flag)?;
        let source = match (&self.from, self.source) {
            (Some(dir), _) => MotionSource::DriveFolder(dir.clone()),
            (None, DepositSourceArg::Drive) => {
                let model = boomdyn::model::load_model(self.sim.model.as_deref())?;
                // the drive lays its nozzles at the deposit's spacing
                let (options, terrain) = self.sim.request(self.nozzle_spacing)?;
                MotionSource::Drive(Box::new(DriveSource {
                    model,
                    options,
                    terrain,
                    solver: match self.sim.solver {
                        DriveSolverArg::Rapier => DriveSolverChoice::Rapier,
                        DriveSolverArg::Linear => DriveSolverChoice::Linear,
                    },
                }))
            }
            (None, DepositSourceArg::Run) => {
                let model = boomdyn::model::load_model(self.sim.model.as_deref())?;
                let mut s = boomdyn::deposit::ClosedFormSource::defaults(&model);
                s.speed_m_s = self.sim.speed * KMH_TO_M_PER_S;
                s.dt_s = self.sim.dt;
                s.duration_s = self.sim.duration;
                MotionSource::ClosedForm(Box::new(model), s)
            }
        };
        Ok(DepositRequest {
            source,
            component: self.motion.into(),
            settings,
        })
    }
}

/// `boomdyn drive --terrain`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TerrainKind {
    /// The model's block (0.1 x 0.1 m), 0.5 m ahead of the front axle at t = 0.
    Block,
    /// ISO 8608 random profile (--iso-class, --seed, --correlated).
    Iso8608,
    /// CSV profile x_m,left_m,right_m (--terrain-file).
    File,
}

/// `boomdyn drive --block-side`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BlockSideArg {
    /// Under the left track (y > 0).
    Left,
    /// Under the right track.
    Right,
    /// Under both tracks.
    Both,
}

/// `boomdyn drive --contact`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ContactArg {
    /// Road height under the hub.
    Point,
    /// Rigid tyre circle on the terrain.
    Envelope,
}

/// `boomdyn obstacle --contact`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TyreContactArg {
    /// Road height under the hub.
    Point,
    /// Rigid tyre circle on the terrain.
    Envelope,
    /// Distributed radial springs over the lower half circle.
    #[value(name = "radial-springs")]
    RadialSprings,
}

/// `boomdyn drive --roll-suspension`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RollArg {
    /// Frame roll held to the chassis.
    Locked,
    /// Roll spring and damper of the model file.
    Spring,
}

/// `boomdyn drive --coupling`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DriveCouplingArg {
    /// Booms act back on the frame.
    #[value(name = "two-way")]
    TwoWay,
    /// Booms driven by the frame's motion only (the paper's assumption).
    #[value(name = "one-way")]
    OneWay,
}

/// `boomdyn drive --solver`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DriveSolverArg {
    /// Nonlinear flexible multibody model on rapier.
    Rapier,
    /// Exact linearisation about static equilibrium.
    Linear,
}

/// The drive model's options: `boomdyn drive`'s simulation flags, shared with `boomdyn
/// deposit` (same names, defaults and checks).
#[derive(Debug, Clone, Args)]
pub struct DriveSimArgs {
    /// Model file (TOML); default: the embedded SWAN3WP-500, type A section.
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Forward speed, km/h.
    #[arg(
        long,
        value_name = "KMH",
        default_value_t = 4.0,
        allow_hyphen_values = true
    )]
    pub speed: f64,
    /// Road.
    #[arg(long, value_enum, default_value_t = TerrainKind::Block)]
    pub terrain: TerrainKind,
    /// Tracks the block lies under.
    #[arg(long, value_enum, default_value_t = BlockSideArg::Both)]
    pub block_side: BlockSideArg,
    /// ISO 8608 class, A..H.
    #[arg(long, value_name = "C", default_value = "D")]
    pub iso_class: String,
    /// Seed of the ISO 8608 profile.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Right track equal to the left (ISO 8608).
    #[arg(long)]
    pub correlated: bool,
    /// CSV road profile x_m,left_m,right_m (m).
    #[arg(long, value_name = "FILE")]
    pub terrain_file: Option<PathBuf>,
    /// Tyre contact.
    #[arg(long, value_enum, default_value_t = ContactArg::Envelope)]
    pub contact: ContactArg,
    /// Frame roll relative to the chassis.
    #[arg(long, value_enum, default_value_t = RollArg::Spring)]
    pub roll_suspension: RollArg,
    /// Boom coupling.
    #[arg(long, value_enum, default_value_t = DriveCouplingArg::TwoWay)]
    pub coupling: DriveCouplingArg,
    /// Solver.
    #[arg(long, value_enum, default_value_t = DriveSolverArg::Rapier)]
    pub solver: DriveSolverArg,
    /// FE elements per boom.
    #[arg(long, value_name = "N", default_value_t = 40)]
    pub elements: usize,
    /// Keep the lowest N clamped modes per boom (fast path); default: full FE.
    #[arg(long, value_name = "N")]
    pub boom_modes: Option<usize>,
    /// Time step, s.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-3,
        allow_hyphen_values = true
    )]
    pub dt: f64,
    /// Simulated duration, s.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 5.0,
        allow_hyphen_values = true
    )]
    pub duration: f64,
    /// Chassis and boom steps per output step (both integrators are second order in their
    /// step).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub substeps: usize,
}

/// `boomdyn drive`.
#[derive(Debug, Args)]
pub struct DriveArgs {
    /// The simulation.
    #[command(flatten)]
    pub sim: DriveSimArgs,
    /// Nozzle spacing along the booms, m: nozzles.csv has one column per nozzle, at the
    /// integer multiples of it across the spray width (0.5 m: 25 nozzles).
    #[arg(
        long,
        value_name = "M",
        default_value_t = boomdyn::multibody::DEFAULT_NOZZLE_SPACING_M,
        allow_hyphen_values = true
    )]
    pub nozzle_spacing: f64,
    /// Folder for drive.csv, nozzles.csv and summary.json (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Summary format on stdout.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
}

/// `drive`'s command reads the simulation flags as its own (`args.model`, `args.request()`).
impl std::ops::Deref for DriveArgs {
    type Target = DriveSimArgs;
    fn deref(&self) -> &DriveSimArgs {
        &self.sim
    }
}

impl DriveSimArgs {
    /// The validated drive options and terrain choice, the nozzles `nozzle_spacing_m` apart.
    pub fn request(
        &self,
        nozzle_spacing_m: f64,
    ) -> Result<
        (
            boomdyn::multibody::DriveOptions,
            boomdyn::multibody::TerrainChoice,
        ),
        InputError,
    > {
        use boomdyn::multibody::BoomCoupling;
        use boomdyn::multibody::{BlockSide, ContactModel};
        use boomdyn::multibody::{DriveOptions, TerrainChoice};
        let mut o = DriveOptions::defaults();
        o.world.speed = ForwardSpeed::from_km_h("command line", "--speed", self.speed)?;
        o.world.dt = self.dt;
        o.duration = self.duration;
        o.substeps = self.substeps;
        o.nozzle_spacing_m = nozzle_spacing_m;
        o.world.contact = match self.contact {
            ContactArg::Point => ContactModel::Point,
            ContactArg::Envelope => ContactModel::Envelope,
        };
        o.world.coupling = match self.coupling {
            DriveCouplingArg::TwoWay => BoomCoupling::TwoWay,
            DriveCouplingArg::OneWay => BoomCoupling::OneWay,
        };
        o.layout.elements = self.elements;
        o.layout.boom_modes = self.boom_modes;
        o.layout.roll_locked = self.roll_suspension == RollArg::Locked;
        if self.elements < 1 {
            return Err(InputError::invalid(
                "command line",
                "--elements",
                self.elements,
                "must be >= 1",
            ));
        }
        o.validate()?;
        let terrain = match self.terrain {
            TerrainKind::Block => TerrainChoice::Block(match self.block_side {
                BlockSideArg::Left => BlockSide::Left,
                BlockSideArg::Right => BlockSide::Right,
                BlockSideArg::Both => BlockSide::Both,
            }),
            TerrainKind::Iso8608 => TerrainChoice::Iso8608 {
                class: self.iso_class.parse()?,
                seed: self.seed,
                correlated: self.correlated,
            },
            TerrainKind::File => {
                TerrainChoice::File(self.terrain_file.clone().ok_or_else(|| {
                    InputError::invalid(
                        "command line",
                        "--terrain-file",
                        "(none)",
                        "--terrain file needs --terrain-file FILE",
                    )
                })?)
            }
        };
        Ok((o, terrain))
    }
}
