//! `boomdyn sweep`: the per-case cost of each method through the sweep's own code path (decode
//! the case from its index, solve it, format its row), 5 s at dt = 1 ms: the closed form with
//! 1 mode (issue 14 target: >= 10 000 cases/s per core, i.e. <= 100 us a case), the FE boom by
//! modal superposition (40 elements), and the multibody drive with modal booms (8 modes, the
//! block under both tracks).

use criterion::{criterion_group, criterion_main, Criterion};

use boomdyn::model::load_model;
use boomdyn::sweep::{
    write_outcome, DriveSweep, MethodFamily, Scratch, SweepFile, SweepMethod, SweepSpec,
};

const DT_S: f64 = 1e-3;
const STEPS: usize = 5000;

fn spec(toml_text: &str, family: MethodFamily) -> SweepSpec {
    let file: SweepFile = toml::from_str(toml_text).unwrap();
    file.expand_for(&load_model(None).unwrap(), "bench", family)
        .unwrap()
}

/// One case as a sweep worker runs it: decode, solve, format the row.
fn per_case(c: &mut Criterion, name: &str, spec: &SweepSpec, method: SweepMethod, modes: usize) {
    let mut case = spec.case(0);
    let mut scratch = Scratch::default();
    let mut cell = String::new();
    let mut rows = Vec::with_capacity(1 << 16);
    let mut i = 0u64;
    c.bench_function(&format!("sweep/per_case/{name}"), |b| {
        b.iter(|| {
            spec.fill_case(i % spec.len(), &mut case);
            i += 1;
            let m = method
                .solve_case(&case, modes, DT_S, STEPS, &mut scratch)
                .unwrap();
            rows.clear();
            let mut w = csv::Writer::from_writer(&mut rows);
            write_outcome(&mut w, &case, &m, &mut cell).unwrap();
            w.flush().unwrap();
        })
    });
}

fn bench(c: &mut Criterion) {
    // 4 speeds with their pulse edges on the 1 ms grid and off it, as a sweep mixes them
    let speeds = "speeds_kmh = [4.0, 5.0, 6.0, 8.0]\n";
    let cf = spec(speeds, MethodFamily::ClosedForm);
    per_case(c, "closed_form_1mode_5s", &cf, SweepMethod::ClosedForm, 1);
    let fe = spec(speeds, MethodFamily::Fe);
    let modal = SweepMethod::FeModal(boomdyn::fe::FeRequest {
        solver: boomdyn::fe::Solver::Modal,
        ..Default::default()
    });
    per_case(c, "fe_modal_40el_5s", &fe, modal, 1);
    let drive = spec(&format!("{speeds}boom_modes = [8]\n"), MethodFamily::Drive);
    per_case(
        c,
        "drive_modal8_5s",
        &drive,
        SweepMethod::Drive(DriveSweep::default()),
        0,
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
