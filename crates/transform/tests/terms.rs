//! The term machinery: the paper's terms reproduce the former closed
//! assembly bit for bit, declared structure flags hold numerically, and the
//! built-in terms' builders reject bad parameters by key.

use pipedyn_eigen::{BoundaryCondition, Clamped, RotationalSpring, SimplySupported, solve};
use pipedyn_flow::TwoPhaseState;
use pipedyn_transform::{
    AxialTension, Block, Coefficient, ElasticFoundation, ExternalDamping, FollowerLoad,
    GittOperators, InternalDamping, STRUCTURE_TOL, Structure, Symmetry, Target, Term, TermContext,
    TipMass, TransformError, term_model, term_models,
};
use std::sync::Arc;

/// A free end: X'' = X''' = 0 in the outward coordinate (defined here; the
/// eigen crate's built-in may arrive separately).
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

fn two_phase() -> TwoPhaseState {
    // β_l, β_g, γ and Γ_g/Γ_l of the paper's ε_g = 0.5 case (docs/model.md §4).
    TwoPhaseState::dimensionless(0.3382, 4.06e-4, 53.17, 0.0347).unwrap()
}

/// Source: the assembly before terms existed (commit de53e92,
/// `TruncatedModel::system_into`): K = (diag μ⁴ + γ(B + G)) + s A and
/// C = (2 Σ Γ_k √β_k) G, entry by entry in that order. The term sum must
/// give the same bits.
#[test]
fn paper_terms_reproduce_the_former_assembly_bit_for_bit() {
    let top = RotationalSpring::from_factor(0.3).unwrap();
    let bottom = RotationalSpring::from_factor(0.7).unwrap();
    let ops = GittOperators::assemble(&solve(&top, &bottom, 10).unwrap());
    let state = two_phase();
    let model = ops.bind(state.clone());
    let n = ops.order();
    for gamma_l in [0.0, 0.37, 4.0, 9.99, 15.0] {
        let sys = model.system(gamma_l);
        let load = state.loading(gamma_l);
        let (s, c, gamma) = (load.velocity_sq_sum, 2.0 * load.coriolis_sum, state.gamma());
        for j in 0..n {
            for i in 0..n {
                let diag = if i == j { ops.mu4()[i] } else { 0.0 };
                let k0 = diag + gamma * (ops.b()[(i, j)] + ops.g()[(i, j)]);
                let k = k0 + s * ops.a()[(i, j)];
                assert_eq!(sys.stiffness[(i, j)].to_bits(), k.to_bits(), "K[{i},{j}]");
                let d = c * ops.g()[(i, j)];
                assert_eq!(sys.damping[(i, j)].to_bits(), d.to_bits(), "C[{i},{j}]");
                let m = if i == j { 1.0 } else { 0.0 };
                assert_eq!(sys.mass[(i, j)].to_bits(), f64::to_bits(m), "M[{i},{j}]");
            }
        }
        assert!(sys.structure.gyroscopic());
    }
}

fn extra_terms() -> Vec<Arc<dyn Term>> {
    vec![
        Arc::new(ElasticFoundation::new(100.0).unwrap()),
        Arc::new(AxialTension::new(-5.0).unwrap()),
        Arc::new(InternalDamping::new(1e-3).unwrap()),
        Arc::new(ExternalDamping::new(0.2).unwrap()),
        Arc::new(TipMass::new(0.5).unwrap()),
        Arc::new(FollowerLoad::new(12.0).unwrap()),
    ]
}

/// Every declared flag must hold in the assembled matrices (measured to
/// 1e-10 relative), for conservative and non-conservative ends, with and
/// without each extra term.
#[test]
fn declared_structure_holds_numerically() {
    let ends: [(&str, &dyn BoundaryCondition, &dyn BoundaryCondition); 4] = [
        ("SS", &SimplySupported, &SimplySupported),
        ("CC", &Clamped, &Clamped),
        ("CF", &Clamped, &Free),
        ("SF", &SimplySupported, &Free),
    ];
    for (name, top, bottom) in ends {
        let ops = GittOperators::assemble(&solve(top, bottom, 12).unwrap());
        let free = name.ends_with('F');
        let mut sets: Vec<Vec<Arc<dyn Term>>> = vec![Vec::new()];
        for t in extra_terms() {
            if t.name() == "tip-mass" && !free {
                continue;
            }
            sets.push(vec![t]);
        }
        for terms in sets {
            let model = ops.bind_with_terms(two_phase(), &terms).unwrap();
            let declared = model.structure();
            for gamma_l in [0.0, 2.5, 7.0] {
                let sys = model.system(gamma_l);
                assert_eq!(sys.structure, declared);
                let actual = Structure::measure(&sys, 1e-10);
                assert!(
                    declared.is_implied_by(&actual),
                    "{name} {:?}: declared {declared:?}, measured {actual:?}",
                    terms.iter().map(|t| t.name()).collect::<Vec<_>>()
                );
            }
            let names: Vec<_> = terms.iter().map(|t| t.name()).collect();
            // What the declarations must say: pinned ends and no mass or
            // damping term give a gyroscopic conservative system (a follower
            // load between fixed ends is a plain compression, A symmetric); a
            // free end never does (its A and G are not structured).
            let conservative = !free && !names.iter().any(|n| n.contains("damping"));
            assert_eq!(
                declared.gyroscopic(),
                conservative && !names.contains(&"tip-mass"),
                "{name} {names:?}: {declared:?}"
            );
        }
    }
}

/// A plugin that lies about its block's symmetry is refused at bind time.
#[derive(Debug)]
struct Liar;
impl Term for Liar {
    fn name(&self) -> &'static str {
        "liar"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: 1.0,
            matrix: basis.g().clone(),
            symmetry: Symmetry::Symmetric,
        }])
    }
}

#[test]
fn false_symmetry_declarations_are_refused() {
    let ops = GittOperators::assemble(&solve(&SimplySupported, &SimplySupported, 6).unwrap());
    let err = ops
        .bind_with_terms(two_phase(), &[Arc::new(Liar)])
        .unwrap_err();
    assert!(
        matches!(&err, TransformError::InvalidBlock { term, message } if term == "liar" && message.contains("Symmetric")),
        "{err}"
    );
    // G itself is skew to the stated tolerance, so its truthful declaration passes.
    assert!(Symmetry::Skew.holds(ops.g(), STRUCTURE_TOL));
}

/// Source: SS modes √2 sin(iπx) give D_ij = ∫ X̃_i' X̃_j' = (iπ)² δ_ij
/// (= −A_ij, integration by parts with X̃ = 0 at both ends).
#[test]
fn slope_product_matches_the_closed_form() {
    let ops = GittOperators::assemble(&solve(&SimplySupported, &SimplySupported, 15).unwrap());
    let d = ops.slope_product();
    for i in 0..15 {
        for j in 0..15 {
            let exact = if i == j {
                ((i + 1) as f64 * std::f64::consts::PI).powi(2)
            } else {
                0.0
            };
            assert!((d[(i, j)] - exact).abs() < 1e-11 * (15.0 * std::f64::consts::PI).powi(2));
            assert_eq!(d[(i, j)], d[(j, i)]);
        }
    }
}

#[test]
fn builders_convert_si_keys_and_reject_bad_ones() {
    let ctx = TermContext {
        ei: Some(2.0),
        length: Some(0.5),
        total_mass_per_length: Some(4.0),
    };
    let table = |s: &str| -> pipedyn_transform::Params { toml::from_str(s).unwrap() };
    let none = TermContext::default();
    // k* = kL⁴/EI, T* = TL²/EI, χ = m_e/((ΣM + m)L).
    let f = term_model("elastic-foundation", &table("k = 64.0"), &ctx).unwrap();
    assert_eq!(f.describe(), "elastic-foundation (k* = 2)");
    let t = term_model("axial-tension", &table("tension = -8.0"), &ctx).unwrap();
    assert_eq!(t.describe(), "axial-tension (T* = -1)");
    let m = term_model("tip-mass", &table("mass = 1.0"), &ctx).unwrap();
    assert_eq!(m.describe(), "tip-mass (chi = 0.5)");
    // p = F L²/EI, either sign.
    let p = term_model("follower-load", &table("force = 16.0"), &ctx).unwrap();
    assert_eq!(p.describe(), "follower-load (p = 2)");
    let p = term_model("follower-load", &table("p = -3.5"), &ctx).unwrap();
    assert_eq!(p.describe(), "follower-load (p = -3.5)");
    let err = term_model("follower-load", &table("p = inf"), &ctx).unwrap_err();
    assert!(
        matches!(&err, TransformError::OutOfRange { field, .. } if field == "p"),
        "{err}"
    );
    let err = term_model("follower-load", &table("force = nan"), &ctx).unwrap_err();
    assert!(
        matches!(&err, TransformError::OutOfRange { field, .. } if field == "force"),
        "{err}"
    );
    let err = term_model("follower-load", &table("force = 1.0\np = 1.0"), &ctx).unwrap_err();
    assert!(
        err.to_string().contains("exactly one of `force` or `p`"),
        "{err}"
    );
    let err = term_model("follower-load", &table("force = 1.0"), &none).unwrap_err();
    assert!(err.to_string().contains("`force` needs the pipe"), "{err}");

    let err = term_model("elastic-foundation", &table("k = 1.0"), &none).unwrap_err();
    assert!(err.to_string().contains("`k` needs the pipe"), "{err}");
    let err = term_model("elastic-foundation", &table("k = 1.0\nk_star = 2.0"), &ctx).unwrap_err();
    assert!(
        err.to_string().contains("exactly one of `k` or `k_star`"),
        "{err}"
    );
    let err = term_model("elastic-foundation", &table("kk = 1.0"), &ctx).unwrap_err();
    assert!(err.to_string().contains("unknown field `kk`"), "{err}");
    let err = term_model("external-damping", &table("sigma_star = -1.0"), &ctx).unwrap_err();
    assert!(
        matches!(&err, TransformError::OutOfRange { field, .. } if field == "sigma_star"),
        "{err}"
    );
    let err = term_model("internal-damping", &table("alpha_star = nan"), &ctx).unwrap_err();
    assert!(matches!(&err, TransformError::OutOfRange { field, .. } if field == "alpha_star"));
    let err = term_model("no-such-term", &table(""), &ctx).unwrap_err();
    assert!(
        err.to_string().contains("known terms: axial-tension"),
        "{err}"
    );

    let names: Vec<_> = term_models().iter().map(|e| e.name).collect();
    for n in [
        "axial-tension",
        "elastic-foundation",
        "external-damping",
        "follower-load",
        "internal-damping",
        "tip-mass",
    ] {
        assert!(names.contains(&n), "{n} not registered: {names:?}");
    }
}

#[test]
fn a_tip_mass_on_a_pinned_end_is_refused() {
    let ops = GittOperators::assemble(&solve(&Clamped, &SimplySupported, 6).unwrap());
    let err = ops
        .bind_with_terms(two_phase(), &[Arc::new(TipMass::new(1.0).unwrap())])
        .unwrap_err();
    assert!(err.to_string().contains("does not move"), "{err}");
}

/// Source: Beck's column (Beck 1952; Bolotin 1963; docs/model.md §13): the
/// follower load + p w'' keeps the free end's w''' = 0, so its block is the
/// strong projection p A, the operator of the paper's centrifugal term
/// Σ Γ_k² A. With one massless phase (β = 0: no Coriolis) and γ = 0, K of
/// the follower load p at Γ_l = 0 is K of the bare pipe at Γ_l = √p (to
/// rounding). On a clamped–free basis A is not symmetric, so the block is
/// declared general and the system is not gyroscopic; between pinned or
/// clamped ends A is symmetric and the follower load is conservative.
#[test]
fn follower_load_is_the_strong_projection_and_declares_its_symmetry() {
    let p = 7.5;
    let state = TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).unwrap();
    let follower: Arc<dyn Term> = Arc::new(FollowerLoad::new(p).unwrap());
    let ends: [(&str, &dyn BoundaryCondition, &dyn BoundaryCondition, bool); 3] = [
        ("CF", &Clamped, &Free, false),
        ("SS", &SimplySupported, &SimplySupported, true),
        ("CC", &Clamped, &Clamped, true),
    ];
    for (name, top, bottom, pinned) in ends {
        let ops = GittOperators::assemble(&solve(top, bottom, 12).unwrap());
        let blocks = follower.blocks(&ops).unwrap();
        assert_eq!(blocks.len(), 1);
        let b = &blocks[0];
        assert_eq!((b.target, b.factor), (Target::Stiffness, p));
        assert!(matches!(b.coefficient, Coefficient::Constant));
        let expected = if pinned {
            Symmetry::Symmetric
        } else {
            Symmetry::General
        };
        assert_eq!(b.symmetry, expected, "{name}");
        let loaded = ops
            .bind_with_terms(state.clone(), std::slice::from_ref(&follower))
            .unwrap();
        assert_eq!(loaded.structure().gyroscopic(), pinned, "{name}");
        let k = loaded.system(0.0).stiffness;
        let flowing = ops.bind(state.clone()).system(p.sqrt()).stiffness;
        let scale = k.norm_max();
        for j in 0..12 {
            for i in 0..12 {
                assert!(
                    (k[(i, j)] - flowing[(i, j)]).abs() <= 1e-13 * scale,
                    "{name} K[{i},{j}]: {} vs {}",
                    k[(i, j)],
                    flowing[(i, j)]
                );
            }
        }
        // The strong form is + p w'' on K, valid at a free end.
        let strong = follower.strong_form().unwrap();
        assert_eq!(strong.interior.len(), 1);
        assert!(strong.ends.is_empty() && strong.points.is_empty());
        let s = &strong.interior[0];
        assert_eq!(
            (s.target, s.factor, s.derivative),
            (Target::Stiffness, p, 2)
        );
    }
}
