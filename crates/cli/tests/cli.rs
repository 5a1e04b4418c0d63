//! The `pipedyn` binary, end to end (assert_cmd): JSON contracts, numbers
//! against the paper, bad input (exit 2, one line naming the key, no file),
//! atomic outputs and figures.

use std::fs;

use serde_json::Value;

mod common;
use common::{assert_bad, json, listing, num, run};

// ------------------------------------------------------------- help

#[test]
fn help_lists_every_subcommand_with_units_and_exit_codes() {
    let r = run(&["--help"]);
    assert_eq!(r.code, 0);
    for sub in [
        "modes",
        "frequencies",
        "critical",
        "events",
        "sweep",
        "convergence",
        "map",
        "response",
        "reproduce",
    ] {
        assert!(r.stdout.contains(&format!("  {sub} ")), "{sub} missing");
    }
    assert!(r.stdout.contains("m/s") && r.stdout.contains("Hz"));
    assert!(r.stdout.contains("Exit codes"));
    let r = run(&["reproduce", "--help"]);
    assert!(r.stdout.contains("1 if any entry is outside"));
    for flag in ["--table", "--out", "--no-figures", "--json"] {
        assert!(r.stdout.contains(flag), "{flag}");
    }
    let r = run(&["sweep", "--help"]);
    for flag in [
        "--gamma-l",
        "--orders",
        "--out",
        "--plot",
        "--argand",
        "--case",
        "--set",
        "--json",
    ] {
        assert!(r.stdout.contains(flag), "{flag}");
    }
}

// ------------------------------------------------------------- JSON contracts

#[test]
fn modes_json() {
    let v = json(&["modes"]);
    let mu = v["mu"].as_array().unwrap();
    assert_eq!(mu.len(), 10);
    // docs/model.md §5: r1 = r2 = 0.5 gives μ₁ ≈ 3.70969.
    assert!((num(&mu[0]) - 3.70969).abs() < 1e-5);
    let v = json(&[
        "modes",
        "--set",
        "boundary.top.r=0",
        "--set",
        "boundary.bottom.r=0",
        "--set",
        "solver.modes=3",
    ]);
    for (i, m) in v["mu"].as_array().unwrap().iter().enumerate() {
        assert!((num(m) - (i + 1) as f64 * std::f64::consts::PI).abs() < 1e-9);
    }
}

/// Re ω >= 0 only, ascending in Re ω, ties (equal Re) by Im ω.
fn check_ordering(v: &Value) {
    let omega = v["omega"].as_array().unwrap();
    assert!(!omega.is_empty());
    let w: Vec<(f64, f64)> = omega
        .iter()
        .map(|o| (num(&o["re"]), num(&o["im"])))
        .collect();
    let scale = w.iter().fold(1.0_f64, |m, (a, b)| m.max(a.hypot(*b)));
    for pair in w.windows(2) {
        let ((r0, i0), (r1, i1)) = (pair[0], pair[1]);
        assert!(r0 >= 0.0 && r1 >= 0.0);
        if (r1 - r0).abs() <= 1e-9 * scale {
            assert!(i0 <= i1, "tie not ordered by Im: {pair:?}");
        } else {
            assert!(r0 < r1, "not ascending in Re: {pair:?}");
        }
    }
}

#[test]
fn frequencies_json_follows_the_ordering_rule() {
    // Γ_l = 4: ten stable orders, one root each.
    let v = json(&["frequencies", "--gamma-l", "4"]);
    check_ordering(&v);
    let omega = v["omega"].as_array().unwrap();
    assert_eq!(omega.len(), 10);
    assert_eq!(v["pattern"], "SSSS");
    // Table 2: Re ω₁ at Γ_l = 4, r = 0.5, ε_g = 0.5 ≈ 15.868; Hz given too.
    assert!((num(&omega[0]["re"]) - 15.868).abs() < 0.01);
    assert!(num(&omega[0]["re_hz"]) > 0.0);
    // Γ_l = 7: order 1 diverges, ±iσ both have Re ω = 0, ordered by Im.
    let v = json(&["frequencies", "--gamma-l", "7"]);
    check_ordering(&v);
    assert_eq!(v["pattern"], "DSSS");
    let omega = v["omega"].as_array().unwrap();
    assert_eq!(num(&omega[0]["re"]), 0.0);
    assert_eq!(num(&omega[1]["re"]), 0.0);
    assert!(num(&omega[0]["im"]) < 0.0 && num(&omega[1]["im"]) > 0.0);
    // Γ_l = 10: a flutter quadruple a ± ib, same Re, ordered by Im.
    let v = json(&["frequencies", "--gamma-l", "10"]);
    check_ordering(&v);
    assert_eq!(v["pattern"], "FfSS");
    let omega = v["omega"].as_array().unwrap();
    assert!((num(&omega[0]["re"]) - num(&omega[1]["re"])).abs() < 1e-8);
    assert!(num(&omega[0]["im"]) < 0.0 && num(&omega[1]["im"]) > 0.0);
}

#[test]
fn critical_matches_the_paper() {
    let v = json(&["critical"]);
    let g = num(&v["gamma_l_cr"]);
    // Table 5, r1 = r2 = 0.5: 6.49 (computed 6.4889).
    assert!((g - 6.4889).abs() < 5e-4, "{g}");
    assert!((g - 6.49).abs() < 0.01);
    assert!(num(&v["u_l_cr_m_per_s"]) > 0.0);
    let v = json(&["critical", "--gamma-max", "2"]);
    assert!(v["gamma_l_cr"].is_null());
    assert_eq!(num(&v["gamma_max"]), 2.0);
}

#[test]
fn events_json_has_labels() {
    let v = json(&["events", "--gamma-max", "15"]);
    let events = v["events"].as_array().unwrap();
    assert!(events.len() >= 6, "{events:?}");
    let first = &events[0];
    assert_eq!(first["from"], "SSSS");
    assert_eq!(first["to"], "DSSS");
    assert_eq!(first["label"], "V_cr1");
    assert!((num(&first["gamma_l"]) - 6.4889).abs() < 1e-3);
    let mut saw_null = false;
    for e in events {
        for key in ["gamma_l", "from", "to", "label", "labels"] {
            assert!(e.get(key).is_some(), "{key} missing in {e}");
        }
        let labels = e["labels"].as_array().unwrap();
        match labels.first() {
            Some(l) => assert_eq!(&e["label"], l),
            None => {
                assert!(e["label"].is_null());
                saw_null = true;
            }
        }
    }
    // Unnamed changes exist on [0, 15] for this case (e.g. SFfS → DFfS).
    assert!(saw_null);
    // A change that carries two labels lists both.
    assert!(
        events
            .iter()
            .any(|e| e["labels"].as_array().unwrap().len() >= 2)
    );
    let names: Vec<&str> = events
        .iter()
        .flat_map(|e| e["labels"].as_array().unwrap())
        .map(|l| l.as_str().unwrap())
        .collect();
    for l in ["V_cr1", "V_cr1s", "V_12", "V_12d", "V_34", "V_12a"] {
        assert!(names.contains(&l), "{l} missing");
    }
}

#[test]
fn sweep_writes_csv_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("sweep.csv");
    let svg = dir.path().join("sweep.svg");
    let argand = dir.path().join("argand.svg");
    let v = json(&[
        "sweep",
        "--gamma-l",
        "6:8:0.5",
        "--set",
        "solver.modes=6",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
        "--argand",
        argand.to_str().unwrap(),
    ]);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    assert_eq!(v["gamma_l"].as_array().unwrap().len(), 5);
    assert_eq!(num(&v["failed"]), 0.0);
    for p in points {
        assert!(p["error"].is_null());
        let orders = p["orders"].as_array().unwrap();
        assert_eq!(orders.len(), 4);
        for o in orders {
            for key in ["order", "slot", "re", "im", "re_hz"] {
                assert!(o.get(key).is_some(), "{key}");
            }
        }
    }
    assert_eq!(points[0]["pattern"], "SSSS");
    assert_eq!(points[2]["pattern"], "DSSS");
    let text = fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .starts_with("gamma_l,u_l_m_per_s,pattern,slot_1,branch_1,re_1,im_1")
    );
    assert_eq!(lines.count(), 5);
    for f in [&svg, &argand] {
        let s = fs::read_to_string(f).unwrap();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
    }
    let s = fs::read_to_string(&svg).unwrap();
    assert!(s.contains("Re ω (–)") && s.contains("U_l (m/s)") && s.contains("Re ω (Hz)"));
    // Only the three outputs, no temporary files left.
    assert_eq!(
        listing(dir.path()),
        vec!["argand.svg", "sweep.csv", "sweep.svg"]
    );
}

#[test]
fn sweep_table_is_readable_and_stderr_quiet() {
    let r = run(&["sweep", "--gamma-l", "0:1:0.5", "--set", "solver.modes=5"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    // No progress bar when stdout/stderr are not terminals (N_W = 5 is
    // coarse: its estimates may exceed the tolerance, and say so).
    assert!(
        r.stderr.lines().all(common::is_tolerance_warning),
        "{}",
        r.stderr
    );
    assert!(r.stdout.contains("Γ_l (–)") && r.stdout.contains("U_l (m/s)"));
    assert!(r.stdout.contains("SSSS"));
}

#[test]
fn convergence_json_has_rows_per_truncation_order() {
    let v = json(&["convergence", "--modes", "4,6,8"]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert_eq!(num(&v["reference_modes"]), 8.0);
    for (row, n) in rows.iter().zip([4.0, 6.0, 8.0]) {
        assert_eq!(num(&row["modes"]), n);
        assert_eq!(row["re"].as_array().unwrap().len(), 4);
        // Issue 11: absolute errors against the collocation reference.
        assert!(num(&row["error"]) > 0.0 && num(&row["gamma_l_cr_error"]) > 0.0);
        assert!(row["failure"].is_null());
    }
    // GITT converges: the error falls with N_W; the reference is far better.
    assert!(num(&rows[2]["gamma_l_cr_error"]) < num(&rows[0]["gamma_l_cr_error"]));
    assert!(num(&v["reference"]["self_error"]) < 1e-3 * num(&rows[2]["error"]));
    // Converged to well below 0.1 % (Table 2).
    for d in rows[1]["relative_change"].as_array().unwrap() {
        assert!(num(d).abs() < 1e-3);
    }
}

#[test]
fn map_json_csv_and_heat_map() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    let svg = dir.path().join("map.svg");
    let v = json(&[
        "map",
        "--x",
        "boundary.top.r=0.3,0.5",
        "--y",
        "fluid.eps_g=0,0.5",
        "--set",
        "solver.modes=6",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(v["x"]["key"], "boundary.top.r");
    assert_eq!(v["y"]["key"], "fluid.eps_g");
    let grid = v["gamma_l_cr"].as_array().unwrap();
    assert_eq!(grid.len(), 2);
    assert_eq!(grid[0].as_array().unwrap().len(), 2);
    // (r1 = 0.5, ε_g = 0.5) is the paper's case: ≈ 6.49; liquid only is more stable.
    let g = num(&grid[1][1]);
    assert!((g - 6.49).abs() < 0.02, "{g}");
    assert!(num(&grid[0][1]) > g);
    assert_eq!(v["points"].as_array().unwrap().len(), 4);
    assert_eq!(fs::read_to_string(&csv).unwrap().lines().count(), 5);
    assert!(fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    assert_eq!(listing(dir.path()), vec!["map.csv", "map.svg"]);
}

#[test]
fn response_json_starts_from_rest() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("trace.svg");
    let v = json(&[
        "response",
        "--gamma-l",
        "4",
        "--tau",
        "0:1:0.25",
        "--at",
        "0.5",
        "--set",
        "solver.modes=6",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    let tau = v["tau"].as_array().unwrap();
    let w = v["w"].as_array().unwrap();
    assert_eq!(tau.len(), 5);
    assert_eq!(w.len(), 5);
    assert!(num(&w[0]).abs() < 1e-12);
    assert!(w.iter().skip(1).any(|x| num(x).abs() > 1e-3));
    assert!(num(&v["residual"]) < 1e-10);
    assert!(
        fs::read_to_string(&svg)
            .unwrap()
            .contains("τ, dimensionless time (–)")
    );
    // v0 = 0: rest forever.
    let v = json(&[
        "response",
        "--tau",
        "0:2:1",
        "--v0",
        "0",
        "--set",
        "solver.modes=4",
    ]);
    assert!(v["w"].as_array().unwrap().iter().all(|x| num(x) == 0.0));
}

#[test]
fn reproduce_writes_tables_and_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    let r = run(&["reproduce", "--out", out.to_str().unwrap()]);
    assert_eq!(r.code, 0, "{}\n{}", r.stdout, r.stderr);
    assert!(r.stdout.contains("Table 1") && r.stdout.contains("paper"));
    let files = listing(&out);
    for f in [
        "table1.md",
        "table1.csv",
        "table1.json",
        "table2.md",
        "table5.csv",
        "reproduction.md",
        "reproduction.json",
        "fig03.svg",
        "fig05.svg",
        "fig07.svg",
        "fig07-argand.svg",
        "fig09.svg",
        "fig10.svg",
        "fig11.svg",
        "fig14.svg",
        "fig14.csv",
        "map-r1-r2.svg",
    ] {
        assert!(files.contains(&f.to_string()), "{f} missing in {files:?}");
    }
    assert!(files.iter().all(|f| !f.starts_with('.')), "{files:?}");
    let v: Value =
        serde_json::from_str(&fs::read_to_string(out.join("reproduction.json")).unwrap()).unwrap();
    assert_eq!(v["failures"], 0);
    assert!(v["table5"].is_object());
}

#[test]
fn reproduce_json_and_table_selection() {
    let v = json(&["reproduce", "--table", "1"]);
    assert_eq!(v["within_tolerance"], true);
    assert!(v["table1"].is_object());
    assert!(v["table2"].is_null() && v["table5"].is_null());
    let cell = &v["table1"]["rows"][0]["cells"][0];
    for key in ["computed", "paper", "deviation", "within"] {
        assert!(cell.get(key).is_some(), "{key}");
    }
    let dir = tempfile::tempdir().unwrap();
    let r = run(&[
        "reproduce",
        "--table",
        "2",
        "--no-figures",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(
        listing(dir.path()),
        vec![
            "reproduction.json",
            "reproduction.md",
            "table2.csv",
            "table2.json",
            "table2.md"
        ]
    );
}

// ------------------------------------------------------------- bad input

#[test]
fn bad_input_exits_2_with_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let malformed = dir.path().join("bad.toml");
    fs::write(&malformed, "[pipe\nei = 1\n").unwrap();
    let missing = dir.path().join("missing.toml");
    let out = dir.path().join("out.csv");
    let out_s = out.to_str().unwrap().to_string();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["--case".into(), missing.to_str().unwrap().into()],
            "missing.toml",
        ),
        (
            vec!["--case".into(), malformed.to_str().unwrap().into()],
            "line 1",
        ),
        (vec!["--set".into(), "pipe.eii=1".into()], "pipe.eii"),
        (
            vec!["--set".into(), "boundary.top.model=hinged".into()],
            "boundary.top.model",
        ),
        (
            vec!["--set".into(), "fluid.slip=drift-flux".into()],
            "fluid.slip",
        ),
        (
            vec!["--set".into(), "boundary.top.r=1.5".into()],
            "boundary.top.r = 1.5 is out of range",
        ),
        (vec!["--set".into(), "fluid.eps_g=1".into()], "fluid.eps_g"),
        (
            vec!["--set".into(), "fluid.eps_g=nan".into()],
            "fluid.eps_g",
        ),
        (
            vec!["--set".into(), "solver.modes=0".into()],
            "solver.modes",
        ),
        (vec!["--set".into(), "novalue".into()], "novalue"),
        (vec!["--gamma-l".into(), "5:1:0.1".into()], "--gamma-l"),
        (vec!["--gamma-l".into(), "0:1:0".into()], "--gamma-l"),
        (vec!["--gamma-l".into(), "nan".into()], "--gamma-l"),
        (vec!["--gamma-l".into(), "0:1e6:0.001".into()], "--gamma-l"),
        (vec!["--gamma-l".into(), "-1".into()], "--gamma-l"),
        (vec!["--orders".into(), "11".into()], "--orders"),
    ];
    for (extra, needle) in &cases {
        let mut args: Vec<&str> = vec!["sweep", "--out", &out_s];
        if !extra.iter().any(|a| a == "--gamma-l") {
            args.extend(["--gamma-l", "0:1:0.5"]);
        }
        args.extend(extra.iter().map(String::as_str));
        assert_bad(&args, needle);
        assert!(!out.exists(), "{args:?} created the output file");
        assert!(listing(dir.path()).len() == 1, "{:?}", listing(dir.path()));
    }
    // The same errors with --json still print nothing on stdout.
    assert_bad(
        &["critical", "--json", "--set", "boundary.bottom.r=-0.1"],
        "boundary.bottom.r",
    );
    // Other subcommands' flags.
    assert_bad(&["frequencies", "--gamma-l", "inf"], "--gamma-l");
    assert_bad(&["critical", "--gamma-max", "0"], "--gamma-max");
    assert_bad(&["response", "--at", "1.5"], "--at");
    assert_bad(&["response", "--tau", "3:1:1"], "--tau");
    assert_bad(&["response", "--v0", "nan"], "--v0");
    assert_bad(&["convergence", "--modes", "6,8.5"], "--modes");
    assert_bad(&["reproduce", "--table", "3"], "--table");
    assert_bad(
        &[
            "map",
            "--x",
            "boundary.top.r=0:2:1",
            "--y",
            "boundary.bottom.r=0.5",
        ],
        "boundary.top.r = 2",
    );
    assert_bad(
        &[
            "map",
            "--x",
            "pipe.colour=1",
            "--y",
            "boundary.bottom.r=0.5",
        ],
        "pipe.colour",
    );
    assert_bad(&["map", "--x", "boundary.top.r"], "--x");
    assert_bad(
        &[
            "map",
            "--x",
            "boundary.top.r=0:1:1e-3",
            "--y",
            "boundary.bottom.r=0:1:1e-2",
        ],
        "--x",
    );
}

#[test]
fn unusable_output_paths_are_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let nowhere = dir.path().join("no/such/dir/x.csv");
    assert_bad(
        &[
            "sweep",
            "--gamma-l",
            "1",
            "--out",
            nowhere.to_str().unwrap(),
        ],
        "does not exist",
    );
    assert_bad(&["sweep", "--gamma-l", "1", "--out", d], "is a directory");
    let png = dir.path().join("fig.png");
    assert_bad(
        &["sweep", "--gamma-l", "1", "--plot", png.to_str().unwrap()],
        ".svg",
    );
    let file = dir.path().join("file");
    fs::write(&file, "x").unwrap();
    assert_bad(
        &["reproduce", "--table", "1", "--out", file.to_str().unwrap()],
        "not a directory",
    );
    assert_eq!(listing(dir.path()), vec!["file"]);
}

#[test]
fn outputs_replace_existing_files_atomically() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("trace.csv");
    fs::write(&out, "old contents\n").unwrap();
    // Bad input leaves the old file untouched.
    let r = run(&[
        "response",
        "--tau",
        "0:1:0.5",
        "--set",
        "fluid.eps_g=2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 2);
    assert_eq!(fs::read_to_string(&out).unwrap(), "old contents\n");
    // A good run replaces it whole, leaving no temporary file.
    let r = run(&[
        "response",
        "--tau",
        "0:1:0.5",
        "--set",
        "solver.modes=4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let text = fs::read_to_string(&out).unwrap();
    assert!(text.starts_with("tau,t_s,w,w_m\n"));
    assert_eq!(text.lines().count(), 4);
    assert_eq!(listing(dir.path()), vec!["trace.csv"]);
}

#[test]
fn case_files_are_read() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("liquid.toml");
    let text = pipedyn::FU2025_CASE.replace("eps_g = 0.5", "eps_g = 0.0");
    assert_ne!(text, pipedyn::FU2025_CASE);
    fs::write(&case, text).unwrap();
    let v = json(&["critical", "--case", case.to_str().unwrap()]);
    assert_eq!(v["case"]["eps_g"], 0.0);
    // Figure 5 (ε_g = 0, r = 0.5): first divergence at 6.98.
    assert!((num(&v["gamma_l_cr"]) - 6.98).abs() < 0.01);
    // --set overrides the file.
    let v = json(&[
        "critical",
        "--case",
        case.to_str().unwrap(),
        "--set",
        "fluid.eps_g=0.5",
    ]);
    assert!((num(&v["gamma_l_cr"]) - 6.4889).abs() < 1e-3);
}

#[test]
fn response_at_a_defective_point_fails_cleanly() {
    // At Γ_l,cr two eigenvalues meet at 0: the modal basis is defective.
    let v = json(&["critical", "--set", "solver.modes=4"]);
    let g = num(&v["gamma_l_cr"]).to_string();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("w.csv");
    let r = run(&[
        "response",
        "--gamma-l",
        &g,
        "--set",
        "solver.modes=4",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert!(r.stdout.is_empty());
    assert_eq!(r.stderr.lines().count(), 1);
    assert!(r.stderr.contains("nearly defective"), "{}", r.stderr);
    assert!(!out.exists());
}

#[test]
fn review_findings_are_bad_input() {
    // Overflowing velocities, a resolution below float spacing, two output
    // flags on one file, and two map axes on the same spring: exit 2 each.
    let dir = tempfile::tempdir().unwrap();
    let same = dir.path().join("same.svg");
    let same = same.to_str().unwrap();
    // Issue 13: the message names the flag the user gave.
    assert_bad(&["frequencies", "--gamma-l", "1e160"], "--gamma-l");
    assert_bad(&["critical", "--gamma-max", "1e200"], "--gamma-max");
    assert_bad(
        &["events", "--resolution", "1e-16", "--set", "solver.modes=4"],
        "resolution",
    );
    assert_bad(
        &[
            "response", "--tau", "0:1:0.5", "--out", same, "--plot", same,
        ],
        "same file",
    );
    assert_bad(
        &[
            "map",
            "--x",
            "boundary.top.r=0:1:0.5",
            "--y",
            "boundary.top.lambda=0:10:5",
        ],
        "same parameter",
    );
    assert!(listing(dir.path()).is_empty());
}
