//! Chebyshev collocation (pipedyn-collocation) against independent results:
//! GITT at N_W = 40 (a second discretization), the issue's converged values
//! of the paper's cases, and classical beam eigenvalues.

use pipedyn::Case;
use pipedyn::accuracy::{Discretization, auto_truncation, max_order_error};
use pipedyn::collocation::{CollocationError, CollocationModel, DEFAULT_POINTS, critical_gamma};
use pipedyn::eigen::{BoundaryCondition, Clamped, RotationalSpring, SimplySupported};
use pipedyn::flow::TwoPhaseState;
use pipedyn::paper::{paper_model, paper_state};
use pipedyn::stability::{StabilityAnalyzer, orders};
use std::sync::Arc;

const TABLE1: &str = include_str!("../fixtures/table1.csv");

/// The end of a Table 1 λ entry, as the paper module builds it.
fn end(lambda: &str) -> Arc<dyn BoundaryCondition> {
    match lambda {
        "0" => Arc::new(SimplySupported),
        "inf" => Arc::new(Clamped),
        l => Arc::new(RotationalSpring::from_lambda(l.parse().unwrap()).unwrap()),
    }
}

/// (name, top, bottom) of every Table 1 row, from fixtures/table1.csv.
/// One Table 1 row: its name and end conditions.
type Row = (
    String,
    Arc<dyn BoundaryCondition>,
    Arc<dyn BoundaryCondition>,
);

fn table1_rows() -> Vec<Row> {
    TABLE1
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("bc,"))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].to_string(), end(f[1]), end(f[2]))
        })
        .collect()
}

fn colloc(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    eps_g: f64,
) -> CollocationModel {
    CollocationModel::new(top, bottom, DEFAULT_POINTS, paper_state(eps_g).unwrap()).unwrap()
}

/// Source: GITT at N_W = 40 (issue 11 acceptance: 5e-7 on every Table 1 row).
#[test]
fn critical_velocity_matches_gitt_at_40_terms_on_every_table1_row() {
    let mut worst: f64 = 0.0;
    for (name, top, bottom) in table1_rows() {
        for eps in [0.01, 0.5, 0.9] {
            let gitt = paper_model(top.as_ref(), bottom.as_ref(), 40, eps).unwrap();
            let g = pipedyn::stability::critical_gamma(&gitt, 30.0)
                .unwrap()
                .unwrap();
            let c = critical_gamma(&colloc(top.as_ref(), bottom.as_ref(), eps), 30.0)
                .unwrap()
                .unwrap();
            worst = worst.max((g - c).abs());
            assert!(
                (g - c).abs() < 5e-7,
                "{name} eps_g={eps}: GITT {g} collocation {c}"
            );
        }
    }
    eprintln!("worst |ΔΓ_l,cr| against GITT N_W = 40: {worst:.2e}");
}

/// Source: GITT at N_W = 40, orders 1–4 at Γ_l = 4, relative 5e-7.
#[test]
fn frequencies_match_gitt_at_40_terms_at_gamma_4() {
    for (name, top, bottom) in table1_rows() {
        let gitt = paper_model(top.as_ref(), bottom.as_ref(), 40, 0.5).unwrap();
        let g = orders(StabilityAnalyzer::new(&gitt).frequencies(4.0).unwrap());
        let model = colloc(top.as_ref(), bottom.as_ref(), 0.5);
        let c = orders(StabilityAnalyzer::new(&model).frequencies(4.0).unwrap());
        for i in 0..4 {
            assert_eq!(g[i].slot, c[i].slot, "{name} order {}", i + 1);
            let (a, b) = (g[i].omega, c[i].omega);
            let rel = (a.re - b.re).hypot(a.im - b.im) / a.abs();
            assert!(
                rel < 5e-7,
                "{name} order {}: GITT {a:?} collocation {b:?} ({rel:.1e})",
                i + 1
            );
        }
    }
}

/// Source: issue 11, the converged Γ_l,cr of the paper's default case
/// (r1 = r2 = 0.5, ε_g = 0.5) and of CC at ε_g = 0.5.
#[test]
fn paper_cases_converge_to_the_stated_limits() {
    let case = Case::default_case()
        .with_override("solver.method", "collocation")
        .unwrap();
    let d = Discretization::of(&case).unwrap();
    let g = d.critical_gamma(30.0).unwrap().unwrap();
    assert!((g - 6.488933).abs() < 1e-6, "default case: {g}");
    let cc = colloc(&Clamped, &Clamped, 0.5);
    let g = critical_gamma(&cc, 30.0).unwrap().unwrap();
    assert!((g - 8.054634).abs() < 1e-6, "CC: {g}");
}

/// A free end, X'' = X''' = 0 (defined here; not a built-in model).
#[derive(Debug)]
struct Free;
impl BoundaryCondition for Free {
    fn name(&self) -> &'static str {
        "free"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    }
}

fn lowest(model: &CollocationModel) -> f64 {
    let mut an = StabilityAnalyzer::new(model);
    orders(an.frequencies(0.0).unwrap())[0].omega.re
}

/// Source: the classical cantilever root β₁ = 1.8751040687 (Blevins),
/// ω₁ = β₁² with no flow and no gravity.
///
/// Spectral integration keeps every matrix bounded, so the free end's
/// rows no longer cost digits: ω₁ holds to 1e-12 from 16 points on
/// (docs/model.md §15; the former bordered differentiation matrices were
/// off by 3e-8 at 32 points and 2e-6 at 64).
#[test]
fn clamped_free_beam_has_the_classical_first_frequency() {
    let still = TwoPhaseState::dimensionless(0.3, 0.0, 0.0, 0.0).unwrap();
    let m = CollocationModel::new(&Clamped, &Free, 16, still).unwrap();
    let w = lowest(&m);
    assert!((w - 3.5160152685).abs() < 1e-9, "{w}");
}

/// Source: the classical cantilever root β₁ = 1.8751040687119611
/// (Blevins). The convergence in points of clamped–free ω₁
/// (docs/model.md §15, Rounding): converged and at rounding from 16 to
/// 64 points.
#[test]
fn clamped_free_first_frequency_against_points() {
    let still = TwoPhaseState::dimensionless(0.3, 0.0, 0.0, 0.0).unwrap();
    let exact = 1.875_104_068_711_961_1_f64.powi(2);
    for p in [16, 20, 24, DEFAULT_POINTS, 40, 48, 64] {
        let m = CollocationModel::new(&Clamped, &Free, p, still.clone()).unwrap();
        let e = (lowest(&m) - exact).abs();
        eprintln!("clamped-free, {p} points: |Δω₁| = {e:.2e}");
        assert!(e < 1e-12, "{p} points: {e:.2e}");
    }
}

/// Source: pinned–pinned beam, ω₁ = π² (closed form).
#[test]
fn pinned_pinned_beam_has_frequency_pi_squared() {
    let still = TwoPhaseState::dimensionless(0.3, 0.0, 0.0, 0.0).unwrap();
    let m =
        CollocationModel::new(&SimplySupported, &SimplySupported, DEFAULT_POINTS, still).unwrap();
    let w = lowest(&m);
    let pi2 = std::f64::consts::PI.powi(2);
    assert!((w - pi2).abs() < 1e-10, "{w} vs {pi2} ({:.1e})", w - pi2);
}

#[derive(Debug)]
struct WavenumberSpring;
impl BoundaryCondition for WavenumberSpring {
    fn name(&self) -> &'static str {
        "mu-spring"
    }
    fn relations(&self, mu: f64) -> [[f64; 4]; 2] {
        [[1.0, 0.0, 0.0, 0.0], [0.0, mu, 1.0, 0.0]]
    }
}

#[test]
fn relations_that_depend_on_mu_are_refused() {
    let err = CollocationModel::new(&WavenumberSpring, &Clamped, 40, paper_state(0.5).unwrap())
        .unwrap_err();
    assert!(matches!(
        err,
        CollocationError::WavenumberDependent { end: "top", .. }
    ));
    let err = CollocationModel::new(&Clamped, &Clamped, 8, paper_state(0.5).unwrap()).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("solver.points = 8 is out of range"),
        "{err}"
    );
}

/// The spurious-root rule, tested against GITT at N_W = 40 (whose roots are
/// accurate far beyond the collocation limit): below the limit, every
/// collocation root is a GITT root and every GITT root is found.
#[test]
fn no_root_below_the_resolution_limit_is_spurious_or_missing() {
    for (name, top, bottom) in table1_rows() {
        for points in [24, DEFAULT_POINTS, 48, 64] {
            let model = CollocationModel::new(
                top.as_ref(),
                bottom.as_ref(),
                points,
                paper_state(0.5).unwrap(),
            )
            .unwrap();
            let limit = pipedyn::transform::SystemFamily::frequency_limit(&model);
            let gitt = paper_model(top.as_ref(), bottom.as_ref(), 40, 0.5).unwrap();
            let g: Vec<_> = StabilityAnalyzer::new(&gitt)
                .frequencies(4.0)
                .unwrap()
                .iter()
                .filter(|w| w.abs() <= limit)
                .copied()
                .collect();
            let c = StabilityAnalyzer::new(&model)
                .frequencies(4.0)
                .unwrap()
                .to_vec();
            assert!(c.iter().all(|w| w.abs() <= limit));
            assert_eq!(g.len(), c.len(), "{name} {points} points: limit {limit}");
            for (a, b) in g.iter().zip(&c) {
                let d = (a.re - b.re).hypot(a.im - b.im) / a.abs().max(1.0);
                assert!(
                    d < 1e-5,
                    "{name} {points} points: GITT {a:?} collocation {b:?}"
                );
            }
        }
    }
}

/// Issues 11 and 22: `solver.modes = "auto"` with tolerance 1e-6 picks a
/// discretization whose estimate (Γ_l,cr and the lowest four orders at
/// Γ_l = 0 and half the onset, docs/model.md §17) is below a quarter of the
/// tolerance (for the paper's pipe GITT would need N_W > 32 for its fourth
/// order, so collocation is chosen); the choice is then within 1e-6 of the
/// converged reference (collocation, 48 points) on Γ_l,cr and the orders.
#[test]
fn auto_truncation_picks_the_smallest_adequate_order() {
    let default = Case::default_case()
        .with_overrides(&[
            ("solver.modes".into(), "auto".into()),
            ("solver.tolerance".into(), "1e-6".into()),
        ])
        .unwrap();
    let cc = default
        .with_overrides(&[
            ("boundary.top.r".into(), "1".into()),
            ("boundary.bottom.r".into(), "1".into()),
        ])
        .unwrap();
    for case in [&default, &cc] {
        let pick = auto_truncation(case).unwrap();
        assert!(pick.met && pick.estimate <= 0.25e-6, "{}", pick.estimate);
        assert_eq!(pick.quantity, "gamma_l_cr");
        let reference = Discretization::of(
            &case
                .with_overrides(&[
                    ("solver.method".into(), "collocation".into()),
                    ("solver.points".into(), "48".into()),
                ])
                .unwrap(),
        )
        .unwrap();
        let chosen = Discretization::of(&pick.case).unwrap();
        let g = |d: &Discretization| d.critical_gamma(30.0).unwrap().unwrap();
        let cr_error = (g(&chosen) - g(&reference)).abs();
        let order_error = max_order_error(
            &chosen.orders(0.0, 4).unwrap(),
            &reference.orders(0.0, 4).unwrap(),
        );
        assert!(
            cr_error < 1e-6 && order_error < 1e-6,
            "{}: Γ_l,cr off by {cr_error:.1e}, orders by {order_error:.1e}",
            pick.case_label()
        );
    }
}

/// Source: GITT at N_W = 30 (a second discretization). The event search
/// of pipedyn-stability runs unchanged on the collocation model (through
/// `StabilityAnalyzer`, spurious roots dropped). Collocation's matrices do
/// not have the gyroscopic structure (K ≠ Kᵀ), but its spectrum shows the
/// Hamiltonian pairing (docs/model.md §12), so neutral roots are decided
/// and the patterns are the paper's S / D / F f slots: every pattern change
/// on [0, 15] must be the same, at the same Γ_l to within GITT's truncation
/// error and the search resolution.
#[test]
fn events_agree_with_gitt() {
    use pipedyn::stability::EventOptions;
    let case = Case::default_case();
    let gitt = case
        .with_override("solver.modes", "30")
        .unwrap()
        .model()
        .unwrap();
    let colloc = case.collocation_model().unwrap();
    let options = EventOptions::default();
    let a = StabilityAnalyzer::new(&gitt)
        .events(15.0, &options)
        .unwrap();
    let b = StabilityAnalyzer::new(&colloc)
        .events(15.0, &options)
        .unwrap();
    let show = |c: &[pipedyn::stability::PatternChange]| {
        c.iter()
            .map(|c| format!("{:.5} {} -> {}", c.gamma_l, c.from, c.to))
            .collect::<Vec<_>>()
    };
    assert_eq!(a.len(), b.len(), "{:?}\n{:?}", show(&a), show(&b));
    // Divergence at 6.4889, restabilization at 8.742, flutter at 8.779, …
    assert!(a.len() >= 3, "{:?}", show(&a));
    assert!(a[0].to.to_string().starts_with('D'), "{:?}", show(&a));
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(
            (&x.from, &x.to),
            (&y.from, &y.to),
            "{:?}\n{:?}",
            show(&a),
            show(&b)
        );
        assert!((x.gamma_l - y.gamma_l).abs() < 1e-4, "{x:?} vs {y:?}");
    }
    // And the first instability (divergence of order 1 at Γ_l,cr) by both.
    let fa = pipedyn::stability::first_instability(&gitt, 15.0)
        .unwrap()
        .unwrap();
    let fb = pipedyn::stability::first_instability(&colloc, 15.0)
        .unwrap()
        .unwrap();
    assert_eq!((fa.kind, fa.order), (fb.kind, fb.order));
    assert!((fa.gamma_l - fb.gamma_l).abs() < 1e-5, "{fa:?} vs {fb:?}");
}

/// Source: GITT at N_W = 24 (a second discretization; its Γ_l,cr error is
/// below 1e-6 on these cases). `map` with solver.method = "collocation"
/// computes every point by collocation, for the first divergence alone and
/// for the first instability (which, for these pinned-spring ends, is that
/// divergence).
#[test]
fn map_by_collocation_agrees_with_gitt() {
    use pipedyn::map::{Axis, Search, critical_map};
    let x = Axis::new("boundary.top.r", vec![0.3, 0.8]);
    let y = Axis::new("fluid.eps_g", vec![0.2, 0.7]);
    let base = Case::default_case();
    let gitt_case = base.with_override("solver.modes", "24").unwrap();
    let colloc_case = base.with_override("solver.method", "collocation").unwrap();
    let gitt = critical_map(&gitt_case, &x, &y, 30.0, Search::FirstDivergence);
    let colloc = critical_map(&colloc_case, &x, &y, 30.0, Search::FirstDivergence);
    let (gitt, colloc) = (gitt.unwrap(), colloc.unwrap());
    for (a, b) in gitt.points.iter().zip(&colloc.points) {
        let (a, b) = (
            a.gamma_l_cr().unwrap().unwrap(),
            b.gamma_l_cr().unwrap().unwrap(),
        );
        assert!((a - b).abs() < 2e-6, "GITT {a} collocation {b}");
    }
    // The two maps differ: collocation really ran (at N_W = 24 GITT is off
    // by more than rounding).
    assert_ne!(gitt.points, colloc.points);
    let first = critical_map(&colloc_case, &x, &y, 30.0, Search::FirstInstability).unwrap();
    for (a, b) in gitt.points.iter().zip(&first.points) {
        let a = a.gamma_l_cr().unwrap().unwrap();
        let onset = b.instability().expect("a first instability");
        assert_eq!(onset.kind, pipedyn::stability::InstabilityKind::Divergence);
        assert!(
            (a - onset.gamma_l).abs() < 2e-6,
            "GITT {a} collocation {onset:?}"
        );
    }
}

/// The time response and mode shapes need GITT's eigenfunctions: with
/// solver.method = "collocation" they refuse, naming the key, instead of
/// silently using GITT; a term without a strong form is refused by
/// collocation, naming the term, instead of being dropped.
#[test]
fn analyses_collocation_cannot_do_are_refused() {
    let case = Case::default_case()
        .with_override("solver.method", "collocation")
        .unwrap();
    let err = pipedyn::response::free_response(&case, 1.0, 0.1).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("solver.method: \"collocation\" is not supported by the time response"),
        "{err}"
    );
    let err = pipedyn::shapes::mode_shapes(&case, 1.0, 2, 11).unwrap_err();
    assert!(
        err.to_string().contains("not supported by mode shapes"),
        "{err}"
    );
    // A tip mass now collocates (its end parts enter the bottom's shear
    // relation, kept with its λ² entry); a term without a strong form is
    // refused by name, never dropped.
    let with_term = Case::from_toml_str(&format!(
        "{}\n[[terms]]\nmodel = \"tip-mass\"\nchi = 0.5\n",
        case.to_toml_string()
    ))
    .unwrap();
    assert!(with_term.collocation_model().is_ok());
    #[derive(Debug)]
    struct Opaque;
    impl pipedyn::transform::Term for Opaque {
        fn name(&self) -> &'static str {
            "opaque"
        }
        fn blocks(
            &self,
            _: &pipedyn::transform::GittOperators,
        ) -> Result<Vec<pipedyn::transform::Block>, pipedyn::transform::TransformError> {
            Ok(Vec::new())
        }
    }
    let terms: Vec<Arc<dyn pipedyn::transform::Term>> = vec![Arc::new(Opaque)];
    let err = CollocationModel::with_terms(
        &Clamped,
        &Clamped,
        DEFAULT_POINTS,
        paper_state(0.5).unwrap(),
        &terms,
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("the term `opaque` cannot be collocated: it has no strong"),
        "{err}"
    );
}

fn with_terms(terms: &str) -> Case {
    let case = Case::default_case();
    Case::from_toml_str(&format!("{}\n{terms}", case.to_toml_string())).unwrap()
}

/// Source: closed form. A pinned–pinned beam on an elastic foundation k*
/// without gravity: K_nn = n⁴π⁴ − Γ² n²π² + k*, so divergence at
/// Γ² = min_n (n²π² + k*/(n²π²)) (docs/model.md §13; n = 2 for k* = 500).
/// The term enters collocation through its strong form k* w.
#[test]
fn elastic_foundation_by_collocation_has_the_closed_form_divergence() {
    use pipedyn::transform::{ElasticFoundation, Term};
    let still = TwoPhaseState::dimensionless(0.3, 0.0, 0.0, 0.0).unwrap();
    for k_star in [0.0, 100.0, 500.0] {
        let terms: Vec<Arc<dyn Term>> = vec![Arc::new(ElasticFoundation::new(k_star).unwrap())];
        let m = CollocationModel::with_terms(
            &SimplySupported,
            &SimplySupported,
            DEFAULT_POINTS,
            still.clone(),
            &terms,
        )
        .unwrap();
        let g = critical_gamma(&m, 30.0).unwrap().unwrap();
        let s = m.loading(g).velocity_sq_sum;
        let pi2 = std::f64::consts::PI.powi(2);
        let exact = (1..6)
            .map(|n| (n * n) as f64 * pi2 + k_star / ((n * n) as f64 * pi2))
            .fold(f64::INFINITY, f64::min);
        assert!(
            (s - exact).abs() < 1e-8 * exact,
            "k* = {k_star}: {s} vs {exact}"
        );
    }
}

/// Source: GITT at N_W = 40 (a second discretization). Every built-in term
/// with a strong form (foundation, axial tension, internal and external
/// damping) on the default case: Γ_l,cr and the lowest four roots at
/// Γ_l = 4 agree (relative 1e-6). The internal damping is the one that
/// damps the end springs too (`damp_springs = true`, α* ∂⁵w/∂x⁴∂τ with the
/// ends' own relations, what this collocation applies); the default,
/// beam-only form also adds α* ∂X''/∂τ to the spring ends' moment relation
/// (an end part, docs/model.md §13), which this collocation does not apply
/// yet.
#[test]
fn builtin_terms_by_collocation_agree_with_gitt() {
    let case = with_terms(
        "[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 50.0\n\
         [[terms]]\nmodel = \"axial-tension\"\nt_star = 3.0\n\
         [[terms]]\nmodel = \"internal-damping\"\nalpha_star = 0.001\ndamp_springs = true\n\
         [[terms]]\nmodel = \"external-damping\"\nsigma_star = 0.4\n",
    );
    let gitt = case
        .with_override("solver.modes", "40")
        .unwrap()
        .model()
        .unwrap();
    let colloc = case.collocation_model().unwrap();
    let ga = pipedyn::stability::critical_gamma(&gitt, 30.0)
        .unwrap()
        .unwrap();
    let gb = critical_gamma(&colloc, 30.0).unwrap().unwrap();
    assert!(
        (ga - gb).abs() < 1e-6 * ga,
        "Γ_l,cr GITT {ga} collocation {gb}"
    );
    let lowest = |f: &[pipedyn::stability::ComplexFrequency]| {
        let mut v: Vec<_> = f.iter().copied().filter(|w| w.re >= 0.0).collect();
        v.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
        v.truncate(4);
        v
    };
    let a = lowest(StabilityAnalyzer::new(&gitt).frequencies(4.0).unwrap());
    let b = lowest(StabilityAnalyzer::new(&colloc).frequencies(4.0).unwrap());
    for (x, y) in a.iter().zip(&b) {
        let rel = (x.re - y.re).hypot(x.im - y.im) / x.abs();
        assert!(rel < 1e-6, "GITT {x:?} collocation {y:?} ({rel:.1e})");
        assert!(x.im > 0.0, "damped: {x:?}");
    }
}

/// Issue 22: the beam-only Kelvin–Voigt damping puts α* ∂X'''/∂τ in an
/// end's shear relation; on a translational spring that relation would be
/// first order in time, so collocation refuses it (naming the term) rather
/// than compute the undamped-shear physics in its place. On a free end the
/// part is exact to drop, and collocation agrees with GITT (source: GITT at
/// N_W = 60, the cantilever's roots converged there to 1e-6).
#[test]
fn beam_only_kelvin_voigt_is_refused_on_a_translational_spring_and_exact_on_a_free_end() {
    let text = |bottom: &str| {
        format!(
            "[dimensionless]\nbeta = 0.2\ngamma = 0\n[boundary.top]\nmodel = \"clamped\"\n\
             [boundary.bottom]\n{bottom}\n[[terms]]\nmodel = \"internal-damping\"\nalpha_star = 0.005\n"
        )
    };
    let spring = Case::from_toml_str(&text("model = \"elastic\"\nt = 0.5")).unwrap();
    let err = spring.collocation_model().unwrap_err().to_string();
    assert!(
        err.contains("internal-damping") && err.contains("shear"),
        "{err}"
    );
    let free = Case::from_toml_str(&text("model = \"free\"")).unwrap();
    let colloc = Discretization::Collocation(free.collocation_model().unwrap());
    let gitt = Discretization::Gitt(
        free.with_override("solver.modes", "60")
            .unwrap()
            .model()
            .unwrap(),
    );
    let (a, b) = (colloc.orders(3.0, 2).unwrap(), gitt.orders(3.0, 2).unwrap());
    assert!(max_order_error(&a, &b) < 1e-6, "{a:?} {b:?}");
}
