//! `boomdyn sweep`: the sweep file and flags -> the lazy case list -> solved on worker threads
//! -> rows streamed in case order to `sweep.csv` (or a shard's file) and one line; and
//! `boomdyn sweep merge DIR`.

use crate::cli::{SweepAction, SweepArgs};
use boomdyn::sweep::{Shard, SweepFile, SweepSettings};
use boomdyn::{Error, InputError};

/// Runs the command.
pub fn execute(args: &SweepArgs) -> Result<(), Error> {
    if let Some(SweepAction::Merge { dir }) = &args.action {
        let r = boomdyn::sweep::merge_shards(dir)?;
        super::stdout::line(&format!(
            "merged {} shards: {} rows -> {}",
            r.shards,
            r.rows,
            r.path.display()
        ))?;
        return Ok(());
    }
    use boomdyn::model::{check_dt, check_duration, check_modes};
    let model = boomdyn::model::load_model(args.model.as_deref())?;
    let (mut file, source) = match &args.file {
        Some(p) => (SweepFile::read(p)?, p.display().to_string()),
        None => (SweepFile::default(), "command line".to_string()),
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
    file.elements.extend(&args.elements);
    file.terrains.extend(args.terrains.iter().cloned());
    file.block_sides.extend(args.block_sides.iter().cloned());
    file.iso_classes.extend(args.iso_classes.iter().cloned());
    file.seeds.extend(&args.seeds);
    file.correlated |= args.correlated;
    file.boom_modes.extend(
        args.boom_modes
            .iter()
            .map(|m| boomdyn::sweep::BoomModesEntry::parse(m)),
    );
    file.contacts.extend(args.contacts.iter().cloned());
    file.couplings.extend(args.couplings.iter().cloned());
    file.roll_suspensions
        .extend(args.roll_suspensions.iter().cloned());
    let method = args.method();
    let cl = "command line";
    let drive = method.family() == boomdyn::sweep::MethodFamily::Drive;
    if drive && args.modes.is_some() {
        return Err(InputError::invalid(
            cl,
            "--modes",
            args.modes.unwrap_or(0),
            "the closed form's cantilever modes do not apply to --method drive: use --boom-modes",
        )
        .into());
    }
    if !drive && args.substeps.is_some() {
        return Err(InputError::invalid(
            cl,
            "--substeps",
            args.substeps.unwrap_or(0),
            "applies to --method drive only",
        )
        .into());
    }
    if args.substeps == Some(0) {
        return Err(InputError::invalid(cl, "--substeps", 0, "must be >= 1").into());
    }
    let spec = file.expand_for(&model, &source, method.family())?;
    let dt = check_dt(cl, "--dt", args.dt.unwrap_or(model.simulation.dt))?;
    let duration = check_duration(
        cl,
        "--duration",
        args.duration.unwrap_or(model.simulation.duration),
    )?;
    // the sample cap of `run`: one case's histories must fit the stated budget
    boomdyn::grid::TimeGrid::check_samples(cl, "--dt", dt, duration)?;
    let shard = match &args.shard {
        Some(text) => Shard::parse(cl, "--shard", text)?,
        None => Shard::WHOLE,
    };
    if args.shard.is_some() && args.out.is_none() {
        return Err(InputError::invalid(
            cl,
            "--shard",
            args.shard.as_deref().unwrap_or(""),
            "a shard writes DIR/sweep.K-of-N.csv: give --out DIR",
        )
        .into());
    }
    let settings = SweepSettings {
        method,
        // the drive's booms take their modes from the case (--boom-modes)
        modes: if drive {
            0
        } else {
            check_modes(cl, "--modes", args.modes.unwrap_or(model.simulation.modes))?
        },
        dt,
        steps: boomdyn::grid::TimeGrid::covering(dt, duration).steps,
        threads: args.threads,
        progress: true,
        shard,
    };
    if let boomdyn::sweep::SweepMethod::Drive(d) = &settings.method {
        // every case of this shard (options, layout, step guard, road) before anything is
        // written: a drive case runs for milliseconds, its check costs a small share of that
        let mut case = spec.case(0);
        for position in 0..shard.cases_of(spec.len()) {
            spec.fill_case(shard.case_index(position), &mut case);
            boomdyn::sweep::check_drive_case(&case, d, dt, settings.steps)?;
        }
    }
    let spec_text = format!(
        "# boomdyn sweep spec v1\n{}{}",
        spec.describe(),
        settings.describe()
    );
    let header = boomdyn::sweep::header_of(
        boomdyn::sweep::columns_of(method.name()).expect("every method has its columns"),
    );
    let sharded = args.shard.is_some();
    let rows = shard.cases_of(spec.len());
    let start = std::time::Instant::now();
    let (stats, resumed) = match &args.out {
        Some(dir) => {
            // refuse another sweep's output before creating anything
            boomdyn::sweep::check_existing(dir, shard, sharded, &spec_text, &header, rows)?;
            let opened =
                boomdyn::sweep::open_output(dir, shard, sharded, &spec_text, &header, rows)?;
            let mut w = std::io::BufWriter::with_capacity(1 << 16, opened.file);
            let stats = boomdyn::sweep::run_streaming(&spec, &settings, opened.done, &mut w)
                .map_err(|e| match e {
                    Error::Write { source, .. } => Error::Write {
                        path: opened.path.clone(),
                        source,
                    },
                    e => e,
                })?;
            (stats, opened.done)
        }
        None => (
            boomdyn::sweep::run_streaming(&spec, &settings, 0, &mut std::io::sink())?,
            0,
        ),
    };
    let seconds = start.elapsed().as_secs_f64();
    let of = if sharded {
        format!(
            " (shard {}/{} of {} cases)",
            shard.index,
            shard.count,
            spec.len()
        )
    } else {
        String::new()
    };
    let skipped = if resumed > 0 {
        format!(", {resumed} already done")
    } else {
        String::new()
    };
    if stats.cases > 0 {
        super::stdout::line(&format!(
            "{} cases{of}{skipped} in {:.3} s ({:.0} cases/s); tip (absolute) up to {:+.4} m, down to {:+.4} m",
            stats.cases,
            seconds,
            stats.cases as f64 / seconds,
            stats.tip_abs_max,
            stats.tip_abs_min
        ))?;
    } else {
        super::stdout::line(&format!("0 cases{of}{skipped}: nothing left to run"))?;
    }
    Ok(())
}
