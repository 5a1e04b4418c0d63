//! `pipedyn compare-slip` end to end, and bad flow input through the binary.

use serde_json::Value;

mod common;

/// The exit code, stdout and stderr of `pipedyn ARGS`.
fn run(args: &[&str]) -> (i32, String, String) {
    let r = common::run(args);
    (r.code, r.stdout, r.stderr)
}

#[test]
fn compare_slip_json_covers_every_model() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("slip.csv");
    let svg = dir.path().join("slip.svg");
    let (code, stdout, stderr) = run(&[
        "compare-slip",
        "--eps-g",
        "0.3,0.5",
        "--json",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    let models = v["models"].as_array().unwrap();
    let get = |name: &str| models.iter().find(|m| m["model"] == name).unwrap();
    for name in ["zivi", "smith", "chisholm", "armand", "woldesemayat-ghajar"] {
        assert!(get(name)["gamma_l_cr"][0].as_f64().unwrap() > 0.0, "{name}");
    }
    assert!(get("drift-flux")["skipped"].is_string());
    assert_eq!(get("woldesemayat-ghajar")["velocity_dependent"], true);
    assert_eq!(get("zivi")["velocity_dependent"], false);
    // Monette–Pettigrew's K(0.5) = 1 is the homogeneous model's K: the same
    // state, so the same Γ_l,cr (Table 1's ε_g = 0.5 column is both).
    assert_eq!(
        get("monette-pettigrew")["gamma_l_cr"][1],
        get("homogeneous")["gamma_l_cr"][1]
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("model,eps_g,gamma_l_cr,error\n"));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

#[test]
fn bad_flow_input_is_one_line_and_exit_2() {
    for (args, needle) in [
        (
            vec!["critical", "--set", "fluid.quality=1.5"],
            "fluid.quality = 1.5",
        ),
        (
            vec![
                "critical",
                "--set",
                "fluid.mass_flow_gas=-1",
                "--set",
                "fluid.mass_flow_liquid=1",
            ],
            "fluid.mass_flow_gas = -1",
        ),
        (vec!["compare-slip", "--eps-g", "1.5"], "--eps-g"),
    ] {
        let (code, _, stderr) = run(&args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains(needle), "{stderr}");
    }
}
