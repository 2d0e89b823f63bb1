//! The hot stepping loops allocate nothing: a counting global allocator wraps each `step`.
//! (One test binary of its own; the count is per thread, so tests running in parallel do
//! not see each other's allocations.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // try_with: a thread being torn down has no counter left, and is not measured
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f`.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn closed_form_stepper_does_not_allocate() {
    let model = boomdyn::model::load_model(None).unwrap();
    let cascade = boomdyn::closed_form::Cascade::new(
        boomdyn::closed_form::CascadeParameters::from_model(&model, 10).unwrap(),
    );
    let mut stepper = cascade.stepper(1e-3);
    let mut peak = 0.0f64;
    let n = allocations_in(|| {
        for k in 0..5000 {
            let u = if k < 90 { 4800.0 } else { 0.0 };
            stepper.step(u, u);
            peak = peak.max(stepper.tip_rel().abs());
        }
    });
    assert!(peak > 0.0);
    assert_eq!(n, 0, "{n} allocations in 5000 steps");
}

#[test]
fn fe_newmark_and_hht_steps_do_not_allocate() {
    use boomdyn::closed_form::CascadeParameters;
    use boomdyn::fe::coupled_system;
    use boomdyn::fe::one_way_system;
    use boomdyn::fe::DampedBoom;
    use boomdyn::fe::ModalStepper;
    use boomdyn::fe::{DampingModel, NewmarkParameters, NewmarkStepper};
    let model = boomdyn::model::load_model(None).unwrap();
    let boom = DampedBoom::new(
        boomdyn::reference::UniformCantilever::type_a().mesh(40),
        DampingModel::default(),
        0.12,
    )
    .unwrap();
    let parameters = CascadeParameters::from_model(&model, 1).unwrap();
    for p in [
        NewmarkParameters::average_acceleration(),
        NewmarkParameters::hht(-0.1).unwrap(),
    ] {
        for (system, scale) in [
            (one_way_system(&boom), 10.0),
            (coupled_system(&boom, &parameters).unwrap().0, 4800.0),
        ] {
            let mut stepper = NewmarkStepper::new(system, p, 1e-3, 0.0).unwrap();
            assert!(stepper.uses_banded_kernels());
            let n = allocations_in(|| {
                for k in 0..1000 {
                    stepper.step(if k < 90 { scale } else { 0.0 });
                    stepper.jump(0.0);
                }
            });
            assert!(stepper.displacement().iter().any(|x| *x != 0.0));
            assert_eq!(n, 0, "{n} allocations in 1000 steps ({p:?})");
        }
    }
    let mut modal = ModalStepper::new(&boom, 10, 1e-3).unwrap();
    let mut peak = 0.0f64;
    let n = allocations_in(|| {
        for k in 0..1000 {
            let s = if k < 90 { 10.0 } else { 0.0 };
            modal.step(s, s);
            peak = peak.max(modal.tip_rel().abs());
        }
    });
    assert!(peak > 0.0);
    assert_eq!(n, 0, "{n} allocations in 1000 modal steps");
}
