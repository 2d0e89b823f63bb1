//! The `boomdyn` binary: [`cli`] parses the flags into validated requests, [`commands`] runs
//! one command each. Exit codes: 0 success, 2 bad input (model file, record, option), 1 any
//! other failure.

mod cli;
mod commands;

use std::process::ExitCode;

use clap::Parser;

use boomdyn::Error;
use cli::{Cli, Command};

fn main() -> ExitCode {
    let result = match &Cli::parse().command {
        Command::Run(args) => commands::run::execute(args),
        #[cfg(feature = "report")]
        Command::Validate(args) => commands::validate::execute(args),
        Command::Sweep(args) => commands::sweep::execute(args),
        Command::Compare(args) => commands::compare::execute(args),
        Command::IdentifyDamping(args) => commands::identify_damping::execute(args),
        Command::Modes(args) => commands::modes::execute(args),
        Command::Obstacle(args) => commands::obstacle::execute(args),
        Command::Deposit(args) => commands::deposit::execute(args),
        Command::Drive(args) => commands::drive::execute(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let e = cli::with_flag_names(e);
            eprintln!("error: {e}");
            ExitCode::from(match e {
                Error::Input(_) => 2,
                _ => 1,
            })
        }
    }
}
