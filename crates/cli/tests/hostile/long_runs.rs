//! Long runs, small stacks and interruption (issue 24, classes 2 and 6):
//! every long analysis shows it is alive off a terminal, a small main
//! stack or a refused thread pool does not crash, and SIGINT during a long
//! scan ends the run with 130 at once.
//!
//! `PIPEDYN_TEST_PROGRESS_MS` shortens the 5 s between two progress lines
//! so that these runs (each about a second in a debug build) show some.

use super::*;

/// Milliseconds between progress lines in these tests.
const INTERVAL_MS: &str = "20";

/// `pipedyn ARGS` off a terminal (stderr a pipe) with short progress
/// intervals.
fn run_watched(args: &[&str]) -> Run {
    let mut c = Command::new(BIN);
    c.env("PIPEDYN_TEST_PROGRESS_MS", INTERVAL_MS).args(args);
    run_cmd(c)
}

/// The progress lines of `label` in `stderr`: `LABEL: done/total (p %), …`.
fn progress_lines<'a>(stderr: &'a str, label: &str) -> Vec<&'a str> {
    let prefix = format!("{label}: ");
    stderr
        .lines()
        .filter(|l| l.starts_with(&prefix) && l.contains(" elapsed"))
        .collect()
}

#[test]
fn each_long_analysis_prints_progress_lines_off_a_terminal() {
    // Issue 24 class 2: events, convergence, shapes and response were
    // silent for their whole run.
    let cases: &[(&[&str], &str)] = &[
        (
            &["events", "--gamma-max", "30", "--set", "solver.modes=10"],
            "events samples of Γ_l",
        ),
        (
            &["convergence", "--modes", "1:24:1"],
            "convergence truncation orders",
        ),
        (
            &["shapes", "--points", "5000", "--orders", "4"],
            "shapes stages",
        ),
        (&["response", "--w0", "sin:4000"], "response stages"),
    ];
    for (args, label) in cases {
        let r = run_watched(args);
        assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
        let lines = progress_lines(&r.stderr, label);
        assert!(
            !lines.is_empty(),
            "{args:?}: no `{label}` line in {}",
            r.stderr
        );
        // The counts are those of the stage: done ≤ total.
        for l in &lines {
            let counts = l[label.len() + 2..].split(' ').next().unwrap();
            let (done, total) = counts.split_once('/').unwrap();
            let (done, total): (u64, u64) = (done.parse().unwrap(), total.parse().unwrap());
            assert!(done <= total && total > 0, "{l}");
        }
    }
    // --quiet and --json print none.
    for flag in ["--quiet", "--json"] {
        let q = run_watched(&[
            "events",
            "--gamma-max",
            "30",
            "--set",
            "solver.modes=10",
            flag,
        ]);
        assert_eq!(q.code, 0, "{}", q.stderr);
        assert!(
            progress_lines(&q.stderr, "events samples of Γ_l").is_empty(),
            "{}",
            q.stderr
        );
    }
}

#[test]
fn sigint_during_a_long_critical_scan_exits_130_at_once() {
    // Issue 24 class 2 (62 s silent) and the interrupt contract: the
    // scan's progress shows within a second, SIGINT ends it with 130.
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(BIN)
        .current_dir(dir.path())
        .env("PIPEDYN_TEST_PROGRESS_MS", INTERVAL_MS)
        .args([
            "critical",
            "--gamma-max",
            "5e4",
            "--set",
            "boundary.bottom.model=\"free\"",
            "--set",
            "solver.modes=30",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    assert!(
        line.starts_with("critical scan steps of Γ_l: ") && line.contains("/1000000 ("),
        "{line}"
    );
    let sent = Instant::now();
    kill(&child, "-INT");
    let status = child.wait().unwrap();
    let took = sent.elapsed();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut err, &mut rest).unwrap();
    assert_eq!(status.code(), Some(130), "{rest}");
    assert!(rest.contains("interrupted"), "{rest}");
    // The main thread looks at signals every 20 ms; 2 s is slack for a
    // loaded 2-core machine (the contract is a prompt exit, not a speed).
    assert!(took < Duration::from_secs(2), "{took:?}");
    assert!(listing(dir.path()).is_empty());
}

#[test]
fn a_24_kib_main_stack_and_a_refused_pool_do_not_crash() {
    // Issue 24 class 6. The waiting is off the main thread too, so a few
    // KiB above what the loader needs is enough (`ulimit -s 8` stops even
    // /bin/true before main; with cargo's large environment 16 KiB is at
    // the loader's edge, so the test takes 24).
    let dir = tempfile::tempdir().unwrap();
    let r = run_sh(
        "ulimit -s 24",
        &["events", "--gamma-max", "10", "--set", "solver.modes=12"],
        dir.path(),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    // No thread at all (root ignores `ulimit -u`, so the test hook stands
    // in for it): the one-thread fallback runs on a stack of its own, not
    // on the 64 KiB main stack it overflowed before.
    let r = run_sh(
        "ulimit -s 64; PIPEDYN_TEST_NO_THREADS=1; export PIPEDYN_TEST_NO_THREADS",
        &["critical", "--set", "solver.modes=12"],
        dir.path(),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    let lines: Vec<&str> = r.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{}", r.stderr);
    assert!(lines[0].contains("running on one thread"), "{}", lines[0]);
    assert!(r.stdout.contains("6.4889"), "{}", r.stdout);
    assert!(listing(dir.path()).is_empty());
}
