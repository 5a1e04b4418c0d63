//! `pipedyn curve`: bad input, the JSON and CSV shapes, both modes.

use std::fs;

mod common;
use common::{assert_bad, json};

/// Clamped top, free bottom, one phase, γ = 0 (Gregory & Païdoussis 1966).
const CANTILEVER: &str = "dimensionless = { beta = 0.2, gamma = 0 }\n\
[boundary.top]\nmodel = \"clamped\"\n[boundary.bottom]\nmodel = \"free\"\n\
[solver]\nmodes = 8\n";

/// Pinned–pinned with axial tension T* (docs/model.md §13).
const PINNED: &str = "dimensionless = { beta = 0.2, gamma = 0 }\n\
[boundary.top]\nmodel = \"simply-supported\"\n[boundary.bottom]\nmodel = \"simply-supported\"\n\
[solver]\nmodes = 4\n[[terms]]\nmodel = \"axial-tension\"\nt_star = 0.0\n";

#[test]
fn bad_input_is_exit_2_with_one_line() {
    assert_bad(
        &["curve", "--x", "boundary.top.rr=0:1:0.5"],
        "boundary.top.rr",
    );
    assert_bad(
        &["curve", "--x", "boundary.top.r=0:1.5:0.5"],
        "boundary.top.r = 1.5",
    );
    assert_bad(&["curve", "--x", "boundary.top.r=0:1"], "START:END:STEP");
    assert_bad(
        &[
            "curve",
            "--x",
            "boundary.top.r=0.5",
            "--gamma-max",
            "5",
            "--gamma-l",
            "3",
        ],
        "--gamma-max",
    );
    assert_bad(
        &["curve", "--x", "boundary.top.r=0.5", "--resolution", "1e-3"],
        "required arguments",
    );
}

// Gregory & Païdoussis (1966): the cantilever at β = 0.2 flutters once
// (u_cf ≈ 5.59; N_W = 8 here, so only the shape and the order of
// magnitude are checked, to 0.1); β = 0.295 has three changes (S-segment).
#[test]
fn json_and_csv_have_one_entry_per_change() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("cantilever.toml");
    fs::write(&case, CANTILEVER).unwrap();
    let csv = dir.path().join("curve.csv");
    let svg = dir.path().join("curve.svg");
    let v = json(&[
        "curve",
        "--case",
        case.to_str().unwrap(),
        "--x",
        "dimensionless.beta=0.2,0.295",
        "--gamma-max",
        "10",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(v["command"], "curve");
    assert_eq!(v["mode"], "gamma-max");
    assert_eq!(v["key"], "dimensionless.beta");
    assert_eq!(v["failed"], 0);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    assert_eq!(points[0]["changes"].as_array().unwrap().len(), 1);
    assert_eq!(points[1]["changes"].as_array().unwrap().len(), 3);
    let changes = v["changes"].as_array().unwrap();
    assert_eq!(changes.len(), 4);
    let first = &changes[0];
    assert_eq!(first["value"], 0.2);
    assert_eq!(first["transition"], "onset");
    assert_eq!(first["kind"], "flutter");
    assert!(
        (first["gamma_l"].as_f64().unwrap() - 5.59).abs() < 0.1,
        "{first}"
    );
    assert_eq!(changes[2]["transition"], "restabilization");
    assert!(v["files"]["csv"].is_string() && v["files"]["plot"].is_string());
    let text = fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text.lines().collect();
    assert_eq!(
        rows[0],
        "dimensionless.beta,gamma_l,transition,kind,from,to,re_omega,im_omega,error_estimate,error"
    );
    assert_eq!(rows.len(), 5, "{text}");
    assert!(rows[1].starts_with("0.2,") && rows[1].contains(",onset,flutter,stable,flutter,"));
    assert!(rows.iter().all(|r| r.split(',').count() == 10), "{text}");
    let svg = fs::read_to_string(&svg).unwrap();
    assert!(svg.contains(">\nflutter\n<") && svg.contains(">\nrestabilization\n<"));
}

// Closed form (docs/model.md §13): pinned–pinned, T* n²π² added to
// K_nn = n⁴π⁴ − Γ² n²π², so at Γ_l = 4 the pipe restabilizes at
// T* = 16 − π²; a value list with no change gives one `none` row.
#[test]
fn fixed_gamma_l_mode_locates_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("pinned.toml");
    fs::write(&case, PINNED).unwrap();
    let csv = dir.path().join("fixed.csv");
    let v = json(&[
        "curve",
        "--case",
        case.to_str().unwrap(),
        "--x",
        "terms[0].t_star=0:10:1",
        "--gamma-l",
        "4",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(v["mode"], "gamma-l");
    assert_eq!(v["gamma_l"], 4.0);
    let changes = v["changes"].as_array().unwrap();
    assert_eq!(changes.len(), 1, "{v}");
    let t = changes[0]["value"].as_f64().unwrap();
    assert!(
        (t - (16.0 - std::f64::consts::PI.powi(2))).abs() < 1e-6,
        "{t}"
    );
    assert_eq!(changes[0]["transition"], "restabilization");
    assert_eq!(changes[0]["from"], "divergence");
    assert_eq!(v["points"].as_array().unwrap().len(), 11);
    let text = fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 2, "{text}");
    let v = json(&[
        "curve",
        "--case",
        case.to_str().unwrap(),
        "--x",
        "terms[0].t_star=7:9:1",
        "--gamma-l",
        "4",
    ]);
    assert!(v["changes"].as_array().unwrap().is_empty());
    assert_eq!(v["points"][0]["state"], "stable");
}
