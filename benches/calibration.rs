//! The `spin` calibration of `benches/sweep.rs`, also run by `cargo xtask
//! bench-report` in its paired cross-check (included there by `#[path]`):
//! one definition, so both time exactly the same task.
//!
//! A task is pure floating-point arithmetic (no allocation, no library
//! code); [`TASKS`] of them are about the work of the 50 × 50 map. Their
//! 1-thread / 2-thread time ratio is the speed-up the machine itself gives
//! at that moment.

use std::hint::black_box;

/// Points per axis of the r1 × r2 map the calibration stands beside.
pub const MAP_SIDE: usize = 50;
/// Calibration tasks per run: one per map point.
pub const TASKS: usize = MAP_SIDE * MAP_SIDE;
/// Iterations of the calibration loop per task (about 0.2 ms).
pub const SPIN_STEPS: u32 = 100_000;

/// One calibration task: a dependent chain of multiply-adds.
pub fn spin(seed: usize) -> f64 {
    let mut x = 1.0 + seed as f64 * 1e-9;
    for _ in 0..SPIN_STEPS {
        x = black_box(x) * 0.999_999_9 + 1e-7;
    }
    x
}
