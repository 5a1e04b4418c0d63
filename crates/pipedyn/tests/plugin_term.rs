//! A term defined outside the core (here, in a test crate) and used from a
//! case file by name, plus the case file's `[[terms]]` errors.

use pipedyn::Case;
use pipedyn::stability::critical_gamma;
use pipedyn::transform::{
    Block, Coefficient, GittOperators, Symmetry, Target, Term, TermEntry, TransformError,
    parse_params,
};
use serde::Deserialize;
use std::f64::consts::PI;

/// A plugin: a Winkler foundation written from scratch, k* w → K += k* I.
#[derive(Debug)]
struct PluginSpring {
    k_star: f64,
}

impl Term for PluginSpring {
    fn name(&self) -> &'static str {
        "test-plugin-spring"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let n = basis.order();
        Ok(vec![Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.k_star,
            matrix: faer::Mat::identity(n, n),
            symmetry: Symmetry::Symmetric,
        }])
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PluginParams {
    k_star: f64,
}

inventory::submit! {
    TermEntry {
        name: "test-plugin-spring",
        summary: "test plugin: Winkler foundation k* w",
        params: &[("k_star", "k* = kL^4/EI")],
        alternatives: &[],
        build: |params, _| {
            let p: PluginParams = parse_params("test-plugin-spring", params)?;
            Ok(Box::new(PluginSpring { k_star: p.k_star }))
        },
    }
}

/// Single-phase water in a pinned–pinned pipe with negligible gravity
/// (γ ≈ 1e-12), so the closed form of docs/model.md §10 applies.
fn case_text(terms: &str) -> String {
    format!(
        r#"
[pipe]
ei = 0.003
length = 0.547
mass_per_length = 0.0657
inner_diameter = 0.00925
gravity = 1e-10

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
    )
}

/// Source: the closed form Γ_cr² = min_n [n²π² + k*/(n²π²)] (docs/model.md
/// §10) for the plugin term, and bit-identical results to the built-in
/// `elastic-foundation` with the same k*.
#[test]
fn a_plugin_term_is_used_from_a_case_file_by_name() {
    let plugin = Case::from_toml_str(&case_text(
        "[[terms]]\nmodel = \"test-plugin-spring\"\nk_star = 100.0\n",
    ))
    .unwrap();
    assert_eq!(plugin.terms().len(), 1);
    assert_eq!(plugin.terms()[0].name(), "test-plugin-spring");
    let model = plugin.model().unwrap();
    assert!(
        model
            .terms()
            .iter()
            .any(|t| t.name() == "test-plugin-spring")
    );
    let g = critical_gamma(&model, 20.0).unwrap().unwrap();
    let exact = (1..=5)
        .map(|n| (n as f64 * PI).powi(2) + 100.0 / (n as f64 * PI).powi(2))
        .fold(f64::INFINITY, f64::min);
    assert!((g * g - exact).abs() < 1e-6, "{} vs {exact}", g * g);

    let builtin = Case::from_toml_str(&case_text(
        "[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 100.0\n",
    ))
    .unwrap();
    let g2 = critical_gamma(&builtin.model().unwrap(), 20.0)
        .unwrap()
        .unwrap();
    assert_eq!(g.to_bits(), g2.to_bits());

    // No terms: the plain model.
    let plain = Case::from_toml_str(&case_text("")).unwrap();
    let g0 = critical_gamma(&plain.model().unwrap(), 20.0)
        .unwrap()
        .unwrap();
    assert!((g0 - PI).abs() < 1e-6);
}

/// SI keys convert with the case's pipe: k = k* EI/L⁴ gives k*.
#[test]
fn si_keys_use_the_case_pipe() {
    let (ei, l) = (0.003_f64, 0.547_f64);
    let k = 100.0 * ei / l.powi(4);
    let si = Case::from_toml_str(&case_text(&format!(
        "[[terms]]\nmodel = \"elastic-foundation\"\nk = {k:?}\n\n[[terms]]\nmodel = \"axial-tension\"\ntension = {:?}\n",
        -5.0 * ei / (l * l)
    )))
    .unwrap();
    assert_eq!(si.terms().len(), 2);
    let g = critical_gamma(&si.model().unwrap(), 20.0).unwrap().unwrap();
    let exact = PI * PI + 100.0 / (PI * PI) - 5.0;
    assert!((g * g - exact).abs() < 1e-6, "{} vs {exact}", g * g);
    // The effective case writes the terms back and parses to the same case.
    let text = si.to_toml_string();
    assert!(
        text.contains("[[terms]]\nmodel = \"elastic-foundation\""),
        "{text}"
    );
    let again = Case::from_toml_str(&text).unwrap();
    assert_eq!(again.to_toml_string(), text);
    assert_eq!(again.terms().len(), 2);
}

#[test]
fn bad_terms_are_errors_naming_the_key() {
    let err = |terms: &str| {
        Case::from_toml_str(&case_text(terms))
            .unwrap_err()
            .to_string()
    };
    let e = err("[[terms]]\nmodel = \"no-such-term\"\n");
    assert!(
        e.starts_with("terms[0].model: unknown term `no-such-term`"),
        "{e}"
    );
    assert!(e.contains("elastic-foundation"), "{e}");
    let e = err("[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 1.0\nkk = 2.0\n");
    assert!(e.starts_with("terms[0].kk: "), "{e}");
    let e = err(
        "[[terms]]\nmodel = \"external-damping\"\nsigma_star = 1.0\n\n[[terms]]\nmodel = \"internal-damping\"\nalpha_star = -1.0\n",
    );
    assert!(
        e.starts_with("terms[1].alpha_star = -1.0 is out of range"),
        "{e}"
    );
    let e = err("[[terms]]\nk_star = 1.0\n");
    assert_eq!(e, "missing key `terms[0].model`");
    let e = err("[terms]\nmodel = \"tip-mass\"\n");
    assert!(e.starts_with("terms: must be an array of tables"), "{e}");
    let e = err("[[terms]]\nmodel = \"axial-tension\"\ntension = 1.0\nt_star = 2.0\n");
    assert!(
        e.starts_with("terms[0]: ") && e.contains("exactly one of"),
        "{e}"
    );
    // A tip mass needs a moving bottom end: refused when the model is built.
    let case =
        Case::from_toml_str(&case_text("[[terms]]\nmodel = \"tip-mass\"\nchi = 1.0\n")).unwrap();
    let e = case.model().unwrap_err().to_string();
    assert!(e.starts_with("terms[0]: term `tip-mass`"), "{e}");
}

/// `--set` reaches `[[terms]]` by index (`terms.0.k_star` or
/// `terms[0].k_star`); an index equal to the count appends a term. Checked
/// against the same case written out in the file (an independent path: the
/// TOML parser, no override), through the closed form of docs/model.md §10.
#[test]
fn overrides_reach_terms_by_index() {
    let set = |case: &Case, pairs: &[(&str, &str)]| {
        let pairs: Vec<(String, String)> = pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        case.with_overrides(&pairs)
    };
    let written = Case::from_toml_str(&case_text(
        "[[terms]]\nmodel = \"elastic-foundation\"\nk_star = 100.0\n",
    ))
    .unwrap();
    let plain = Case::from_toml_str(&case_text("")).unwrap();

    // Appending: model and parameter in either order.
    for pairs in [
        [
            ("terms.0.model", "elastic-foundation"),
            ("terms.0.k_star", "100.0"),
        ],
        [
            ("terms[0].k_star", "100.0"),
            ("terms[0].model", "elastic-foundation"),
        ],
    ] {
        let appended = set(&plain, &pairs).unwrap();
        assert_eq!(appended.to_toml_string(), written.to_toml_string());
    }

    // Editing an existing term: the closed form Γ_cr² = min_n [n²π² + k*/(n²π²)].
    let stiffer = set(&written, &[("terms.0.k_star", "400")]).unwrap();
    let g = critical_gamma(&stiffer.model().unwrap(), 20.0)
        .unwrap()
        .unwrap();
    let exact = (1..=5)
        .map(|n| (n as f64 * PI).powi(2) + 400.0 / (n as f64 * PI).powi(2))
        .fold(f64::INFINITY, f64::min);
    assert!((g * g - exact).abs() < 1e-6, "{} vs {exact}", g * g);

    // `k` and `k_star` are alternatives declared by the term's registry
    // entry: setting one removes the other.
    let si = set(&written, &[("terms.0.k", "1.0")]).unwrap();
    let table = si.table()["terms"].as_array().unwrap()[0]
        .as_table()
        .unwrap();
    assert!(table.contains_key("k") && !table.contains_key("k_star"));
    // A different model drops the old model's parameters.
    let damped = set(
        &written,
        &[
            ("terms.0.model", "external-damping"),
            ("terms.0.sigma_star", "0.1"),
        ],
    )
    .unwrap();
    assert_eq!(damped.terms()[0].name(), "external-damping");

    // Errors name the key as the messages do: `terms[i].key`.
    let e = set(&written, &[("terms.0.k_star", "-1")])
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("terms[0].k_star = -1.0 is out of range"),
        "{e}"
    );
    let e = set(&written, &[("terms.0.kk", "1")])
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("terms[0].kk: "), "{e}");
    let e = set(&written, &[("terms.2.k_star", "1")])
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("terms[2]: index out of range"), "{e}");
    assert!(e.contains("[0, 1]"), "{e}");
    let e = set(&written, &[("terms.0.model.x", "1")])
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("terms[0].model: is a string, not a table"),
        "{e}"
    );
}
