//! The paper's tables end to end (issue #5): `Table1::compute`,
//! `Table2::compute` and `Table5::compute` (all 25 boundary pairs, every
//! event up to Γ_l = 15), each as the library computes it (rayon over rows
//! or pairs on the global pool).
//!
//! Bench IDs: `tables/table1`, `tables/table2`, `tables/table5`.

use criterion::{Criterion, criterion_group, criterion_main};
use pipedyn::paper::{Table1, Table2, Table5};
use std::time::Duration;

fn tables(c: &mut Criterion) {
    let mut g = c.benchmark_group("tables");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .sample_size(10);
    g.bench_function("table1", |b| {
        b.iter(|| Table1::compute().expect("Table 1 computes"))
    });
    g.bench_function("table2", |b| {
        b.iter(|| Table2::compute().expect("Table 2 computes"))
    });
    g.bench_function("table5", |b| {
        b.iter(|| Table5::compute().expect("Table 5 computes"))
    });
    g.finish();
}

criterion_group!(benches, tables);
criterion_main!(benches);
