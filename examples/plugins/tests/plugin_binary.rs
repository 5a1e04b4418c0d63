//! The plugin binary `pipedyn-with-plugins`, end to end (assert_cmd): both
//! plugins are listed by `plugins`, selected by name from a case file, and
//! give the values of independent closed forms.

use std::f64::consts::PI;

use serde_json::Value;

#[path = "../../../crates/cli/tests/common/mod.rs"]
mod common;
use common::{json, num, run};

/// The paper's pipe (Table 3) made horizontal (g = 0), pinned at the top,
/// held by a torsion spring of compliance c = 0.5 (λ = 2) at the bottom,
/// with a constant slip ratio K = 2 at ε_g = 0.5: both plugins by name.
const CASE: &str = r#"
[pipe]
ei = 0.003
length = 0.547
mass_per_length = 0.0657
inner_diameter = 0.00925
gravity = 0.0

[fluid]
rho_gas = 1.2
rho_liquid = 1000.0
eps_g = 0.5
slip = "constant-slip"
slip_params = { k = 2.0 }

[boundary.top]
model = "simply-supported"

[boundary.bottom]
model = "rotational-compliance"
c = 0.5

[solver]
modes = 30
"#;

fn case_file() -> tempfile::NamedTempFile {
    let file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(file.path(), CASE).unwrap();
    file
}

/// The root of `f` in [a, b] by bisection (f(a), f(b) of opposite signs).
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    assert!(fa * f(b) < 0.0, "no sign change in [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[test]
fn plugins_lists_both_plugins_and_the_built_ins() {
    let v = json(&["plugins"]);
    let names = |kind: &str| -> Vec<String> {
        v[kind]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["name"].as_str().unwrap().to_string())
            .collect()
    };
    let boundary = names("boundary");
    for n in [
        "clamped",
        "rotational-compliance",
        "rotational-spring",
        "simply-supported",
    ] {
        assert!(boundary.iter().any(|b| b == n), "{n} missing: {boundary:?}");
    }
    let slip = names("slip");
    for n in ["constant-slip", "homogeneous", "monette-pettigrew"] {
        assert!(slip.iter().any(|s| s == n), "{n} missing: {slip:?}");
    }
    let entry = |kind: &str, name: &str| -> Value {
        v[kind]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["name"] == name)
            .unwrap()
            .clone()
    };
    let compliance = entry("boundary", "rotational-compliance");
    assert_eq!(compliance["params"].as_array().unwrap().len(), 1);
    assert_eq!(compliance["params"][0]["name"], "c");
    assert!(
        compliance["description"]
            .as_str()
            .unwrap()
            .contains("compliance")
    );
    let slip = entry("slip", "constant-slip");
    assert_eq!(slip["params"][0]["name"], "k");

    let r = run(&["plugins"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    for n in ["rotational-compliance", "constant-slip", "  c ", "  k "] {
        assert!(r.stdout.contains(n), "{n} missing from\n{}", r.stdout);
    }
}

/// Pinned at x = 0, spring λ at x = 1: X = a sin μx + b sinh μx, and the two
/// conditions at x = 1 give −2μ sin μ + λ (cos μ − sin μ coth μ) = 0
/// (closed form, derived in this test's comment; λ → ∞ is tan μ = tanh μ).
#[test]
fn compliance_end_matches_the_closed_form_eigenvalues() {
    let file = case_file();
    let path = file.path().to_str().unwrap();
    let v = json(&["modes", "--case", path, "--set", "solver.modes=8"]);
    let lambda = 1.0 / 0.5;
    let f = |mu: f64| -2.0 * mu * mu.sin() + lambda * (mu.cos() - mu.sin() / mu.tanh());
    let mu = v["mu"].as_array().unwrap();
    assert_eq!(mu.len(), 8);
    for (i, m) in mu.iter().enumerate() {
        let n = (i + 1) as f64;
        let exact = bisect(f, n * PI + 1e-9, (n + 0.5) * PI - 1e-9);
        assert!(
            (num(m) - exact).abs() < 1e-12,
            "mu_{}: {} vs {exact}",
            i + 1,
            num(m)
        );
    }
    assert_eq!(v["case"]["bottom"], "rotational-compliance (c = 0.5)");

    // c = 0 is the clamped end, bit for bit.
    let soft = json(&["modes", "--case", path, "--set", "boundary.bottom.c=0"]);
    let clamped = json(&[
        "modes",
        "--case",
        path,
        "--set",
        "boundary.bottom.model=clamped",
    ]);
    assert_eq!(soft["mu"], clamped["mu"]);
}

/// Constant slip K = 2 at ε_g = 0.5: α = ε_g/(ε_g + K(1 − ε_g)) = 1/3, and
/// the mass ratios from M_l = ρ_l A (1 − α), M_g = ρ_g A α (docs/model.md §4).
/// With g = 0 the divergence of the pinned–spring pipe solves
/// X'''' + V² X'' = 0, X = a sin Vx + c x, i.e.
/// −V² sin V + λ (V cos V − sin V) = 0 (λ → ∞: tan V = V, V = 4.4934),
/// with V² = Γ_l² (1 + (Γ_g/Γ_l)²).
#[test]
fn constant_slip_and_compliance_give_the_closed_form_divergence() {
    let file = case_file();
    let path = file.path().to_str().unwrap();
    let v = json(&["critical", "--case", path]);
    let case = &v["case"];
    let (eps, k) = (0.5, 2.0);
    let alpha = eps / (eps + k * (1.0 - eps));
    let area = PI * 0.00925_f64.powi(2) / 4.0;
    let (m_l, m_g) = (1000.0 * area * (1.0 - alpha), 1.2 * area * alpha);
    let total = m_l + m_g + 0.0657;
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    assert_eq!(num(&case["slip_ratio"]), k);
    assert!(rel(num(&case["void_fraction"]), alpha) < 1e-14);
    assert!(rel(num(&case["beta_l"]), m_l / total) < 1e-13);
    assert!(rel(num(&case["beta_g"]), m_g / total) < 1e-13);
    assert_eq!(num(&case["gamma"]), 0.0);

    let lambda = 2.0;
    let buckling = |x: f64| -x * x * x.sin() + lambda * (x * x.cos() - x.sin());
    let v_cr = bisect(buckling, PI + 1e-9, 4.4934);
    let ratio = k * (m_g / m_l).sqrt();
    let expected = v_cr / (1.0 + ratio * ratio).sqrt();
    let computed = num(&v["gamma_l_cr"]);
    // Measured: 3.5e-7 at N_W = 10, 1.2e-8 at 20, 1.7e-9 at 30 (this case).
    assert!(
        (computed - expected).abs() < 1e-7,
        "Γ_l,cr = {computed}, closed form {expected}"
    );
    // U_l,cr = Γ_l,cr / (L sqrt(M_l / EI)), in m/s.
    let u = num(&v["u_l_cr_m_per_s"]);
    assert!(rel(u, computed / (0.547 * (m_l / 0.003).sqrt())) < 1e-12);
}

#[test]
fn constant_slip_one_is_homogeneous_bit_for_bit() {
    let constant = run(&[
        "frequencies",
        "--gamma-l",
        "4",
        "--set",
        "fluid.slip=constant-slip",
        "--set",
        "fluid.slip_params.k=1",
        "--json",
    ]);
    let homogeneous = run(&[
        "frequencies",
        "--gamma-l",
        "4",
        "--set",
        "fluid.slip=homogeneous",
        "--json",
    ]);
    assert_eq!(constant.code, 0, "{}", constant.stderr);
    assert_eq!(homogeneous.code, 0, "{}", homogeneous.stderr);
    // Identical apart from the slip model's name in the case summary.
    assert_eq!(
        constant
            .stdout
            .replace("\"slip\": \"constant-slip\"", "\"slip\": \"homogeneous\""),
        homogeneous.stdout
    );
    // And K = 2 is a different flow: the comparison can fail.
    let two = run(&[
        "frequencies",
        "--gamma-l",
        "4",
        "--set",
        "fluid.slip=constant-slip",
        "--set",
        "fluid.slip_params.k=2",
        "--json",
    ]);
    assert_ne!(two.stdout, homogeneous.stdout);
}

#[test]
fn bad_plugin_parameters_name_the_key() {
    let file = case_file();
    let path = file.path().to_str().unwrap();
    for (set, key) in [
        (
            "fluid.slip_params.k=-1",
            "fluid.slip_params.k = -1 is out of range",
        ),
        (
            "boundary.bottom.c=-1",
            "boundary.bottom.c = -1 is out of range",
        ),
        ("boundary.bottom.cc=1", "boundary.bottom.cc"),
        ("fluid.slip_params.kk=1", "fluid.slip_params.kk"),
    ] {
        let r = run(&["critical", "--case", path, "--set", set]);
        assert_eq!(r.code, 2, "{set}: {}", r.stderr);
        assert_eq!(r.stderr.lines().count(), 1, "{set}: {}", r.stderr);
        assert!(r.stderr.contains(key), "{set}: {}", r.stderr);
        assert!(r.stdout.is_empty());
    }
}

/// A pinned–pinned pipe of single-phase water with g = 0 (γ = 0) and a
/// `[[terms]]` list, N_W = 20.
fn foundation_case(terms: &str) -> tempfile::NamedTempFile {
    let text = format!(
        r#"
[pipe]
ei = 0.003
length = 0.547
mass_per_length = 0.0657
inner_diameter = 0.00925
gravity = 0.0

[fluid]
rho_gas = 1.2
rho_liquid = 1000.0
eps_g = 0.0
slip = "homogeneous"

[boundary.top]
model = "simply-supported"

[boundary.bottom]
model = "simply-supported"

[solver]
modes = 20
{terms}
"#
    );
    let file = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    std::fs::write(file.path(), text).unwrap();
    file
}

fn pasternak(k_star: f64, g_star: f64) -> String {
    format!(
        "[[terms]]\nmodel = \"pasternak-foundation\"\nk_star = {k_star:?}\ng_star = {g_star:?}\n"
    )
}

/// Source: the closed form of a pinned–pinned beam on a Pasternak
/// foundation conveying fluid, γ = 0: the static buckling of
/// w'''' + (Γ² − g*) w'' + k* w = 0 in sin nπx gives
/// Γ_cr² = min_n [n²π² + k*/(n²π²) + g*] (docs/model.md §13, the
/// foundation-and-tension check with T* = g*). k* = 500 has n = 2.
#[test]
fn pasternak_term_from_a_case_file_matches_the_closed_form() {
    let v = json(&["plugins"]);
    let term = v["terms"]
        .as_array()
        .expect("plugins lists the terms")
        .iter()
        .find(|e| e["name"] == "pasternak-foundation")
        .expect("the plugin term is listed");
    let keys: Vec<&str> = term["params"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(keys, ["k_star", "g_star"]);

    for (k_star, g_star, mode) in [
        (0.0, 0.0, 1),
        (100.0, 2.0, 1),
        (10.0, 7.5, 1),
        (500.0, 0.0, 2),
        (500.0, 10.0, 2),
    ] {
        let file = foundation_case(&pasternak(k_star, g_star));
        let r = json(&["critical", "--case", file.path().to_str().unwrap()]);
        let exact = |n: i32| {
            let q = (f64::from(n) * PI).powi(2);
            q + k_star / q + g_star
        };
        let best = (1..=6)
            .min_by(|&a, &b| exact(a).total_cmp(&exact(b)))
            .unwrap();
        assert_eq!(best, mode, "k* = {k_star}: the critical mode");
        let g = num(&r["gamma_l_cr"]);
        assert!(
            (g * g - exact(best)).abs() < 1e-6,
            "k* = {k_star}, g* = {g_star}: Γ_cr² = {} vs {}",
            g * g,
            exact(best)
        );
        // The next mode's closed form is farther than the tolerance, so
        // picking the wrong n would fail.
        assert!((exact(best + 1) - exact(best)).abs() > 1e-3);
    }
}

/// g* = 0 is the built-in Winkler `elastic-foundation`, and k* = 0 the
/// built-in `axial-tension` with T* = g*: the same blocks, so the same
/// frequencies bit for bit (the comparison can fail: g* changes them).
#[test]
fn pasternak_limits_are_the_built_in_terms_bit_for_bit() {
    let freqs = |terms: &str| {
        let file = foundation_case(terms);
        let v = json(&[
            "frequencies",
            "--case",
            file.path().to_str().unwrap(),
            "--gamma-l",
            "2",
        ]);
        v["omega"].clone()
    };
    let winkler = freqs("[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 100.0\n");
    assert_eq!(freqs(&pasternak(100.0, 0.0)), winkler);
    let tension = freqs("[[terms]]\nmodel = \"axial-tension\"\nt_star = 3.0\n");
    assert_eq!(freqs(&pasternak(0.0, 3.0)), tension);
    assert_ne!(freqs(&pasternak(100.0, 3.0)), winkler);
}

#[test]
fn bad_pasternak_parameters_name_the_key() {
    for (terms, key) in [
        (
            pasternak(-1.0, 0.0),
            "terms[0].k_star = -1.0 is out of range",
        ),
        (
            pasternak(0.0, -2.0),
            "terms[0].g_star = -2.0 is out of range",
        ),
        (
            "[[terms]]\nmodel = \"pasternak-foundation\"\nk_star = 1.0\nkk = 2.0\n".to_string(),
            "terms[0].kk",
        ),
    ] {
        let file = foundation_case(&terms);
        let r = run(&["critical", "--case", file.path().to_str().unwrap()]);
        assert_eq!(r.code, 2, "{terms}: {}", r.stderr);
        assert_eq!(r.stderr.lines().count(), 1, "{terms}: {}", r.stderr);
        assert!(r.stderr.contains(key), "{terms}: {}", r.stderr);
        assert!(r.stdout.is_empty());
    }
}
