//! `boomdyn drive`: the flexible multibody sprayer ([`boomdyn::multibody`]) over a terrain ->
//! `drive.csv`, `nozzles.csv` and `summary.json` (with the resolved `layout`).

use crate::cli::{DriveArgs, Format};
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &DriveArgs) -> Result<(), Error> {
    use boomdyn::multibody::{self, Layout};
    use std::io::IsTerminal;
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let (options, terrain) = args.request()?;
    let layout = Layout::from_model(&model, &options.layout)?;
    let (road, name) = multibody::build_road(&model, &layout, &terrain, &options)?;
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
    let result = if args.solver == crate::cli::DriveSolverArg::Linear {
        let edges = match &terrain {
            multibody::TerrainChoice::Block(_) => {
                let b =
                    multibody::block_road(&model, &layout, boomdyn::multibody::BlockSide::Both)?;
                vec![b.leading_edge, b.leading_edge + b.length]
            }
            _ => Vec::new(),
        };
        multibody::run_linear(&model, &layout, road.as_ref(), &edges, &name, &options)?
    } else {
        multibody::run_layout(&model, &layout, road, &name, &options, &mut progress)?
    };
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
        Format::Json => println!("{json}"),
        Format::Text => print!("{}", multibody::summary_text(&result)),
    }
    Ok(())
}
