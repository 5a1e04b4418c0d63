//! Classical beam eigenvalues by spectral integration, through the
//! stability analyzer every command uses.

use pipedyn_collocation::{CollocationModel, DEFAULT_POINTS};
use pipedyn_eigen::{Clamped, Free, SimplySupported};
use pipedyn_flow::TwoPhaseState;
use pipedyn_stability::{StabilityAnalyzer, orders};

fn still() -> TwoPhaseState {
    TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).unwrap()
}

fn lowest(model: &CollocationModel, k: usize) -> Vec<f64> {
    let mut an = StabilityAnalyzer::new(model);
    orders(an.frequencies(0.0).unwrap())
        .iter()
        .take(k)
        .map(|o| o.omega.re)
        .collect()
}

/// Source: the cantilever roots λ_n of 1 + cos λ cosh λ = 0 (Blevins,
/// *Formulas for natural frequency and mode shape*, table 8-1):
/// λ₁ = 1.8751040687119611, λ₂ = 4.694091132974175, λ₃ = 7.854757438237613;
/// ω = λ² with no flow and no gravity.
#[test]
fn clamped_free_beam_has_the_classical_frequencies() {
    let m = CollocationModel::new(&Clamped, &Free, DEFAULT_POINTS, still()).unwrap();
    let w = lowest(&m, 3);
    let exact = [1.8751040687119611_f64, 4.694091132974175, 7.854757438237613].map(|l| l * l);
    for (i, (w, e)) in w.iter().zip(exact).enumerate() {
        eprintln!("clamped-free ω{} = {w:.15} ({:.1e})", i + 1, w - e);
    }
    assert!(
        (w[0] - exact[0]).abs() < 1e-12,
        "ω1 {} ({:.1e})",
        w[0],
        w[0] - exact[0]
    );
    assert!((w[1] - exact[1]).abs() < 1e-10, "ω2 {}", w[1]);
    assert!((w[2] - exact[2]).abs() < 1e-10, "ω3 {}", w[2]);
}

/// Source: pinned–pinned beam, ω_n = (nπ)² (closed form).
#[test]
fn pinned_pinned_beam_has_frequencies_n_pi_squared() {
    let m =
        CollocationModel::new(&SimplySupported, &SimplySupported, DEFAULT_POINTS, still()).unwrap();
    let w = lowest(&m, 4);
    for (i, w) in w.iter().enumerate() {
        let e = ((i + 1) as f64 * std::f64::consts::PI).powi(2);
        eprintln!("pinned-pinned ω{} = {w:.15} ({:.1e})", i + 1, w - e);
        assert!((w - e).abs() < 1e-10 * e, "ω{} {w} vs {e}", i + 1);
    }
}
