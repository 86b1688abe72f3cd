//! Counting heap allocations, for tests and benches that check a hot path allocates
//! nothing: [`CountingAllocator`] wraps the system allocator and counts every allocation and
//! reallocation, in the whole process and in each thread; install it as the global allocator
//! of a test or example binary, then [`allocations_per_call`] measures a closure by the
//! allocations of the thread that calls it (so that the test harness's own threads, which
//! allocate now and then, are not counted: with the process-wide count, `tests/no_alloc.rs`
//! saw a few allocations from outside the calls in some runs).
//!
//! ```
//! use screwkin::testing::allocations::{allocations_per_call, CountingAllocator};
//! #[global_allocator]
//! static GLOBAL: CountingAllocator = CountingAllocator;
//! # fn main() {
//! assert_eq!(allocations_per_call(|| 2.0_f64.sqrt()), 0.0);
//! assert_eq!(allocations_per_call(|| vec![1.0_f64; 5]), 1.0);
//! # }
//! ```

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Const-initialised and without a destructor: reading or bumping it never allocates.
    static THREAD_ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    // `try_with`, not `with`: it cannot panic inside the allocator (a const-initialised
    // counter without a destructor is not torn down, so it always succeeds here).
    let _ = THREAD_ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

/// The system allocator, counting each allocation and reallocation (see the
/// [module documentation](self)).
pub struct CountingAllocator;

// SAFETY: every call is forwarded unchanged to the system allocator; the count is a side
// effect on an atomic.
unsafe impl GlobalAlloc for CountingAllocator {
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

/// The allocations counted so far by [`CountingAllocator`] (in the whole process: 0 when it
/// is not the global allocator).
pub fn allocations_so_far() -> usize {
    ALLOCATIONS.load(Ordering::SeqCst)
}

/// The allocations counted so far by [`CountingAllocator`] in the calling thread.
pub fn thread_allocations_so_far() -> usize {
    THREAD_ALLOCATIONS.with(Cell::get)
}

/// Heap allocations per call of `f`: the mean over 100 calls after one warm-up call, of the
/// allocations made by the calling thread (meaningful only with [`CountingAllocator`] as the
/// global allocator; what `f` hands to other threads is not counted).
pub fn allocations_per_call<R>(mut f: impl FnMut() -> R) -> f64 {
    black_box(f());
    let before = thread_allocations_so_far();
    for _ in 0..100 {
        black_box(f());
    }
    (thread_allocations_so_far() - before) as f64 / 100.0
}
