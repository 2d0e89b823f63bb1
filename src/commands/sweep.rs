//! `boomdyn sweep`: the sweep file and flags -> cases -> solved in parallel -> `sweep.csv` and one line.

use crate::cli::SweepArgs;
use boomdyn::Error;

/// Runs the command.
pub fn execute(args: &SweepArgs) -> Result<(), Error> {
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
        steps: boomdyn::grid::TimeGrid::covering(dt, duration).steps,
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
