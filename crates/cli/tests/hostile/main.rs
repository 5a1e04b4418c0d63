//! The `pipedyn` binary against a hostile environment (issue 13): closed
//! pipes, full disks, oversized or irregular case files, unwritable and
//! too-long output paths, a failing second output, SIGINT mid-write, Γ_l out
//! of range on every subcommand, parser errors and negative numbers. Each
//! test checks the exit code, the number of stderr lines and that no file
//! is left behind; `soak_*` runs 20 concurrent writers to one output with
//! kills at random moments.

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::thread::sleep;
use std::time::{Duration, Instant};

#[path = "../common/mod.rs"]
mod common;
use common::{Run, assert_one_error, listing};

mod disagreements;
mod long_runs;
mod memory;
mod outputs_values;
mod signals;

const BIN: &str = env!("CARGO_BIN_EXE_pipedyn");

/// Runs `c`, its output read lossily (these tests feed hostile bytes).
fn run_cmd(mut c: Command) -> Run {
    Run::lossy(c.output().expect("the binary runs"))
}

/// Runs `pipedyn ARGS`.
fn run(args: &[&str]) -> Run {
    let mut c = Command::new(BIN);
    c.args(args);
    run_cmd(c)
}

/// Runs `pipedyn ARGS` from `sh` after the shell command `setup` (ulimit, trap).
fn run_sh(setup: &str, args: &[&str], dir: &Path) -> Run {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    let mut c = Command::new("sh");
    c.current_dir(dir)
        .arg("-c")
        .arg(format!("{setup}; exec '{BIN}' {}", quoted.join(" ")));
    run_cmd(c)
}

// ------------------------------------------------------- stdout / stderr

#[test]
fn a_pipe_closed_early_ends_quietly() {
    // ~1500 table rows, far more than a pipe buffer: the writes hit EPIPE.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep.csv");
    let mut child = Command::new(BIN)
        .args([
            "sweep",
            "--quiet",
            "--gamma-l",
            "0:15:0.01",
            "--no-events",
            "--out",
        ])
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    // The reader is dropped here: the pipe is closed (like `| head -1`).
    let out_err = child.wait_with_output().unwrap();
    assert!(first.starts_with("case: "), "{first}");
    assert_eq!(out_err.status.code(), Some(0), "{out_err:?}");
    assert!(
        String::from_utf8_lossy(&out_err.stderr)
            .lines()
            .all(common::is_tolerance_warning),
        "{}",
        String::from_utf8_lossy(&out_err.stderr)
    );
    // The file was complete before stdout was written.
    assert_eq!(fs::read_to_string(&out).unwrap().lines().count(), 1502);
    assert_eq!(listing(dir.path()), vec!["sweep.csv"]);
}

#[test]
fn a_full_disk_on_stdout_is_one_line_and_exit_3() {
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let mut c = Command::new(BIN);
    c.args(["critical", "--set", "solver.modes=4"]).stdout(full);
    let r = run_cmd(c);
    assert_one_error(&r, 3, "cannot write to standard output", "/dev/full");
    // --json too.
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let mut c = Command::new(BIN);
    c.args(["modes", "--json"]).stdout(full);
    assert_one_error(&run_cmd(c), 3, "No space left", "/dev/full --json");
}

// ------------------------------------------------------------ case files

#[test]
fn oversized_and_irregular_case_files_are_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.toml");
    // Sparse: 17 MiB of zeros costs no disk.
    fs::File::create(&big).unwrap().set_len(17 << 20).unwrap();
    let fifo = dir.path().join("fifo.toml");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let sub = dir.path().join("sub");
    fs::create_dir(&sub).unwrap();
    for (path, needle) in [
        (big.as_path(), "16 MiB"),
        (Path::new("/dev/zero"), "not a regular file"),
        (fifo.as_path(), "not a regular file"),
        (sub.as_path(), "not a regular file"),
    ] {
        let t0 = Instant::now();
        let r = run(&["critical", "--case", path.to_str().unwrap()]);
        assert_one_error(&r, 2, needle, &path.display().to_string());
        assert!(t0.elapsed() < Duration::from_secs(30));
    }
    assert_eq!(listing(dir.path()), vec!["big.toml", "fifo.toml", "sub"]);
}

// ---------------------------------------------------------- output paths

#[test]
fn unwritable_and_irregular_output_paths_are_bad_input_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let good = dir.path().join("good.csv");
    let t0 = Instant::now();
    // The second output is unwritable: the first must not be written either.
    let r = run(&[
        "sweep",
        "--gamma-l",
        "0:15:0.001",
        "--out",
        good.to_str().unwrap(),
        "--plot",
        "/proc/bad.svg",
    ]);
    assert_one_error(&r, 2, "--plot `/proc/bad.svg`", "/proc");
    // The message names the target, not the temporary file.
    assert!(!r.stderr.contains(".pipedyn-"), "{}", r.stderr);
    // Checked before the 15001-point sweep.
    assert!(t0.elapsed() < Duration::from_secs(20), "{:?}", t0.elapsed());
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
    // A device is never replaced.
    let r = run(&["response", "--tau", "0:1:0.5", "--out", "/dev/null"]);
    assert_one_error(&r, 2, "not a regular file", "/dev/null");
    assert!(Path::new("/dev/null").exists());
    let r = run(&["reproduce", "--table", "1", "--out", "/proc/x"]);
    assert_one_error(&r, 2, "--out `/proc/x`", "reproduce /proc");
}

#[test]
fn names_up_to_255_bytes_work_and_longer_ones_are_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    // 255 bytes: a temporary name built from it would exceed the limit.
    let ok = dir.path().join(format!("{}.csv", "n".repeat(251)));
    let r = run(&[
        "response",
        "--tau",
        "0:1:0.5",
        "--set",
        "solver.modes=4",
        "--out",
        ok.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stderr.lines().all(common::is_tolerance_warning),
        "{}",
        r.stderr
    );
    assert_eq!(fs::read_to_string(&ok).unwrap().lines().count(), 4);
    fs::remove_file(&ok).unwrap();
    let long = dir.path().join(format!("{}.csv", "n".repeat(252)));
    let r = run(&[
        "response",
        "--tau",
        "0:1:0.5",
        "--out",
        long.to_str().unwrap(),
    ]);
    assert_one_error(&r, 2, "256 bytes long", "256-byte name");
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

#[test]
fn a_failing_second_output_leaves_no_file() {
    // `ulimit -f` caps every file at a few KiB: the CSV (3 rows) fits, the
    // SVG does not, so its write fails like a full disk (SIGXFSZ ignored).
    let dir = tempfile::tempdir().unwrap();
    let r = run_sh(
        "trap '' XFSZ; ulimit -f 8",
        &[
            "sweep",
            "--gamma-l",
            "0:1:0.5",
            "--no-events",
            "--out",
            "a.csv",
            "--plot",
            "b.svg",
        ],
        dir.path(),
    );
    assert_one_error(&r, 3, "cannot write `b.svg`", "ulimit -f");
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

#[test]
fn an_existing_output_survives_a_failed_run() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("a.csv"), "old\n").unwrap();
    let r = run_sh(
        "trap '' XFSZ; ulimit -f 8",
        &[
            "sweep",
            "--gamma-l",
            "0:1:0.5",
            "--out",
            "a.csv",
            "--plot",
            "b.svg",
        ],
        dir.path(),
    );
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert_eq!(
        fs::read_to_string(dir.path().join("a.csv")).unwrap(),
        "old\n"
    );
    assert_eq!(listing(dir.path()), vec!["a.csv"]);
}

// ---------------------------------------------------------------- signals

fn temp_files(dir: &Path) -> Vec<String> {
    listing(dir)
        .into_iter()
        .filter(|n| n.starts_with(".pipedyn-"))
        .collect()
}

fn kill(child: &Child, sig: &str) {
    let ok = Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .unwrap()
        .success();
    assert!(ok, "kill {sig}");
}

// --------------------------------------------------------------- Γ_l range

#[test]
fn gamma_l_beyond_1e6_is_bad_input_on_every_subcommand() {
    let cases: &[(&[&str], &str)] = &[
        (&["sweep", "--gamma-l", "1e7"], "--gamma-l"),
        (&["sweep", "--gamma-l", "0:2e6:1e5"], "--gamma-l"),
        (&["convergence", "--gamma-l", "1e7"], "--gamma-l"),
        (&["frequencies", "--gamma-l", "1e7"], "--gamma-l"),
        (&["response", "--gamma-l", "1e7"], "--gamma-l"),
        (&["critical", "--gamma-max", "1e7"], "--gamma-max"),
        (&["events", "--gamma-max", "1e7"], "--gamma-max"),
        (&["map", "--gamma-max", "1e7"], "--gamma-max"),
        (
            &["map", "--set", "solver.gamma_max=1e7"],
            "solver.gamma_max",
        ),
        (
            &["critical", "--set", "solver.gamma_max=1e7"],
            "solver.gamma_max",
        ),
    ];
    for (args, needle) in cases {
        let r = run(args);
        assert_one_error(&r, 2, needle, &format!("{args:?}"));
        assert!(r.stderr.contains("1e6"), "{args:?}: {}", r.stderr);
    }
}

// ------------------------------------------------------------- the parser

#[test]
fn parser_errors_are_one_line_with_a_help_hint() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["critical", "--gamma-max", "1", "--gamma-max", "2"],
            "cannot be used multiple times",
        ),
        (&["frobnicate"], "frobnicate"),
        (&["critical", "stray"], "stray"),
        (&[], "no subcommand"),
        (&["sweep", "--no-such-flag"], "--no-such-flag"),
    ];
    for (args, needle) in cases {
        let r = run(args);
        assert_one_error(&r, 2, needle, &format!("{args:?}"));
        assert!(r.stderr.contains("--help"), "{args:?}: {}", r.stderr);
    }
    // The hint names the subcommand.
    let r = run(&["critical", "stray"]);
    assert!(r.stderr.contains("pipedyn critical --help"), "{}", r.stderr);
}

#[test]
fn negative_numbers_parse_and_are_then_range_checked() {
    for (args, needle) in [
        (vec!["sweep", "--gamma-l", "-1:1:0.1"], "[0, 1e6]"),
        (vec!["frequencies", "--gamma-l", "-1"], "[0, 1e6]"),
        (vec!["critical", "--gamma-max", "-5"], "(0, 1e6]"),
        (vec!["response", "--at", "-0.5"], "[0, 1]"),
        (vec!["events", "--step", "-0.1"], "> 0"),
    ] {
        let r = run(&args);
        assert_one_error(&r, 2, needle, &format!("{args:?}"));
        assert!(r.stderr.contains("invalid value '-"), "{}", r.stderr);
    }
    // A negative value that is valid is accepted.
    let r = run(&[
        "response",
        "--tau",
        "0:1:0.5",
        "--v0",
        "-1",
        "--set",
        "solver.modes=4",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stderr.lines().all(common::is_tolerance_warning),
        "{}",
        r.stderr
    );
}

// ---------------------------------------------------------------- messages

#[test]
fn huge_tau_at_a_stable_velocity_reports_lost_precision() {
    let r = run(&["response", "--gamma-l", "1", "--tau", "1e15,1e16"]);
    assert_one_error(&r, 2, "loses precision", "huge tau");
    assert!(!r.stderr.contains("unstable"), "{}", r.stderr);
}

#[test]
fn echoed_values_are_cut_to_about_80_characters() {
    let long = format!("boundary.top.model={}", "x".repeat(100_000));
    let r = run(&["critical", "--set", &long]);
    assert_one_error(&r, 2, "boundary.top.model", "long model name");
    assert!(r.stderr.len() < 600, "{} bytes", r.stderr.len());
    let long = format!("{}:1:0.1", "9".repeat(100_000));
    let r = run(&["sweep", "--gamma-l", &long]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.len() < 600, "{} bytes", r.stderr.len());
}

#[test]
fn a_gas_denser_than_its_liquid_is_a_warning() {
    let r = run(&[
        "critical",
        "--set",
        "fluid.rho_gas=2000",
        "--set",
        "solver.modes=4",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{}", r.stderr);
    assert!(lines[0].starts_with("warning: ") && lines[0].contains("fluid.rho_gas"));
}

// ------------------------------------------------------------ environment

#[test]
fn thread_and_stack_limits_do_not_abort() {
    let dir = tempfile::tempdir().unwrap();
    // A 64 KiB main-thread stack: the work runs on threads with their own.
    let r = run_sh(
        "ulimit -s 64",
        &["critical", "--set", "solver.modes=12"],
        dir.path(),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stderr.is_empty(), "{}", r.stderr);
    // An absurd RAYON_NUM_THREADS is bounded, with one notice.
    let mut c = Command::new(BIN);
    c.env("RAYON_NUM_THREADS", "100000")
        .args(["critical", "--set", "solver.modes=4"]);
    let r = run_cmd(c);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{}", r.stderr);
    assert!(lines[0].contains("RAYON_NUM_THREADS"), "{}", lines[0]);
    assert!(listing(dir.path()).is_empty());
}

#[test]
fn reproduce_on_a_full_disk_leaves_no_file_and_no_directory() {
    // Issue 13: `reproduce --out` on a full disk left 5 of 34 files.
    let dir = tempfile::tempdir().unwrap();
    let r = run_sh(
        "trap '' XFSZ; ulimit -f 2",
        &["reproduce", "--table", "1", "--no-figures", "--out", "d"],
        dir.path(),
    );
    assert_one_error(&r, 3, "cannot write `d/", "reproduce, ulimit -f");
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}

#[test]
fn outputs_get_the_usual_permissions() {
    use std::os::unix::fs::PermissionsExt as _;
    let dir = tempfile::tempdir().unwrap();
    let r = run_sh(
        "umask 022",
        &[
            "response",
            "--tau",
            "0:1:0.5",
            "--set",
            "solver.modes=4",
            "--out",
            "w.csv",
        ],
        dir.path(),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    let mode = fs::metadata(dir.path().join("w.csv"))
        .unwrap()
        .permissions()
        .mode();
    assert_eq!(mode & 0o777, 0o644);
}

#[test]
fn long_runs_are_announced_and_quiet_silences_it() {
    // ~75000 points at N_W = 40: far beyond the 20 s threshold anywhere.
    let args = [
        "sweep",
        "--gamma-l",
        "0:15:0.0002",
        "--no-events",
        "--set",
        "solver.modes=40",
    ];
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut first = String::new();
    stderr.read_line(&mut first).unwrap();
    assert!(
        first.starts_with("note: this run will take about"),
        "{first}"
    );
    assert!(
        first.contains("points") && first.contains("--quiet"),
        "{first}"
    );
    // Off a terminal, a progress line follows after 5 s.
    let t0 = Instant::now();
    let mut second = String::new();
    stderr.read_line(&mut second).unwrap();
    assert!(second.starts_with("sweep points: "), "{second}");
    assert!(
        second.contains("/75001 (") && second.contains("elapsed"),
        "{second}"
    );
    assert!(t0.elapsed() >= Duration::from_secs(3), "{:?}", t0.elapsed());
    // SIGINT during the computation: exit 130, nothing written.
    kill(&child, "-INT");
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    assert_eq!(child.wait().unwrap().code(), Some(130));
    assert_eq!(rest.lines().count(), 1, "{rest}");
    // --quiet: no note (and no progress lines).
    let mut quiet: Vec<&str> = args.to_vec();
    quiet.push("--quiet");
    let child = Command::new(BIN)
        .args(&quiet)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    sleep(Duration::from_millis(1500));
    kill(&child, "-INT");
    let out = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{text}");
    assert_eq!(text.lines().count(), 1, "{text}");
    assert!(text.starts_with("interrupted"), "{text}");
}

/// An argument that is not valid UTF-8, as the subcommand or inside it
/// (issue 24, class 1): bad input, exit 2 with one stderr line, never the
/// panic (exit 101) that reading it as a `String` gave.
#[test]
fn non_utf8_arguments_are_bad_input_not_a_panic() {
    use std::ffi::OsString;
    use std::os::unix::ffi::OsStringExt;
    let bad = |bytes: &[u8]| OsString::from_vec(bytes.to_vec());
    for args in [
        vec![bad(b"\xff")],
        vec![OsString::from("--quiet"), bad(b"\xffcritical")],
        vec![bad(b"\xff"), OsString::from("critical")],
    ] {
        let mut c = Command::new(BIN);
        c.args(&args).env("RUST_BACKTRACE", "1");
        let r = run_cmd(c);
        assert_one_error(&r, 2, "error:", &format!("{args:?}"));
    }
}
