//! Cost of each stage of the pipeline against the truncation order N_W
//! (issue #5): eigenvalues and eigenfunctions, GITT matrix assembly, one QEP
//! solve, and one complete frequencies evaluation at Γ_l = 4, on the default
//! case (Fu et al. 2025, Table 3) with `solver.modes = N_W`.
//!
//! Bench IDs (parsed by `cargo xtask bench-report`):
//!
//! - `truncation/eigen/N`: `pipedyn::eigen::solve(top, bottom, N)`.
//! - `truncation/assembly/N`: `GittOperators::assemble(&modes)` (A, B, G by
//!   quadrature; flow-independent).
//! - `truncation/bind/N`: `operators.bind(state)` (Γ_l-independent stiffness).
//! - `truncation/qep_solve/N`: `QepSolver::frequencies_into(&system(4), ..)`
//!   with a reused solver: linearization, eigenvalues only, sort.
//! - `truncation/analyzer_frequencies/N`: `StabilityAnalyzer::frequencies(4)`
//!   on a reused analyzer: K(Γ_l), C(Γ_l), then the solve.
//! - `truncation/frequencies/N`: the whole path from a parsed case to sorted
//!   frequencies at Γ_l = 4: modes + assembly + bind + a new analyzer + one
//!   solve.
//!
//! Diagnostics (x86-64 with AVX only): `truncation/eigen_clean/N` and
//! `truncation/assembly_clean/N` are `eigen` and `assembly` with a
//! `vzeroupper` before each call. faer's hand-written AVX-512 matmul kernels
//! (private-gemm-x86) return without `vzeroupper`; the dirty upper register
//! state that they leave makes all later SSE-encoded scalar code (the
//! determinant scan and Brent of `eigen::solve`, the quadrature loops, …)
//! run several times slower until something clears it. The ratio
//! `eigen / eigen_clean` measures that penalty; the plain figures are what
//! the library costs in a process that has run a matmul before. The library
//! makes every faer call inside `pipedyn::numeric::faer_call`, which clears
//! the state when it returns, so the ratio should stay ≈ 1; the diagnostic
//! guards against a regression (docs/notes/avx-upper-state.md).

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use pipedyn::Case;
use pipedyn::eigen::solve;
use pipedyn::stability::{QepSolver, StabilityAnalyzer};
use pipedyn::transform::GittOperators;
use std::hint::black_box;
use std::time::Duration;

/// Truncation orders of issue #5.
const ORDERS: [usize; 9] = [4, 6, 8, 10, 12, 16, 20, 30, 40];
/// Γ_l of the single-point evaluations.
const GAMMA_L: f64 = 4.0;

/// Clears the upper halves of the vector registers (see the module docs)
/// with the library's own faer scope, here empty: it clears when it ends.
#[inline(always)]
fn clear_upper_state() {
    pipedyn::numeric::faer_call(|| ());
}

fn case(n: usize) -> Case {
    Case::default_case()
        .with_override("solver.modes", &n.to_string())
        .expect("solver.modes in [1, 200]")
}

fn truncation(c: &mut Criterion) {
    let mut g = c.benchmark_group("truncation");
    g.warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1200))
        .sample_size(20);
    for n in ORDERS {
        let case = case(n);
        let modes = case.beam_modes().expect("modes");
        let ops = GittOperators::assemble(&modes);
        let model = ops.bind(case.state().clone());
        let sys = model.system(GAMMA_L);

        g.bench_with_input(BenchmarkId::new("eigen", n), &n, |b, &n| {
            b.iter(|| solve(case.top(), case.bottom(), black_box(n)).expect("modes"))
        });
        g.bench_with_input(BenchmarkId::new("eigen_clean", n), &n, |b, &n| {
            b.iter(|| {
                clear_upper_state();
                solve(case.top(), case.bottom(), black_box(n)).expect("modes")
            })
        });
        g.bench_with_input(BenchmarkId::new("assembly", n), &modes, |b, modes| {
            b.iter(|| GittOperators::assemble(black_box(modes)))
        });
        g.bench_with_input(BenchmarkId::new("assembly_clean", n), &modes, |b, modes| {
            b.iter(|| {
                clear_upper_state();
                GittOperators::assemble(black_box(modes))
            })
        });
        g.bench_with_input(BenchmarkId::new("bind", n), &ops, |b, ops| {
            b.iter(|| black_box(ops).bind(case.state().clone()))
        });
        g.bench_with_input(BenchmarkId::new("qep_solve", n), &sys, |b, sys| {
            let mut solver = QepSolver::new(n);
            let mut out = Vec::with_capacity(2 * n);
            b.iter(|| {
                solver
                    .frequencies_into(black_box(sys), &mut out)
                    .expect("QEP solves");
                black_box(out[0])
            })
        });
        g.bench_with_input(
            BenchmarkId::new("analyzer_frequencies", n),
            &model,
            |b, model| {
                let mut an = StabilityAnalyzer::new(model);
                b.iter(|| an.frequencies(black_box(GAMMA_L)).expect("QEP solves")[0])
            },
        );
        g.bench_with_input(BenchmarkId::new("frequencies", n), &case, |b, case| {
            b.iter(|| {
                let modes = solve(case.top(), case.bottom(), case.n_w()).expect("modes");
                let model = GittOperators::assemble(&modes).bind(case.state().clone());
                let mut an = StabilityAnalyzer::new(&model);
                an.frequencies(black_box(GAMMA_L)).expect("QEP solves")[0]
            })
        });
    }
    g.finish();
}

criterion_group!(benches, truncation);
criterion_main!(benches);
