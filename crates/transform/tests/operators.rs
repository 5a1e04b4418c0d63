//! GITT operators against closed forms (SS sine modes) and their structure.

use pipedyn_eigen::{RotationalSpring, SimplySupported, solve};
use pipedyn_transform::GittOperators;
use std::f64::consts::PI;

/// Closed forms for X̃_i = √2 sin(iπx) (derived by hand; also in the crate docs):
/// A_ij = −(jπ)² δ_ij;
/// G_ij = 4ij/(i² − j²) if i + j odd, else 0;
/// B_ii = (iπ)²/2, B_ij = 8ij³/(i² − j²)² if i + j odd, else 0.
fn ss_closed_forms(i: usize, j: usize) -> (f64, f64, f64) {
    let (fi, fj) = (i as f64, j as f64);
    let a = if i == j { -(fj * PI).powi(2) } else { 0.0 };
    if i == j {
        (a, (fi * PI).powi(2) / 2.0, 0.0)
    } else if (i + j) % 2 == 1 {
        let d = fi * fi - fj * fj;
        (a, 8.0 * fi * fj.powi(3) / (d * d), 4.0 * fi * fj / d)
    } else {
        (a, 0.0, 0.0)
    }
}

#[test]
fn simply_supported_matches_closed_forms() {
    let n = 20;
    let modes = solve(&SimplySupported, &SimplySupported, n).unwrap();
    let ops = GittOperators::assemble(&modes);
    for i in 0..n {
        for j in 0..n {
            let (a, b, g) = ss_closed_forms(i + 1, j + 1);
            // Entries scale with μ_j²; compare relative to that scale.
            let scale = ((j + 1) as f64 * PI).powi(2);
            assert!((ops.a()[(i, j)] - a).abs() < 1e-12 * scale, "A[{i},{j}]");
            assert!((ops.b()[(i, j)] - b).abs() < 1e-12 * scale, "B[{i},{j}]");
            assert!((ops.g()[(i, j)] - g).abs() < 1e-12 * scale, "G[{i},{j}]");
        }
        assert!((ops.mu4()[i] - ((i + 1) as f64 * PI).powi(4)).abs() < 1e-12 * ops.mu4()[i]);
    }
}

/// A small deterministic generator, so the "random" factors are reproducible.
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn spring_ends_give_symmetric_and_skew_operators() {
    let mut seed = 0x5eed_u64;
    let mut factors: Vec<(f64, f64)> = (0..12).map(|_| (lcg(&mut seed), lcg(&mut seed))).collect();
    factors.extend([(0.0, 1.0), (1.0, 1.0), (0.01, 0.99)]);
    for (r1, r2) in factors {
        let top = RotationalSpring::from_factor(r1).unwrap();
        let bottom = RotationalSpring::from_factor(r2).unwrap();
        let modes = solve(&top, &bottom, 16).unwrap();
        let ops = GittOperators::assemble(&modes);
        let n = modes.len();
        let norm = |m: &faer::Mat<f64>| m.norm_max();
        let (sa, sbg, sg) = (norm(ops.a()), norm(ops.b()) + norm(ops.g()), norm(ops.g()));
        for i in 0..n {
            for j in 0..n {
                let a = (ops.a()[(i, j)] - ops.a()[(j, i)]).abs();
                let bg = (ops.b()[(i, j)] + ops.g()[(i, j)]) - (ops.b()[(j, i)] + ops.g()[(j, i)]);
                let g = ops.g()[(i, j)] + ops.g()[(j, i)];
                assert!(
                    a < 1e-12 * sa,
                    "r=({r1},{r2}) A not symmetric at {i},{j}: {a:e}"
                );
                assert!(
                    bg.abs() < 1e-12 * sbg,
                    "r=({r1},{r2}) B+G not symmetric: {bg:e}"
                );
                assert!(g.abs() < 1e-12 * sg, "r=({r1},{r2}) G not skew: {g:e}");
            }
            // A = −∫ X̃_i' X̃_j' is negative definite: its diagonal is negative.
            assert!(ops.a()[(i, i)] < 0.0);
        }
    }
}

#[test]
fn operators_converge_with_quadrature() {
    // The default rule agrees with a much finer one to rounding level.
    let s = RotationalSpring::from_factor(0.3).unwrap();
    let modes = solve(&s, &SimplySupported, 12).unwrap();
    let coarse = GittOperators::assemble(&modes);
    let fine =
        GittOperators::assemble_with_rule(&modes, pipedyn_numeric::CompositeRule::new(80, 30));
    let scale = coarse.a().norm_max();
    for (x, y) in [
        (coarse.a(), fine.a()),
        (coarse.b(), fine.b()),
        (coarse.g(), fine.g()),
    ] {
        assert!((x - y).norm_max() < 1e-12 * scale);
    }
}
