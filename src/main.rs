//! The `boomdyn` binary: a thin layer over the library. Exit codes: 0 success, 2 bad input
//! (model file, record, option), 1 any other failure.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use boomdyn::Error;
use cli::{Cli, Command, Format, RunArgs, ValidateArgs};

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run(args),
        Command::Validate(args) => validate(args),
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

fn validate(args: &ValidateArgs) -> Result<(), Error> {
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let files = boomdyn::validation::generate(&model)?;
    let refs: Vec<(&str, Vec<u8>)> = files.iter().map(|(n, b)| (n.as_str(), b.clone())).collect();
    boomdyn::output::write_outputs(&args.out, &refs)?;
    println!("wrote {} files to {}", files.len(), args.out.display());
    Ok(())
}
