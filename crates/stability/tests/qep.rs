//! QEP solutions: closed forms, residuals, spectral symmetry and ordering.

use faer::Mat;
use pipedyn_eigen::{RotationalSpring, SimplySupported, solve};
use pipedyn_flow::TwoPhaseState;
use pipedyn_stability::{
    ComplexFrequency, QepSolver, Slot, StabilityAnalyzer, orders, pattern, scaled_residual,
};
use pipedyn_transform::{GittOperators, TruncatedModel};
use std::f64::consts::PI;

fn model(r1: f64, r2: f64, n: usize, state: TwoPhaseState) -> TruncatedModel {
    let top = RotationalSpring::from_factor(r1).unwrap();
    let bottom = RotationalSpring::from_factor(r2).unwrap();
    GittOperators::assemble(&solve(&top, &bottom, n).unwrap()).bind(state)
}

/// The paper's ε_g = 0.5 groups (docs/model.md §4), as a dimensionless state.
fn paper_like() -> TwoPhaseState {
    TwoPhaseState::dimensionless(0.338233, 4.0588e-4, 53.1663, 0.0346).unwrap()
}

#[test]
fn beam_alone_gives_mu_squared() {
    // No flow, no gravity: ω_i = ±μ_i² = ±(iπ)² for SS.
    let modes = solve(&SimplySupported, &SimplySupported, 8).unwrap();
    let state = TwoPhaseState::dimensionless(0.3, 0.0, 0.0, 0.0).unwrap();
    let m = GittOperators::assemble(&modes).bind(state);
    let mut an = StabilityAnalyzer::new(&m);
    let f = an.frequencies(0.0).unwrap().to_vec();
    assert_eq!(f.len(), 16);
    let positive: Vec<_> = f.iter().filter(|w| w.re > 0.0).collect();
    for (i, w) in positive.iter().enumerate() {
        let exact = ((i + 1) as f64 * PI).powi(2);
        assert!((w.re - exact).abs() < 1e-9 * exact, "{i}: {w:?}");
        assert!(w.im.abs() < 1e-9 * exact);
    }
}

#[test]
fn residuals_are_at_rounding_level() {
    for (r1, r2, g) in [
        (0.5, 0.5, 4.0),
        (0.01, 0.99, 7.0),
        (0.3, 0.7, 9.0),
        (0.99, 0.01, 13.9),
    ] {
        let m = model(r1, r2, 12, paper_like());
        let sys = m.system(g);
        let mut solver = QepSolver::new(12);
        let modes = solver.eigenpairs(&sys).unwrap();
        assert_eq!(modes.len(), 24);
        for md in &modes {
            let r = scaled_residual(&sys, md.omega, &md.vector);
            assert!(
                r < 1e-12,
                "r=({r1},{r2}) Γ={g}: residual {r:e} at {:?}",
                md.omega
            );
        }
        // Eigenvalues-only and with-vectors agree.
        let only = solver.frequencies(&sys).unwrap();
        for (a, b) in only.iter().zip(&modes) {
            assert!((a.re - b.omega.re).abs() < 1e-8 * a.abs().max(1.0));
            assert!((a.im - b.omega.im).abs() < 1e-8 * a.abs().max(1.0));
        }
    }
}

#[test]
fn spectrum_is_hamiltonian_and_sorted() {
    // Gyroscopic conservative: with ω, also −ω̄ (and ω̄, −ω) are eigenvalues.
    let m = model(0.3, 0.5, 10, paper_like());
    let mut an = StabilityAnalyzer::new(&m);
    for g in [0.0, 4.0, 7.0, 9.0, 12.0, 14.5] {
        let f = an.frequencies(g).unwrap().to_vec();
        let scale = f.iter().fold(1.0_f64, |s, w| s.max(w.abs()));
        for w in &f {
            let mirror = f
                .iter()
                .map(|v| (v.re + w.re).hypot(v.im - w.im))
                .fold(f64::INFINITY, f64::min);
            assert!(mirror < 1e-7 * scale, "Γ={g}: no −conj partner for {w:?}");
        }
        for pair in f.windows(2) {
            assert!(
                pair[0].re <= pair[1].re + 1e-9 * scale,
                "not ascending: {pair:?}"
            );
        }
        // Slots sum to N: every eigenvalue accounted for.
        assert_eq!(orders(&f).len(), 10, "Γ={g}: {}", pattern(&f, 10));
    }
}

#[test]
fn non_identity_mass_is_honoured() {
    // M = 4I (and C doubled) halves every frequency. A non-identity mass
    // takes the general companion path: the small dense QR for 2N ≤ 48,
    // faer above.
    for n in [6, 30] {
        let m = model(0.5, 0.5, n, paper_like());
        let mut sys = m.system(3.0);
        let mut solver = QepSolver::new(n);
        let base = solver.frequencies(&sys).unwrap();
        sys.mass = Mat::from_fn(n, n, |i, j| if i == j { 4.0 } else { 0.0 });
        sys.damping = &sys.damping * faer::Scale(2.0);
        let scaled = solver.frequencies(&sys).unwrap();
        let scale = base.iter().fold(1.0_f64, |s, w| s.max(w.abs()));
        for (a, b) in base.iter().zip(&scaled) {
            assert!(
                (a.re - 2.0 * b.re).abs() < 1e-9 * scale,
                "N={n}: {a:?} {b:?}"
            );
            assert!(
                (a.im - 2.0 * b.im).abs() < 1e-9 * scale,
                "N={n}: {a:?} {b:?}"
            );
        }
    }
}

#[test]
fn classification_of_synthetic_spectra() {
    let w = ComplexFrequency::new;
    // Divergent pair, a flutter quadruple, two stable pairs.
    let f = vec![
        w(-30.0, 0.0),
        w(-20.0, 2.0),
        w(-20.0, -2.0),
        w(-5.0, 0.0),
        w(0.0, -3.0),
        w(0.0, 3.0),
        w(5.0, 0.0),
        w(20.0, -2.0),
        w(20.0, 2.0),
        w(30.0, 0.0),
    ];
    assert_eq!(pattern(&f, 5).to_string(), "DSFfS");
    let o = orders(&f);
    assert_eq!(o[0].slot, Slot::Divergent);
    assert_eq!(o[0].omega, w(0.0, -3.0));
    assert_eq!(o[2].omega, w(20.0, -2.0));
    assert_eq!(pattern(&f, 2).to_string(), "DS");
}

#[test]
fn bad_arguments_are_errors() {
    let m = model(0.5, 0.5, 4, paper_like());
    let mut an = StabilityAnalyzer::new(&m);
    for g in [f64::NAN, -1.0, f64::INFINITY] {
        let e = an.frequencies(g).unwrap_err().to_string();
        assert!(e.contains("gamma_l"), "{e}");
    }
    let mut solver = QepSolver::new(5);
    assert!(solver.frequencies(&m.system(1.0)).is_err());
}

/// The 2N eigenvalues of the unscaled companion [[0, I], [−K, −C]] by faer's
/// general eigensolver, as ω = −iλ.
fn companion_reference(sys: &pipedyn_transform::TruncatedSystem) -> Vec<ComplexFrequency> {
    let n = sys.order();
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -sys.stiffness[(i - n, j)],
        (false, false) => -sys.damping[(i - n, j - n)],
    });
    let mut w: Vec<ComplexFrequency> = a
        .eigenvalues()
        .unwrap()
        .into_iter()
        .map(|l| ComplexFrequency::new(l.im, -l.re))
        .collect();
    pipedyn_stability::sort_frequencies(&mut w);
    w
}

#[test]
fn structured_solver_matches_the_general_companion_solver() {
    // The N × N square-reduced (Hamiltonian) solver against faer's dense
    // 2N × 2N eigensolver, away from eigenvalue collisions where both are
    // accurate to ~1e-12 of the spectral scale.
    for (r1, r2) in [(0.01, 0.01), (0.5, 0.5), (0.99, 0.3), (0.0, 1.0)] {
        for n in [4, 10, 16, 30] {
            let m = model(r1, r2, n, paper_like());
            let mut solver = QepSolver::new(n);
            for g in [0.0, 2.5, 4.0, 6.0, 7.7, 9.9, 12.5, 14.7] {
                let sys = m.system(g);
                let ours = solver.frequencies(&sys).unwrap();
                let reference = companion_reference(&sys);
                let scale = reference.iter().fold(1.0_f64, |s, w| s.max(w.abs()));
                assert_eq!(ours.len(), reference.len());
                // Element by element in the documented order: no root missing
                // or duplicated.
                for (w, v) in ours.iter().zip(&reference) {
                    let d = (v.re - w.re).hypot(v.im - w.im);
                    assert!(
                        d < 1e-9 * scale,
                        "r=({r1},{r2}) N={n} Γ={g}: {w:?} vs reference {v:?} ({d:e})"
                    );
                }
                // The unstructured reference is Hamiltonian too: with ω,
                // also −ω̄ (a property of the physics, not of our solver).
                for w in &reference {
                    let mirror = reference
                        .iter()
                        .map(|v| (v.re + w.re).hypot(v.im - w.im))
                        .fold(f64::INFINITY, f64::min);
                    assert!(mirror < 1e-8 * scale, "Γ={g}: no −conj partner for {w:?}");
                }
            }
        }
    }
}
