//! The `boomdyn` binary: a thin layer over the library. Exit codes: 0 success, 2 bad input
//! (model file, record, option), 1 any other failure.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use boomdyn::Error;
use cli::{Cli, Command, CompareArgs, Format, IdentifyDampingArgs, RunArgs};

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run(args),
        Command::Compare(args) => compare(args),
        Command::IdentifyDamping(args) => identify_damping(args),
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
    let request = args.request(&model)?;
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
