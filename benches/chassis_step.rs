//! Cost of the rapier chassis: one step (tyre forces from the terrain contacts, rapier step)
//! and one simulated second of the crossing at the default step, 8 km/h.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

use boomdyn::chassis::{run_crossing, ChassisWorld, CrossingConfig, WorldOptions, DEFAULT_DT};
use boomdyn::model::load_model;

fn bench(c: &mut Criterion) {
    let model = load_model(None).unwrap();
    let speed = boomdyn::model::ForwardSpeed::from_km_h("bench", "speed", 8.0).unwrap();
    let options = WorldOptions {
        speed,
        dt: DEFAULT_DT,
        with_obstacle: true,
    };
    c.bench_function("chassis rapier step", |b| {
        // a fresh world every 400 steps keeps the wheels around the block
        let mut world = ChassisWorld::new(&model, &options).unwrap();
        b.iter(|| {
            if world.steps_taken() >= 400 {
                world = ChassisWorld::new(&model, &options).unwrap();
            }
            black_box(world.step().unwrap())
        })
    });
    let mut config = CrossingConfig::defaults(&model, speed);
    config.duration = 1.0;
    c.bench_function("chassis simulated second (crossing, 1 ms step)", |b| {
        b.iter(|| black_box(run_crossing(&model, &config).unwrap().summary.front))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
