//! Closed-form cascade: 5 s at 1 kHz (5000 steps) with 1 and 10 modes, by the structured exact
//! stepper (the sweep path; the pulse's edge on and off the grid) and by per-sample
//! closed-form evaluation.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

use boomdyn::closed_form::{Cascade, CascadeParameters, PulseEvaluation};
use boomdyn::excitation::{Excitation, RectangularPulse};
use boomdyn::model::load_model;

const DT: f64 = 1e-3;
const STEPS: usize = 5000;

fn cascade(modes: usize) -> Cascade {
    Cascade::new(CascadeParameters::from_model(&load_model(None).unwrap(), modes).unwrap())
}

fn bench(c: &mut Criterion) {
    let pulse = RectangularPulse {
        amplitude: 4800.0,
        duration: 0.09,
    };
    let mut g = c.benchmark_group("closed_form_5s_1khz");
    for modes in [1usize, 10] {
        let cas = cascade(modes);
        // stepping only: the propagator is built once, as in a sweep
        let mut stepper = cas.stepper(DT);
        g.bench_with_input(BenchmarkId::new("stepper_loop", modes), &modes, |b, _| {
            b.iter(|| {
                stepper.reset();
                let mut peak = 0.0f64;
                for k in 0..STEPS {
                    let u = if k < 90 { 4800.0 } else { 0.0 };
                    stepper.step(u, u);
                    peak = peak.max((stepper.root_displacement() + stepper.tip_rel()).abs());
                }
                peak
            })
        });
        // the whole response with histories, propagator included
        g.bench_with_input(
            BenchmarkId::new("pulse_response_on_grid", modes),
            &modes,
            |b, _| {
                b.iter(|| {
                    cas.pulse_response_on_grid(&pulse, DT, STEPS)
                        .unwrap()
                        .unwrap()
                })
            },
        );
        // the trailing edge off the grid (0.1 m at 7 km/h: t0 = 0.0514 s): the pulse stepper
        // splits the edge's step, one extra exponential per case
        let off_grid = RectangularPulse {
            amplitude: 4800.0,
            duration: 0.1 / (7.0 / 3.6),
        };
        g.bench_with_input(
            BenchmarkId::new("pulse_response_stepped_off_grid", modes),
            &modes,
            |b, _| b.iter(|| cas.pulse_response_stepped(&off_grid, DT, STEPS).unwrap()),
        );
        g.bench_with_input(
            BenchmarkId::new("pulse_stepper_loop_off_grid", modes),
            &modes,
            |b, _| {
                b.iter(|| {
                    let mut s = cas.pulse_stepper(&off_grid, DT);
                    let mut peak = 0.0f64;
                    for _ in 0..STEPS {
                        s.step();
                        let st = s.state();
                        peak = peak.max((st.root_displacement() + st.tip_rel()).abs());
                    }
                    peak
                })
            },
        );
    }
    g.sample_size(10);
    let cas = cascade(1);
    g.bench_function("direct_closed_form_per_sample/1", |b| {
        b.iter(|| {
            cas.respond(
                &Excitation::Pulse(pulse),
                DT,
                STEPS,
                PulseEvaluation::Direct,
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
