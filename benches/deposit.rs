//! Deposit map: 25 nozzles, 5 s at 1 kHz of closed-form boom motion (the default model at
//! 8 km/h, the longest field: 11.1 m), 1 cm grid (1111 x 1354 cells); the motion is
//! computed once, the bench times `compute_deposit` (grid, treated area, figures).

use criterion::{criterion_group, criterion_main, Criterion};

use boomdyn::deposit::{closed_form_motion, ClosedFormSource};
use boomdyn::deposit::{compute_deposit, DepositSettings};
use boomdyn::model::{load_model, KMH_TO_M_PER_S};

fn bench(c: &mut Criterion) {
    let model = load_model(None).unwrap();
    let mut source = ClosedFormSource::defaults(&model);
    source.speed_m_s = 8.0 * KMH_TO_M_PER_S;
    let settings = DepositSettings::default();
    let motion = closed_form_motion(&model, &source, settings.nozzle_spacing_m).unwrap();
    assert_eq!(motion.time_s.len(), 5001);
    let mut g = c.benchmark_group("deposit_5s_1khz_1cm");
    g.sample_size(20);
    g.bench_function("compute_deposit", |b| {
        b.iter(|| {
            compute_deposit(&motion, &settings)
                .unwrap()
                .metrics
                .cv_field
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
