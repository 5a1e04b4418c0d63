//! Times the facade's own sweep, `pipedyn::sweep::sweep`, of the paper's
//! case over `POINTS` Γ_l in [0, 15] (4 orders, no events), in-process:
//! the Rust side of `benches/baseline/python_sweep.py`, which runs this
//! and `Case.sweep` alternately and records the ratio
//! (docs/benchmarks-by-hand.md). Prints the median and each call's wall
//! time in seconds as JSON.
//!
//! `cargo run --release -p pipedyn --example sweep_timing -- POINTS REPEATS ESTIMATE(0|1)`

use std::time::Instant;

use pipedyn::Prepared;
use pipedyn::sweep::{SweepOptions, sweep};

fn main() {
    let arg = |i: usize, d: usize| {
        std::env::args()
            .nth(i)
            .and_then(|s| s.parse().ok())
            .unwrap_or(d)
    };
    let (points, repeats, estimate) = (arg(1, 1500), arg(2, 11), arg(3, 0) == 1);
    let mut prepared = Prepared::paper();
    prepared.estimate = estimate;
    let options = SweepOptions {
        gamma_l: (0..points)
            .map(|i| 15.0 * i as f64 / (points - 1).max(1) as f64)
            .collect(),
        orders: Some(4),
        events: false,
    };
    let mut times = Vec::new();
    for i in 0..=repeats {
        let t0 = Instant::now();
        let r =
            sweep(&prepared, &options, &pipedyn::run::Monitor::NONE).expect("the paper's sweep");
        assert_eq!(r.points.len(), points);
        // The first call warms up (thread pool, caches).
        if i > 0 {
            times.push(t0.elapsed().as_secs_f64());
        }
    }
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    println!("{{\"median_s\": {median}, \"times_s\": {times:?}}}");
}
