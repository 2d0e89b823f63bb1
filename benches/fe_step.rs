//! Cost of the FE boom's time stepping (issue 6). Groups:
//! - `fe_step/{newmark,hht}_{one_way,coupled}/N`: one `NewmarkStepper::step` at N = 10, 40,
//!   400, 4000 elements per boom, dt = 1 ms, Rayleigh damping (bordered-band kernels);
//!   throughput in DOFs, so criterion prints DOF/s (ns per DOF = 1e3 / Melem/s);
//! - `fe_step_profile_kernel/newmark_one_way/N`: the same step on the general profile
//!   kernels (the reference the banded kernels replace);
//! - `peer_transient_5s/*`: the peers' problem (`boomdyn::reference::PeerProblem`, the one
//!   of benches/peers/common.py), 5000 Newmark steps, solve only (as the peers time it) and
//!   with the set-up (assembly and factorisation); diffsol ESDIRK34 (the reference rtol, `REFERENCE_RTOL`, and per-state atol) on it;
//!   modal superposition (10 modes) over the same pulse (DampedBoom's own Rayleigh fit and
//!   load);
//! - `modal_analysis/N`: the damped boom's modal analysis and Rayleigh fit (assembly
//!   included), N = 40, 400, 10 000;
//! - `mode_solve/{lanczos_10,lanczos_24,dense_all}/N`: the mode solve alone on an assembled
//!   beam: the lowest 10 or 24 modes by Lanczos (the path of every mesh), N = 400, 10 000,
//!   and every mode by the dense oracle, N = 400;
//! - `modal_step/10`: one step of the modal fast path with 10 modes.

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;

use boomdyn::closed_form::CascadeParameters;
use boomdyn::fe::coupled_system;
use boomdyn::fe::integrate::{integrate_adaptive, AdaptiveDrive, REFERENCE_RTOL};
use boomdyn::fe::one_way_system;
use boomdyn::fe::DampedBoom;
use boomdyn::fe::ModalStepper;
use boomdyn::fe::{
    beam_modes, beam_modes_lowest, DampingModel, LinearDynamics, NewmarkParameters, NewmarkStepper,
};
use boomdyn::model::load_model;
use boomdyn::reference::peer_problem::{PEER_DT, PEER_STEPS};
use boomdyn::reference::{PeerProblem, UniformCantilever};

const DT: f64 = 1e-3;

fn boom(elements: usize) -> DampedBoom {
    DampedBoom::new(
        UniformCantilever::type_a().mesh(elements),
        DampingModel::default(),
        0.12,
    )
    .unwrap()
}

fn bench_step(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    elements: usize,
    mut stepper: NewmarkStepper,
    scale: f64,
) {
    group.throughput(Throughput::Elements(stepper.system().dofs() as u64));
    let mut k = 0u64;
    group.bench_with_input(BenchmarkId::new(name, elements), &elements, |b, _| {
        b.iter(|| {
            k += 1;
            // a bounded, non-trivial input: the state stays finite over any run length
            let s = if k % 2000 < 1000 { scale } else { -scale };
            stepper.step(black_box(s));
        })
    });
}

fn fe_step(c: &mut Criterion) {
    let model = load_model(None).unwrap();
    let parameters = CascadeParameters::from_model(&model, 1).unwrap();
    let mut group = c.benchmark_group("fe_step");
    for elements in [10usize, 40, 400, 4000] {
        let boom = boom(elements);
        let systems: [(&str, LinearDynamics, f64); 2] = [
            ("one_way", one_way_system(&boom), 10.0),
            (
                "coupled",
                coupled_system(&boom, &parameters).unwrap().0,
                4800.0,
            ),
        ];
        for (coupling, system, scale) in systems {
            for (integrator, p) in [
                ("newmark", NewmarkParameters::average_acceleration()),
                ("hht", NewmarkParameters::hht(-0.1).unwrap()),
            ] {
                let stepper = NewmarkStepper::new(system.clone(), p, DT, 0.0).unwrap();
                assert!(stepper.uses_banded_kernels());
                let name = format!("{integrator}_{coupling}");
                bench_step(&mut group, &name, elements, stepper, scale);
            }
        }
    }
    group.finish();
    let mut group = c.benchmark_group("fe_step_profile_kernel");
    for elements in [40usize, 400, 4000] {
        let stepper = NewmarkStepper::new_profile(
            one_way_system(&boom(elements)),
            NewmarkParameters::average_acceleration(),
            DT,
            0.0,
        )
        .unwrap();
        bench_step(&mut group, "newmark_one_way", elements, stepper, 10.0);
    }
    group.finish();
}

fn peer_transient(c: &mut Criterion) {
    let mut group = c.benchmark_group("peer_transient_5s");
    group.sample_size(20);
    for elements in [40usize, 400] {
        let problem = PeerProblem { elements };
        let fresh = problem.stepper().unwrap();
        group.bench_with_input(
            BenchmarkId::new("newmark_solve", elements),
            &elements,
            |b, _| {
                b.iter_batched(
                    || fresh.clone(),
                    |mut s| problem.run(&mut s)[PEER_STEPS],
                    BatchSize::LargeInput,
                )
            },
        );
        group.bench_with_input(
            BenchmarkId::new("newmark_with_setup", elements),
            &elements,
            |b, _| b.iter(|| problem.run(&mut problem.stepper().unwrap())[PEER_STEPS]),
        );
    }
    let record = PeerProblem::record();
    for elements in [40usize, 400] {
        // the peers' Rayleigh damping fitted like DampedBoom's, here from the FE modes
        let boom = boom(elements);
        let modes = 10;
        let fresh = ModalStepper::new(&boom, modes, PEER_DT).unwrap();
        group.bench_with_input(
            BenchmarkId::new("modal_10_modes_solve", elements),
            &elements,
            |b, _| {
                b.iter_batched(
                    || fresh.clone(),
                    |mut s| {
                        for k in 1..=PEER_STEPS {
                            let (s0, s1) = (PeerProblem::input(k - 1), PeerProblem::input(k));
                            s.step(s0, s1);
                        }
                        s.tip_rel()
                    },
                    BatchSize::SmallInput,
                )
            },
        );
    }
    group.sample_size(10);
    let problem = PeerProblem { elements: 40 };
    let system = problem.system();
    group.bench_function("diffsol_esdirk34/40", |b| {
        b.iter(|| {
            integrate_adaptive(
                &system,
                AdaptiveDrive::Input(&record),
                PEER_DT,
                PEER_STEPS,
                REFERENCE_RTOL,
                &[problem.tip_dof()],
            )
            .unwrap()
            .internal_steps
        })
    });
    group.finish();
}

fn modal(c: &mut Criterion) {
    let mut group = c.benchmark_group("modal_analysis");
    group.sample_size(10);
    for elements in [40usize, 400, 10_000] {
        let mesh = UniformCantilever::type_a().mesh(elements);
        group.bench_with_input(BenchmarkId::from_parameter(elements), &elements, |b, _| {
            b.iter(|| DampedBoom::new(mesh, DampingModel::default(), 0.12).unwrap())
        });
    }
    group.finish();
    let mut group = c.benchmark_group("mode_solve");
    group.sample_size(10);
    for elements in [400usize, 10_000] {
        let beam = UniformCantilever::type_a().mesh(elements).assemble();
        for count in [10usize, 24] {
            group.bench_with_input(
                BenchmarkId::new(format!("lanczos_{count}"), elements),
                &elements,
                |b, _| b.iter(|| beam_modes_lowest(&beam, count).unwrap()),
            );
        }
        if elements <= 400 {
            group.bench_with_input(
                BenchmarkId::new("dense_all", elements),
                &elements,
                |b, _| b.iter(|| beam_modes(&beam).unwrap()),
            );
        }
    }
    group.finish();
    let mut group = c.benchmark_group("modal_step");
    let boom = boom(40);
    let mut stepper = ModalStepper::new(&boom, 10, DT).unwrap();
    let mut k = 0u64;
    group.bench_function("10", |b| {
        b.iter(|| {
            k += 1;
            let s = if k % 2000 < 1000 { 10.0 } else { -10.0 };
            stepper.step(black_box(s), black_box(s));
            black_box(stepper.tip_rel())
        })
    });
    group.finish();
}

criterion_group!(benches, fe_step, peer_transient, modal);
criterion_main!(benches);
