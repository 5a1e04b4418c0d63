//! Point terms through the `pipedyn` command (docs/model.md §13): a rigid
//! point support holds w(x0) = 0 in every mode shape and at every time of a
//! response (the GITT coordinates are constrained, w̄ = Z q), and bad input
//! is one error line with exit 2. Each test names its source.

use std::path::Path;

use serde_json::Value;

mod common;
use common::{assert_bad, json};

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Two unequal spans: a pinned–pinned pipe (β = 0.2, so the Coriolis force
/// makes the shapes complex; γ = 0) on a support at x0 = 0.4, off the
/// nodes of the symmetric sines, with extra TOML appended.
fn two_spans(dir: &Path, extra: &str) -> String {
    let path = dir.join("two-spans.toml");
    std::fs::write(
        &path,
        format!(
            "dimensionless = {{ beta = 0.2, gamma = 0.0 }}\n\n\
             [boundary.top]\nmodel = \"simply-supported\"\n\n\
             [boundary.bottom]\nmodel = \"simply-supported\"\n\n\
             [solver]\nmodes = 20\n\n\
             [[terms]]\nmodel = \"point-support\"\nx0 = 0.4\n{extra}"
        ),
    )
    .unwrap();
    path.to_str().unwrap().to_string()
}

/// Source: the constraint itself (w(x0) = 0 exactly for every coordinate
/// vector q, since every column of Z satisfies it to rounding): each mode
/// shape, normalized to max |w| = 1, vanishes at x0 to 1e-10, and moves
/// elsewhere.
#[test]
fn mode_shapes_vanish_at_a_point_support() {
    let dir = tempfile::tempdir().unwrap();
    let case = two_spans(dir.path(), "");
    let v = json(&[
        "shapes",
        "--case",
        &case,
        "--gamma-l",
        "2",
        "--orders",
        "3",
        "--points",
        "11",
    ]);
    let x = nums(&v["x"]);
    assert_eq!(x[4], 0.4);
    for s in v["shapes"].as_array().unwrap() {
        let (re, im) = (nums(&s["re"]), nums(&s["im"]));
        assert!(
            re[4].hypot(im[4]) < 1e-10,
            "order {}: w(0.4) = {} + {}i",
            s["order"],
            re[4],
            im[4]
        );
        let peak = re
            .iter()
            .zip(&im)
            .fold(0.0_f64, |m, (a, b)| m.max(a.hypot(*b)));
        assert!(peak > 0.9, "{peak}");
    }
}

/// Source: as above, in time: the response from v0 sin(πx) (projected on
/// the supported shapes) keeps w(0.4, τ) = 0 to 1e-10 at every τ while the
/// pipe moves elsewhere; with no flow the energy is conserved (docs/model.md
/// §16: the balance holds on the constrained coordinates).
#[test]
fn the_response_keeps_the_support_still_and_conserves_energy() {
    let dir = tempfile::tempdir().unwrap();
    let case = two_spans(dir.path(), "");
    let at_support = json(&[
        "response",
        "--case",
        &case,
        "--gamma-l",
        "2",
        "--tau",
        "0:5:0.25",
        "--at",
        "0.4",
    ]);
    let w = nums(&at_support["w"]);
    assert_eq!(w.len(), 21);
    assert!(w.iter().all(|v| v.abs() < 1e-10), "{w:?}");
    let elsewhere = json(&[
        "response",
        "--case",
        &case,
        "--gamma-l",
        "2",
        "--tau",
        "0:5:0.25",
        "--at",
        "0.7",
    ]);
    let w = nums(&elsewhere["w"]);
    assert!(w.iter().any(|v| v.abs() > 1e-3), "{w:?}");
    // sin(2πx) is not 0 at the support: the supported shapes cannot hold
    // it all, and the reported projection error says so (0 without the
    // support: it is the second beam mode).
    let v = json(&[
        "response",
        "--case",
        &case,
        "--gamma-l",
        "2",
        "--tau",
        "0:1:0.5",
        "--at",
        "0.4",
        "--v0",
        "sin:2",
    ]);
    assert!(nums(&v["w"]).iter().all(|w| w.abs() < 1e-10));
    let err = v["initial"]["v0_projection_error"].as_f64().unwrap();
    assert!(err > 0.01 && err < 1.0, "{err}");
    let v = json(&[
        "response",
        "--case",
        &case,
        "--gamma-l",
        "0",
        "--tau",
        "0:20:1",
        "--energy",
    ]);
    let e = v["energy"].as_array().unwrap();
    let e0 = e[0]["total"].as_f64().unwrap();
    assert!(e0 > 0.0);
    for p in e {
        let total = p["total"].as_f64().unwrap();
        assert!((total - e0).abs() < 1e-9 * e0, "{total} against {e0}");
    }
}

/// Bad input: one error line naming the key and its range, exit 2
/// (crates/cli/tests/common/mod.rs, `assert_bad`).
#[test]
fn bad_point_terms_are_one_line_errors() {
    let dir = tempfile::tempdir().unwrap();
    let case = two_spans(dir.path(), "");
    for x0 in ["0", "1", "nan", "1.5"] {
        let set = format!("terms[0].x0={x0}");
        assert_bad(
            &["frequencies", "--case", &case, "--set", &set],
            "terms[0].x0 = ",
        );
    }
    let spring = two_spans(
        dir.path(),
        "\n[[terms]]\nmodel = \"point-spring\"\nx0 = 0.7\nk_star = 1.0\nstiffness = 3.0\n",
    );
    assert_bad(
        &["frequencies", "--case", &spring],
        "exactly one of `stiffness` or `k_star`",
    );
    let missing = two_spans(
        dir.path(),
        "\n[[terms]]\nmodel = \"point-mass\"\nchi = 1.0\n",
    );
    assert_bad(&["frequencies", "--case", &missing], "terms[1].x0");
    let twice = two_spans(
        dir.path(),
        "\n[[terms]]\nmodel = \"point-support\"\nx0 = 0.4\n",
    );
    assert_bad(&["frequencies", "--case", &twice], "not independent");
}
