//! The registry is a real plugin boundary: a model defined here, outside
//! `pipedyn-eigen`, is found by name and solved. Also: every bad input gives
//! a typed error that names the field.

use pipedyn_eigen::{
    BoundaryCondition, BoundaryModelEntry, BuildContext, EigenError, MAX_MODES, RotationalSpring,
    SimplySupported, boundary_model, boundary_models, parse_params, solve,
};
use std::f64::consts::PI;

/// A guided (sliding) end defined outside the crate: no rotation, no
/// shear: X' = 0, X''' = 0 (the built-in `guided` is the same end).
#[derive(Debug)]
struct PluginGuided;

impl BoundaryCondition for PluginGuided {
    fn name(&self) -> &'static str {
        "plugin-guided"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct NoParams {}

pipedyn_eigen::inventory::submit! {
    BoundaryModelEntry {
        params: &[],
        name: "plugin-guided",
        summary: "test plugin: sliding clamp",
        alternatives: &[],
        build: |params, _| {
            parse_params::<NoParams>("plugin-guided", params)?;
            Ok(Box::new(PluginGuided))
        },
    }
}

#[test]
fn plugin_model_is_found_by_name_and_solved() {
    let names: Vec<_> = boundary_models().iter().map(|e| e.name).collect();
    assert!(names.contains(&"plugin-guided"), "{names:?}");
    let ctx = BuildContext::default();
    let bottom = boundary_model("plugin-guided", &pipedyn_eigen::Params::new(), &ctx).unwrap();
    let top = boundary_model("simply-supported", &pipedyn_eigen::Params::new(), &ctx).unwrap();
    // Pinned–guided: cos μ = 0 ⇒ μ_i = (i − 1/2)π (closed form).
    let modes = solve(top.as_ref(), bottom.as_ref(), 8).unwrap();
    for (i, mu) in modes.mu().iter().enumerate() {
        let exact = (i as f64 + 0.5) * PI;
        assert!((mu - exact).abs() < 1e-12, "mode {i}: {mu} vs {exact}");
    }
}

#[test]
fn builtin_models_are_registered() {
    let names: Vec<_> = boundary_models().iter().map(|e| e.name).collect();
    for n in [
        "clamped",
        "elastic",
        "free",
        "guided",
        "linear",
        "rotational-spring",
        "simply-supported",
    ] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
}

fn table(src: &str) -> pipedyn_eigen::Params {
    toml::from_str(src).unwrap()
}

#[test]
fn spring_from_each_parameter_form() {
    let ctx = BuildContext {
        ei: Some(0.003),
        length: Some(0.547),
    };
    let by_r = boundary_model("rotational-spring", &table("r = 0.5"), &ctx).unwrap();
    let by_l = boundary_model("rotational-spring", &table("lambda = 3.0"), &ctx).unwrap();
    // k = λ EI / L with λ = 3.
    let k = 3.0 * 0.003 / 0.547;
    let by_k = boundary_model(
        "rotational-spring",
        &table(&format!("stiffness = {k}")),
        &ctx,
    )
    .unwrap();
    let mu = |b: &dyn BoundaryCondition| solve(b, b, 3).unwrap().mu().to_vec();
    let reference = mu(by_r.as_ref());
    for other in [mu(by_l.as_ref()), mu(by_k.as_ref())] {
        for (a, b) in reference.iter().zip(other) {
            assert!((a - b).abs() < 1e-12);
        }
    }
}

#[test]
fn bad_inputs_name_the_field() {
    let ctx = BuildContext::default();
    let msg = |r: Result<Box<dyn BoundaryCondition>, EigenError>| r.unwrap_err().to_string();

    let m = msg(boundary_model(
        "no-such-end",
        &pipedyn_eigen::Params::new(),
        &ctx,
    ));
    assert!(
        m.contains("no-such-end") && m.contains("rotational-spring"),
        "{m}"
    );

    let m = msg(boundary_model("rotational-spring", &table("r = 1.5"), &ctx));
    assert!(m.contains("r = 1.5") && m.contains("[0, 1]"), "{m}");

    let m = msg(boundary_model(
        "rotational-spring",
        &table("lambda = -1.0"),
        &ctx,
    ));
    assert!(m.contains("lambda") && m.contains(">= 0"), "{m}");

    let m = msg(boundary_model(
        "rotational-spring",
        &table("rr = 0.5"),
        &ctx,
    ));
    assert!(m.contains("rr"), "{m}");

    let m = msg(boundary_model(
        "rotational-spring",
        &table("r = 0.5\nlambda = 1.0"),
        &ctx,
    ));
    assert!(m.contains("exactly one"), "{m}");

    let m = msg(boundary_model(
        "rotational-spring",
        &table("stiffness = 1.0"),
        &ctx,
    ));
    assert!(m.contains("EI"), "{m}");

    let m = msg(boundary_model("clamped", &table("r = 0.5"), &ctx));
    assert!(m.contains("unknown field") && m.contains('r'), "{m}");

    let m = msg(boundary_model(
        "rotational-spring",
        &table("r = \"half\""),
        &ctx,
    ));
    assert!(m.contains("rotational-spring"), "{m}");

    for bad in [f64::NAN, f64::INFINITY, -0.1, 1.0 + 1e-12] {
        assert!(matches!(
            RotationalSpring::from_factor(bad),
            Err(EigenError::OutOfRange { ref field, .. }) if field == "r"
        ));
    }
    for bad in [f64::NAN, f64::INFINITY, -1e-9] {
        assert!(RotationalSpring::from_lambda(bad).is_err());
    }
    assert!(RotationalSpring::from_stiffness(1.0, -1.0, 1.0).is_err());
    assert!(RotationalSpring::from_stiffness(1.0, 1.0, 0.0).is_err());
    assert!(RotationalSpring::from_stiffness(f64::NAN, 1.0, 1.0).is_err());

    for n in [0, MAX_MODES + 1] {
        let e = solve(&SimplySupported, &SimplySupported, n).unwrap_err();
        let m = e.to_string();
        assert!(m.contains("solver.modes") && m.contains("[1, 200]"), "{m}");
    }
    let e = EigenError::OutOfRange {
        field: "r".into(),
        value: 2.0,
        expected: "x",
    }
    .with_prefix("boundary.top");
    assert!(e.to_string().starts_with("boundary.top.r = 2"));
}

/// A hostile plugin: relations that are all zero or NaN must give an error, not a panic.
#[derive(Debug)]
struct Broken(f64);

impl BoundaryCondition for Broken {
    fn name(&self) -> &'static str {
        "broken"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[self.0; 4], [0.0; 4]]
    }
}

#[test]
fn degenerate_plugins_are_errors() {
    for v in [0.0, f64::NAN, f64::INFINITY] {
        assert!(solve(&Broken(v), &SimplySupported, 3).is_err());
    }
}

/// A plugin whose relations change (slightly) with μ: the solver skips the
/// Krylov scan for it and still solves, matching the constant spring.
#[derive(Debug)]
struct DriftingSpring;

impl BoundaryCondition for DriftingSpring {
    fn name(&self) -> &'static str {
        "drifting-spring"
    }
    fn relations(&self, mu: f64) -> [[f64; 4]; 2] {
        let r = 0.5 * (1.0 + 1e-12 * mu);
        [[1.0, 0.0, 0.0, 0.0], [0.0, 3.0 * r, 1.0 - r, 0.0]]
    }
}

#[test]
fn mu_dependent_plugin_still_solves() {
    let reference = RotationalSpring::from_factor(0.5).unwrap();
    let a = solve(&DriftingSpring, &DriftingSpring, 6).unwrap();
    let b = solve(&reference, &reference, 6).unwrap();
    for (x, y) in a.mu().iter().zip(b.mu()) {
        assert!((x - y).abs() < 1e-9, "{x} vs {y}");
    }
}
