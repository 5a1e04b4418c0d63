//! The `pipedyn` binary, end to end: how each subcommand names the
//! discretization it computes with (`solver.modes = "auto"`,
//! `solver.method = "collocation"`).

mod common;
use common::{json, ok};

/// Issue 11: `solver.modes = "auto"` is resolved once, when the case is
/// loaded, so every subcommand computes with, checks against and reports
/// the N_W it picked (header and case JSON), never the fallback N_W = 10; a
/// collocation case's header names its points, not an N_W it does not use.
#[test]
fn auto_truncation_is_reported_by_every_subcommand() {
    let set = [
        "--set",
        "solver.modes=auto",
        "--set",
        "solver.tolerance=1e-6",
    ];
    let with = |cmd: &'static str| [&[cmd][..], &set[..]].concat();
    let critical = json(&with("critical"));
    let n = critical["auto_modes"]["n_w"].as_u64().unwrap();
    // Issue 22: auto measures Γ_l,cr and the lowest orders at Γ_l = 0 and
    // at half the onset, to a quarter of the tolerance. On the paper's pipe GITT
    // would need N_W > 32 for the fourth order's 1e-6, so collocation is
    // chosen, with its number of points.
    assert!(critical["auto_modes"]["estimate"].as_f64().unwrap() <= 0.25e-6);
    assert_eq!(critical["auto_modes"]["met"], true);
    let method = critical["auto_modes"]["method"]
        .as_str()
        .unwrap()
        .to_string();
    let label = match method.as_str() {
        "gitt" => format!("N_W = {n} (solver.modes = \"auto\": estimated error"),
        _ => format!("collocation, {n} points (solver.modes = \"auto\""),
    };
    for cmd in ["critical", "frequencies", "events", "sweep"] {
        let v = json(&with(cmd));
        assert_eq!(v["case"]["auto_modes"]["n_w"].as_u64(), Some(n), "{cmd}");
        assert_eq!(v["case"]["auto_modes"]["method"], method.as_str(), "{cmd}");
        let text = ok(&with(cmd)).stdout;
        assert!(
            text.contains(&label) && !text.contains("N_W = 10"),
            "{cmd}: {text}"
        );
    }
    assert!(json(&["critical"])["case"].get("auto_modes").is_none());
    let text = ok(&["critical", "--set", "solver.method=collocation"]).stdout;
    assert!(
        text.contains("collocation, 32 points") && !text.contains("N_W = 10"),
        "{text}"
    );
}

/// The figures' labels name the discretization the same way as the header:
/// a collocation sweep's title says its points, a GITT one its N_W.
#[test]
fn figure_labels_name_the_discretization() {
    let dir = tempfile::tempdir().unwrap();
    for (method, label, wrong) in [
        ("collocation", "collocation, 32 points", "N_W ="),
        ("gitt", "N_W = 10", "collocation,"),
    ] {
        let svg = dir.path().join(format!("{method}.svg"));
        let set = format!("solver.method={method}");
        ok(&[
            "sweep",
            "--set",
            &set,
            "--gamma-l",
            "0:2:0.5",
            "--plot",
            svg.to_str().unwrap(),
        ]);
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(
            text.contains(label) && !text.contains(wrong),
            "{method}: title lacks {label:?}"
        );
    }
}
