//! Flow on: agreement with GITT at large N_W and the convergence of
//! collocation itself in points, with every built-in term.

mod common;

use common::{lowest, rel};
use pipedyn_collocation::{CollocationModel, critical_gamma};
use pipedyn_eigen::{Clamped, Free, SimplySupported, solve};
use pipedyn_flow::{FlowLoading, TwoPhaseState};
use pipedyn_transform::{
    AxialTension, Block, Coefficient, ElasticFoundation, ExternalDamping, FollowerLoad,
    GittOperators, InternalDamping, StrongForm, StrongPart, Target, Term, TipMass, TransformError,
};
use std::sync::Arc;

/// A named case: its state and extra terms.
type Case = (&'static str, TwoPhaseState, Vec<Arc<dyn Term>>);

fn cantilever(points: usize, state: &TwoPhaseState, terms: &[Arc<dyn Term>]) -> CollocationModel {
    CollocationModel::with_terms(&Clamped, &Free, points, state.clone(), terms).unwrap()
}

/// Source: GITT (pipedyn_transform, a second discretization) at
/// N_W = 40 and 60 on the paper-like cantilever β = 0.2, γ = ±10 (hanging
/// and standing), Γ_l = 3. GITT converges algebraically with a free end,
/// so its own change from 40 to 60 bounds its error: collocation must lie
/// within three times that change of GITT at 60 (and the change is small).
#[test]
fn cantilever_with_gravity_of_both_signs_agrees_with_gitt() {
    for gamma in [10.0, -10.0] {
        let state = TwoPhaseState::dimensionless(0.2, 0.0, gamma, 0.0).unwrap();
        let gitt = |n: usize| {
            let ops = GittOperators::assemble(&solve(&Clamped, &Free, n).unwrap());
            lowest(&ops.bind(state.clone()), 3.0, 4)
        };
        let (g40, g60) = (gitt(40), gitt(60));
        let c = lowest(&cantilever(32, &state, &[]), 3.0, 4);
        for i in 0..4 {
            let change = rel(g40[i], g60[i]);
            let err = rel(c[i], g60[i]);
            eprintln!(
                "γ = {gamma}: order {}: collocation {:?}, GITT 60 {:?}, |Δ| {err:.1e}, GITT 40→60 {change:.1e}",
                i + 1,
                c[i],
                g60[i]
            );
            assert!(change < 1e-5, "GITT not converged: {change:.1e}");
            assert!(
                err < 3.0 * change + 1e-10,
                "order {}: {err:.1e} vs {change:.1e}",
                i + 1
            );
        }
    }
}

/// Source: collocation's own convergence (32 against 48 points, the
/// lowest four roots at Γ_l = 3 to 1e-10 relative) on the cantilever
/// β = 0.2, Γ_l = 3 with each built-in term: internal damping α* = 0.005,
/// external damping σ* = 0.4, an elastic foundation k* = 50, a follower
/// load p = 10, a tip mass χ = 0.5 under γ = 10 (a Gravity coefficient on
/// its end part and interior part), and a standing pipe (γ = −5).
#[test]
fn every_term_converges_in_points() {
    let hanging = TwoPhaseState::dimensionless(0.2, 0.0, 10.0, 0.0).unwrap();
    let standing = TwoPhaseState::dimensionless(0.2, 0.0, -5.0, 0.0).unwrap();
    let cases: Vec<Case> = vec![
        (
            "internal damping",
            hanging.clone(),
            vec![Arc::new(InternalDamping::new(0.005).unwrap())],
        ),
        (
            "external damping",
            hanging.clone(),
            vec![Arc::new(ExternalDamping::new(0.4).unwrap())],
        ),
        (
            "foundation",
            hanging.clone(),
            vec![Arc::new(ElasticFoundation::new(50.0).unwrap())],
        ),
        (
            "follower load",
            hanging.clone(),
            vec![Arc::new(FollowerLoad::new(10.0).unwrap())],
        ),
        (
            "tension",
            hanging.clone(),
            vec![Arc::new(AxialTension::new(5.0).unwrap())],
        ),
        (
            "tip mass",
            hanging.clone(),
            vec![Arc::new(TipMass::new(0.5).unwrap())],
        ),
        ("standing pipe", standing, vec![]),
    ];
    for (name, state, terms) in cases {
        let a = lowest(&cantilever(32, &state, &terms), 3.0, 4);
        let b = lowest(&cantilever(48, &state, &terms), 3.0, 4);
        for i in 0..4 {
            let d = rel(a[i], b[i]);
            eprintln!("{name}: order {}: {:?} ({d:.1e})", i + 1, b[i]);
            assert!(
                d < 1e-10,
                "{name} order {}: 32 {:?} 48 {:?} ({d:.1e})",
                i + 1,
                a[i],
                b[i]
            );
        }
    }
}

/// Source: GITT at N_W = 60 with the same terms (its blocks, docs/model.md
/// §13): the tip mass under gravity, whose Gravity coefficient varies with
/// the loading; collocation within three times GITT's own 40 → 60 change.
#[test]
fn tip_mass_under_gravity_agrees_with_gitt() {
    let state = TwoPhaseState::dimensionless(0.2, 0.0, 10.0, 0.0).unwrap();
    let terms: Vec<Arc<dyn Term>> = vec![Arc::new(TipMass::new(0.5).unwrap())];
    let gitt = |n: usize| {
        let ops = GittOperators::assemble(&solve(&Clamped, &Free, n).unwrap());
        lowest(&ops.bind_with_terms(state.clone(), &terms).unwrap(), 3.0, 4)
    };
    let (g40, g60) = (gitt(40), gitt(60));
    let c = lowest(&cantilever(32, &state, &terms), 3.0, 4);
    for i in 0..4 {
        let change = rel(g40[i], g60[i]);
        let err = rel(c[i], g60[i]);
        eprintln!(
            "tip mass γ = 10: order {}: |Δ| {err:.1e}, GITT 40→60 {change:.1e}",
            i + 1
        );
        assert!(
            err < 3.0 * change + 1e-10,
            "order {}: {err:.1e} vs {change:.1e}",
            i + 1
        );
    }
}

/// A foundation whose modulus follows the flow, c · Σ Γ_k² · w, through a
/// `Coefficient::Custom`: K is then not of the form K₀ + (ΣΓ²) A alone.
#[derive(Debug)]
struct FlowFoundation(f64);

fn velocity_sq(load: &FlowLoading) -> f64 {
    load.velocity_sq_sum
}

impl Term for FlowFoundation {
    fn name(&self) -> &'static str {
        "test-flow-foundation"
    }
    fn blocks(&self, _: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(Vec::new())
    }
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm::interior(vec![StrongPart {
            target: Target::Stiffness,
            coefficient: Coefficient::Custom(velocity_sq),
            factor: self.0,
            derivative: 0,
            profile: pipedyn_transform::Profile::uniform(),
        }]))
    }
}

/// Source: closed form. Pinned–pinned, one phase, γ = 0, with the
/// flow-dependent foundation −c Γ² w: K_nn = n⁴π⁴ − Γ²(n²π² + c), so the
/// first divergence is Γ² = π⁴/(π² + c). `critical_gamma` takes any flow
/// dependence of K (det scan and Brent).
#[test]
fn critical_gamma_takes_a_flow_dependent_part() {
    let state = TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).unwrap();
    let c = 3.0;
    let terms: Vec<Arc<dyn Term>> = vec![Arc::new(FlowFoundation(-c))];
    let m = CollocationModel::with_terms(&SimplySupported, &SimplySupported, 32, state, &terms)
        .unwrap();
    let g = critical_gamma(&m, 10.0).unwrap().unwrap();
    let pi2 = std::f64::consts::PI.powi(2);
    let exact = (pi2 * pi2 / (pi2 + c)).sqrt();
    assert!((g - exact).abs() < 1e-10, "{g} vs {exact}");
}
