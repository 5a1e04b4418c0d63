//! Extra terms in a sweep (issue 10): a 1500-point Γ_l sweep of the default
//! case (N_W = 10) with no extra term and with pairs of extra terms. The
//! target: every pair stays under 2× the time without terms.
//!
//! Bench IDs: `terms/sweep_1500_serial/<terms>`, `<terms>` one of `none`,
//! `foundation+tension` (K stays symmetric: the structured solver),
//! `foundation+external-damping` and `internal+external-damping` (C is no
//! longer skew: the general companion path). Serial sweeps, so the figure
//! does not depend on how busy the other core is.
//!
//! `terms/sweep_1500_serial_cpu/<terms>` is the same sweep timed by the CPU
//! time of the bench's own thread (Linux `/proc/thread-self/schedstat`,
//! the scheduler's on-CPU nanoseconds) instead of the wall clock: on a
//! shared machine, time spent waiting for a core is left out, so the
//! ratios stay meaningful under load. Where that file cannot be read the
//! group falls back to the wall clock.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use pipedyn::Case;
use pipedyn::stability::{linspace, sweep_serial};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// On-CPU time of this thread in nanoseconds (first field of
/// `/proc/thread-self/schedstat`), or `None` where it is not available.
fn thread_cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()?
        .split_whitespace()
        .next()?
        .parse()
        .ok()
}

/// Points of the Γ_l sweep on [0, 15].
const SWEEP_POINTS: usize = 1500;

const PAIRS: [(&str, &str); 4] = [
    ("none", ""),
    (
        "foundation+tension",
        "[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 100.0\n\n[[terms]]\nmodel = \"axial-tension\"\nt_star = -5.0\n",
    ),
    (
        "foundation+external-damping",
        "[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 100.0\n\n[[terms]]\nmodel = \"external-damping\"\nsigma_star = 0.1\n",
    ),
    (
        "internal+external-damping",
        "[[terms]]\nmodel = \"internal-damping\"\nalpha_star = 1e-4\n\n[[terms]]\nmodel = \"external-damping\"\nsigma_star = 0.1\n",
    ),
];

fn terms(c: &mut Criterion) {
    let grid = linspace(0.0, 15.0, SWEEP_POINTS);
    let mut g = c.benchmark_group("terms");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .sample_size(10);
    for (name, extra) in PAIRS {
        let text = format!("{}\n{extra}", pipedyn::FU2025_CASE);
        let case = Case::from_toml_str(&text).expect("case with terms");
        let model = case.model().expect("model");
        g.bench_with_input(
            BenchmarkId::new("sweep_1500_serial", name),
            &grid,
            |b, grid| b.iter(|| sweep_serial(&model, black_box(grid), 4)),
        );
        g.bench_with_input(
            BenchmarkId::new("sweep_1500_serial_cpu", name),
            &grid,
            |b, grid| {
                b.iter_custom(|iters| {
                    let (wall, cpu) = (Instant::now(), thread_cpu_ns());
                    for _ in 0..iters {
                        black_box(sweep_serial(&model, black_box(grid), 4));
                    }
                    match (cpu, thread_cpu_ns()) {
                        (Some(a), Some(b)) => Duration::from_nanos(b.saturating_sub(a)),
                        _ => wall.elapsed(),
                    }
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, terms);
criterion_main!(benches);
