//! Mode shapes, initial conditions and energies (issue 15), each against an
//! independent result: closed-form beam eigenfunctions, the classical
//! cantilever flutter of Gregory & Païdoussis (1966; Païdoussis, *Fluid–
//! Structure Interactions* vol. 1, 1998, §3.5: u_cf ≈ 5.59 at β = 0.2,
//! γ = 0), and the energy balance of a gyroscopic conservative system.

use std::f64::consts::PI;

use pipedyn::Case;
use pipedyn::eigen::{
    BeamModes, BoundaryCondition, Clamped, RotationalSpring, SimplySupported, solve,
};
use pipedyn::flow::TwoPhaseState;
use pipedyn::response::{
    InitialShape, ResponseError, Samples, free_response, free_response_from, free_response_from_of,
    free_response_of, initial,
};
use pipedyn::shapes::{mode_shapes, mode_shapes_of};
use pipedyn::stability::QepSolver;
use pipedyn::transform::{GittOperators, TruncatedModel};

/// A free end: X'' = X''' = 0 (no moment, no shear; a pipe discharging
/// from its free end adds no boundary term, docs/model.md §other ends).
#[derive(Debug)]
struct Free;

impl BoundaryCondition for Free {
    fn name(&self) -> &'static str {
        "free (test)"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    }
}

/// One phase with mass ratio β, gravity γ: the classical groups.
fn built(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    n: usize,
    beta: f64,
    gamma: f64,
) -> (BeamModes, TruncatedModel) {
    let modes = solve(top, bottom, n).unwrap();
    let state = TwoPhaseState::dimensionless(beta, 0.0, gamma, 0.0).unwrap();
    let model = GittOperators::assemble(&modes).bind(state);
    (modes, model)
}

fn grid(points: usize) -> Vec<f64> {
    (0..points)
        .map(|j| j as f64 / (points - 1) as f64)
        .collect()
}

/// Closed form: pinned–pinned beam, no flow, no gravity — the first mode is
/// sin(πx) (X̃_1 = √2 sin(πx), normalized to max 1).
#[test]
fn pinned_pinned_first_shape_is_sin_pi_x() {
    let (modes, model) = built(&SimplySupported, &SimplySupported, 8, 0.3, 0.0);
    // A grid without x = 1/2: the normalization must not depend on it.
    let x = grid(40);
    let shapes = mode_shapes_of(&model, &modes, 0.0, 2, &x).unwrap();
    let s = &shapes.shapes[0];
    assert!((s.omega.re - PI * PI).abs() < 1e-9 && s.omega.im.abs() < 1e-9);
    assert!((s.x_max - 0.5).abs() < 1e-6, "x_max = {}", s.x_max);
    for (xv, w) in x.iter().zip(&s.values) {
        assert!((w.re - (PI * xv).sin()).abs() < 1e-10, "x = {xv}: {w}");
        assert!(w.im.abs() < 1e-10, "x = {xv}: {w}");
    }
    // The second, sin(2πx) up to sign, peaks at 1/4 or 3/4 with |w| = 1.
    let s2 = &shapes.shapes[1];
    assert!((s2.omega.re - 4.0 * PI * PI).abs() < 1e-8);
    let peak = s2.values.iter().fold(0.0_f64, |m, w| m.max(w.norm()));
    assert!(peak <= 1.0 + 1e-12);
    for (xv, w) in x.iter().zip(&s2.values) {
        let exact = (2.0 * PI * xv).sin() * (2.0 * PI * s2.x_max).sin().signum();
        assert!((w.re - exact).abs() < 1e-9, "x = {xv}: {w} vs {exact}");
    }
}

/// Gregory & Païdoussis: the clamped–free pipe at β = 0.2, γ = 0 loses
/// stability by single-mode flutter at u_cf ≈ 5.59. Just above it (Γ = 5.7)
/// the growing mode is a travelling wave: its phase changes monotonically
/// along the pipe, by more than π/4.
#[test]
fn cantilever_flutter_mode_is_a_travelling_wave() {
    let (modes, model) = built(&Clamped, &Free, 10, 0.2, 0.0);
    let mut solver = QepSolver::new(10);
    let growing = |g: f64, solver: &mut QepSolver| {
        solver
            .frequencies(&model.system(g))
            .unwrap()
            .iter()
            .any(|w| w.im < -1e-9 && w.re > 1e-9)
    };
    assert!(!growing(5.45, &mut solver), "stable below u_cf ≈ 5.59");
    assert!(growing(5.7, &mut solver), "flutter above u_cf ≈ 5.59");
    let x = grid(101);
    let shapes = mode_shapes_of(&model, &modes, 5.7, 4, &x).unwrap();
    let unstable = shapes
        .shapes
        .iter()
        .find(|s| s.omega.im < 0.0 && s.omega.re > 0.0)
        .expect("a growing flutter mode among the lowest four orders");
    // Skip x = 0, where the clamped end holds w = 0 and the phase is undefined.
    let phase = unstable.phase();
    let phase = &phase[1..];
    let steps: Vec<f64> = phase.windows(2).map(|w| w[1] - w[0]).collect();
    let rising = steps.iter().all(|d| *d >= 0.0);
    let falling = steps.iter().all(|d| *d <= 0.0);
    assert!(rising || falling, "phase not monotonic: {phase:?}");
    let span = (phase[phase.len() - 1] - phase[0]).abs();
    assert!(span > PI / 4.0, "phase varies by {span} only");
    // A stable standing mode of a conservative system is real: contrast.
    let (m2, model2) = built(&Clamped, &Free, 10, 0.2, 0.0);
    let still = mode_shapes_of(&model2, &m2, 0.0, 1, &x).unwrap();
    let p = still.shapes[0].phase();
    let spread = p[1..].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(
        spread < 1e-8,
        "the no-flow cantilever mode is real: {spread}"
    );
}

/// With Γ_l = 0 and γ = 0, K = diag(μ⁴) and C = 0, so w(x, 0) = X̃_1(x)
/// evolves as X̃_1(x) cos(μ₁² τ) exactly, for any ends.
#[test]
fn mode_one_initial_displacement_is_a_pure_cosine_for_any_ends() {
    let spring = RotationalSpring::from_factor(0.5).unwrap();
    let ends: [(&dyn BoundaryCondition, &dyn BoundaryCondition); 4] = [
        (&SimplySupported, &SimplySupported),
        (&Clamped, &Clamped),
        (&Clamped, &Free),
        (&spring, &SimplySupported),
    ];
    let taus: Vec<f64> = (0..=400).map(|k| 0.25 * k as f64).collect();
    for (top, bottom) in ends {
        let (modes, model) = built(top, bottom, 8, 0.3, 0.0);
        let w1 = modes.mu()[0].powi(2);
        let r = free_response_from_of(
            &model,
            &modes,
            0.0,
            &InitialShape::BeamMode {
                k: 1,
                amplitude: 1.0,
            },
            &InitialShape::Zero,
        )
        .unwrap();
        assert_eq!(r.projection_errors(), (0.0, 0.0));
        let x = 0.37;
        let trace = r.trace(x, &taus).unwrap();
        for (tau, w) in taus.iter().zip(&trace) {
            let exact = modes.value(0, x) * (w1 * tau).cos();
            assert!(
                (w - exact).abs() < 1e-9,
                "{}–{} at τ = {tau}: {w} vs {exact}",
                top.name(),
                bottom.name()
            );
        }
    }
}

/// No flow, a conservative system: E = T + V_s + V_g is constant to 1e-9
/// relative over τ ∈ [0, 100] (paper's pipe with springs and gravity, and a
/// hanging cantilever with gravity), and the flow does no work.
#[test]
fn energy_is_conserved_without_flow() {
    let taus: Vec<f64> = (0..=1000).map(|k| 0.1 * k as f64).collect();
    let case = Case::default_case();
    let r = free_response_from(
        &case,
        0.0,
        &InitialShape::Sine {
            k: 2,
            amplitude: 0.3,
        },
        &InitialShape::Sine {
            k: 1,
            amplitude: 1.0,
        },
    )
    .unwrap();
    let (modes, model) = built(&Clamped, &Free, 8, 0.2, 10.0);
    let r2 = free_response_from_of(
        &model,
        &modes,
        0.0,
        &InitialShape::BeamMode {
            k: 2,
            amplitude: 0.1,
        },
        &InitialShape::Sine {
            k: 1,
            amplitude: 1.0,
        },
    )
    .unwrap();
    for r in [r, r2] {
        let e = r.energies(&taus).unwrap();
        let e0 = e[0].total;
        assert!(e0 > 0.0 && e[0].gravity > 0.0);
        for p in &e {
            assert!(
                (p.total - e0).abs() < 1e-9 * e0,
                "τ = {}: E = {} vs {e0}",
                p.tau,
                p.total
            );
            assert!(p.flow_work.abs() < 1e-9 * e0);
            assert!(p.kinetic >= 0.0 && p.strain >= 0.0);
        }
        // Energy moves between kinetic and potential: a real test of T.
        let tmin = e.iter().fold(f64::INFINITY, |m, p| m.min(p.kinetic));
        assert!(tmin < 0.5 * e0);
    }
}

/// With flow, E changes, by exactly the work of the flow, and — since the
/// paper's pipe (w = 0 at both ends) is gyroscopic conservative — that
/// work is minus the change of the centrifugal potential ½ S w̄ᵀ A w̄
/// (S = Σ Γ_k², A symmetric, C skew: the Coriolis force does no work).
#[test]
fn flow_changes_the_energy_by_the_work_it_does() {
    let case = Case::default_case();
    let gamma_l = 4.0;
    let r = free_response(&case, gamma_l, 1.0).unwrap();
    let model = case.model().unwrap();
    let s = model.loading(gamma_l).velocity_sq_sum;
    let a = model.operators().a();
    let n = r.order();
    let taus: Vec<f64> = (0..=500).map(|k| 0.2 * k as f64).collect();
    let e = r.energies(&taus).unwrap();
    let e0 = e[0].total;
    let centrifugal = |tau: f64| {
        let q = r.modal(tau);
        let mut v = 0.0;
        for i in 0..n {
            for j in 0..n {
                v += q[i] * 0.5 * (a[(i, j)] + a[(j, i)]) * q[j];
            }
        }
        0.5 * s * v
    };
    let c0 = centrifugal(0.0);
    let mut largest_change = 0.0_f64;
    for p in &e {
        largest_change = largest_change.max((p.total - e0).abs());
        assert!(
            (p.total - e0 - p.flow_work).abs() < 1e-9 * e0,
            "balance at τ = {}",
            p.tau
        );
        let hamiltonian = -(centrifugal(p.tau) - c0);
        assert!(
            (p.flow_work - hamiltonian).abs() < 1e-9 * e0,
            "τ = {}: W = {} vs −Δ(½ S qᵀAq) = {hamiltonian}",
            p.tau,
            p.flow_work
        );
    }
    assert!(largest_change > 1e-2 * e0, "{largest_change}");
}

/// The default initial condition through the general path is the same
/// computation, bit for bit.
#[test]
fn default_initial_condition_is_unchanged() {
    let case = Case::default_case()
        .with_override("solver.modes", "6")
        .unwrap();
    let modes = case.beam_modes().unwrap();
    let model = case.model().unwrap();
    let old = free_response_of(&model, &modes, 4.0, 0.7).unwrap();
    let new = free_response_from(
        &case,
        4.0,
        &InitialShape::from_name("w0", "zero").unwrap(),
        &InitialShape::Sine {
            k: 1,
            amplitude: 0.7,
        },
    )
    .unwrap();
    for tau in [0.0, 1.5, 290.0] {
        assert_eq!(
            old.deflection(0.3, tau).to_bits(),
            new.deflection(0.3, tau).to_bits()
        );
    }
}

/// Projections: sin(πx) lies in the pinned–pinned basis (error ≈ 0);
/// linear samples of it give ∫ √2 sin² = 1/√2 to the interpolation error
/// h²π²/8; a sine against spring ends leaves a reported remainder.
#[test]
fn projections_and_their_errors() {
    let (modes, model) = built(&SimplySupported, &SimplySupported, 6, 0.3, 0.0);
    let ops = model.operators();
    let p = initial::project(
        &InitialShape::from_name("v0", "sin:1").unwrap(),
        &modes,
        ops,
    )
    .unwrap();
    assert!((p.coefficients[0] - 0.5_f64.sqrt()).abs() < 1e-14);
    assert!(p.error < 1e-12, "{}", p.error);
    let x = grid(201);
    let v: Vec<f64> = x.iter().map(|x| (PI * x).sin()).collect();
    let samples = InitialShape::Samples(Samples::new(x, v).unwrap());
    let p = initial::project(&samples, &modes, ops).unwrap();
    let h: f64 = 1.0 / 200.0;
    assert!((p.coefficients[0] - 0.5_f64.sqrt()).abs() < h * h * PI * PI / 8.0);
    assert!(p.error > 0.0 && p.error < 1e-4, "{}", p.error);
    // sin(πx) has w'' = 0 at the ends but not the spring relation.
    let case = Case::default_case();
    let (m, o) = (case.beam_modes().unwrap(), case.model().unwrap());
    let p = initial::project(
        &InitialShape::from_name("w0", "sin:1").unwrap(),
        &m,
        o.operators(),
    )
    .unwrap();
    assert!(p.error > 1e-6 && p.error < 0.1, "{}", p.error);
    // A sine beyond the basis (k π > μ_N) is mostly lost, and says so.
    let p = initial::project(
        &InitialShape::Sine {
            k: 40,
            amplitude: 1.0,
        },
        &modes,
        ops,
    )
    .unwrap();
    assert!(p.error > 0.99, "{}", p.error);
}

#[test]
fn bad_initial_conditions_are_errors_naming_the_field() {
    for bad in ["sin:0", "sin", "mode:x", "cos:1", ""] {
        let e = InitialShape::from_name("w0", bad).unwrap_err();
        assert!(e.to_string().starts_with("w0 = "), "{e}");
    }
    assert!(matches!(
        Samples::new(vec![0.0, 0.5], vec![0.0, 1.0]),
        Err(ResponseError::OutOfRange { field: "x", .. })
    ));
    assert!(matches!(
        Samples::new(vec![0.0, 0.6, 0.5, 1.0], vec![0.0; 4]),
        Err(ResponseError::OutOfRange { field: "x", .. })
    ));
    assert!(matches!(
        Samples::new(vec![0.0, 1.0], vec![0.0, f64::NAN]),
        Err(ResponseError::OutOfRange { field: "value", .. })
    ));
    let case = Case::default_case();
    let e = free_response_from(
        &case,
        1.0,
        &InitialShape::BeamMode {
            k: 11,
            amplitude: 1.0,
        },
        &InitialShape::Zero,
    )
    .unwrap_err();
    assert!(matches!(e, ResponseError::OutOfRange { field: "w0", .. }));
    assert!(e.to_string().contains("beam mode number"), "{e}");
    assert!(mode_shapes(&case, 1.0, 0, 11).is_err());
    assert!(mode_shapes(&case, 1.0, 2, 1).is_err());
    assert!(mode_shapes(&case, f64::NAN, 2, 11).is_err());
}
