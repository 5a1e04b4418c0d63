//! Acceptance tests of issue 10's built-in terms, each against an
//! independent result named in the test.

use pipedyn::eigen::{BoundaryCondition, Clamped, RotationalSpring, SimplySupported, solve};
use pipedyn::flow::TwoPhaseState;
use pipedyn::numeric::brent;
use pipedyn::stability::{QepSolver, critical_gamma};
use pipedyn::transform::{
    AxialTension, ElasticFoundation, ExternalDamping, GittOperators, InternalDamping, Term,
    TipMass, TruncatedModel,
};
use std::f64::consts::PI;
use std::sync::Arc;

/// A free end, X'' = X''' = 0 in the outward coordinate (defined here; see
/// docs/model.md §10).
#[derive(Debug)]
struct Free;
impl BoundaryCondition for Free {
    fn name(&self) -> &'static str {
        "test-free"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    }
}

/// Single phase (β = 0.5, no gas) and γ.
fn single_phase(gamma: f64) -> TwoPhaseState {
    TwoPhaseState::dimensionless(0.5, 0.0, gamma, 0.0).unwrap()
}

fn model(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    n_w: usize,
    state: TwoPhaseState,
    terms: &[Arc<dyn Term>],
) -> TruncatedModel {
    GittOperators::assemble(&solve(top, bottom, n_w).unwrap())
        .bind_with_terms(state, terms)
        .unwrap()
}

/// Source: the closed form for a pinned–pinned pipe on a Winkler foundation
/// under uniform tension (docs/model.md §10; Païdoussis, *Fluid–Structure
/// Interactions* vol. 1, §3.3): with sine modes every term is diagonal and
/// mode n diverges at u² = n²π² + k*/(n²π²) + T*; the first divergence is
/// the minimum over n.
#[test]
fn foundation_and_tension_divergence_matches_the_closed_form() {
    for k_star in [0.0, 10.0, 100.0, 500.0] {
        for t_star in [-5.0, 0.0, 10.0] {
            let terms: Vec<Arc<dyn Term>> = vec![
                Arc::new(ElasticFoundation::new(k_star).unwrap()),
                Arc::new(AxialTension::new(t_star).unwrap()),
            ];
            let m = model(
                &SimplySupported,
                &SimplySupported,
                20,
                single_phase(0.0),
                &terms,
            );
            let (n_cr, exact) = (1..=20)
                .map(|n| {
                    let p = (n as f64 * PI).powi(2);
                    (n, p + k_star / p + t_star)
                })
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            let g = critical_gamma(&m, 20.0)
                .unwrap()
                .expect("diverges below 20");
            assert!(
                (g * g - exact).abs() < 1e-6,
                "k*={k_star} T*={t_star}: Γ² = {} vs {exact} (n = {n_cr})",
                g * g
            );
            // The critical mode: K(Γ_cr) is diagonal in the sine basis, and
            // its vanishing entry is mode n_cr's.
            let k = m.system(g).stiffness;
            let scale = (20.0 * PI).powi(4);
            let zero = (0..20)
                .min_by(|&i, &j| k[(i, i)].abs().total_cmp(&k[(j, j)].abs()))
                .unwrap();
            assert_eq!(zero + 1, n_cr, "k*={k_star} T*={t_star}");
            assert!(k[(zero, zero)].abs() < 1e-9 * scale);
            if k_star == 500.0 {
                assert_eq!(n_cr, 2, "k* = 500 diverges in the second mode");
            }
        }
    }
}

fn all_frequencies(m: &TruncatedModel, gamma_l: f64) -> Vec<pipedyn::stability::ComplexFrequency> {
    let mut solver = QepSolver::new(m.order());
    solver.frequencies(&m.system(gamma_l)).unwrap()
}

/// Source: divergence is static (ω = 0), so velocity-proportional damping
/// cannot move it: pinned–pinned, single phase, γ = 0 stays at Γ_cr = π
/// (the undamped classical value, Païdoussis §3.3). Checked both on K and on
/// the damped QEP's spectrum on either side of π.
#[test]
fn damping_leaves_the_divergence_at_pi() {
    let dampers: [Arc<dyn Term>; 2] = [
        Arc::new(InternalDamping::new(1e-3).unwrap()),
        Arc::new(ExternalDamping::new(0.5).unwrap()),
    ];
    for damper in dampers {
        let m = model(
            &SimplySupported,
            &SimplySupported,
            20,
            single_phase(0.0),
            &[Arc::clone(&damper)],
        );
        assert!(!m.structure().skew_damping, "damping is not gyroscopic");
        let g = critical_gamma(&m, 10.0).unwrap().unwrap();
        assert!((g - PI).abs() < 1e-6, "{}: Γ_cr = {g}", damper.describe());
        let below = all_frequencies(&m, PI * (1.0 - 1e-3));
        assert!(
            below.iter().all(|w| w.im > 0.0),
            "{}: {below:?}",
            damper.describe()
        );
        let above = all_frequencies(&m, PI * (1.0 + 1e-3));
        let growing: Vec<_> = above.iter().filter(|w| w.im < 0.0).collect();
        assert_eq!(growing.len(), 1, "{}: {above:?}", damper.describe());
        assert!(
            growing[0].re.abs() < 1e-8,
            "divergence, not flutter: {:?}",
            growing[0]
        );
    }
}

/// Source: a damped system without flow (C positive definite, K positive
/// definite) is asymptotically stable: every root decays, Im ω > 0
/// (Thomson–Tait; Païdoussis §3.2). Pinned, clamped, spring and free ends,
/// with and without gravity.
#[test]
fn every_root_of_a_damped_system_without_flow_decays() {
    let spring = RotationalSpring::from_factor(0.5).unwrap();
    let ends: [(&str, &dyn BoundaryCondition, &dyn BoundaryCondition); 4] = [
        ("SS", &SimplySupported, &SimplySupported),
        ("CC", &Clamped, &Clamped),
        ("RR", &spring, &spring),
        ("CF", &Clamped, &Free),
    ];
    let dampers: [Arc<dyn Term>; 2] = [
        Arc::new(InternalDamping::new(2e-3).unwrap()),
        Arc::new(ExternalDamping::new(0.1).unwrap()),
    ];
    for (name, top, bottom) in ends {
        for gamma in [0.0, 53.17] {
            for damper in &dampers {
                let m = model(top, bottom, 12, single_phase(gamma), &[Arc::clone(damper)]);
                let freqs = all_frequencies(&m, 0.0);
                assert_eq!(freqs.len(), 24);
                assert!(
                    freqs.iter().all(|w| w.im > 0.0),
                    "{name} γ={gamma} {}: {freqs:?}",
                    damper.describe()
                );
            }
        }
    }
}

/// The classical frequency equation of a cantilever with a tip mass ratio χ
/// (Timoshenko, Young & Weaver, *Vibration Problems in Engineering*, §5.9):
/// 1 + cos μ cosh μ + χμ (cos μ sinh μ − sin μ cosh μ) = 0, ω = μ².
fn tip_mass_equation(mu: f64, chi: f64) -> f64 {
    1.0 + mu.cos() * mu.cosh() + chi * mu * (mu.cos() * mu.sinh() - mu.sin() * mu.cosh())
}

/// Source: the classical frequency equation above. Clamped–free, no flow,
/// γ = 0, χ = 1: the first natural frequency to 1e-5 at N_W = 30 (the
/// Galerkin value converges from above; the convergence is printed).
#[test]
fn tip_mass_first_frequency_matches_the_classical_equation() {
    let chi = 1.0;
    let f = |mu: f64| tip_mass_equation(mu, chi);
    let mu = brent(f, 0.5, 1.8, f(0.5), f(1.8), 1e-15).unwrap();
    let exact = mu * mu;
    // χ = 0 is the bare cantilever, μ₁ = 1.8751: checks the equation.
    let g = |mu: f64| tip_mass_equation(mu, 0.0);
    let bare = brent(g, 1.5, 2.5, g(1.5), g(2.5), 1e-15).unwrap();
    assert!((bare - 1.875_104_068_711_961).abs() < 1e-12);

    let tip: Arc<dyn Term> = Arc::new(TipMass::new(chi).unwrap());
    let mut last = f64::INFINITY;
    eprintln!("tip mass chi = {chi}: classical omega_1 = {exact:.12} (mu = {mu:.12})");
    for n_w in [2, 5, 10, 15, 20, 30] {
        let m = model(&Clamped, &Free, n_w, single_phase(0.0), &[Arc::clone(&tip)]);
        assert!(!m.structure().identity_mass);
        let freqs = all_frequencies(&m, 0.0);
        let w1 = freqs
            .iter()
            .filter(|w| w.re > 0.0)
            .map(|w| w.re)
            .fold(f64::INFINITY, f64::min);
        eprintln!(
            "  N_W = {n_w:2}: omega_1 = {w1:.12}, error = {:.3e}",
            w1 - exact
        );
        assert!(
            w1 >= exact - 1e-12 && w1 <= last + 1e-12,
            "Rayleigh–Ritz: from above"
        );
        last = w1;
        if n_w == 30 {
            assert!((w1 - exact).abs() < 1e-5, "N_W = 30: {w1} vs {exact}");
        }
    }
}
