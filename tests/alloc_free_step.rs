//! The hot stepping loops allocate nothing: a counting global allocator wraps each `step`.
//! (One test binary of its own, so no other test's allocations are counted.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f`.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    f();
    ALLOCATIONS.load(Ordering::SeqCst) - before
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
