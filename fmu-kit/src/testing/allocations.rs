//! A counting global allocator, for the tests that a step path allocates nothing. A test crate
//! installs it with
//! `#[global_allocator] static GLOBAL: CountingAllocator = CountingAllocator;` and counts with
//! [`start_counting`] and [`stop_counting`]. Only the counting thread's allocations are counted:
//! the test harness allocates on its own threads, and the tests run in parallel.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

pub struct CountingAllocator;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator and only counts.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(|c| c.get()) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// Counts this thread's allocations from now on.
pub fn start_counting() {
    COUNTING.with(|c| c.set(true));
}

/// Stops counting; returns the allocations counted since [`start_counting`] and resets them.
pub fn stop_counting() -> usize {
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.with(|a| a.replace(0))
}
