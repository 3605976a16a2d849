//! The counting allocator of the no-allocation tests counts: a test that relies on it seeing
//! zero could otherwise never fail.

use fmu_kit::testing::allocations::{CountingAllocator, start_counting, stop_counting};
use std::hint::black_box;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn it_counts_this_threads_allocations_and_resets() {
    start_counting();
    let a = black_box(vec![1.0f64; 8]);
    let b = black_box(String::from("ring"));
    assert_eq!(stop_counting(), 2);
    drop((a, b));
    // Stopped: nothing more is counted, and the count started again from zero.
    let _c = black_box(vec![0u8; 4]);
    start_counting();
    assert_eq!(stop_counting(), 0);
}
