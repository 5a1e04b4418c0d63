//! Free, guided and elastic ends against closed-form frequency equations
//! (Blevins, *Formulas for Natural Frequency and Mode Shape*, Table 8-1:
//! free–free and clamped–clamped cos μ cosh μ = 1, pinned–free and
//! clamped–pinned tan μ = tanh μ, clamped–free cos μ cosh μ = −1,
//! clamped–guided tan μ + tanh μ = 0, pinned–guided cos μ = 0), each root
//! also re-solved in the test by bisection on the written-out equation.

// Index loops mirror the subscripts of the formulas they check.
#![allow(clippy::needless_range_loop)]

use pipedyn_eigen::{
    BoundaryCondition, Clamped, Elastic, Free, Guided, ModeBasis, RotationalSpring,
    SimplySupported, solve,
};
use std::f64::consts::PI;

/// The `k`-th sign change (k from 1) of `f` on (lo, ∞), scanned with step
/// 0.01 and bisected to the last bit: an independent root finder.
fn root(f: impl Fn(f64) -> f64, lo: f64, k: usize) -> f64 {
    let mut a = lo;
    let mut found = 0;
    loop {
        let b = a + 0.01;
        if f(a).signum() != f(b).signum() {
            found += 1;
            if found == k {
                let (mut a, mut b) = (a, b);
                for _ in 0..200 {
                    let m = 0.5 * (a + b);
                    if m == a || m == b {
                        break;
                    }
                    if f(a).signum() == f(m).signum() {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                return 0.5 * (a + b);
            }
        }
        a = b;
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[test]
fn pinned_free_has_one_rigid_mode_sqrt3_x() {
    let modes = solve(&SimplySupported, &Free, 6).unwrap();
    assert_eq!(modes.rigid_body_count(), 1);
    assert_eq!(modes.mu()[0], 0.0);
    assert_eq!(modes.basis(0), ModeBasis::Krylov);
    for x in [0.0, 0.1, 0.5, 0.83, 1.0] {
        // Normalized rigid rotation about the pin: X̃ = √3 x.
        assert!(
            (modes.value(0, x) - 3f64.sqrt() * x).abs() < 1e-14,
            "x = {x}"
        );
        let d = modes.derivatives(0, x);
        assert!((d[1] - 3f64.sqrt()).abs() < 1e-14 && d[2] == 0.0 && d[3] == 0.0);
    }
    // Blevins: 3.926602312047919 (tan μ = tanh μ), re-solved here.
    assert!(close(modes.mu()[1], 3.926602312047919, 1e-13));
    // tan μ = tanh μ without the poles: sin μ − cos μ tanh μ = 0.
    let f = |m: f64| m.sin() - m.cos() * m.tanh();
    for i in 1..6 {
        let exact = root(f, 1.0, i);
        assert!(close(modes.mu()[i], exact, 1e-12), "mode {i}");
    }
    // Flipped: free top, pinned bottom: X̃ = √3 (x − 1) (the sign rule makes
    // the leading coefficient positive).
    let flipped = solve(&Free, &SimplySupported, 2).unwrap();
    assert!((flipped.value(0, 0.25) + 3f64.sqrt() * 0.75).abs() < 1e-14);
    assert_eq!(flipped.mu()[1], modes.mu()[1]);
}

#[test]
fn free_free_has_two_rigid_modes_then_clamped_clamped_roots() {
    let modes = solve(&Free, &Free, 8).unwrap();
    assert_eq!(modes.rigid_body_count(), 2);
    for x in [0.0, 0.3, 0.5, 1.0] {
        assert!((modes.value(0, x) - 1.0).abs() < 1e-14);
        let exact = 12f64.sqrt() * (x - 0.5);
        assert!((modes.value(1, x) - exact).abs() < 1e-14, "x = {x}");
    }
    assert!(close(modes.mu()[2], 4.730040744862704, 1e-13));
    assert!(close(modes.mu()[3], 7.853204624095838, 1e-13));
    let cc = solve(&Clamped, &Clamped, 6).unwrap();
    let f = |m: f64| m.cos() - 1.0 / m.cosh();
    for i in 0..6 {
        assert!(close(modes.mu()[i + 2], cc.mu()[i], 1e-12), "mode {i}");
        let exact = root(f, 1.0, i + 1);
        assert!(close(modes.mu()[i + 2], exact, 1e-12), "mode {i}");
    }
}

#[test]
fn clamped_free_cantilever() {
    // cos μ cosh μ = −1; Blevins 1.87510406871196, 4.69409113297418.
    let modes = solve(&Clamped, &Free, 10).unwrap();
    assert_eq!(modes.rigid_body_count(), 0);
    assert!(close(modes.mu()[0], 1.8751040687119611, 1e-13));
    assert!(close(modes.mu()[1], 4.694091132974175, 1e-13));
    let f = |m: f64| m.cos() * m.cosh() + 1.0;
    for (i, &mu) in modes.mu().iter().enumerate() {
        assert!(close(mu, root(f, 0.5, i + 1), 1e-12), "mode {i}");
    }
}

#[test]
fn guided_pinned_is_half_odd_pi() {
    // cos μ = 0 ⇒ μ_i = (i − ½)π, X̃_i = √2 cos((i − ½)πx) with X̃'(0) = 0.
    for (top, bottom) in [
        (
            &Guided as &dyn BoundaryCondition,
            &SimplySupported as &dyn BoundaryCondition,
        ),
        (&SimplySupported, &Guided),
    ] {
        let modes = solve(top, bottom, 40).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            assert!(close(mu, (i as f64 + 0.5) * PI, 1e-13), "mode {i}: {mu}");
        }
    }
    let modes = solve(&Guided, &SimplySupported, 5).unwrap();
    for i in 0..5 {
        let k = (i as f64 + 0.5) * PI;
        let exact = 2f64.sqrt() * (k * 0.3).cos();
        assert!((modes.value(i, 0.3).abs() - exact.abs()).abs() < 1e-12);
    }
}

#[test]
fn clamped_guided_and_guided_free() {
    // Clamped–guided (Blevins "clamped–sliding"): tan μ + tanh μ = 0,
    // 2.36502037243135, 5.49780391900084, … Guided–free has the same
    // elastic roots plus the rigid translation X̃ = 1.
    let f = |m: f64| m.sin() + m.cos() * m.tanh();
    let cg = solve(&Clamped, &Guided, 12).unwrap();
    assert!(close(cg.mu()[0], 2.365020372431352, 1e-13));
    for (i, &mu) in cg.mu().iter().enumerate() {
        let exact = root(f, 1.0, i + 1);
        assert!(close(mu, exact, 1e-12), "mode {i}: {mu} vs {exact}");
    }
    let gf = solve(&Guided, &Free, 12).unwrap();
    assert_eq!(gf.rigid_body_count(), 1);
    assert!((gf.value(0, 0.7) - 1.0).abs() < 1e-14);
    for i in 0..11 {
        assert!(close(gf.mu()[i + 1], cg.mu()[i], 1e-12), "mode {i}");
    }
    // Guided–guided: rigid translation, then iπ (cos modes).
    let gg = solve(&Guided, &Guided, 6).unwrap();
    assert_eq!(gg.rigid_body_count(), 1);
    for i in 1..6 {
        assert!(close(gg.mu()[i], i as f64 * PI, 1e-13));
    }
}

/// 1 + cos μ cosh μ + (κ/μ³)(cos μ sinh μ − sin μ cosh μ) = 0, times μ³:
/// the cantilever (clamped top) with a translational spring κ at the free
/// tip (Blevins Table 8-1 case with tip spring; derived in the test from
/// X = A(cosh − cos) + B(sinh − sin), X''(1) = 0, X'''(1) = κ X(1)).
fn tip_spring(kappa: f64) -> impl Fn(f64) -> f64 {
    move |m: f64| {
        let (s, c, sh, ch) = (m.sin(), m.cos(), m.sinh(), m.cosh());
        (m.powi(3) * (1.0 + c * ch) - kappa * (c * sh - s * ch)) / ch
    }
}

#[test]
fn cantilever_with_tip_spring_matches_its_characteristic_equation() {
    let mut previous = solve(&Clamped, &Free, 6).unwrap().mu().to_vec();
    for kappa in [0.5, 5.0, 50.0, 500.0] {
        let tip = Elastic::from_stiffnesses(kappa, 0.0).unwrap();
        let modes = solve(&Clamped, &tip, 6).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            let exact = root(tip_spring(kappa), 0.5, i + 1);
            assert!(
                close(mu, exact, 1e-11),
                "kappa {kappa} mode {i}: {mu} vs {exact}"
            );
            // A restoring spring raises every eigenvalue …
            assert!(mu > previous[i], "kappa {kappa} mode {i}");
        }
        previous = modes.mu().to_vec();
    }
    // … towards the clamped–pinned roots (κ → ∞ forces X = 0).
    let cp = solve(&Clamped, &SimplySupported, 6).unwrap();
    for i in 0..6 {
        assert!(previous[i] < cp.mu()[i]);
    }
    let stiff = Elastic::from_stiffnesses(1e12, 0.0).unwrap();
    let near = solve(&Clamped, &stiff, 3).unwrap();
    for i in 0..3 {
        assert!(close(near.mu()[i], cp.mu()[i], 1e-9));
    }
}

/// Pinned top, translational spring κ at the bottom tip (no moment there):
/// X = A sin μx + B sinh μx satisfies X(0) = X''(0) = 0; X''(1) = 0 and
/// X'''(1) = κ X(1) give det [[−sin, sinh], [−μ³cos − κ sin, μ³cosh − κ sinh]]
/// = μ³(cos sinh − sin cosh) + 2κ sin sinh (κ = 0: tan μ = tanh μ).
fn pinned_top_tip_spring(kappa: f64) -> impl Fn(f64) -> f64 {
    move |m: f64| {
        let (s, c, sh, ch) = (m.sin(), m.cos(), m.sinh(), m.cosh());
        let det = (-s) * (m.powi(3) * ch - kappa * sh) - sh * (-m.powi(3) * c - kappa * s);
        det / ch
    }
}

#[test]
fn pinned_top_with_spring_supported_tip() {
    // κ = 0 is pinned–free (rigid rotation plus tan μ = tanh μ); κ > 0 lifts
    // the rigid mode to a low elastic root.
    for kappa in [1e-3, 0.3, 3.0, 30.0] {
        let tip = Elastic::from_stiffnesses(kappa, 0.0).unwrap();
        let modes = solve(&SimplySupported, &tip, 5).unwrap();
        assert_eq!(modes.rigid_body_count(), 0);
        for (i, &mu) in modes.mu().iter().enumerate() {
            let exact = root(pinned_top_tip_spring(kappa), 1e-3, i + 1);
            assert!(
                close(mu, exact, 1e-10),
                "kappa {kappa} mode {i}: {mu} vs {exact}"
            );
        }
        // Rigid rotation on a spring: μ⁴ ≈ 3κ (X̃ = √3x, energy κ X̃(1)²)
        // to first order in κ.
        if kappa < 0.01 {
            assert!((modes.mu()[0].powi(4) / (3.0 * kappa) - 1.0).abs() < 1e-3);
        }
    }
}

#[test]
fn soft_springs_below_the_scan_start_are_found() {
    // Free–free on two equal translational springs κ ≪ 1: the rigid modes
    // 1 and √12(x − ½) become μ⁴ ≈ 2κ (bounce) and 6κ (rocking) to first
    // order (Rayleigh quotient of the rigid modes). Many of these lie below
    // MU_SCAN_START = 0.25 (μ⁴ < 0.0039).
    for kappa in [1e-11, 1e-8, 1e-6, 1e-4, 1e-3, 0.0015, 0.002, 0.01] {
        let s = Elastic::from_stiffnesses(kappa, 0.0).unwrap();
        let modes = solve(&s, &s, 4).unwrap();
        assert_eq!(modes.rigid_body_count(), 0, "kappa {kappa}");
        let nu: Vec<f64> = modes.mu().iter().map(|m| m.powi(4)).collect();
        assert!(
            (nu[0] / (2.0 * kappa) - 1.0).abs() < 50.0 * kappa,
            "kappa {kappa}: {nu:?}"
        );
        assert!(
            (nu[1] / (6.0 * kappa) - 1.0).abs() < 50.0 * kappa,
            "kappa {kappa}: {nu:?}"
        );
        // The elastic modes are only slightly stiffened.
        assert!(close(modes.mu()[2], 4.730040744862704, 10.0 * kappa));
    }
    // Monotone in κ and never a missed or doubled root: exactly two roots
    // below μ = 2 for every κ of a fine sweep through the scan start.
    // A missed or doubled root would shift the indices: a jump. Each μ_i
    // must rise with κ, by little per step of a fine sweep from 1e-10 to
    // 1e4 (through MU_SCAN_START, the π/8 brackets and KRYLOV_MU_MAX), and
    // the pair below μ = 1 is always two roots for κ < 0.05.
    let mut last = [0.0; 4];
    for k in 0..=280 {
        let kappa = 1e-10 * 10f64.powf(k as f64 / 20.0);
        let s = Elastic::from_stiffnesses(kappa, 0.0).unwrap();
        let modes = solve(&s, &s, 4).unwrap();
        for i in 0..4 {
            let mu = modes.mu()[i];
            assert!(mu > last[i], "kappa {kappa}: mode {i} {mu} <= {}", last[i]);
            if k > 0 {
                assert!(
                    mu < 1.2 * last[i].max(0.01),
                    "kappa {kappa}: mode {i} jumped"
                );
            }
            last[i] = mu;
        }
        if kappa < 0.05 {
            assert!(modes.mu()[1] < 1.0, "kappa {kappa}: {:?}", modes.mu());
        }
    }
}

#[test]
fn elastic_limits_are_bit_identical_to_the_classical_ends() {
    let limits: [(f64, f64, &dyn BoundaryCondition); 4] = [
        (0.0, 0.0, &Free),
        (1.0, 0.0, &SimplySupported),
        (1.0, 1.0, &Clamped),
        (0.0, 1.0, &Guided),
    ];
    let others: [&dyn BoundaryCondition; 5] = [
        &Free,
        &SimplySupported,
        &Clamped,
        &Guided,
        &RotationalSpring::from_factor(0.4).unwrap(),
    ];
    for (t, r, classical) in limits {
        let e = Elastic::from_factors(t, r).unwrap();
        for other in others {
            for n in [1, 7, 40] {
                let a = solve(&e, other, n).unwrap();
                let b = solve(classical, other, n).unwrap();
                assert_eq!(a.mu(), b.mu(), "t={t} r={r} vs {}", other.name());
                for i in 0..n {
                    assert_eq!(a.coefficients(i), b.coefficients(i));
                }
                let a = solve(other, &e, n).unwrap();
                let b = solve(other, classical, n).unwrap();
                assert_eq!(a.mu(), b.mu(), "flipped t={t} r={r} vs {}", other.name());
            }
        }
    }
    // t = 1 with a rotational spring is the paper's torsion spring.
    for r in [0.01, 0.5, 0.99] {
        let e = Elastic::from_factors(1.0, r).unwrap();
        let s = RotationalSpring::from_factor(r).unwrap();
        assert_eq!(
            solve(&e, &e, 30).unwrap().mu(),
            solve(&s, &s, 30).unwrap().mu()
        );
    }
}
