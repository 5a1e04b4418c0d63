//! `pipedyn shapes` and the new `response` options (issue 15), end to end:
//! JSON contracts, CSV files, energy balance, any initial condition, and
//! bad input (exit 2, one line).

use std::f64::consts::PI;
use std::fs;

use serde_json::Value;

mod common;
use common::{assert_bad, json, run};

fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The shapes' ω are the orders of `frequencies` (same classification), and
/// each shape is normalized: max |w| = 1, w = 1 at x_max.
#[test]
fn shapes_json_matches_frequencies_and_is_normalized() {
    let v = json(&[
        "shapes",
        "--gamma-l",
        "4",
        "--orders",
        "3",
        "--points",
        "21",
    ]);
    let f = json(&["frequencies", "--gamma-l", "4"]);
    let x = nums(&v["x"]);
    assert_eq!(x.len(), 21);
    let shapes = v["shapes"].as_array().unwrap();
    assert_eq!(shapes.len(), 3);
    for (k, s) in shapes.iter().enumerate() {
        assert_eq!(s["order"].as_u64(), Some(k as u64 + 1));
        let order = &f["orders"][k];
        assert_eq!(s["slot"], order["slot"]);
        let re = s["omega"]["re"].as_f64().unwrap();
        assert!((re - order["re"].as_f64().unwrap()).abs() < 1e-8 * re.abs().max(1.0));
        let (wr, wi) = (nums(&s["re"]), nums(&s["im"]));
        let peak = wr
            .iter()
            .zip(&wi)
            .fold(0.0_f64, |m, (a, b)| m.max(a.hypot(*b)));
        assert!(peak <= 1.0 + 1e-12 && peak > 0.9, "order {}: {peak}", k + 1);
        // Both ends hold w = 0 in the paper's pipe.
        assert!(wr[0].abs() < 1e-10 && wr[20].abs() < 1e-10);
    }
}

#[test]
fn shapes_writes_csv_and_figure() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("shapes.csv");
    let svg = dir.path().join("shapes.svg");
    // Γ_l = 7 is past the first divergence of the paper's pipe (≈ 6.49).
    let r = run(&[
        "shapes",
        "--gamma-l",
        "7",
        "--orders",
        "2",
        "--points",
        "11",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("Re w_1") && r.stdout.contains("Im w_2"));
    let text = fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "x,re_1,im_1,re_2,im_2");
    assert_eq!(lines.len(), 12);
    let figure = fs::read_to_string(&svg).unwrap();
    assert!(figure.contains("<svg") && figure.contains("Re w") && figure.contains("order 2"));
}

/// E = T + V_s + V_g is constant with no flow; with flow it changes by the
/// work the flow does (E(τ) − E(0) = W(τ)).
#[test]
fn response_energy_balance() {
    for (gamma_l, conserved) in [("0", true), ("4", false)] {
        let v = json(&[
            "response",
            "--gamma-l",
            gamma_l,
            "--tau",
            "0:100:0.5",
            "--energy",
        ]);
        let e = v["energy"].as_array().unwrap();
        assert_eq!(e.len(), 201);
        let e0 = e[0]["total"].as_f64().unwrap();
        let mut change = 0.0_f64;
        for p in e {
            let total = p["total"].as_f64().unwrap();
            let work = p["flow_work"].as_f64().unwrap();
            assert!((total - e0 - work).abs() < 1e-9 * e0, "Γ_l = {gamma_l}");
            change = change.max((total - e0).abs());
        }
        if conserved {
            assert!(change < 1e-9 * e0, "no flow: {change}");
        } else {
            assert!(change > 1e-3 * e0, "with flow: {change}");
        }
    }
}

/// A CSV of samples of sin(πx) gives the response of `sin:1` to the
/// interpolation error, and the projection error is reported.
#[test]
fn response_initial_condition_from_a_csv_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w0.csv");
    let mut text = String::from("x,w\n");
    for j in 0..=200 {
        let x = j as f64 / 200.0;
        text.push_str(&format!("{x},{}\n", 0.01 * (PI * x).sin()));
    }
    fs::write(&path, text).unwrap();
    let base = [
        "response",
        "--gamma-l",
        "2",
        "--tau",
        "0:5:0.5",
        "--v0",
        "zero",
    ];
    let mut from_file = base.to_vec();
    from_file.extend(["--w0", path.to_str().unwrap()]);
    let a = json(&from_file);
    let mut named = base.to_vec();
    named.extend(["--w0", "0.01"]);
    let b = json(&named);
    let (wa, wb) = (nums(&a["w"]), nums(&b["w"]));
    assert!((wa[0] - 0.01).abs() < 1e-5, "w(1/2, 0) = {}", wa[0]);
    for (p, q) in wa.iter().zip(&wb) {
        assert!((p - q).abs() < 1e-6, "{p} vs {q}");
    }
    let err = a["initial"]["w0_projection_error"].as_f64().unwrap();
    assert!(err > 0.0 && err < 0.05, "{err}");
    assert_eq!(a["initial"]["v0_projection_error"].as_f64(), Some(0.0));
}

/// The field file holds w(x, τ) for every τ and x; its column at x = 1/2
/// is the trace.
#[test]
fn response_field_matches_the_trace() {
    let dir = tempfile::tempdir().unwrap();
    let field = dir.path().join("field.csv");
    let v = json(&[
        "response",
        "--tau",
        "0:2:0.5",
        "--points",
        "11",
        "--field",
        field.to_str().unwrap(),
    ]);
    let w = nums(&v["w"]);
    let text = fs::read_to_string(&field).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(text.lines().next(), Some("tau,t_s,x,w"));
    assert_eq!(rows.len(), 5 * 11);
    for (k, wk) in w.iter().enumerate() {
        let row = &rows[k * 11 + 5];
        assert_eq!(row[2], 0.5);
        assert!((row[3] - wk).abs() < 1e-12 * wk.abs().max(1e-3));
    }
}

/// The default report keeps its form; named shapes are described.
#[test]
fn response_reports_the_initial_condition() {
    let r = run(&["response", "--tau", "0,1"]);
    assert_eq!(r.code, 0);
    assert!(r.stdout.contains("from w = 0, ∂w/∂τ = 1 sin(πx);"));
    assert!(!r.stdout.contains("projection"));
    let r = run(&[
        "response", "--tau", "0,1", "--w0", "mode:2", "--v0", "sin:3",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout.contains("from w = X̃_2(x), ∂w/∂τ = sin(3πx)"),
        "{}",
        r.stdout
    );
    assert!(r.stdout.contains("projection on the 10 beam modes"));
}

#[test]
fn bad_shapes_and_initial_conditions_exit_2() {
    assert_bad(&["shapes", "--orders", "0"], "--orders");
    assert_bad(&["shapes", "--orders", "11"], "--orders");
    assert_bad(&["shapes", "--points", "1"], "--points");
    assert_bad(&["shapes", "--gamma-l", "-1"], "--gamma-l");
    assert_bad(&["response", "--w0", "sin:0"], "w0");
    assert_bad(&["response", "--v0", "mode:11"], "v0 = 11 is out of range");
    assert_bad(&["response", "--w0", "/no/such/file.csv"], "--w0");
    assert_bad(&["response", "--v0", "inf"], "--v0");
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    fs::write(&bad, "x,w\n0,0\n0.5,1\n").unwrap();
    assert_bad(
        &["response", "--w0", bad.to_str().unwrap()],
        "must cover [0, 1]",
    );
    let anim = dir.path().join("a.txt");
    assert_bad(
        &["response", "--animate", anim.to_str().unwrap()],
        "--animate",
    );
    assert!(!anim.exists());
}

#[test]
fn help_documents_the_new_options() {
    let r = run(&["--help"]);
    assert!(r.stdout.contains("  shapes "));
    let r = run(&["shapes", "--help"]);
    for flag in [
        "--gamma-l",
        "--orders",
        "--points",
        "--out",
        "--plot",
        "--json",
        "travelling",
    ] {
        assert!(r.stdout.contains(flag), "{flag}");
    }
    let r = run(&["response", "--help"]);
    for flag in [
        "--w0",
        "--v0",
        "--field",
        "--animate",
        "--energy",
        "mode:K",
        "sin:K",
    ] {
        assert!(r.stdout.contains(flag), "{flag}");
    }
}
