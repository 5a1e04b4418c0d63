//! `pipedyn map` searches the first instability of any kind: hanging
//! cantilevers flutter in every cell, against Païdoussis's values; the
//! paper's map is its first divergence; `--divergence-only` prints what
//! earlier versions printed, byte for byte.

use std::path::Path;

use serde_json::Value;

mod common;
use common::{json, num, ok};

/// A hanging cantilever conveying fluid, clamped at the top, free at the
/// bottom, one phase; β and γ are set by the map's axes.
const CANTILEVER: &str = r#"dimensionless = { beta = 0.2, gamma = 0 }

[boundary.top]
model = "clamped"

[boundary.bottom]
model = "free"

[solver]
modes = 10
"#;

fn write(dir: &Path, text: &str) -> String {
    let path = dir.join("cantilever.toml");
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

fn point(v: &Value, x: f64, y: f64) -> &Value {
    v["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| num(&p["x"]) == x && num(&p["y"]) == y)
        .unwrap_or_else(|| panic!("no point ({x}, {y})"))
}

/// Source: Païdoussis, "Dynamics of tubular cantilevers conveying fluid",
/// J. Mech. Eng. Sci. 12 (1970), and Païdoussis, Fluid-Structure
/// Interactions Vol. 1, §3.5: hanging cantilevers conveying air, flutter
/// at u = 6.15, ω = 21.3 for β = 2.3e-4, γ = 61.1 and at u = 5.62,
/// ω = 19.5 for β = 2.03e-3, γ = 42.4 (theory, quoted to 3 digits: ±0.05
/// in Γ, ±0.5 in ω). pipedyn at N_W = 10 gives 6.1447, ω = 21.295 and
/// 5.6235, ω = 19.509 (N_W = 20: 6.1447, 21.293 and 5.6235, 19.508).
#[test]
fn paidoussis_1970_hanging_cantilevers_flutter_through_map() {
    let dir = tempfile::tempdir().unwrap();
    let case = write(dir.path(), CANTILEVER);
    let v = json(&[
        "map",
        "--case",
        &case,
        "--x",
        "dimensionless.beta=2.3e-4,2.03e-3",
        "--y",
        "dimensionless.gamma=61.1,42.4",
        "--gamma-max",
        "10",
    ]);
    assert_eq!(v["search"], "first_instability");
    assert_eq!(v["failed"], 0);
    for (beta, gamma, g_cr, omega) in [(2.3e-4, 61.1, 6.15, 21.3), (2.03e-3, 42.4, 5.62, 19.5)] {
        let p = point(&v, beta, gamma);
        assert_eq!(p["kind"], "flutter", "{p}");
        assert!((num(&p["gamma_l_cr"]) - g_cr).abs() <= 0.05, "{p}");
        assert!((num(&p["omega"]["re"]) - omega).abs() <= 0.5, "{p}");
        // At onset the root is on the real axis (Im ω ≈ 0).
        assert!(num(&p["omega"]["im"]).abs() < 1e-6, "{p}");
    }
    // The other two cells flutter too, and the kind grid says so.
    assert!(
        v["kind"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|row| row.as_array().unwrap())
            .all(|k| k == "flutter"),
        "{}",
        v["kind"]
    );
}

/// A β × γ map of the cantilever: every cell flutters, in the text table
/// (F), the JSON, the CSV (kind, Re ω, Im ω at onset) and the heat map
/// (hatched, with its legend). Source for the one cell with a classical
/// value: Gregory & Païdoussis (1966), β = 0.2, γ = 0: u_cf ≈ 5.59
/// (docs/model.md §10.5). Gravity stabilizes a hanging cantilever
/// (Païdoussis FSI Vol. 1, §3.5): Γ_l,cr rises with γ.
#[test]
fn a_cantilever_map_flutters_in_every_cell() {
    let dir = tempfile::tempdir().unwrap();
    let case = write(dir.path(), CANTILEVER);
    let (csv, svg) = (dir.path().join("m.csv"), dir.path().join("m.svg"));
    let args = [
        "map",
        "--case",
        &case,
        "--x",
        "dimensionless.beta=0.1,0.2,0.25",
        "--y",
        "dimensionless.gamma=0,10,20",
        "--gamma-max",
        "15",
    ];
    let v = json(&args);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 9);
    for p in points {
        assert_eq!(p["kind"], "flutter", "{p}");
        assert!(p["order"].as_u64().unwrap() >= 1, "{p}");
        assert!(num(&p["omega"]["re"]) > 1.0, "{p}");
        assert!(p["error"].is_null() && p["u_l_cr_m_per_s"].is_null(), "{p}");
    }
    assert!((num(&point(&v, 0.2, 0.0)["gamma_l_cr"]) - 5.59).abs() < 0.01);
    for beta in [0.1, 0.2, 0.25] {
        let g = |gamma| num(&point(&v, beta, gamma)["gamma_l_cr"]);
        assert!(g(0.0) < g(10.0) && g(10.0) < g(20.0), "β = {beta}");
    }

    let mut with_files = args.to_vec();
    with_files.extend([
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let text = ok(&with_files).stdout;
    let table: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("y \\ x"))
        .take(5)
        .collect();
    assert_eq!(table.len(), 5, "{text}");
    assert!(
        table[2..].iter().all(|l| l.matches(" F").count() == 3),
        "{text}"
    );
    let csv = std::fs::read_to_string(&csv).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (kind, re, im, gamma) = (
        col("kind"),
        col("omega_re"),
        col("omega_im"),
        col("gamma_l_cr"),
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 9);
    // The same numbers as the JSON (to the last bits serde_json's float
    // parser may round differently).
    let same = |cell: &str, v: &Value| {
        let (a, b) = (cell.parse::<f64>().unwrap(), num(v));
        assert!((a - b).abs() <= 1e-14 * a.abs().max(1.0), "{a} vs {b}");
    };
    for (row, p) in rows.iter().zip(points) {
        assert_eq!(row[kind], "flutter");
        same(row[gamma], &p["gamma_l_cr"]);
        same(row[re], &p["omega"]["re"]);
        same(row[im], &p["omega"]["im"]);
    }
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.contains("flutter onset") && svg.contains("First instability"));
}

/// The paper's map (r1 × r2, ε_g = 0.5, N_W = 10): its gyroscopic
/// conservative pipe loses stability by divergence, so the first
/// instability is the first divergence (docs/model.md §12): the same
/// Γ_l,cr to 1e-9, kind divergence, order 1, ω ≈ 0 at onset.
#[test]
fn the_paper_map_first_instability_is_its_first_divergence() {
    let axes = [
        "map",
        "--x",
        "boundary.top.r=0,0.5,1",
        "--y",
        "boundary.bottom.r=0,1",
    ];
    let first = json(&axes);
    let mut div_args = axes.to_vec();
    div_args.push("--divergence-only");
    let div = json(&div_args);
    for (a, b) in first["points"]
        .as_array()
        .unwrap()
        .iter()
        .zip(div["points"].as_array().unwrap())
    {
        assert!(
            (num(&a["gamma_l_cr"]) - num(&b["gamma_l_cr"])).abs() < 1e-9,
            "{a} {b}"
        );
        assert_eq!(a["kind"], "divergence");
        assert_eq!(a["order"], 1);
        let omega = num(&a["omega"]["re"]).hypot(num(&a["omega"]["im"]));
        assert!(omega < 1e-3, "{a}");
        assert!(b.get("kind").is_none(), "{b}");
    }
    assert!(div.get("search").is_none() && div.get("kind").is_none());
}

/// `--divergence-only` keeps the old meaning and output: the default map's
/// JSON is what pipedyn printed before first instabilities were searched
/// (`tests/golden/map_default_divergence.json`, written by `pipedyn map
/// --json` at commit 58a8180, not by hand), value for value, plus the
/// error estimates every JSON result has carried since issue 22 (each
/// point's `error_estimate`, the top-level `estimate`), which are checked
/// and then removed before the comparison.
#[test]
fn divergence_only_prints_the_old_default_map_plus_its_estimates() {
    let old: serde_json::Value =
        serde_json::from_str(include_str!("golden/map_default_divergence.json")).unwrap();
    let mut now = json(&["map", "--divergence-only"]);
    let obj = now.as_object_mut().unwrap();
    assert!(obj.remove("estimate").unwrap()["ladder"].is_string());
    // Issue 23 adds the case's terms and pipe length to every summary
    // (declared in xtask's same-output); the rest is the old map.
    let summary = obj["case"].as_object_mut().unwrap();
    assert_eq!(summary.remove("terms").unwrap(), serde_json::json!([]));
    assert!(summary.remove("length_m").unwrap().as_f64().is_some());
    for p in obj["points"].as_array_mut().unwrap() {
        let e = p.as_object_mut().unwrap().remove("error_estimate").unwrap();
        assert!(e.as_f64().is_some_and(|e| e < 1e-3), "{e}");
    }
    assert!(now == old, "the JSON changed:\n{now}");
}
