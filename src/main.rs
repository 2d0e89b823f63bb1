//! The `boomdyn` binary: a thin layer over the library. Exit codes: 0 success, 2 bad input
//! (model file, record, option), 1 any other failure.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use boomdyn::Error;
use cli::{Cli, Command, Format, ModesArgs, RunArgs};

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run(args),
        Command::Modes(args) => modes(args),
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
