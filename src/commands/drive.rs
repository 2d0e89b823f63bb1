//! `boomdyn drive`: the flexible multibody sprayer ([`boomdyn::multibody`]) over a terrain ->
//! `drive.csv`, `nozzles.csv` and `summary.json` (with the resolved `layout`).

use crate::cli::{DriveArgs, Format};
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &DriveArgs) -> Result<(), Error> {
    use boomdyn::multibody;
    use std::io::IsTerminal;
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let (options, terrain) = args.request(args.nozzle_spacing)?;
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
    let solver = match args.solver {
        crate::cli::DriveSolverArg::Rapier => multibody::DriveSolver::Rapier,
        crate::cli::DriveSolverArg::Linear => multibody::DriveSolver::Linear,
    };
    for w in multibody::drive_warnings(&model, &terrain, &options, solver)? {
        crate::cli::warn(&w);
    }
    let result = multibody::run_terrain(&model, &terrain, &options, solver, &mut progress)?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let json = multibody::summary_json(&result);
    if let Some(dir) = &args.out {
        boomdyn::output::write_outputs(
            dir,
            &[
                ("drive.csv", multibody::drive_csv(&result)),
                ("summary.json", json.clone().into_bytes()),
            ]
            .into_iter()
            .chain(
                (!result.nozzle_y.is_empty())
                    .then(|| ("nozzles.csv", multibody::nozzles_csv(&result))),
            )
            .collect::<Vec<_>>(),
        )?;
    }
    match args.format {
        Format::Json => super::stdout::line(&json)?,
        Format::Text => super::stdout::emit(&multibody::summary_text(&result))?,
    }
    Ok(())
}
