//! The point terms and the constrained coordinates of a point support, and
//! the beam-only Kelvin–Voigt block, on the transform API (docs/model.md
//! §13). Each test names its source.

use pipedyn_eigen::{Clamped, Free, Guided, RotationalSpring, SimplySupported, solve};
use pipedyn_flow::TwoPhaseState;
use pipedyn_transform::{
    Coefficient, GittOperators, InternalDamping, Params, PointMass, PointSpring, PointSupport,
    STRUCTURE_TOL, Structure, Target, Term, TermContext, TransformError, term_model,
};
use std::sync::Arc;

fn two_phase() -> TwoPhaseState {
    // β_l, β_g, γ and Γ_g/Γ_l of the paper's ε_g = 0.5 case (docs/model.md §4).
    TwoPhaseState::dimensionless(0.3382, 4.06e-4, 53.17, 0.0347).unwrap()
}

fn springs(n: usize) -> GittOperators {
    let top = RotationalSpring::from_factor(0.5).unwrap();
    let bottom = RotationalSpring::from_factor(0.5).unwrap();
    GittOperators::assemble(&solve(&top, &bottom, n).unwrap())
}

/// Source: the definition of the constrained coordinates (docs/model.md
/// §13): Z has orthonormal columns, R Z = 0 with R_kj = X̃_j(x0_k), the
/// projected systems are of order N − c, M stays exactly I, and every
/// declared structure still holds on the matrices (measured at 1e-12).
#[test]
fn supports_constrain_the_coordinates_and_keep_the_structure() {
    let ops = springs(12);
    let supports: Vec<Arc<dyn Term>> = vec![
        Arc::new(PointSupport::new(0.3).unwrap()),
        Arc::new(PointSupport::new(0.71).unwrap()),
    ];
    let model = ops.bind_with_terms(two_phase(), &supports).unwrap();
    assert_eq!(model.order(), 10);
    let z = model.coordinates().unwrap();
    assert_eq!((z.nrows(), z.ncols()), (12, 10));
    let ztz = z.transpose() * z;
    for i in 0..10 {
        for j in 0..10 {
            let want = f64::from(i == j);
            assert!((ztz[(i, j)] - want).abs() < 1e-14, "ZᵀZ[{i},{j}]");
        }
    }
    for x0 in [0.3, 0.71] {
        let r = ops.values_at(x0);
        for j in 0..10 {
            let rz: f64 = (0..12).map(|i| r[i] * z[(i, j)]).sum();
            assert!(rz.abs() < 1e-13, "R Z at {x0}: {rz}");
        }
    }
    let structure = model.structure();
    assert!(structure.gyroscopic(), "spring ends: {structure:?}");
    for gamma_l in [0.0, 4.0] {
        let sys = model.system(gamma_l);
        assert_eq!(sys.order(), 10);
        assert_eq!(sys.mass, faer::Mat::<f64>::identity(10, 10));
        assert!(structure.is_implied_by(&Structure::measure(&sys, STRUCTURE_TOL)));
    }
    // A support adds no block and nothing to the equation itself.
    let s = PointSupport::new(0.3).unwrap();
    assert!(s.blocks(&ops).unwrap().is_empty());
    let form = s.strong_form().unwrap();
    assert!(form.interior.is_empty() && form.ends.is_empty() && form.points.is_empty());
    assert_eq!(s.constraints()[0].x0, 0.3);
    // Amplitudes and coordinates: w̄ = Z q and q = Zᵀ w̄.
    let q: Vec<faer::c64> = (0..10).map(|k| faer::c64::new(k as f64, 1.0)).collect();
    let w = model.amplitudes(&q);
    let v = ops.values_at(0.3);
    let at: faer::c64 = w
        .iter()
        .zip(&v)
        .fold(faer::c64::new(0.0, 0.0), |a, (p, x)| a + *p * *x);
    assert!(at.norm() < 1e-12, "{at:?}");
    let back = model.coordinates_of(&w.iter().map(|c| c.re).collect::<Vec<_>>());
    for (k, b) in back.iter().enumerate() {
        assert!((b - k as f64).abs() < 1e-12);
    }
}

/// Source: the constraint set must leave coordinates free and be
/// independent; otherwise a typed error names the term and the key `x0`.
#[test]
fn degenerate_supports_are_refused_naming_x0() {
    let ops = springs(3);
    let at = |x: f64| -> Arc<dyn Term> { Arc::new(PointSupport::new(x).unwrap()) };
    for terms in [
        vec![at(0.2), at(0.5), at(0.8)],
        vec![at(0.5), at(0.5)],
        vec![at(0.4), at(0.4 + 1e-12)],
    ] {
        let err = ops.bind_with_terms(two_phase(), &terms).unwrap_err();
        assert!(
            matches!(&err, TransformError::InvalidParameters { model, key: Some(k), .. }
                if model == "point-support" && k == "x0"),
            "{err}"
        );
    }
    // Sine modes of even order vanish at 1/2, odd ones do not: one support
    // there is independent with N = 2 modes, and leaves one coordinate.
    let ss = GittOperators::assemble(&solve(&SimplySupported, &SimplySupported, 2).unwrap());
    let m = ss.bind_with_terms(two_phase(), &[at(0.5)]).unwrap();
    assert_eq!(m.order(), 1);
}

/// Source: the definitions of the blocks (docs/model.md §13). The spring's
/// and the mass's inertia are the rank-one k* X̃(x0) X̃(x0)ᵀ; the tension
/// of the mass's weight ∫₀^{x0} X̃_i' X̃_j' is checked against an
/// independent composite Simpson rule (20 000 intervals on [0, x0]); at
/// x0 = 1 it is the whole D.
#[test]
fn point_blocks_match_their_definitions() {
    let ops = springs(8);
    let x0 = 0.37;
    let v = ops.values_at(x0);
    let spring = PointSpring::new(x0, 25.0).unwrap().blocks(&ops).unwrap();
    assert_eq!(spring.len(), 1);
    assert_eq!(spring[0].target, Target::Stiffness);
    assert_eq!(spring[0].factor, 25.0);
    for i in 0..8 {
        for j in 0..8 {
            assert_eq!(spring[0].matrix[(i, j)], v[i] * v[j]);
        }
    }
    let mass = PointMass::new(x0, 0.4).unwrap().blocks(&ops).unwrap();
    assert_eq!(mass[0].target, Target::Mass);
    assert!(matches!(mass[1].coefficient, Coefficient::Gravity));
    let modes = ops.beam_modes();
    let intervals = 20_000;
    let h = x0 / intervals as f64;
    for i in 0..8 {
        for j in 0..8 {
            let f = |x: f64| modes.derivatives(i, x)[1] * modes.derivatives(j, x)[1];
            let mut s = f(0.0) + f(x0);
            for k in 1..intervals {
                s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k as f64 * h);
            }
            let simpson = s * h / 3.0;
            let got = mass[1].matrix[(i, j)];
            assert!(
                (got - simpson).abs() < 1e-9 * simpson.abs().max(1.0),
                "[{i},{j}] {got} against {simpson}"
            );
        }
    }
    let whole = ops.slope_product_to(1.0);
    let d = ops.slope_product();
    for i in 0..8 {
        for j in 0..8 {
            assert!((whole[(i, j)] - d[(i, j)]).abs() < 1e-11 * d.norm_max());
        }
    }
    // Strong forms as docs/model.md §13 states them.
    let form = PointMass::new(x0, 0.4).unwrap().strong_form().unwrap();
    let inside = &form.interior[0];
    assert_eq!((inside.factor, inside.derivative), (-0.4, 2));
    assert_eq!((inside.profile.at(0.3), inside.profile.at(0.4)), (1.0, 0.0));
    let points: Vec<_> = form
        .points
        .iter()
        .map(|p| (p.target, p.factor, p.derivative))
        .collect();
    assert_eq!(
        points,
        [(Target::Mass, 0.4, 0), (Target::Stiffness, 0.4, 1)]
    );
    let form = PointSpring::new(x0, 25.0).unwrap().strong_form().unwrap();
    assert_eq!(form.points[0].factor, 25.0);
    assert!(form.interior.is_empty() && form.ends.is_empty());
}

/// Source: integration by parts, ∫ X̃_i X̃_j'''' = ∫ X̃_i'' X̃_j'' +
/// [X̃_i X̃_j''' − X̃_i' X̃_j'']₀¹: E = diag(μ⁴) at pinned, clamped, free
/// and guided ends (1e-9 relative to μ_N⁴), and E < diag(μ⁴) on the
/// diagonal with rotational springs (the springs' energy X̃_i'(end)² λ is
/// left out).
#[test]
fn curvature_product_is_the_beam_s_share_of_mu4() {
    let n = 10;
    let ends: [(
        &dyn pipedyn_eigen::BoundaryCondition,
        &dyn pipedyn_eigen::BoundaryCondition,
    ); 3] = [
        (&SimplySupported, &SimplySupported),
        (&Clamped, &Free),
        (&Clamped, &Guided),
    ];
    for (top, bottom) in ends {
        let ops = GittOperators::assemble(&solve(top, bottom, n).unwrap());
        let e = ops.curvature_product();
        let mu4 = ops.mu4();
        let scale = mu4[n - 1];
        for i in 0..n {
            for j in 0..n {
                let want = if i == j { mu4[i] } else { 0.0 };
                assert!(
                    (e[(i, j)] - want).abs() < 1e-9 * scale,
                    "{}–{}: E[{i},{j}] = {} against {want}",
                    top.name(),
                    bottom.name(),
                    e[(i, j)]
                );
            }
        }
    }
    let ops = springs(n);
    let e = ops.curvature_product();
    for i in 0..n {
        assert!(e[(i, i)] < ops.mu4()[i], "mode {i}");
    }
    // The term: beam-only by default, α* diag(μ⁴) with damp_springs.
    let ctx = TermContext::default();
    let beam = term_model(
        "internal-damping",
        &Params::new().with("alpha_star", 0.01),
        &ctx,
    )
    .unwrap()
    .blocks(&ops)
    .unwrap();
    assert_eq!(beam[0].matrix, e);
    let both = term_model(
        "internal-damping",
        &Params::new()
            .with("alpha_star", 0.01)
            .with("damp_springs", true),
        &ctx,
    )
    .unwrap()
    .blocks(&ops)
    .unwrap();
    for i in 0..n {
        assert_eq!(both[0].matrix[(i, i)], ops.mu4()[i]);
    }
    // Beam only: the beam's own moment (X'') and shear (X''') at both ends.
    let form = InternalDamping::new(0.01).unwrap().strong_form().unwrap();
    let mut parts: Vec<(usize, bool)> = form
        .ends
        .iter()
        .map(|p| {
            (
                p.derivative,
                p.relation == pipedyn_transform::EndRelation::Shear,
            )
        })
        .collect();
    parts.sort();
    assert_eq!(parts, vec![(2, false), (2, false), (3, true), (3, true)]);
    let form = InternalDamping::new(0.01)
        .unwrap()
        .with_damp_springs(true)
        .strong_form()
        .unwrap();
    assert!(form.ends.is_empty());
    let err = term_model(
        "internal-damping",
        &Params::new()
            .with("alpha_star", 0.01)
            .with("damp_springs", 1.0),
        &ctx,
    )
    .unwrap_err();
    assert!(
        matches!(&err, TransformError::InvalidParameters { key: Some(k), .. } if k == "damp_springs"),
        "{err}"
    );
}

/// Source: the builders' contract (docs/model.md §13): typed errors naming
/// the key and its range.
#[test]
fn bad_point_parameters_are_typed_errors() {
    let ctx = TermContext::default();
    let p = |pairs: &[(&str, f64)]| {
        pairs
            .iter()
            .fold(Params::new(), |acc, (k, v)| acc.with(k, *v))
    };
    for model in ["point-spring", "point-mass", "point-support"] {
        let other: &[(&str, f64)] = match model {
            "point-spring" => &[("k_star", 1.0)],
            "point-mass" => &[("chi", 1.0)],
            _ => &[],
        };
        for x0 in [0.0, 1.0, f64::NAN, -1.0, f64::INFINITY] {
            let mut pairs = other.to_vec();
            pairs.push(("x0", x0));
            let err = term_model(model, &p(&pairs), &ctx).unwrap_err();
            assert!(
                matches!(&err, TransformError::OutOfRange { field, .. } if field == "x0"),
                "{model} x0 = {x0}: {err}"
            );
            assert!(err.to_string().contains("(0, 1)"), "{err}");
        }
        let err = term_model(model, &p(other), &ctx).unwrap_err();
        assert!(
            matches!(&err, TransformError::InvalidParameters { key: Some(k), .. } if k == "x0"),
            "{model}: {err}"
        );
    }
    let err = term_model(
        "point-spring",
        &p(&[("x0", 0.5), ("k_star", 1.0), ("stiffness", 2.0)]),
        &ctx,
    )
    .unwrap_err();
    assert!(err.to_string().contains("exactly one of"), "{err}");
    let err = term_model("point-spring", &p(&[("x0", 0.5), ("k_star", -2.0)]), &ctx).unwrap_err();
    assert!(matches!(&err, TransformError::OutOfRange { field, .. } if field == "k_star"));
    let err = term_model("point-mass", &p(&[("x0", 0.5), ("mass", 1.0)]), &ctx).unwrap_err();
    assert!(err.to_string().contains("needs the pipe"), "{err}");
    let ctx = TermContext {
        ei: Some(2.0),
        length: Some(0.5),
        total_mass_per_length: Some(4.0),
    };
    let t = term_model(
        "point-spring",
        &p(&[("x0", 0.5), ("stiffness", 16.0)]),
        &ctx,
    )
    .unwrap();
    assert_eq!(t.describe(), "point-spring (x0 = 0.5, k* = 1)");
    let t = term_model("point-mass", &p(&[("x0", 0.5), ("mass", 1.0)]), &ctx).unwrap();
    assert_eq!(t.describe(), "point-mass (x0 = 0.5, chi = 0.5)");
}
