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
    // The paper's pinned-spring pipe loses stability by divergence.
    for m in models.iter().filter(|m| m["skipped"].is_null()) {
        assert!(
            m["kind"]
                .as_array()
                .unwrap()
                .iter()
                .all(|k| k == "divergence"),
            "{m}"
        );
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.starts_with("model,eps_g,gamma_l_cr,error_estimate,kind,order,omega_re,omega_im,"),
        "{text}"
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

/// The paper's pipe (fixtures/fu2025.toml: spring-held top r1 = 0.5) with
/// a free bottom end, the two-phase hanging cantilever: it loses stability
/// by flutter, for every slip model and ε_g, and every point solves (exit
/// 0). woldesemayat-ghajar, velocity-dependent, used to fail here: its
/// divergence check read λ_min of K's symmetric part, which says nothing
/// about det K once a free end makes K non-symmetric.
#[test]
fn a_two_phase_cantilever_flutters_for_every_slip_model() {
    let (code, stdout, stderr) = run(&[
        "compare-slip",
        "--set",
        "boundary.bottom.model=free",
        "--eps-g",
        "0.3,0.7",
        "--gamma-max",
        "20",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["failed"], 0);
    assert_eq!(v["search"], "first_instability");
    let models: Vec<&Value> = v["models"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["skipped"].is_null())
        .collect();
    assert!(models.len() >= 7, "{}", v["models"]);
    for m in &models {
        for (k, (g, onset)) in m["gamma_l_cr"]
            .as_array()
            .unwrap()
            .iter()
            .zip(m["onset"].as_array().unwrap())
            .enumerate()
        {
            assert_eq!(m["kind"][k], "flutter", "{m}");
            assert_eq!(onset["kind"], "flutter", "{m}");
            assert!(g.as_f64().unwrap() > 0.0, "{m}");
            assert!(onset["omega"]["re"].as_f64().unwrap() > 0.0, "{m}");
        }
    }
    assert!(models.iter().any(|m| m["model"] == "woldesemayat-ghajar"));
}

/// A `[dimensionless]` case gives β and γ, not a fluid: no slip model to
/// compare. Bad input, exit 2 with one line (it used to exit 0 with every
/// point failed).
#[test]
fn compare_slip_refuses_a_dimensionless_case() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("d.toml");
    let text = "dimensionless = { beta = 0.2, gamma = 10 }\n\
                [boundary.top]\nmodel = \"clamped\"\n[boundary.bottom]\nmodel = \"free\"\n";
    std::fs::write(&case, text).unwrap();
    common::assert_bad(
        &["compare-slip", "--case", case.to_str().unwrap()],
        "[dimensionless]",
    );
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
