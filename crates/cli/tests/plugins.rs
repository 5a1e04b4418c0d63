//! `pipedyn plugins` (assert_cmd): the JSON contract
//! `{"boundary": [...], "slip": [...], "terms": [...]}` and the terminal
//! table, checked against the registries of the library itself.

use serde_json::Value;

mod common;

/// The exit code, stdout and stderr of `pipedyn ARGS`.
fn pipedyn(args: &[&str]) -> (i32, String, String) {
    let r = common::run(args);
    (r.code, r.stdout, r.stderr)
}

fn keys(v: &Value) -> Vec<&str> {
    let mut k: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    k.sort();
    k
}

/// The registry as the library sees it: (name, summary, params).
type Listing = Vec<(String, String, Vec<(String, String)>)>;

fn registry() -> (Listing, Listing, Listing) {
    let own = |p: &[(&str, &str)]| {
        p.iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect()
    };
    let boundary = pipedyn::eigen::boundary_models()
        .into_iter()
        .map(|e| (e.name.to_string(), e.summary.to_string(), own(e.params)))
        .collect();
    let slip = pipedyn::flow::slip_models()
        .map(|e| (e.name.to_string(), e.summary.to_string(), own(e.params)))
        .collect();
    let terms = pipedyn::transform::term_models()
        .into_iter()
        .map(|e| (e.name.to_string(), e.summary.to_string(), own(e.params)))
        .collect();
    (boundary, slip, terms)
}

fn listing(v: &Value) -> Listing {
    v.as_array()
        .unwrap()
        .iter()
        .map(|e| {
            assert_eq!(keys(e), ["description", "name", "params"], "{e}");
            let params = e["params"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| {
                    assert_eq!(keys(p), ["description", "name"], "{p}");
                    (
                        p["name"].as_str().unwrap().to_string(),
                        p["description"].as_str().unwrap().to_string(),
                    )
                })
                .collect();
            (
                e["name"].as_str().unwrap().to_string(),
                e["description"].as_str().unwrap().to_string(),
                params,
            )
        })
        .collect()
}

#[test]
fn json_lists_every_registered_model_with_its_parameters() {
    let (code, stdout, stderr) = pipedyn(&["plugins", "--json"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    let v: Value = serde_json::from_str(&stdout).expect("one JSON object");
    assert_eq!(keys(&v), ["boundary", "slip", "terms"]);
    let (boundary, slip, terms) = registry();
    assert_eq!(listing(&v["boundary"]), boundary);
    assert_eq!(listing(&v["slip"]), slip);
    assert_eq!(listing(&v["terms"]), terms);

    // The built-in terms (docs/model.md §13), sorted by name, each with its
    // SI and dimensionless keys.
    let names: Vec<&str> = terms.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "axial-tension",
            "elastic-foundation",
            "external-damping",
            "follower-load",
            "internal-damping",
            "point-mass",
            "point-spring",
            "point-support",
            "tip-mass"
        ]
    );
    let term_keys = |name: &str| -> Vec<&str> {
        let entry = terms.iter().find(|e| e.0 == name).unwrap();
        entry.2.iter().map(|p| p.0.as_str()).collect()
    };
    assert_eq!(term_keys("elastic-foundation"), ["k", "k_star"]);
    assert_eq!(term_keys("axial-tension"), ["tension", "t_star"]);
    assert_eq!(
        term_keys("internal-damping"),
        ["alpha_star", "damp_springs"]
    );
    assert_eq!(term_keys("external-damping"), ["sigma_star"]);
    assert_eq!(term_keys("tip-mass"), ["mass", "chi"]);
    assert_eq!(term_keys("follower-load"), ["force", "p"]);
    assert_eq!(term_keys("point-spring"), ["x0", "stiffness", "k_star"]);
    assert_eq!(term_keys("point-mass"), ["x0", "mass", "chi"]);
    assert_eq!(term_keys("point-support"), ["x0"]);

    // The built-ins, sorted by name, with the spring's three alternatives.
    let names: Vec<&str> = boundary.iter().map(|e| e.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "clamped",
            "elastic",
            "free",
            "guided",
            "linear",
            "rotational-spring",
            "simply-supported"
        ]
    );
    let spring = boundary
        .iter()
        .find(|e| e.0 == "rotational-spring")
        .expect("the spring is listed");
    let spring: Vec<&str> = spring.2.iter().map(|p| p.0.as_str()).collect();
    assert_eq!(spring, ["r", "lambda", "stiffness"]);
    assert!(boundary[0].2.is_empty());
    let names: Vec<&str> = slip.iter().map(|e| e.0.as_str()).collect();
    for built_in in [
        "homogeneous",
        "monette-pettigrew",
        "zivi",
        "smith",
        "chisholm",
        "armand",
    ] {
        assert!(
            names.contains(&built_in),
            "{built_in} missing from {names:?}"
        );
    }
}

#[test]
fn table_shows_models_parameters_and_where_they_go() {
    let (code, stdout, stderr) = pipedyn(&["plugins"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    let (boundary, slip, terms) = registry();
    for (name, summary, params) in boundary.iter().chain(&slip).chain(&terms) {
        let line = stdout
            .lines()
            .find(|l| l.starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("no row for {name}:\n{stdout}"));
        assert!(line.ends_with(summary.as_str()), "{line}");
        for (key, meaning) in params {
            assert!(
                stdout
                    .lines()
                    .any(|l| l.trim_start().starts_with(&format!("{key} "))
                        && l.ends_with(meaning.as_str())),
                "no row for parameter {key} of {name}:\n{stdout}"
            );
        }
    }
    // Aligned: every description starts in the same column.
    let column = |l: &str, text: &str| l.find(text).map(|b| l[..b].chars().count());
    let rows: Vec<usize> = boundary
        .iter()
        .filter_map(|(n, s, _)| {
            stdout
                .lines()
                .find(|l| l.starts_with(&format!("{n} ")))
                .and_then(|l| column(l, s))
        })
        .collect();
    assert!(rows.windows(2).all(|w| w[0] == w[1]), "{rows:?}\n{stdout}");
    assert!(stdout.contains("fluid.slip_params"));
    assert!(stdout.contains("[boundary.top]"));
    assert!(stdout.contains("[[terms]]"));
}

#[test]
fn help_and_top_level_help_mention_plugins() {
    let (code, stdout, _) = pipedyn(&["--help"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("  plugins "), "{stdout}");
    let (code, stdout, _) = pipedyn(&["plugins", "--help"]);
    assert_eq!(code, 0);
    assert!(
        stdout.contains("--json") && stdout.contains("\"params\""),
        "{stdout}"
    );
}
