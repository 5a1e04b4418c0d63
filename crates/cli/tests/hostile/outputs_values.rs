//! Issue 24, classes 5, 9, 10 and 11: what a run writes (files only when
//! everything succeeded, never over an input), the values it prints (no
//! NaN, inf or 300-digit number anywhere) and its messages (one stderr line
//! for an error, naming the key the user set). Each test names its class.

use super::*;

/// Every stderr line of `r`, unfiltered: a failed run prints its error
/// line alone, warnings included (class 11).
fn only_error_line(r: &Run, code: i32, needle: &str, what: &str) {
    assert_eq!(r.code, code, "{what}: {r:?}");
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{what}: stderr {:?}", r.stderr);
    assert!(lines[0].starts_with("error: "), "{what}: {}", lines[0]);
    assert!(
        lines[0].contains(needle),
        "{what}: `{}` lacks `{needle}`",
        lines[0]
    );
}

/// Whether `text` prints a non-finite number: a word `NaN`, `nan`, `inf`,
/// `-inf` or `infinity` (not `information`, `infinite`).
fn prints_non_finite(text: &str) -> bool {
    text.split(|c: char| !c.is_ascii_alphanumeric())
        .any(|w| matches!(w.to_ascii_lowercase().as_str(), "nan" | "inf" | "infinity"))
}

fn stdout_to_dev_full(c: &mut Command) {
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    c.stdout(full);
}

// ------------------------------------------------------------ class 5

/// Class 5: `sweep --out s.csv > /dev/full` exited 3 but left `s.csv`.
/// The sweep at Γ_l up to 5 (N_W = 10) also warns on its order-4 error
/// estimate, which must not make a second line (class 11).
#[test]
fn a_failed_stdout_leaves_no_output_file_and_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let mut c = Command::new(BIN);
    c.current_dir(dir.path()).args([
        "sweep",
        "--gamma-l",
        "0:5:0.5",
        "--no-events",
        "--out",
        "s.csv",
        "--plot",
        "s.svg",
    ]);
    stdout_to_dev_full(&mut c);
    let r = run_cmd(c);
    only_error_line(&r, 3, "cannot write to standard output", "> /dev/full");
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
    // The same run to a working stdout writes both files and keeps its
    // warning (held until the run succeeded).
    let mut c = Command::new(BIN);
    c.current_dir(dir.path()).args([
        "sweep",
        "--gamma-l",
        "0:5:0.5",
        "--no-events",
        "--out",
        "s.csv",
    ]);
    let r = run_cmd(c);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stderr.starts_with("warning: "), "{:?}", r.stderr);
    assert_eq!(listing(dir.path()), vec!["s.csv"]);
}

/// Class 5: under `ulimit -f 8` without `trap '' XFSZ` the run was killed
/// by SIGXFSZ (exit 153) and left a `.pipedyn-*.tmp`. The CSV of 301 rows
/// (about 100 kB) exceeds the 4–8 KiB limit.
#[test]
fn a_file_size_limit_is_one_line_and_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let r = run_sh(
        "ulimit -f 8",
        &[
            "sweep",
            "--quiet",
            "--gamma-l",
            "0:15:0.05",
            "--no-events",
            "--out",
            "big.csv",
        ],
        dir.path(),
    );
    only_error_line(
        &r,
        3,
        "cannot write `big.csv`: File too large",
        "ulimit -f 8",
    );
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

/// Class 5: `--out DIR/s.csv/` passed the check (`Path` drops the slash)
/// and failed with ENOTDIR after the work.
#[test]
fn a_trailing_slash_is_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    fs::create_dir(dir.path().join("d")).unwrap();
    for out in ["d/s.csv/", "d/s.csv/."] {
        let mut c = Command::new(BIN);
        c.current_dir(dir.path())
            .args(["sweep", "--gamma-l", "0:1:0.5", "--out", out]);
        only_error_line(&run_cmd(c), 2, "ends in `/`", out);
    }
    assert_eq!(listing(dir.path()), vec!["d"]);
    assert!(listing(&dir.path().join("d")).is_empty());
}

/// Class 5: `--out` naming the case file, or the `--w0` / `--v0` file,
/// replaced the input (and `study --samples` likewise). Refused with exit 2 whatever the spelling: `./`,
/// `d/../`, a symbolic link, a hard link; the inputs stay byte for byte.
#[test]
fn an_output_never_replaces_an_input() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path();
    let case = "dimensionless = { beta = 0.2, gamma = 0 }\n\n[boundary.top]\nmodel = \"clamped\"\n\n\
                [boundary.bottom]\nmodel = \"simply-supported\"\n\n[solver]\nmodes = 4\n";
    fs::write(p.join("c.toml"), case).unwrap();
    fs::create_dir(p.join("d")).unwrap();
    std::os::unix::fs::symlink("c.toml", p.join("link.toml")).unwrap();
    std::os::unix::fs::symlink("c.toml", p.join("link.svg")).unwrap();
    fs::hard_link(p.join("c.toml"), p.join("hard.toml")).unwrap();
    let shape = "x,w\n0,0\n0.5,0.01\n1,0\n";
    fs::write(p.join("w.csv"), shape).unwrap();
    let sweep = ["sweep", "--case", "c.toml", "--gamma-l", "0:1:0.5"];
    let response = ["response", "--case", "c.toml", "--tau", "0:1:0.5"];
    let runs: Vec<(Vec<&str>, &str)> = vec![
        ([&sweep[..], &["--out", "./c.toml"]].concat(), "--case"),
        ([&sweep[..], &["--out", "d/../c.toml"]].concat(), "--case"),
        ([&sweep[..], &["--plot", "link.svg"]].concat(), "--case"),
        (
            vec![
                "sweep",
                "--case",
                "link.toml",
                "--gamma-l",
                "0:1:0.5",
                "--out",
                "c.toml",
            ],
            "--case",
        ),
        (
            vec!["shapes", "--case", "c.toml", "--out", "hard.toml"],
            "--case",
        ),
        (
            [
                &response[..],
                &["--w0", "w.csv", "--v0", "zero", "--out", "w.csv"],
            ]
            .concat(),
            "--w0",
        ),
        (
            [
                &response[..],
                &["--w0", "zero", "--v0", "./w.csv", "--field", "w.csv"],
            ]
            .concat(),
            "--v0",
        ),
        (
            vec!["study", "--samples", "w.csv", "--out", "./w.csv"],
            "--samples",
        ),
    ];
    for (args, needle) in &runs {
        let mut c = Command::new(BIN);
        c.current_dir(p).args(args);
        let r = run_cmd(c);
        let what = format!("{args:?}");
        only_error_line(&r, 2, "would replace the input", &what);
        assert!(r.stderr.contains(needle), "{what}: {}", r.stderr);
    }
    // The control: the same response writing elsewhere works.
    let mut c = Command::new(BIN);
    c.current_dir(p)
        .args(response)
        .args(["--w0", "w.csv", "--v0", "zero", "--out", "o.csv"]);
    let r = run_cmd(c);
    assert_eq!(r.code, 0, "{r:?}");
    assert_eq!(fs::read_to_string(p.join("c.toml")).unwrap(), case);
    assert_eq!(fs::read_to_string(p.join("w.csv")).unwrap(), shape);
}

// ------------------------------------------------------------ class 9

/// Class 9: `compare-slip` on a `[dimensionless]` case exited 0 with 152
/// failed points. A dimensionless case has no fluid whose slip model could
/// be swapped: exit 2, one line (the check is the facade's, so Python gets
/// a ValueError too).
#[test]
fn compare_slip_refuses_a_dimensionless_case_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("d.toml");
    fs::write(
        &path,
        "dimensionless = { beta = 0.2, gamma = 10, beta_g = 0.01, gas_velocity_ratio = 0.1 }\n\n\
         [boundary.top]\nmodel = \"clamped\"\n\n[boundary.bottom]\nmodel = \"free\"\n",
    )
    .unwrap();
    let r = run(&["compare-slip", "--case", path.to_str().unwrap()]);
    only_error_line(&r, 2, "[dimensionless]", "compare-slip");
    assert!(r.stdout.is_empty());
}

// ------------------------------------------------------------ class 10

/// Class 10: `lambda = 1e300` rounds r = λ/(λ + 3) to 1, and the header
/// printed `lambda = inf`; text and JSON now say `∞ (clamped)`.
#[test]
fn a_rigid_spring_is_described_without_inf() {
    for set in ["boundary.top.lambda=1e300", "boundary.top.r=1"] {
        let r = run(&["critical", "--set", set, "--set", "solver.modes=4"]);
        assert_eq!(r.code, 0, "{set}: {r:?}");
        assert!(
            r.stdout.contains("lambda = ∞ (clamped)"),
            "{set}: {}",
            r.stdout
        );
        assert!(!prints_non_finite(&r.stdout), "{set}: {}", r.stdout);
        let r = run(&[
            "critical",
            "--json",
            "--set",
            set,
            "--set",
            "solver.modes=4",
        ]);
        assert!(!prints_non_finite(&r.stdout), "{set}: {}", r.stdout);
    }
}

/// Class 10: `table1.md` and `table1.csv` printed `inf` for the CC row's
/// λ (a clamped end). The documented forms (docs/model.md §9) are
/// `∞ (clamped)` in Markdown and the token `clamped` in CSV; Table 1 is
/// still reproduced (exit 0).
#[test]
fn table_1_says_clamped_not_inf() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let r = run(&[
        "reproduce",
        "--table",
        "1",
        "--no-figures",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    let md = fs::read_to_string(out.join("table1.md")).unwrap();
    let csv = fs::read_to_string(out.join("table1.csv")).unwrap();
    assert!(md.contains("| CC   | ∞ (clamped) | ∞ (clamped) |"), "{md}");
    assert_eq!(
        csv.lines()
            .filter(|l| l.starts_with("CC,clamped,clamped,"))
            .count(),
        3,
        "{csv}"
    );
    for text in [&md, &csv, &r.stdout] {
        assert!(!prints_non_finite(text), "{text}");
    }
}

/// Class 10: under velocity-dependent slip the JSON's `slip_ratio`,
/// `beta_l`, `gamma` were null without a word. With mass flow rates they
/// are the rated operating point's (the same point `flow` reports); without,
/// `groups_note` says why there are none. A `[dimensionless]` case with gas
/// explains its missing void fraction the same way.
#[test]
fn velocity_dependent_groups_are_given_or_explained() {
    let drift = [
        "--set",
        "fluid.slip=drift-flux",
        "--set",
        "fluid.slip_params.closure=woldesemayat-ghajar",
    ];
    let mut args = vec!["critical", "--json", "--set", "solver.modes=4"];
    args.extend(drift);
    args.extend([
        "--set",
        "fluid.mass_flow_gas=0.001",
        "--set",
        "fluid.mass_flow_liquid=1",
    ]);
    let r = run(&args);
    assert_eq!(r.code, 0, "{r:?}");
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let case = &v["case"];
    for key in ["slip_ratio", "void_fraction", "beta_l", "beta_g", "gamma"] {
        assert!(
            case[key].as_f64().is_some_and(f64::is_finite),
            "{key}: {case}"
        );
    }
    let at = case["flow"]["operating_gamma_l"].as_f64().unwrap();
    let note = case["groups_note"].as_str().unwrap();
    assert!(note.contains("rated operating point"), "{note}");
    assert!(note.contains(&format!("{at}")), "{note} vs {at}");
    // Text: the same values on a header line of their own.
    args.retain(|a| *a != "--json");
    let text = run(&args).stdout;
    assert!(
        text.contains("at the rated operating point Γ_l = "),
        "{text}"
    );
    assert!(!prints_non_finite(&text), "{text}");

    // No operating point: null, and the note says why.
    let mut args = vec!["critical", "--json", "--set", "solver.modes=4"];
    args.extend(drift);
    let v: serde_json::Value = serde_json::from_str(&run(&args).stdout).unwrap();
    assert!(v["case"]["gamma"].is_null());
    let note = v["case"]["groups_note"].as_str().unwrap();
    assert!(note.contains("fixes no operating point"), "{note}");

    // A constant slip model: the fixed groups, no note (the golden's form).
    let v: serde_json::Value =
        serde_json::from_str(&run(&["critical", "--json", "--set", "solver.modes=4"]).stdout)
            .unwrap();
    assert!(v["case"].get("groups_note").is_none(), "{}", v["case"]);
    assert_eq!(v["case"]["slip_ratio"], 1.0);
}

/// Class 10: the whole output surface of a velocity-dependent case (text,
/// JSON, CSV, SVG) of sweep, frequencies, shapes and response (with the
/// energies) prints no non-finite number, and every run succeeds.
#[test]
fn no_output_prints_nan_or_inf() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path();
    let case = [
        "--set",
        "fluid.slip=drift-flux",
        "--set",
        "fluid.slip_params.closure=woldesemayat-ghajar",
        "--set",
        "solver.modes=6",
        "--set",
        "boundary.top.r=1",
    ];
    let runs: Vec<Vec<&str>> = vec![
        vec![
            "sweep",
            "--gamma-l",
            "0:2:0.5",
            "--out",
            "s.csv",
            "--plot",
            "s.svg",
            "--argand",
            "a.svg",
        ],
        vec!["frequencies", "--gamma-l", "1"],
        vec![
            "shapes",
            "--gamma-l",
            "1",
            "--out",
            "sh.csv",
            "--plot",
            "sh.svg",
        ],
        // The energies used the state's γ, NaN under velocity-dependent
        // slip: "the response overflows at tau = 0", exit 3.
        vec![
            "response", "--tau", "0:2:0.5", "--energy", "--out", "r.csv", "--field", "f.csv",
            "--plot", "r.svg",
        ],
    ];
    for args in runs {
        for json in [false, true] {
            let mut c = Command::new(BIN);
            c.current_dir(p).args(&args).args(case);
            if json {
                c.arg("--json");
            }
            let r = run_cmd(c);
            assert_eq!(r.code, 0, "{args:?}: {r:?}");
            assert!(!prints_non_finite(&r.stdout), "{args:?}: {}", r.stdout);
            assert!(!prints_non_finite(&r.stderr), "{args:?}: {}", r.stderr);
        }
    }
    for f in listing(p) {
        let text = fs::read_to_string(p.join(&f)).unwrap();
        assert!(!prints_non_finite(&text), "{f}: non-finite number");
    }
}

// ------------------------------------------------------------ class 11

/// Class 11: `pipe.ei = 2.2e-308` is a number > 0 but makes γ ≈ 7e307:
/// it failed after the work with "the system matrices are not finite".
/// Refused up front naming `pipe.ei` and the limit on γ.
#[test]
fn an_overflowing_gamma_names_pipe_ei() {
    let r = run(&["critical", "--set", "pipe.ei=2.2e-308"]);
    only_error_line(&r, 2, "pipe.ei = 2.2e-308 is out of range", "pipe.ei");
    assert!(r.stderr.contains("1e300"), "{}", r.stderr);
    let r = run(&["critical", "--set", "pipe.length=1e110"]);
    only_error_line(&r, 2, "pipe.length = 1e110", "pipe.length");
}

/// Class 11: `fluid.mass_flow_gas = 1e300` was reported as
/// `fluid.eps_g = 1`, a key the user never set.
#[test]
fn a_flow_without_liquid_names_the_key_set() {
    let r = run(&[
        "critical",
        "--set",
        "fluid.mass_flow_gas=1e300",
        "--set",
        "fluid.mass_flow_liquid=1",
    ]);
    only_error_line(&r, 2, "fluid.mass_flow_gas = 1e300 is out of range", "ṁ_g");
    assert!(!r.stderr.contains("eps_g"), "{}", r.stderr);
}

/// Class 11: `pipe.ei = 1e-300` printed γ with 300 digits. 1e-290 is the
/// in-range case now (γ ≈ 1.6e289); every echoed number stays short.
#[test]
fn huge_and_tiny_numbers_are_printed_in_scientific_notation() {
    let r = run(&[
        "critical",
        "--set",
        "pipe.ei=1e-290",
        "--set",
        "solver.modes=4",
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.contains("γ = 1.5950e289"), "{}", r.stdout);
    let r = run(&[
        "critical",
        "--set",
        "boundary.top.lambda=1e-300",
        "--set",
        "solver.modes=4",
    ]);
    assert_eq!(r.code, 0, "{r:?}");
    assert!(r.stdout.contains("lambda = 1e-300"), "{}", r.stdout);
    for l in r.stdout.lines() {
        assert!(l.chars().count() < 200, "{l}");
    }
}
