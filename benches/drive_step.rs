//! `boomdyn drive`: one step of the multibody world with two 40-element booms (full FE and
//! 8 modes), and 5 s simulated at dt = 1 ms (issue 13 targets: < 50 ms full FE, < 10 ms
//! modal).
//!
//! `DRIVE_ONCE=fe40` (or `modal8`) runs one 5 s drive and exits instead of benchmarking: the
//! load-independent figure under `valgrind --tool=callgrind`.

use criterion::{criterion_group, Criterion};

use boomdyn::model::load_model;
use boomdyn::multibody::BlockSide;
use boomdyn::multibody::DriveWorld;
use boomdyn::multibody::Layout;
use boomdyn::multibody::{block_road, run_drive, DriveOptions, DEFAULT_BOOM_MODES};

const CASES: [(&str, Option<usize>); 2] = [("fe40", None), ("modal8", Some(DEFAULT_BOOM_MODES))];

fn options(modes: Option<usize>) -> DriveOptions {
    let mut o = DriveOptions::defaults();
    o.layout.boom_modes = modes;
    o
}

fn bench(c: &mut Criterion) {
    let model = load_model(None).unwrap();
    for (name, modes) in CASES {
        let o = options(modes);
        let layout = Layout::from_model(&model, &o.layout).unwrap();
        let road = block_road(&model, &layout, BlockSide::Left).unwrap();
        let mut world = DriveWorld::new(&layout, Box::new(road), &o.world).unwrap();
        c.bench_function(&format!("drive_step/one_step/{name}"), |b| {
            b.iter(|| world.step().unwrap())
        });
        c.bench_function(&format!("drive_step/5s_dt1ms/{name}"), |b| {
            b.iter(|| {
                let road = block_road(&model, &layout, BlockSide::Left).unwrap();
                run_drive(&model, Box::new(road), "block", &o, |_, _| {}).unwrap()
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}

fn main() {
    if let Ok(case) = std::env::var("DRIVE_ONCE") {
        let (_, modes) = CASES
            .iter()
            .find(|(name, _)| *name == case)
            .unwrap_or_else(|| panic!("DRIVE_ONCE={case}: expected fe40 or modal8"));
        let model = load_model(None).unwrap();
        let o = options(*modes);
        let layout = Layout::from_model(&model, &o.layout).unwrap();
        let road = block_road(&model, &layout, BlockSide::Left).unwrap();
        let r = run_drive(&model, Box::new(road), "block", &o, |_, _| {}).unwrap();
        println!(
            "{case}: {} samples, left tip max {:.6e}",
            r.samples.len(),
            r.summary.tips.left.max
        );
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
