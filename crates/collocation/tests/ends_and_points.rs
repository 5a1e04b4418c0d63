//! End parts (tip mass, tension at a free end) and interior points (point
//! spring, point mass, point support) against closed forms.

mod common;

use common::{Support, lowest, mass, roots, spring};
use pipedyn_collocation::{CollocationModel, DEFAULT_POINTS, divergences};
use pipedyn_eigen::{Clamped, Free, SimplySupported};
use pipedyn_flow::TwoPhaseState;
use pipedyn_transform::{AxialTension, Term, TipMass};
use std::sync::Arc;

fn still() -> TwoPhaseState {
    TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).unwrap()
}

/// Source: the cantilever with a tip mass χ (Blevins, table 8-8; the
/// frequency equation of docs/model.md §13):
/// 1 + cos λ cosh λ + χλ(cos λ sinh λ − sin λ cosh λ) = 0, ω = λ², solved
/// here by Brent's method. The real `TipMass` term: its inertia enters the
/// bottom's shear relation as a λ² entry of a kept row.
#[test]
fn tip_mass_cantilever_has_the_closed_form_frequencies() {
    for chi in [0.1, 0.5, 1.0] {
        let f =
            |l: f64| 1.0 + l.cos() * l.cosh() + chi * l * (l.cos() * l.sinh() - l.sin() * l.cosh());
        let exact: Vec<f64> = roots(f, 0.1, 8.0, 800).iter().map(|l| l * l).collect();
        let terms: Vec<Arc<dyn Term>> = vec![Arc::new(TipMass::new(chi).unwrap())];
        let m =
            CollocationModel::with_terms(&Clamped, &Free, DEFAULT_POINTS, still(), &terms).unwrap();
        let w = lowest(&m, 0.0, 2);
        for (i, (w, e)) in w.iter().zip(&exact).enumerate() {
            eprintln!(
                "χ = {chi}: ω{} = {:.14} exact {e:.14} ({:.1e})",
                i + 1,
                w.re,
                (w.re - e) / e
            );
            assert!(
                (w.re - e).abs() < 1e-10 * e,
                "χ = {chi} ω{}: {w:?} vs {e}",
                i + 1
            );
            assert!(w.im.abs() < 1e-10 * e);
        }
    }
}

/// Source: the closed-form frequency equation of a cantilever under a
/// uniform dead tension T (w'''' − T w'' = ω² w, w(0) = w'(0) = 0,
/// w''(1) = 0, w'''(1) − T w'(1) = 0): w = A cosh ax + B sinh ax + C cos bx
/// plus D sin bx, a², b² = (√(T² + 4ω²) ± T)/2, the 4 × 4 determinant solved
/// here by Brent's method. `AxialTension::new(5.0)`: interior −T w'' and
/// the shear end part −T X' at the free end.
#[test]
fn tensioned_cantilever_has_the_closed_form_frequencies() {
    let t = 5.0;
    let det = |w: f64| {
        let r = (t * t + 4.0 * w * w).sqrt();
        let (a, b) = (((r + t) / 2.0).sqrt(), ((r - t) / 2.0).sqrt());
        // Columns A (cosh), B (sinh), C (cos), D (sin); rows w(0), w'(0),
        // w''(1), w'''(1) − T w'(1). Eliminate with w(0): C = −A, w'(0): D = −(a/b) B.
        let (ch, sh, c, s) = (a.cosh(), a.sinh(), b.cos(), b.sin());
        // w'' at 1: A(a² ch + b² c) + B(a² sh + a b s)
        let m11 = a * a * ch + b * b * c;
        let m12 = a * a * sh + a * b * s;
        // w''' − T w' at 1
        let m21 = a.powi(3) * sh - b.powi(3) * s - t * (a * sh + b * s);
        let m22 = a.powi(3) * ch + a * b * b * c - t * (a * ch - a * c);
        m11 * m22 - m12 * m21
    };
    let exact = roots(det, 0.5, 70.0, 7000);
    let terms: Vec<Arc<dyn Term>> = vec![Arc::new(AxialTension::new(t).unwrap())];
    let m = CollocationModel::with_terms(&Clamped, &Free, DEFAULT_POINTS, still(), &terms).unwrap();
    let w = lowest(&m, 0.0, 3);
    for (i, (w, e)) in w.iter().zip(&exact).enumerate() {
        eprintln!(
            "T = {t}: ω{} = {:.14} exact {e:.14} ({:.1e})",
            i + 1,
            w.re,
            (w.re - e) / e
        );
        assert!((w.re - e).abs() < 1e-8 * e, "ω{}: {w:?} vs {e}", i + 1);
    }
}

/// Source: a pinned–pinned beam with a point mass χ at mid-span; its
/// symmetric modes on [0, 1/2] (w(0) = w''(0) = 0, w'(1/2) = 0,
/// −2 w'''(1/2⁻) = χ ω² w(1/2)) give 4 cos(β/2) cosh(β/2) +
/// χβ(cos(β/2) sinh(β/2) − sin(β/2) cosh(β/2)) = 0, ω = β²; the
/// antisymmetric modes do not see the mass, ω = (2π)².
#[test]
fn point_mass_at_mid_span_has_the_closed_form_frequencies() {
    let chi = 0.7;
    let f = |b: f64| {
        let h = 0.5 * b;
        4.0 * h.cos() * h.cosh() + chi * b * (h.cos() * h.sinh() - h.sin() * h.cosh())
    };
    let first = roots(f, 0.5, 6.0, 600)[0].powi(2);
    let terms: Vec<Arc<dyn Term>> = vec![Arc::new(mass(0.5, chi))];
    let m = CollocationModel::with_terms(
        &SimplySupported,
        &SimplySupported,
        DEFAULT_POINTS,
        still(),
        &terms,
    )
    .unwrap();
    let w = lowest(&m, 0.0, 2);
    let second = (2.0 * std::f64::consts::PI).powi(2);
    eprintln!(
        "point mass: ω1 {:.14} ({first:.14}), ω2 {:.14} ({second:.14})",
        w[0].re, w[1].re
    );
    assert!((w[0].re - first).abs() < 1e-10 * first, "{w:?} vs {first}");
    assert!(
        (w[1].re - second).abs() < 1e-10 * second,
        "{w:?} vs {second}"
    );
}

/// Source: a beam pinned at both ends and supported at mid-span is two
/// pinned–clamped-symmetric spans: its first mode is a pinned–pinned span
/// of length 1/2, ω = (2π)², its second a clamped–pinned span of length
/// 1/2, ω = (2 × 3.926602312047919)².
#[test]
fn a_mid_span_support_gives_the_two_span_frequencies() {
    let terms: Vec<Arc<dyn Term>> = vec![Arc::new(Support(0.5))];
    let m = CollocationModel::with_terms(
        &SimplySupported,
        &SimplySupported,
        DEFAULT_POINTS,
        still(),
        &terms,
    )
    .unwrap();
    let w = lowest(&m, 0.0, 2);
    let exact = [
        (2.0 * std::f64::consts::PI).powi(2),
        (2.0 * 3.926_602_312_047_919_f64).powi(2),
    ];
    for (w, e) in w.iter().zip(exact) {
        assert!((w.re - e).abs() < 1e-10 * e, "{w:?} vs {e}");
    }
}

/// Source: the classical two-span column (pinned ends, an elastic or rigid
/// support at mid-span) under a compression P, with Γ² in the role of
/// P L²/EI for a pipe conveying fluid without gravity or Coriolis (β = 0,
/// γ = 0). The antisymmetric mode does not see the support and buckles at
/// Γ = 2π; the symmetric one, on [0, 1/2] with w = A sin Γx + C x,
/// w'(1/2) = 0 and the jump 2 w'''(1/2⁻) = k w(1/2), at the root of
/// 2Γ³ cos(Γ/2) + k (sin(Γ/2) − (Γ/2) cos(Γ/2)) = 0, solved here by Brent's
/// method: 5.412582 for k = 100, 8.985377 for k = 1e5 (the issue's
/// 8.98538, rounded), tending to twice the clamped–pinned root
/// 4.493409457909064 (8.986819, the 8.98682) for a rigid support. A
/// spring stiffer than 16π² (k = 16π² · 1.01, 1e4) makes the antisymmetric
/// mode first, Γ_cr = 2π.
#[test]
fn two_span_divergences_have_the_classical_values() {
    let state = TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).unwrap();
    let two_pi = 2.0 * std::f64::consts::PI;
    let pi2 = std::f64::consts::PI.powi(2);
    let symmetric = |k: f64| {
        let f = |g: f64| {
            2.0 * g.powi(3) * (0.5 * g).cos() + k * ((0.5 * g).sin() - 0.5 * g * (0.5 * g).cos())
        };
        roots(f, 0.5, 9.5, 9000)
    };
    let run = |term: Arc<dyn Term>| -> Vec<f64> {
        let m = CollocationModel::with_terms(
            &SimplySupported,
            &SimplySupported,
            DEFAULT_POINTS,
            state.clone(),
            &[term],
        )
        .unwrap();
        divergences(&m, 10.0).unwrap()
    };
    let check = |got: f64, want: f64, what: &str| {
        eprintln!(
            "{what}: {got:.12} (closed form {want:.12}, {:.1e})",
            got - want
        );
        assert!((got - want).abs() < 1e-6, "{what}: {got} vs {want}");
    };
    let soft = symmetric(100.0)[0];
    assert!((soft - 5.412582).abs() < 1e-6);
    check(run(Arc::new(spring(0.5, 100.0)))[0], soft, "k = 100, first");
    check(
        run(Arc::new(spring(0.5, 16.0 * pi2 * 1.01)))[0],
        two_pi,
        "k = 16π²·1.01, first",
    );
    check(run(Arc::new(spring(0.5, 1e4)))[0], two_pi, "k = 1e4, first");
    let stiff = run(Arc::new(spring(0.5, 1e5)));
    check(stiff[0], two_pi, "k = 1e5, first");
    let want = *symmetric(1e5).last().unwrap();
    assert!((want - 8.98538).abs() < 5e-6);
    check(stiff[1], want, "k = 1e5, second");
    let rigid = run(Arc::new(Support(0.5)));
    check(rigid[0], two_pi, "support, first");
    check(rigid[1], 2.0 * 4.493_409_457_909_064, "support, second");
}
