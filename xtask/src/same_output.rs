//! `cargo xtask same-output --base REV`: are this tree's outputs byte for
//! byte those of another revision?
//!
//! A behaviour-neutral change (a restructuring, a rename) must leave every
//! number the program prints unchanged. This task builds the `pipedyn`
//! binary of this tree and that of `REV` (in a temporary git worktree under
//! `target/same-output/`, with its own target directory so that the two
//! builds do not invalidate each other), runs both over the same list of
//! invocations, and compares standard output and exit code byte for byte:
//!
//! - every subcommand on the built-in default case, with `--json` and as
//!   text;
//! - the analyses on each case of `xtask/cases/` (the hanging cantilever,
//!   a damped pipe under a follower load, a standing pipe: none of them
//!   gyroscopic conservative), with `--json` and as text;
//! - `reproduce --no-figures --out DIR`: every table file it writes.
//!
//! A change that is meant to alter an output is declared in [`DECLARED`]:
//! a JSON key this tree adds (removed from this tree's object before the
//! comparison) or a text line it adds (a line prefix). Anything else that
//! differs is reported.
//!
//! Figures (SVG) are not compared: their bytes depend on the plotting
//! backend's rendering, not on the numbers. Both binaries run on this
//! machine, so the comparison does not depend on the CPU's floating-point
//! paths, which a committed golden file would.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The subcommands run on the default case, each with and without `--json`.
const SUBCOMMANDS: &[&[&str]] = &[
    &["modes"],
    &["frequencies"],
    &["critical"],
    &["events"],
    &["sweep"],
    &["map"],
    &["response"],
    &["convergence"],
    &["compare-slip"],
    &["shapes"],
    &["plugins"],
    &["reproduce", "--quiet"],
    &["critical", "--set", "boundary.top.r=1.5"],
    &["frequencies", "--gamma-l", "4", "--set", "fluid.eps_g=0.9"],
    &["curve", "--x", "fluid.eps_g=0.3:0.9:0.2"],
    &["curve", "--x", "fluid.eps_g=0.3:0.9:0.2", "--gamma-l", "6"],
    &[
        "map",
        "--x",
        "boundary.top.r=0:1:0.5",
        "--y",
        "fluid.eps_g=0.3,0.7",
    ],
];

/// The analyses run on every case of `xtask/cases/` (`--case FILE` is
/// appended), each with and without `--json`.
const CASE_SUBCOMMANDS: &[&[&str]] = &[
    &["modes"],
    &["frequencies", "--gamma-l", "2"],
    &["critical"],
    &["events"],
    &["sweep", "--gamma-l", "0:8:0.5"],
    &["convergence"],
    &["shapes", "--gamma-l", "1"],
    &["response"],
    &["curve", "--x", "dimensionless.beta=0.1:0.5:0.2"],
];

/// The changes this tree declares, each with why: JSON keys it adds (a
/// path of object keys; `*` matches any key or array index) and text lines
/// it adds (a prefix).
const DECLARED: Declared = Declared {
    // Issue 23: the case summary lists each `[[terms]]` entry with its
    // `describe()`, and the pipe length.
    json_keys: &[&["case", "terms"], &["case", "length_m"]],
    // Issue 23: the text header lists the terms.
    text_lines: &["  terms: "],
};

/// See [`DECLARED`].
struct Declared {
    json_keys: &'static [&'static [&'static str]],
    text_lines: &'static [&'static str],
}

pub fn run(args: &[String]) -> ExitCode {
    let mut base = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--base" => base = it.next().cloned(),
            other => {
                eprintln!(
                    "error: unknown argument `{other}`; usage: cargo xtask same-output --base REV"
                );
                return ExitCode::from(2);
            }
        }
    }
    let Some(base) = base else {
        eprintln!("error: --base REV is required (a git revision, e.g. main)");
        return ExitCode::from(2);
    };
    match compare(&base) {
        Ok(0) => {
            println!("same-output: identical to {base}");
            ExitCode::SUCCESS
        }
        Ok(n) => {
            eprintln!("same-output: {n} output(s) differ from {base}");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(3)
        }
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

fn status(cmd: &mut Command, what: &str) -> Result<(), String> {
    let st = cmd.status().map_err(|e| format!("{what}: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({st})"))
    }
}

/// Builds the release binary of the tree at `dir` into `target`.
fn build(dir: &Path, target: &Path) -> Result<PathBuf, String> {
    status(
        Command::new(env!("CARGO"))
            .args([
                "build",
                "--release",
                "--quiet",
                "-p",
                "pipedyn-cli",
                "--bin",
                "pipedyn",
            ])
            .arg("--target-dir")
            .arg(target)
            .current_dir(dir),
        &format!("cargo build in {}", dir.display()),
    )?;
    Ok(target.join("release").join("pipedyn"))
}

fn compare(base: &str) -> Result<usize, String> {
    let root = root();
    let work = root.join("target").join("same-output");
    std::fs::create_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    let tree = work.join("base-tree");
    if tree.exists() {
        let _ = Command::new("git")
            .args(["worktree", "remove", "--force"])
            .arg(&tree)
            .current_dir(&root)
            .status();
        let _ = std::fs::remove_dir_all(&tree);
    }
    status(
        Command::new("git")
            .args(["worktree", "add", "--detach", "--quiet"])
            .arg(&tree)
            .arg(base)
            .current_dir(&root),
        "git worktree add",
    )?;
    let result = (|| {
        eprintln!("same-output: building {base} …");
        let old = build(&tree, &work.join("base-target"))?;
        eprintln!("same-output: building this tree …");
        let new = build(&root, &root.join("target"))?;
        let mut differ = 0;
        let mut compared = 0;
        let mut runs: Vec<Vec<String>> = SUBCOMMANDS
            .iter()
            .map(|a| a.iter().map(|s| s.to_string()).collect())
            .collect();
        for case in cases(&root)? {
            for a in CASE_SUBCOMMANDS {
                let mut v: Vec<String> = a.iter().map(|s| s.to_string()).collect();
                v.extend(["--case".to_string(), case.clone()]);
                runs.push(v);
            }
        }
        for args in &runs {
            for json in [true, false] {
                let mut a: Vec<&str> = args.iter().map(String::as_str).collect();
                if json {
                    a.push("--json");
                }
                compared += 1;
                if !same_run(&old, &new, &a, &root)? {
                    differ += 1;
                }
            }
        }
        // reproduce's table files.
        let (d_old, d_new) = (work.join("out-base"), work.join("out-new"));
        for d in [&d_old, &d_new] {
            let _ = std::fs::remove_dir_all(d);
        }
        for (bin, d) in [(&old, &d_old), (&new, &d_new)] {
            let _ = Command::new(bin)
                .args(["reproduce", "--quiet", "--no-figures", "--out"])
                .arg(d)
                .current_dir(&root)
                .output()
                .map_err(|e| format!("{}: {e}", bin.display()))?;
        }
        let mut names: Vec<String> = std::fs::read_dir(&d_old)
            .map_err(|e| format!("{}: {e}", d_old.display()))?
            .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
            .collect();
        names.sort();
        for name in &names {
            compared += 1;
            let a = std::fs::read(d_old.join(name)).map_err(|e| format!("{name}: {e}"))?;
            match std::fs::read(d_new.join(name)) {
                Ok(b) if a == b => {}
                Ok(b) => {
                    differ += 1;
                    report_diff(&format!("reproduce --out: {name}"), &a, &b);
                }
                Err(_) => {
                    differ += 1;
                    eprintln!("DIFF reproduce --out: {name} is not written by this tree");
                }
            }
        }
        println!("same-output: compared {compared} outputs, {differ} differ");
        Ok(differ)
    })();
    let _ = Command::new("git")
        .args(["worktree", "remove", "--force"])
        .arg(&tree)
        .current_dir(&root)
        .status();
    result
}

fn same_run(old: &Path, new: &Path, args: &[&str], root: &Path) -> Result<bool, String> {
    let run = |bin: &Path| {
        Command::new(bin)
            .args(args)
            .current_dir(root)
            .output()
            .map_err(|e| format!("{}: {e}", bin.display()))
    };
    let (a, b) = (run(old)?, run(new)?);
    let what = args.join(" ");
    if a.status.code() != b.status.code() {
        eprintln!(
            "DIFF {what}: exit {:?} vs {:?}",
            a.status.code(),
            b.status.code()
        );
        return Ok(false);
    }
    if a.stdout != b.stdout && !same_but_declared(&a.stdout, &b.stdout) {
        report_diff(&what, &a.stdout, &b.stdout);
        return Ok(false);
    }
    Ok(true)
}

/// The case files of `xtask/cases/`, relative to the root, sorted.
fn cases(root: &Path) -> Result<Vec<String>, String> {
    let dir = root.join("xtask").join("cases");
    let mut out: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .map(|n| format!("xtask/cases/{n}"))
        .collect();
    out.sort();
    Ok(out)
}

/// True if `new` is `old` plus only the [`DECLARED`] changes.
fn same_but_declared(old: &[u8], new: &[u8]) -> bool {
    if let (Ok(a), Ok(mut b)) = (
        serde_json::from_slice::<serde_json::Value>(old),
        serde_json::from_slice::<serde_json::Value>(new),
    ) {
        for path in DECLARED.json_keys {
            remove_path(&mut b, path);
        }
        return a == b;
    }
    let (a, b) = (String::from_utf8_lossy(old), String::from_utf8_lossy(new));
    let kept: Vec<&str> = b
        .lines()
        .filter(|l| !DECLARED.text_lines.iter().any(|p| l.starts_with(p)))
        .collect();
    a.lines().eq(kept)
}

/// Removes the key at `path` (with `*` for any key or index) from `v`.
fn remove_path(v: &mut serde_json::Value, path: &[&str]) {
    let Some((first, rest)) = path.split_first() else {
        return;
    };
    let children: Vec<&mut serde_json::Value> = match v {
        serde_json::Value::Object(m) if rest.is_empty() => {
            if *first == "*" {
                m.clear();
            } else {
                m.remove(*first);
            }
            return;
        }
        serde_json::Value::Object(m) if *first == "*" => m.values_mut().collect(),
        serde_json::Value::Object(m) => m.get_mut(*first).into_iter().collect(),
        serde_json::Value::Array(a) if *first == "*" => a.iter_mut().collect(),
        _ => Vec::new(),
    };
    for c in children {
        remove_path(c, rest);
    }
}

fn report_diff(what: &str, a: &[u8], b: &[u8]) {
    let (a, b) = (String::from_utf8_lossy(a), String::from_utf8_lossy(b));
    let line = a
        .lines()
        .zip(b.lines())
        .position(|(x, y)| x != y)
        .unwrap_or_else(|| a.lines().count().min(b.lines().count()));
    eprintln!(
        "DIFF {what}: first difference at line {}\n  base: {}\n  this: {}",
        line + 1,
        a.lines().nth(line).unwrap_or("<end>"),
        b.lines().nth(line).unwrap_or("<end>")
    );
}
