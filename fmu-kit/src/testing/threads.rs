//! Instances in threads give bitwise the results they give one after another.

use std::collections::HashSet;

/// The fold of no outputs (the FNV-1a offset basis).
pub const EMPTY_FOLD: u64 = 0xcbf2_9ce4_8422_2325;

/// `hash` with the bits of `values` folded in (FNV-1a over their little-endian bytes): a run's
/// fold of every output after every step.
pub fn fold(hash: u64, values: impl IntoIterator<Item = u64>) -> u64 {
    values.into_iter().flat_map(u64::to_le_bytes).fold(hash, |h, byte| (h ^ byte as u64).wrapping_mul(0x0100_0000_01b3))
}

/// One instance's run, a communication step at a time.
pub trait Run: Send {
    fn step(&mut self);
    /// The final outputs, bit for bit, and a fold of every output along the run.
    fn result(&self) -> (Vec<u64>, u64);
}

/// Runs `instances` runs of `steps` steps made by `new`: first one after another (each to its end
/// before the next starts), then created on this thread and moved to `threads` threads, each
/// stepping its share in turn, one step each round. Asserts that both give the same bits, and
/// that the runs differ from each other (copies of one run would prove less).
pub fn assert_threads_match_sequential<R: Run>(
    instances: usize,
    threads: usize,
    steps: usize,
    new: impl Fn(usize) -> R,
) {
    let sequential: Vec<_> = (0..instances)
        .map(|i| {
            let mut run = new(i);
            for _ in 0..steps {
                run.step();
            }
            run.result()
        })
        .collect();
    let mut groups: Vec<Vec<(usize, R)>> = (0..threads).map(|_| Vec::new()).collect();
    for i in 0..instances {
        groups[i % threads].push((i, new(i)));
    }
    let mut parallel: Vec<(usize, (Vec<u64>, u64))> = std::thread::scope(|s| {
        let handles: Vec<_> = groups
            .into_iter()
            .map(|mut group| {
                s.spawn(move || {
                    for _ in 0..steps {
                        for (_, run) in group.iter_mut() {
                            run.step();
                        }
                    }
                    group.into_iter().map(|(i, run)| (i, run.result())).collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().expect("a worker thread")).collect()
    });
    parallel.sort_by_key(|(i, _)| *i);
    assert_eq!(parallel.len(), instances);
    for (i, result) in parallel {
        assert_eq!(result, sequential[i], "instance {i}");
    }
    let distinct: HashSet<u64> = sequential.iter().map(|(_, hash)| *hash).collect();
    assert_eq!(distinct.len(), instances, "some runs are copies of each other");
}
