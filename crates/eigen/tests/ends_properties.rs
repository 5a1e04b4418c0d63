//! Boundary residuals, the ODE and orthonormality for every new end model
//! (free, guided, elastic, linear), rigid-body modes included; refusal of
//! non-self-adjoint rows; bad inputs name their key.

// Index loops mirror the subscripts of the formulas they check.
#![allow(clippy::needless_range_loop)]

use pipedyn_eigen::{
    BoundaryCondition, BuildContext, Clamped, EigenError, Elastic, Free, Guided, Linear,
    ORTHONORMALITY_TOL, SimplySupported, boundary_model, solve,
};
use pipedyn_numeric::gauss_legendre;

/// Every new model, with stiff, soft and intermediate springs, and a
/// self-adjoint `linear` end with a coupled spring (X_sss = 2X + X_s,
/// X_ss = −X − 3X_s: energy 2X² + 2XX_s + 3X_s² ≥ 0).
fn models() -> Vec<(String, Box<dyn BoundaryCondition>)> {
    let mut v: Vec<(String, Box<dyn BoundaryCondition>)> = vec![
        ("free".into(), Box::new(Free)),
        ("guided".into(), Box::new(Guided)),
        (
            "linear".into(),
            Box::new(Linear::new([[2.0, 1.0, 0.0, -1.0], [1.0, 3.0, 1.0, 0.0]]).unwrap()),
        ),
    ];
    for (t, r) in [
        (0.3, 0.0),
        (0.0, 0.7),
        (0.5, 0.5),
        (1e-4, 0.0),
        (0.999, 0.2),
    ] {
        v.push((
            format!("elastic t={t} r={r}"),
            Box::new(Elastic::from_factors(t, r).unwrap()),
        ));
    }
    v
}

fn partners() -> Vec<(String, Box<dyn BoundaryCondition>)> {
    let mut v = models();
    v.push(("clamped".into(), Box::new(Clamped)));
    v.push(("simply-supported".into(), Box::new(SimplySupported)));
    v
}

/// Calls `f` for each (new model, partner) pair in both orders.
fn each_pair(mut f: impl FnMut(&str, &dyn BoundaryCondition, &dyn BoundaryCondition)) {
    for (a, ma) in models() {
        for (b, mb) in partners() {
            f(&format!("{a} / {b}"), ma.as_ref(), mb.as_ref());
            f(&format!("{b} / {a}"), mb.as_ref(), ma.as_ref());
        }
    }
}

const N: usize = 24;

#[test]
fn boundary_residuals_vanish() {
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, N).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            for (x, sign, bc) in [(0.0, -1.0, top), (1.0, 1.0, bottom)] {
                let d = modes.derivatives(i, x);
                for rel in bc.relations(mu) {
                    let (mut residual, mut scale, mut f) = (0.0, 0.0, 1.0);
                    for k in 0..4 {
                        residual += rel[k] * f * d[k];
                        scale += (rel[k] * mu.max(1.0).powi(k as i32)).abs();
                        f *= sign;
                    }
                    assert!(
                        residual.abs() < 1e-9 * scale,
                        "{case}: mode {i} (mu {mu}) at x={x}: residual {residual:e}"
                    );
                }
            }
        }
    });
}

#[test]
fn fourth_derivative_identity_and_finite_differences() {
    // X'''' = μ⁴X, and each derivative against a Richardson central
    // difference of the one below it (independent of the derivative chain).
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, N).unwrap();
        for (i, &mu) in modes.mu().iter().enumerate() {
            let m = mu.max(1.0);
            for x in [0.05, 0.3, 0.5, 0.71, 0.95] {
                let d = modes.derivatives(i, x);
                assert!(
                    (d[4] - mu.powi(4) * d[0]).abs() < 1e-8 * m.powi(4) * 2.0,
                    "{case}: mode {i}"
                );
                let h = 0.01 / m;
                for k in 0..4 {
                    let fd = |h: f64| {
                        (modes.derivatives(i, x + h)[k] - modes.derivatives(i, x - h)[k])
                            / (2.0 * h)
                    };
                    let rich = (4.0 * fd(h / 2.0) - fd(h)) / 3.0;
                    assert!(
                        (rich - d[k + 1]).abs() < 1e-7 * m.powi(k as i32 + 1) * 2.0,
                        "{case}: mode {i}, derivative {}",
                        k + 1
                    );
                }
            }
        }
    });
}

#[test]
fn orthonormal_under_an_independent_rule() {
    // Composite Gauss–Legendre with 97 panels of 13 nodes: a different rule
    // from the solver's (20-node panels per half-wave).
    let (xi, wi) = gauss_legendre(13);
    let panels = 97;
    let mut nodes = Vec::new();
    let mut weights = Vec::new();
    for p in 0..panels {
        let (a, h) = (p as f64 / panels as f64, 1.0 / panels as f64);
        for (x, w) in xi.iter().zip(&wi) {
            nodes.push(a + 0.5 * h * (x + 1.0));
            weights.push(0.5 * h * w);
        }
    }
    each_pair(|case, top, bottom| {
        let modes = solve(top, bottom, N).unwrap();
        let values: Vec<Vec<f64>> = (0..N)
            .map(|i| nodes.iter().map(|&x| modes.value(i, x)).collect())
            .collect();
        let mut worst = 0.0_f64;
        for i in 0..N {
            for j in i..N {
                let g: f64 = (0..nodes.len())
                    .map(|k| weights[k] * values[i][k] * values[j][k])
                    .sum();
                worst = worst.max((g - if i == j { 1.0 } else { 0.0 }).abs());
            }
        }
        assert!(worst < 1e-10, "{case}: {worst:e}");
    });
}

#[test]
fn non_self_adjoint_rows_are_refused_by_solve() {
    // X_ss = −X_s, X_sss = X + X_s: end energy X² + XX_s + X_s² ≥ 0, but the
    // allowed subspace is not Lagrangian (β + γ = 1 ≠ 0 in
    // X_sss = κX + βX_s, X_ss = γX + δX_s), so the modes are not orthogonal.
    let rows = [[0.0, -1.0, -1.0, 0.0], [1.0, 1.0, 0.0, -1.0]];
    let end = Linear::new(rows).unwrap();
    let err = solve(&Clamped, &end, 8).unwrap_err();
    match &err {
        EigenError::NotOrthonormal {
            inner, tolerance, ..
        } => assert!(inner.abs() > *tolerance && *tolerance == ORTHONORMALITY_TOL),
        other => panic!("expected NotOrthonormal, got {other:?}"),
    }
    let m = err.to_string();
    assert!(
        m.contains("not self-adjoint") && m.contains("linear"),
        "{m}"
    );
}

fn table(src: &str) -> pipedyn_eigen::Params {
    toml::from_str(src).unwrap()
}

fn build(model: &str, src: &str, ctx: &BuildContext) -> Result<Box<dyn BoundaryCondition>, String> {
    boundary_model(model, &table(src), ctx).map_err(|e| e.to_string())
}

#[test]
fn elastic_parameter_forms_agree() {
    let ctx = BuildContext {
        ei: Some(0.003),
        length: Some(0.547),
    };
    let (kappa, lambda) = (7.0, 2.0);
    let kt = kappa * 0.003 / 0.547f64.powi(3);
    let kr = lambda * 0.003 / 0.547;
    let forms = [
        format!("kappa = {kappa}\nlambda = {lambda}"),
        format!(
            "t = {}\nr = {}",
            kappa / (kappa + 3.0),
            lambda / (lambda + 3.0)
        ),
        format!("translational_stiffness = {kt}\nrotational_stiffness = {kr}"),
        format!("kappa = {kappa}\nrotational_stiffness = {kr}"),
    ];
    let reference = solve(
        &Clamped,
        &Elastic::from_stiffnesses(kappa, lambda).unwrap(),
        5,
    )
    .unwrap()
    .mu()
    .to_vec();
    for src in &forms {
        let end = build("elastic", src, &ctx).unwrap();
        let mu = solve(&Clamped, end.as_ref(), 5).unwrap();
        for (a, b) in mu.mu().iter().zip(&reference) {
            assert!((a - b).abs() < 1e-12, "{src}");
        }
    }
    // No parameters: both springs absent, the free end.
    let free = build("elastic", "", &ctx).unwrap();
    assert_eq!(free.relations(1.0), Free.relations(1.0));
    let pinned_like = build("elastic", "t = 1.0", &ctx).unwrap();
    assert_eq!(
        solve(pinned_like.as_ref(), &Clamped, 4).unwrap().mu(),
        solve(&SimplySupported, &Clamped, 4).unwrap().mu()
    );
}

#[test]
fn bad_elastic_and_linear_inputs_name_the_key() {
    let ctx = BuildContext::default();
    let cases = [
        ("elastic", "t = 1.5", "t = 1.5"),
        ("elastic", "r = -0.1", "r = -0.1"),
        ("elastic", "kappa = -1.0", "kappa"),
        ("elastic", "lambda = nan", "lambda"),
        ("elastic", "kappa = inf", "kappa"),
        ("elastic", "t = 0.5\nkappa = 1.0", "at most one of `t`"),
        (
            "elastic",
            "r = 0.5\nrotational_stiffness = 1.0",
            "at most one of `r`",
        ),
        ("elastic", "translational_stiffness = 1.0", "EI"),
        ("elastic", "stiffness = 1.0", "stiffness"),
        ("elastic", "t = \"soft\"", "elastic"),
        ("free", "t = 0.5", "unknown field"),
        ("guided", "r = 0.5", "unknown field"),
        ("linear", "", "rows"),
        ("linear", "rows = [[1.0, 0.0, 0.0, 0.0]]", "rows"),
        (
            "linear",
            "rows = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]",
            "rows",
        ),
        (
            "linear",
            "rows = [[nan, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]",
            "rows",
        ),
        (
            "linear",
            "rows = [[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]",
            "rows",
        ),
        (
            "linear",
            "rows = [[1.0, 0.0, 2.0, 0.0], [-2.0, 0.0, -4.0, 0.0]]",
            "rank 2",
        ),
        // X_sss + 5X = 0 with X_ss = 0: a negative spring.
        (
            "linear",
            "rows = [[5.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 0.0]]",
            "negative end energy",
        ),
        (
            "linear",
            "rows = [[1, 0, 0, 0], [0, 1, 0, 0]]\nextra = 1",
            "extra",
        ),
    ];
    for (model, src, needle) in cases {
        let m = build(model, src, &ctx).unwrap_err();
        assert!(m.contains(needle), "{model} `{src}`: {m}");
    }
    // Integers are accepted as coefficients, and give the clamped end.
    let c = build("linear", "rows = [[1, 0, 0, 0], [0, 1, 0, 0]]", &ctx).unwrap();
    assert_eq!(
        solve(c.as_ref(), &Free, 3).unwrap().mu(),
        solve(&Clamped, &Free, 3).unwrap().mu()
    );
    // SI stiffness whose dimensionless value overflows.
    let huge = BuildContext {
        ei: Some(1e-300),
        length: Some(1e100),
    };
    let m = build("elastic", "translational_stiffness = 1e10", &huge).unwrap_err();
    assert!(m.contains("translational_stiffness"), "{m}");
}
