//! Cost of the collocation reference (issue 11) on the default case
//! (Fu et al. 2025, Table 3, r1 = r2 = 0.5, ε_g = 0.5).
//!
//! Bench IDs:
//!
//! - `collocation/build/P`: `CollocationModel::new` with P points
//!   (differentiation matrices, boundary elimination).
//! - `collocation/frequencies/P`: one `StabilityAnalyzer::frequencies(4)` on
//!   a reused analyzer (target: < 1 ms at P = 48).
//! - `collocation/critical/P`: `pipedyn_collocation::critical_gamma`.
//! - `collocation/reference`: the whole reference of `pipedyn convergence`
//!   (P = 40 and 48, critical velocity and the lowest four orders at Γ_l = 4).

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use pipedyn::Case;
use pipedyn::collocation::{CollocationModel, critical_gamma};
use pipedyn::stability::StabilityAnalyzer;
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let case = Case::default_case();
    let mut g = c.benchmark_group("collocation");
    g.measurement_time(Duration::from_secs(2));
    g.warm_up_time(Duration::from_millis(500));
    for p in [24, 32, 40, 48, 64] {
        let build =
            || CollocationModel::new(case.top(), case.bottom(), p, case.state().clone()).unwrap();
        g.bench_with_input(BenchmarkId::new("build", p), &p, |b, _| {
            b.iter(|| black_box(build()))
        });
        let model = build();
        let mut an = StabilityAnalyzer::new(&model);
        g.bench_with_input(BenchmarkId::new("frequencies", p), &p, |b, _| {
            b.iter(|| black_box(an.frequencies(black_box(4.0)).unwrap().len()))
        });
        g.bench_with_input(BenchmarkId::new("critical", p), &p, |b, _| {
            b.iter(|| black_box(critical_gamma(&model, 30.0).unwrap()))
        });
    }
    g.bench_function("reference", |b| {
        b.iter(|| black_box(pipedyn::accuracy::reference(&case, 4.0, 4).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
