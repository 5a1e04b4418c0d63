//! The exact modal time response against an adaptive Runge–Kutta
//! integrator (ode_solvers), on the paper's Figure 3 setting: Γ_l = 4,
//! ε_g = 0.5, w(1/2, τ) for τ ∈ [290, 300].

use std::f64::consts::PI;

use ode_solvers::{DVector, Dop853, System};
use pipedyn::Case;
use pipedyn::response::{ResponseError, free_response};

/// w̄'' + C w̄' + K w̄ = 0 as a first-order system y = (w̄, w̄').
struct Truncated {
    n: usize,
    k: Vec<f64>,
    c: Vec<f64>,
}

impl System<f64, DVector<f64>> for Truncated {
    fn system(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let n = self.n;
        for i in 0..n {
            dy[i] = y[n + i];
            let mut acc = 0.0;
            for j in 0..n {
                acc += self.k[i * n + j] * y[j] + self.c[i * n + j] * y[n + j];
            }
            dy[n + i] = -acc;
        }
    }
}

fn integrate(case: &Case, gamma_l: f64, v0: f64, tau_end: f64) -> Vec<f64> {
    let modes = case.beam_modes().unwrap();
    let model = case.model().unwrap();
    let n = model.order();
    let sys = model.system(gamma_l);
    let k = (0..n * n).map(|p| sys.stiffness[(p / n, p % n)]).collect();
    let c = (0..n * n).map(|p| sys.damping[(p / n, p % n)]).collect();
    let v = model.operators().project(&modes, |x| v0 * (PI * x).sin());
    let mut y0 = DVector::zeros(2 * n);
    for i in 0..n {
        y0[n + i] = v[i];
    }
    let mut stepper = Dop853::from_param(
        Truncated { n, k, c },
        0.0,
        tau_end,
        tau_end,
        y0,
        1e-13,
        1e-15,
        0.9,
        0.0,
        0.333,
        6.0,
        tau_end,
        0.0,
        50_000_000,
        1000,
        ode_solvers::OutputType::Sparse,
    );
    stepper.integrate().expect("the integrator converges");
    let y = stepper.y_out().last().unwrap();
    (0..n).map(|i| y[i]).collect()
}

fn compare_at_300(case: &Case) {
    let exact = free_response(case, 4.0, 1.0).unwrap();
    let reference = integrate(case, 4.0, 1.0, 300.0);
    let modal = exact.modal(300.0);
    let modes = exact.beam_modes();
    let mut w_ref = 0.0;
    for (i, (a, b)) in modal.iter().zip(&reference).enumerate() {
        assert!(
            (a - b).abs() < 1e-8,
            "w̄_{i}(300): exact {a}, integrator {b}"
        );
        w_ref += modes.value(i, 0.5) * b;
    }
    let w = exact.deflection(0.5, 300.0);
    assert!(
        (w - w_ref).abs() < 1e-8,
        "w(1/2, 300): exact {w}, integrator {w_ref}"
    );
    // The trace of Figure 3 is a bounded oscillation of amplitude ~ v0/ω₁.
    let taus: Vec<f64> = (0..=100).map(|i| 290.0 + 0.1 * i as f64).collect();
    let trace = exact.trace(0.5, &taus).unwrap();
    let peak = trace.iter().fold(0.0_f64, |m, w| m.max(w.abs()));
    assert!(peak > 1e-3 && peak < 1.0, "peak {peak}");
}

/// The paper's case (N_W = 10, r1 = r2 = 0.5). The integrator (8th order,
/// rtol 1e-13) agrees to ≈ 5e-12; it takes a few seconds because the
/// highest mode oscillates at ω ≈ μ_10² ≈ 1000.
#[test]
fn exact_response_matches_an_adaptive_integrator_at_tau_300() {
    compare_at_300(&Case::default_case());
}

/// Clamped–clamped limit (r = 1), fewer modes.
#[test]
fn exact_response_matches_for_clamped_ends() {
    let case = Case::default_case()
        .with_overrides(&[
            ("boundary.top.r".into(), "1".into()),
            ("boundary.bottom.r".into(), "1".into()),
            ("solver.modes".into(), "4".into()),
        ])
        .unwrap();
    compare_at_300(&case);
}

#[test]
fn unstable_response_grows() {
    let case = Case::default_case()
        .with_override("solver.modes", "4")
        .unwrap();
    // Beyond the first divergence (≈ 6.49) the response grows.
    let r = free_response(&case, 7.5, 1.0).unwrap();
    let early = r.deflection(0.5, 1.0).abs();
    let late = r.deflection(0.5, 20.0).abs();
    assert!(late > 100.0 * early, "{early} -> {late}");
    assert!(matches!(
        r.trace(0.5, &[1e6]),
        Err(ResponseError::Overflow { .. })
    ));
}

#[test]
fn defective_point_is_an_error_not_garbage() {
    let case = Case::default_case()
        .with_override("solver.modes", "4")
        .unwrap();
    let model = case.model().unwrap();
    let cr = pipedyn::stability::critical_gamma(&model, 30.0)
        .unwrap()
        .unwrap();
    // At the divergence point two eigenvalues meet at 0 (a Jordan block).
    assert!(matches!(
        free_response(&case, cr, 1.0),
        Err(ResponseError::IllConditioned { .. })
    ));
    // Slightly away from it the modal solution is accurate again.
    let near = free_response(&case, cr + 1e-2, 1.0).unwrap();
    assert!(near.residual() < 1e-12 && near.cancellation() < 1e4);
}
