//! Single-phase, gravity-free limits (γ = 0, ε_g = 0): the divergence
//! velocity of a pipe conveying fluid is π (pinned–pinned), 2π
//! (clamped–clamped) and the first root of tan u = u, 4.4934, for
//! clamped–pinned (Païdoussis, *Fluid–Structure Interactions*, vol. 1, §3.3),
//! for any mass ratio β.

use pipedyn_eigen::{BoundaryCondition, Clamped, SimplySupported, solve};
use pipedyn_flow::TwoPhaseState;
use pipedyn_stability::critical_gamma;
use pipedyn_transform::GittOperators;
use std::f64::consts::PI;

/// First positive root of tan u = u, to 1e-15 (Newton, checked by hand).
const TAN_ROOT: f64 = 4.493_409_457_909_064;

fn gamma_cr(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    n: usize,
    beta: f64,
) -> f64 {
    let modes = solve(top, bottom, n).unwrap();
    let state = TwoPhaseState::dimensionless(beta, 0.0, 0.0, 0.0).unwrap();
    let model = GittOperators::assemble(&modes).bind(state);
    critical_gamma(&model, 20.0)
        .unwrap()
        .expect("diverges below 20")
}

#[test]
fn tan_root_is_right() {
    assert!((TAN_ROOT.tan() - TAN_ROOT).abs() < 1e-12);
}

#[test]
fn classical_divergence_velocities() {
    let cases: [(&str, &dyn BoundaryCondition, &dyn BoundaryCondition, f64); 3] = [
        ("SS", &SimplySupported, &SimplySupported, PI),
        ("CC", &Clamped, &Clamped, 2.0 * PI),
        ("CP", &Clamped, &SimplySupported, TAN_ROOT),
    ];
    for beta in [0.0, 0.2, 0.5, 0.8] {
        for (name, top, bottom, exact) in cases {
            let g20 = gamma_cr(top, bottom, 20, beta);
            let g30 = gamma_cr(top, bottom, 30, beta);
            assert!(
                (g20 - exact).abs() < 1e-5,
                "{name} β={beta} N=20: {g20} vs {exact}"
            );
            assert!(
                (g30 - exact).abs() < 1e-6,
                "{name} β={beta} N=30: {g30} vs {exact}"
            );
            if name == "CC" {
                // Galerkin truncation overestimates: convergence from above.
                assert!(g20 >= g30 && g30 >= exact - 1e-12, "{name}: {g20} {g30}");
            }
        }
    }
}
