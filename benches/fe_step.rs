//! One Newmark step of the one-way FE boom (Rayleigh damping, factorised effective matrix),
//! at 40 and 400 elements: the cost per DOF of `NewmarkStepper::step`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

use boomdyn::fe::boom::DampedBoom;
use boomdyn::fe::one_way::one_way_system;
use boomdyn::fe::{DampingModel, NewmarkParameters, NewmarkStepper};
use boomdyn::reference::UniformCantilever;

fn newmark_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("newmark_step");
    for elements in [40usize, 400] {
        let mesh = UniformCantilever::type_a().mesh(elements);
        let boom = DampedBoom::new(mesh, DampingModel::default(), 0.12).unwrap();
        let system = one_way_system(&boom);
        group.throughput(Throughput::Elements(system.dofs() as u64));
        let mut stepper =
            NewmarkStepper::new(system, NewmarkParameters::average_acceleration(), 1e-4, 0.0)
                .unwrap();
        let mut k = 0u64;
        group.bench_with_input(BenchmarkId::from_parameter(elements), &elements, |b, _| {
            b.iter(|| {
                k += 1;
                // a bounded, non-trivial input: the state stays finite over any run length
                let s = if k % 2000 < 1000 { 1.0 } else { -1.0 };
                stepper.step(std::hint::black_box(s));
            })
        });
    }
    group.finish();
}

criterion_group!(benches, newmark_step);
criterion_main!(benches);
