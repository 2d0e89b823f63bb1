//! The `boomdyn` binary: a thin layer over the library. Exit codes: 0 success, 2 bad input
//! (model file, record, option), 1 any other failure.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use boomdyn::Error;
use cli::{
    Cli, Command, CompareArgs, DriveArgs, ExcitationKind, Format, IdentifyDampingArgs, ModesArgs,
    ObstacleArgs, RunArgs, SweepArgs, ValidateArgs,
};

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run(args),
        Command::Validate(args) => validate(args),
        Command::Sweep(args) => sweep(args),
        Command::Compare(args) => compare(args),
        Command::IdentifyDamping(args) => identify_damping(args),
        Command::Modes(args) => modes(args),
        Command::Obstacle(args) => obstacle(args),
        Command::Drive(args) => drive(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(match e {
                Error::Input(_) => 2,
                _ => 1,
            })
        }
    }
}

fn run(args: &RunArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let mut request = args.request(&model)?;
    let rapier_input = match args.excitation {
        ExcitationKind::Pulse => None,
        ExcitationKind::Rapier => Some(boomdyn::chassis::RapierInput::RoadEquivalent),
        ExcitationKind::RapierTyreForce => Some(boomdyn::chassis::RapierInput::TyreForce),
    };
    if let Some(input) = rapier_input {
        request.excitation =
            boomdyn::chassis::rapier_excitation(&model, request.speed, request.duration, input)?;
    }
    let result = boomdyn::run::run(&model, &request)?;
    if let Some(report) = &result.summary.fe {
        for w in &report.warnings {
            eprintln!("warning: {w}");
        }
    }
    let json = serde_json::to_string_pretty(&result.summary).expect("summary serialises");
    if let Some(dir) = &args.out {
        let mut csv = Vec::new();
        boomdyn::run::timeseries_table(&result)
            .write_csv(&mut csv)
            .expect("writing to memory cannot fail");
        boomdyn::output::write_outputs(
            dir,
            &[
                ("timeseries.csv", csv),
                ("summary.json", json.clone().into_bytes()),
            ],
        )?;
    }
    match args.format {
        Format::Json => println!("{json}"),
        Format::Text => print!("{}", boomdyn::output::format_text(&result.summary)),
    }
    Ok(())
}

fn validate(args: &ValidateArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let files = boomdyn::validation::generate(&model)?;
    let refs: Vec<(&str, Vec<u8>)> = files.iter().map(|(n, b)| (n.as_str(), b.clone())).collect();
    boomdyn::output::write_outputs(&args.out, &refs)?;
    println!("wrote {} files to {}", files.len(), args.out.display());
    Ok(())
}

fn sweep(args: &SweepArgs) -> Result<(), Error> {
    use boomdyn::model::{check_dt, check_duration, check_modes};
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let (mut file, source) = match &args.file {
        Some(p) => (boomdyn::sweep::SweepFile::read(p)?, p.display().to_string()),
        None => (
            boomdyn::sweep::SweepFile::default(),
            "command line".to_string(),
        ),
    };
    file.speeds_kmh.extend(&args.speeds);
    file.lengths_m.extend(&args.lengths);
    file.fixed_end_mass_kg.extend(&args.m2);
    file.suspension_stiffness_n_per_m.extend(&args.k2);
    file.suspension_damping_n_s_per_m.extend(&args.c2);
    file.sections.extend(args.sections.iter().cloned());
    if args.pulse_force.is_some() {
        file.pulse_force_n = args.pulse_force;
    }
    let spec = file.expand(&model, &source)?;
    let cl = "command line";
    let dt = check_dt(cl, "--dt", args.dt.unwrap_or(model.simulation.dt))?;
    let duration = check_duration(
        cl,
        "--duration",
        args.duration.unwrap_or(model.simulation.duration),
    )?;
    let settings = boomdyn::sweep::SweepSettings {
        modes: check_modes(cl, "--modes", args.modes.unwrap_or(model.simulation.modes))?,
        dt,
        steps: (duration / dt - 1e-9).ceil().max(1.0) as usize,
        threads: args.threads,
        progress: true,
    };
    let start = std::time::Instant::now();
    let results = boomdyn::sweep::run_sweep(&spec, &settings)?;
    let seconds = start.elapsed().as_secs_f64();
    if let Some(dir) = &args.out {
        let mut csv = Vec::new();
        boomdyn::sweep::sweep_table(&results)
            .write_csv(&mut csv)
            .expect("writing to memory cannot fail");
        boomdyn::output::write_outputs(dir, &[("sweep.csv", csv)])?;
    }
    let up = results
        .iter()
        .map(|r| r.summary.tip_abs.max)
        .fold(f64::MIN, f64::max);
    let down = results
        .iter()
        .map(|r| r.summary.tip_abs.min)
        .fold(f64::MAX, f64::min);
    println!(
        "{} cases in {:.3} s ({:.0} cases/s); tip (absolute) up to {:+.4} m, down to {:+.4} m",
        results.len(),
        seconds,
        results.len() as f64 / seconds,
        up,
        down
    );
    Ok(())
}

fn compare(args: &CompareArgs) -> Result<(), Error> {
    let measured = boomdyn::excitation::PiecewiseLinear::read_csv(&args.measured, "tip")?;
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let request = args.request(&model, measured.end_time())?;
    let result = boomdyn::run::run(&model, &request)?;
    let response = &result.closed_form;
    let comparison =
        boomdyn::metrics::compare_with_record(&response.time, &response.tip_abs, &measured)
            .map_err(|e| e.into_error(&args.measured, "tip"))?;
    let report = boomdyn::output::CompareReport::new(&args.measured, &result.summary, comparison);
    match args.format {
        Format::Json => println!(
            "{}",
            serde_json::to_string_pretty(&report).expect("report serialises")
        ),
        Format::Text => print!("{}", boomdyn::output::format_compare_text(&report)),
    }
    Ok(())
}

fn identify_damping(args: &IdentifyDampingArgs) -> Result<(), Error> {
    let record = boomdyn::excitation::PiecewiseLinear::read_csv(&args.record, "x")?;
    let estimate =
        boomdyn::metrics::identify_damping(record.times(), record.values(), args.method.into())
            .map_err(|e| e.into_error(&args.record, "x"))?;
    let report = boomdyn::output::DampingReport::new(&args.record, estimate);
    match args.format {
        Format::Json => println!(
            "{}",
            serde_json::to_string_pretty(&report).expect("report serialises")
        ),
        Format::Text => print!("{}", boomdyn::output::format_damping_text(&report)),
    }
    Ok(())
}

fn modes(args: &ModesArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let table = args.table(&model)?;
    match args.format {
        Format::Json => println!(
            "{}",
            serde_json::to_string_pretty(&table).expect("table serialises")
        ),
        Format::Text => {
            println!(
                "{} ({}): {} elements",
                model.name, model.source, args.elements
            );
            println!("mode  closed form Hz        FE Hz   rel. error");
            for r in &table.modes {
                println!(
                    "{:>4}  {:>14.6}  {:>11.6}  {:>+11.3e}",
                    r.index, r.closed_form_hz, r.fe_hz, r.rel_error
                );
            }
        }
    }
    Ok(())
}

fn obstacle(args: &ObstacleArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let config = args.config(&model)?;
    let crossing = boomdyn::chassis::run_crossing(&model, &config)?;
    let json = serde_json::to_string_pretty(&crossing.summary).expect("summary serialises");
    if let Some(dir) = &args.out {
        let mut csv = Vec::new();
        crossing
            .table()
            .write_csv(&mut csv)
            .expect("writing to memory cannot fail");
        boomdyn::output::write_outputs(
            dir,
            &[
                ("obstacle.csv", csv),
                ("summary.json", json.clone().into_bytes()),
            ],
        )?;
    }
    match args.format {
        Format::Json => println!("{json}"),
        Format::Text => print!(
            "{}",
            boomdyn::chassis::format_crossing_text(&crossing.summary)
        ),
    }
    Ok(())
}

fn drive(args: &DriveArgs) -> Result<(), Error> {
    use boomdyn::multibody::{drive, files, Layout};
    use std::io::IsTerminal;
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let (options, terrain) = args.request()?;
    let layout = Layout::from_model(&model, &options.layout)?;
    let (road, name) = drive::build_road(&model, &layout, &terrain, &options)?;
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = indicatif::ProgressBar::new(1);
        b.set_style(
            indicatif::ProgressStyle::with_template("drive {bar:40} {pos}/{len} steps {eta}")
                .expect("valid template"),
        );
        b
    });
    let mut progress = |k: usize, n: usize| {
        if let Some(b) = &bar {
            b.set_length(n as u64);
            b.set_position(k as u64);
        }
    };
    let result = if args.solver == cli::DriveSolverArg::Linear {
        let edges = match &terrain {
            drive::TerrainChoice::Block(_) => {
                let b =
                    drive::block_road(&model, &layout, boomdyn::multibody::road::BlockSide::Both)?;
                vec![b.leading_edge, b.leading_edge + b.length]
            }
            _ => Vec::new(),
        };
        drive::run_linear(&model, &layout, road.as_ref(), &edges, &name, &options)?
    } else {
        drive::run_layout(&model, &layout, road, &name, &options, &mut progress)?
    };
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let json = files::summary_json(&result);
    if let Some(dir) = &args.out {
        boomdyn::output::write_outputs(
            dir,
            &[
                ("drive.csv", files::drive_csv(&result)),
                ("summary.json", json.clone().into_bytes()),
            ]
            .into_iter()
            .chain(
                (!result.nozzle_y.is_empty()).then(|| ("nozzles.csv", files::nozzles_csv(&result))),
            )
            .collect::<Vec<_>>(),
        )?;
    }
    match args.format {
        Format::Json => println!("{json}"),
        Format::Text => print!("{}", files::summary_text(&result)),
    }
    Ok(())
}
