//! Eigenvalues against closed forms and published roots.

use pipedyn_eigen::{BoundaryCondition, Clamped, RotationalSpring, SimplySupported, solve};
use pipedyn_numeric::CompositeRule;
use std::f64::consts::PI;

#[test]
fn simply_supported_roots_are_i_pi() {
    // Closed form: sin μ = 0 ⇒ μ_i = iπ, X̃_i = √2 sin(iπx).
    let modes = solve(&SimplySupported, &SimplySupported, 60).unwrap();
    for (i, mu) in modes.mu().iter().enumerate() {
        let exact = (i + 1) as f64 * PI;
        assert!(
            (mu - exact).abs() < 1e-12 * exact.max(1.0),
            "mode {i}: {mu}"
        );
    }
    for i in [0, 1, 9, 59] {
        for x in [0.1, 0.37, 0.5, 0.93] {
            let exact = 2f64.sqrt() * (((i + 1) as f64) * PI * x).sin();
            assert!((modes.value(i, x) - exact).abs() < 1e-10, "mode {i} at {x}");
        }
    }
}

#[test]
fn clamped_clamped_roots() {
    // cos μ cosh μ = 1; reference digits from issue #2 / Blevins.
    let modes = solve(&Clamped, &Clamped, 2).unwrap();
    assert!((modes.mu()[0] - 4.730040744862704).abs() < 1e-12);
    assert!((modes.mu()[1] - 7.853204624095838).abs() < 1e-12);
}

#[test]
fn clamped_pinned_root() {
    // tan μ = tanh μ; first root 3.926602312047919 (Blevins).
    let modes = solve(&Clamped, &SimplySupported, 1).unwrap();
    assert!((modes.mu()[0] - 3.926602312047919).abs() < 1e-12);
    let flipped = solve(&SimplySupported, &Clamped, 1).unwrap();
    assert!((flipped.mu()[0] - 3.926602312047919).abs() < 1e-12);
}

#[test]
fn rotational_springs_lambda_ten() {
    // Reference values from issue #2.
    let s = RotationalSpring::from_lambda(10.0).unwrap();
    let modes = solve(&s, &s, 4).unwrap();
    let expected = [4.155664, 7.068249, 10.065679, 13.105264];
    for (mu, e) in modes.mu().iter().zip(expected) {
        assert!((mu - e).abs() < 1e-6, "{mu} vs {e}");
    }
}

#[test]
fn half_factor_springs_first_root() {
    // docs/model.md §5: r1 = r2 = 0.5 gives μ₁ ≈ 3.70969.
    let s = RotationalSpring::from_factor(0.5).unwrap();
    let modes = solve(&s, &s, 1).unwrap();
    assert!((modes.mu()[0] - 3.70969).abs() < 5e-6, "{}", modes.mu()[0]);
}

#[test]
fn spring_limits_are_exactly_ss_and_cc() {
    let n = 30;
    let ss = solve(&SimplySupported, &SimplySupported, n).unwrap();
    let r0 = RotationalSpring::from_factor(0.0).unwrap();
    let cc = solve(&Clamped, &Clamped, n).unwrap();
    let r1 = RotationalSpring::from_factor(1.0).unwrap();
    assert_eq!(solve(&r0, &r0, n).unwrap().mu(), ss.mu());
    assert_eq!(solve(&r1, &r1, n).unwrap().mu(), cc.mu());
    assert_eq!(
        solve(&r1, &r0, n).unwrap().mu(),
        solve(&Clamped, &SimplySupported, n).unwrap().mu()
    );
    assert!(r1.lambda().is_infinite() && r0.lambda() == 0.0);
}

const FACTORS: [f64; 5] = [0.0, 0.01, 0.5, 0.99, 1.0];

fn each_pair(mut f: impl FnMut(&str, &RotationalSpring, &RotationalSpring)) {
    for &r1 in &FACTORS {
        for &r2 in &FACTORS {
            let top = RotationalSpring::from_factor(r1).unwrap();
            let bottom = RotationalSpring::from_factor(r2).unwrap();
            f(&format!("r1={r1} r2={r2}"), &top, &bottom);
        }
    }
}

#[test]
fn roots_are_bracketed_between_ss_and_cc_for_n_60() {
    // Monotonicity in stiffness: iπ ≤ μ_i ≤ CC root, which lies within 0.02
    // of (i + 1/2)π for every i.
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, 60).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            let lo = (i + 1) as f64 * PI;
            let hi = (i as f64 + 1.5) * PI;
            assert!(
                mu >= lo - 1e-9 && mu <= hi + 0.02,
                "{case}: mode {i} mu={mu}"
            );
        }
        for w in modes.mu().windows(2) {
            assert!(w[1] - w[0] > 2.0, "{case}: roots too close {w:?}");
        }
    });
}

#[test]
fn orthonormal_for_n_60() {
    // An independent, finer rule than the one used for normalization.
    let rule = CompositeRule::new(150, 24);
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, 60).unwrap();
        let n = modes.len();
        let values: Vec<Vec<f64>> = (0..n)
            .map(|i| rule.nodes.iter().map(|&x| modes.value(i, x)).collect())
            .collect();
        let mut worst = 0.0_f64;
        for i in 0..n {
            for j in i..n {
                let g: f64 = (0..rule.len())
                    .map(|k| rule.weights[k] * values[i][k] * values[j][k])
                    .sum();
                let target = if i == j { 1.0 } else { 0.0 };
                worst = worst.max((g - target).abs());
            }
        }
        assert!(worst < 1e-10, "{case}: worst |<Xi,Xj> - δij| = {worst:e}");
    });
}

#[test]
fn boundary_residuals_for_n_60() {
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, 60).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            for (x, sign, bc) in [
                (0.0, -1.0, top as &dyn BoundaryCondition),
                (1.0, 1.0, bottom as &dyn BoundaryCondition),
            ] {
                let d = modes.derivatives(i, x);
                for rel in bc.relations(mu) {
                    let mut residual = 0.0;
                    let mut scale = 0.0;
                    let mut f = 1.0;
                    for k in 0..4 {
                        residual += rel[k] * f * d[k];
                        // Size of the relation's terms for an O(1) mode.
                        scale += (rel[k] * mu.powi(k as i32)).abs();
                        f *= sign;
                    }
                    assert!(
                        residual.abs() < 1e-9 * scale,
                        "{case}: mode {i} at x={x}: residual {residual:e} vs scale {scale:e}"
                    );
                }
            }
        }
    });
}

#[test]
fn fourth_derivative_identity_for_n_60() {
    // X'''' = μ⁴X, and each analytic derivative agrees with a Richardson
    // finite difference of the one below it (an independent check of the
    // derivative chain).
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, 60).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            for x in [0.05, 0.2, 0.5, 0.77, 0.95] {
                let d = modes.derivatives(i, x);
                let scale = mu.powi(4) * 2f64.sqrt();
                assert!(
                    (d[4] - mu.powi(4) * d[0]).abs() < 1e-8 * scale,
                    "{case}: mode {i}"
                );
                let h = 0.01 / mu;
                for k in 0..4 {
                    let fd = |h: f64| {
                        (modes.derivatives(i, x + h)[k] - modes.derivatives(i, x - h)[k])
                            / (2.0 * h)
                    };
                    let rich = (4.0 * fd(h / 2.0) - fd(h)) / 3.0;
                    let scale = mu.powi(k as i32 + 1) * 2f64.sqrt();
                    assert!(
                        (rich - d[k + 1]).abs() < 1e-8 * scale,
                        "{case}: mode {i}, derivative {}",
                        k + 1
                    );
                }
            }
        }
    });
}
