//! The `boomdyn` binary: a thin layer over the library. Exit codes: 0 success, 2 bad input
//! (model file, record, option), 1 any other failure.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use boomdyn::Error;
use cli::{Cli, Command, ExcitationKind, Format, ObstacleArgs, RunArgs};

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run(args),
        Command::Obstacle(args) => obstacle(args),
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
    if args.excitation == ExcitationKind::Rapier {
        request.excitation =
            boomdyn::chassis::rapier_excitation(&model, request.speed, request.duration)?;
    }
    let result = boomdyn::run::run(&model, &request)?;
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
