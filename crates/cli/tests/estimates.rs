//! Issue 22: every number carries its error (docs/model.md §17) — in
//! JSON, in the text and in CSV, with warnings above `solver.tolerance` and
//! `--no-estimate` to turn it off.

mod common;
use common::{is_tolerance_warning, json, num, ok, run};

const CANTILEVER: &str = "[dimensionless]\nbeta = 0.2\ngamma = 0\n[boundary.top]\nmodel = \"clamped\"\n[boundary.bottom]\nmodel = \"free\"\n";

fn cantilever(dir: &std::path::Path) -> String {
    let p = dir.join("cantilever.toml");
    std::fs::write(&p, CANTILEVER).unwrap();
    p.to_str().unwrap().to_string()
}

/// Issue 22's criterion: the paper's pipe gains its estimate, below 1e-5;
/// it is an estimate (positive), not a rounding zero. Source of the
/// comparison: GITT at N_W = 40, whose Γ_l,cr the estimate must bracket
/// within a factor 3 (docs/model.md §17's table: 2.7e-6 true, 2.4e-6
/// estimated at N_W = 10).
#[test]
fn the_papers_pipe_carries_its_estimate_below_1e_5() {
    let v = json(&["critical"]);
    let e = num(&v["error_estimate"]["gamma_l_cr"]);
    assert!(e > 0.0 && e < 1e-5, "{e}");
    assert_eq!(v["estimate"]["ladder"], "gitt N_W = 6, 8, 10");
    assert_eq!(num(&v["estimate"]["tolerance"]), 1e-4);
    let fine = json(&["critical", "--set", "solver.modes=40", "--no-estimate"]);
    let truth = (num(&v["gamma_l_cr"]) - num(&fine["gamma_l_cr"])).abs();
    assert!(
        e / truth > 1.0 / 3.0 && e / truth < 3.0,
        "estimate {e}, true {truth}"
    );
    // The text shows it with the value.
    let text = ok(&["critical"]).stdout;
    assert!(
        text.contains(&format!("{:.6} ± ", num(&v["gamma_l_cr"]))),
        "{text}"
    );
}

/// Every analysis command's JSON carries `error_estimate`, and
/// `--no-estimate` makes each null (and the top-level `estimate` null).
#[test]
fn every_json_result_carries_an_error_estimate_unless_turned_off() {
    let dir = tempfile::tempdir().unwrap();
    let case = cantilever(dir.path());
    let runs: Vec<Vec<&str>> = vec![
        vec!["modes"],
        vec!["frequencies", "--gamma-l", "3"],
        vec!["critical", "--gamma-max", "8"],
        vec!["events", "--gamma-max", "8"],
        vec!["sweep", "--gamma-l", "0:2:1", "--no-events"],
        vec!["convergence", "--gamma-l", "3", "--modes", "10,12"],
        vec![
            "curve",
            "--x",
            "dimensionless.beta=0.2,0.3",
            "--gamma-max",
            "10",
        ],
        vec![
            "map",
            "--x",
            "dimensionless.beta=0.2,0.3",
            "--y",
            "dimensionless.gamma=0,5",
            "--gamma-max",
            "10",
        ],
        vec!["response", "--gamma-l", "2", "--tau", "0:1:0.5"],
        vec!["shapes", "--gamma-l", "2"],
    ];
    for args in runs {
        let mut with_case = args.clone();
        with_case.extend(["--case", case.as_str()]);
        let text = json(&with_case).to_string();
        assert!(text.contains("\"error_estimate\":"), "{args:?}: {text}");
        // At least one estimate is a number.
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert!(
            has_number_estimate(&v),
            "{args:?}: no numeric estimate in {text}"
        );
        let mut off = with_case.clone();
        off.push("--no-estimate");
        let v = json(&off);
        assert!(!has_number_estimate(&v), "{args:?} --no-estimate: {v}");
    }
}

fn has_number_estimate(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Object(m) => m.iter().any(|(k, x)| {
            (k == "error_estimate" || k == "error_estimates") && contains_number(x)
                || has_number_estimate(x)
        }),
        serde_json::Value::Array(a) => a.iter().any(has_number_estimate),
        _ => false,
    }
}

fn contains_number(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Number(_) => true,
        serde_json::Value::Object(m) => m.values().any(contains_number),
        serde_json::Value::Array(a) => a.iter().any(contains_number),
        _ => false,
    }
}

/// A coarse truncation is warned of, once per quantity, naming the value
/// and `solver.tolerance`; the exit status stays 0; `--no-estimate` is
/// silent. Source: the cantilever's Γ_l,cr error at N_W = 6 is about
/// 1e-3 (docs/model.md §17), far above the default 1e-4.
#[test]
fn an_estimate_above_the_tolerance_is_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let case = cantilever(dir.path());
    let args = [
        "critical",
        "--case",
        &case,
        "--set",
        "solver.modes=8",
        "--gamma-max",
        "8",
    ];
    let r = run(&args);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert!(
        lines
            .iter()
            .any(|l| l.contains("the estimated error of Γ_l,cr")
                && l.contains("is above solver.tolerance = 1e-4")),
        "{}",
        r.stderr
    );
    assert!(
        lines.iter().all(|l| is_tolerance_warning(l)),
        "{}",
        r.stderr
    );
    let mut quiet = args.to_vec();
    quiet.push("--no-estimate");
    assert!(run(&quiet).stderr.is_empty());
    // A looser tolerance silences it.
    let mut loose = args.to_vec();
    loose.extend(["--set", "solver.tolerance=0.01"]);
    assert!(run(&loose).stderr.is_empty());
}

/// CSV carries the estimates as columns: one per order in a sweep.
#[test]
fn the_sweep_csv_has_an_estimate_column_per_order() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    ok(&[
        "sweep",
        "--gamma-l",
        "0:2:1",
        "--no-events",
        "--orders",
        "2",
        "--out",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let k = header
        .iter()
        .position(|h| *h == "error_estimate_1")
        .unwrap();
    assert!(header.contains(&"error_estimate_2"));
    for row in text.lines().skip(1) {
        let e: f64 = row.split(',').nth(k).unwrap().parse().unwrap();
        assert!(e > 0.0 && e < 1e-2, "{row}");
    }
}

/// A point-term case is estimated against collocation (GITT's error there
/// changes sign with N_W), and says so. Source: the two-span first
/// divergence at k* = 100 is 5.412581836 (closed form,
/// crates/collocation/tests); GITT at N_W = 10 is 5.8e-4 above it, and
/// the estimate is that difference to 1%.
#[test]
fn a_point_term_case_is_estimated_against_collocation() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("spans.toml");
    std::fs::write(
        &p,
        "[dimensionless]\nbeta = 0\ngamma = 0\n[boundary.top]\nmodel = \"simply-supported\"\n\
         [boundary.bottom]\nmodel = \"simply-supported\"\n[[terms]]\nmodel = \"point-spring\"\n\
         x0 = 0.5\nk_star = 100\n",
    )
    .unwrap();
    let v = json(&[
        "critical",
        "--case",
        p.to_str().unwrap(),
        "--set",
        "solver.tolerance=0.01",
    ]);
    assert!(
        v["estimate"]["ladder"]
            .as_str()
            .unwrap()
            .starts_with("collocation 32 points")
    );
    let e = num(&v["error_estimate"]["gamma_l_divergence"]);
    let truth = num(&v["gamma_l_divergence"]) - 5.412581836;
    assert!(
        (e - truth.abs()).abs() < 0.01 * truth.abs(),
        "estimate {e}, true {truth}"
    );
}
