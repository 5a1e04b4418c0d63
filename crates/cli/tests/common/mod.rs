//! What the CLI's integration tests share: running the package's binary
//! and reading what it printed. Included by every test file of
//! `crates/cli/tests` (`mod common;`) and, by path, by
//! `examples/plugins/tests` (`#[path = …] mod common;`), so that there is
//! one copy of it.
//!
//! The binary is the one of the package whose tests include this module:
//! `pipedyn-with-plugins` in `examples/plugins`, `pipedyn` here (cargo sets
//! `CARGO_BIN_EXE_<name>` only for the package's own binaries).

#![allow(dead_code)] // each test file uses a different part

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

/// The binary under test.
pub fn binary() -> &'static str {
    option_env!("CARGO_BIN_EXE_pipedyn-with-plugins")
        .or(option_env!("CARGO_BIN_EXE_pipedyn"))
        .expect("a package with a `pipedyn` binary")
}

/// A command running the binary under test.
pub fn pipedyn() -> Command {
    Command::new(binary())
}

/// What a run printed, and its exit code.
#[derive(Debug)]
pub struct Run {
    /// The exit code; -1 when a signal ended the process.
    pub code: i32,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

impl Run {
    /// From a finished process whose output must be UTF-8.
    pub fn of(out: Output) -> Self {
        Run {
            code: out.status.code().unwrap_or(-1),
            stdout: String::from_utf8(out.stdout).expect("UTF-8 stdout"),
            stderr: String::from_utf8(out.stderr).expect("UTF-8 stderr"),
        }
    }

    /// From a finished process, invalid UTF-8 replaced (for tests that
    /// feed the binary hostile bytes).
    pub fn lossy(out: Output) -> Self {
        Run {
            code: out.status.code().unwrap_or(-1),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    }
}

/// Runs the binary with `args`.
pub fn run(args: &[&str]) -> Run {
    Run::of(pipedyn().args(args).output().expect("the binary runs"))
}

/// True for the stderr lines a correct run may print whatever the
/// command: its error estimates' warnings (docs/model.md §17: above
/// `solver.tolerance`, a ladder that does not converge, an estimate that
/// could not be made), which say how accurate the case's discretization
/// is, not that the command misbehaved. `estimates.rs` tests those lines.
pub fn is_tolerance_warning(line: &str) -> bool {
    line.starts_with("warning: the estimated error of ")
        || line.starts_with("warning: the error of ")
        || line.starts_with("warning: solver.modes = \"auto\" reached")
}

/// True for the lines a long run prints off a terminal whatever its
/// outcome (crates/cli/src/progress.rs): the cost note when the estimate
/// passes 20 s and a progress line every 5 s. Whether they appear depends
/// on the machine's speed and load, not on the command's correctness.
pub fn is_progress_line(line: &str) -> bool {
    line.starts_with("note: this run will take about ")
        || (line.contains(" %), ") && line.contains(" elapsed"))
}

/// Runs the binary with `args`; checks exit 0 and a quiet stderr (nothing
/// but [`is_tolerance_warning`] and [`is_progress_line`] lines).
pub fn ok(args: &[&str]) -> Run {
    let r = run(args);
    assert_eq!(r.code, 0, "{args:?}: stderr {}", r.stderr);
    assert!(
        r.stderr
            .lines()
            .all(|l| is_tolerance_warning(l) || is_progress_line(l)),
        "{args:?}: stderr {}",
        r.stderr
    );
    r
}

/// Runs with `--json`, checks exit 0, an empty stderr and that stdout is
/// exactly one JSON object.
pub fn json(args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.push("--json");
    let r = ok(&all);
    let v: Value = serde_json::from_str(&r.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: stdout is not one JSON value ({e}): {}", r.stdout));
    assert!(v.is_object(), "{args:?}: not an object");
    v
}

/// A JSON number.
pub fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Files in `dir`, sorted.
pub fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Exit `code`, nothing on stdout, and exactly one stderr line, starting
/// with `error: ` and containing `needle`; `what` names the run in a
/// failure.
pub fn assert_one_error(r: &Run, code: i32, needle: &str, what: &str) {
    assert_eq!(
        r.code, code,
        "{what}: stdout {:?} stderr {:?}",
        r.stdout, r.stderr
    );
    assert!(r.stdout.is_empty(), "{what}: stdout {:?}", r.stdout);
    // Bad input (exit 2) is refused before any work: one line. A failure
    // after a long computation may follow its progress lines; warnings are
    // held and dropped when a run fails (issue 24, class 11).
    let lines: Vec<&str> = r
        .stderr
        .lines()
        .filter(|l| code == 2 || !is_progress_line(l))
        .collect();
    assert_eq!(lines.len(), 1, "{what}: stderr {:?}", r.stderr);
    assert!(lines[0].starts_with("error: "), "{what}: {}", lines[0]);
    assert!(
        lines[0].contains(needle),
        "{what}: `{}` lacks `{needle}`",
        lines[0]
    );
}

/// `ARGS` are bad input: exit 2 and one error line containing `needle`.
pub fn assert_bad(args: &[&str], needle: &str) {
    assert_one_error(&run(args), 2, needle, &format!("{args:?}"));
}
