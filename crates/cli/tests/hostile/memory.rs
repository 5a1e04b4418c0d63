//! Memory bounds and input files (issue 24, classes 3 and 4): outputs
//! whose estimated memory exceeds the stated 2 GiB limit are refused
//! before the work; a large JSON sweep is written a point at a time;
//! initial-condition files are regular files of at most 16 MiB (a FIFO
//! never blocks); a refused allocation is exit 3 with one line and no
//! file left, not an abort (134).
//!
//! `ulimit -v` limits address space, not resident memory; the tests that
//! use it fix the thread count (`RAYON_NUM_THREADS=2`) and glibc's arenas
//! (`MALLOC_ARENA_MAX=1`, each arena reserves 64 MiB of address space) so
//! that the address space tracks the memory actually used.

use super::*;

/// `ulimit -v KB` with the thread count and malloc arenas fixed (see the
/// module docs).
fn limited(kb: u32) -> String {
    format!("export RAYON_NUM_THREADS=2 MALLOC_ARENA_MAX=1; ulimit -v {kb}")
}

#[test]
fn outputs_beyond_the_memory_limit_are_refused_before_the_work() {
    // Issue 24, class 3: 1e5 points × 200 orders would need tens of GB;
    // `response --field` allowed 1e10 rows.
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &[
                "sweep",
                "--gamma-l",
                "0:15:0.00016",
                "--orders",
                "200",
                "--set",
                "solver.modes=200",
                "--out",
                "s.csv",
            ],
            &["93751 points × 200 orders", "--gamma-l", "--orders"],
        ),
        (
            &[
                "response",
                "--tau",
                "0:1:0.0001",
                "--points",
                "100000",
                "--field",
                "f.csv",
            ],
            &["10001 τ × 100000 points", "--tau", "--points"],
        ),
    ];
    for (args, needles) in cases {
        let t0 = Instant::now();
        let r = run_sh("true", args, dir.path());
        assert_one_error(&r, 2, "above the limit of 2 GiB", &format!("{args:?}"));
        for n in *needles {
            assert!(r.stderr.contains(n), "{args:?}: {}", r.stderr);
        }
        // Refused up front: no solve ran (generous for a loaded machine).
        assert!(t0.elapsed() < Duration::from_secs(10), "{:?}", t0.elapsed());
    }
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
    // The limit is stated in --help.
    let r = run(&["sweep", "--help"]);
    assert!(r.stdout.contains("2 GiB"), "{}", r.stdout);
}

#[test]
fn a_json_sweep_holds_its_points_once_not_as_json() {
    // Issue 24, class 3: `sweep --json` built the whole serde_json Value
    // (about 9 kB per point of 4 orders; 754 MB for 75001 points). 3001
    // points × 10 orders peaked at ~90 MB RSS that way; streamed, at
    // ~22 MB, so 90 MB of address space suffices now and did not before.
    let dir = tempfile::tempdir().unwrap();
    let r = run_sh(
        &limited(90_000),
        &[
            "--quiet",
            "sweep",
            "--json",
            "--no-events",
            "--no-estimate",
            "--orders",
            "10",
            "--gamma-l",
            "0:15:0.005",
        ],
        dir.path(),
    );
    assert_eq!(r.code, 0, "{}", r.stderr);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).expect("one JSON object");
    assert_eq!(v["points"].as_array().map(Vec::len), Some(3001));
    assert_eq!(v["command"], "sweep");
}

#[test]
fn a_refused_allocation_is_exit_3_with_one_line_and_no_file() {
    // Issue 24, class 3: under `ulimit -v` an allocation failure aborted
    // (exit 134). N_W = 200 needs ~145 MB; 100 MB of address space is not
    // enough, while the same command at N_W = 4 runs within it.
    let dir = tempfile::tempdir().unwrap();
    let args = |modes: &'static str| {
        [
            "--quiet",
            "sweep",
            "--gamma-l",
            "0:1:0.5",
            "--no-events",
            "--set",
            modes,
            "--out",
            "s.csv",
        ]
    };
    let r = run_sh(&limited(100_000), &args("solver.modes=200"), dir.path());
    assert_one_error(&r, 3, "out of memory", "ulimit -v, N_W = 200");
    assert!(r.stderr.contains("bytes"), "{}", r.stderr);
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
    let r = run_sh(&limited(100_000), &args("solver.modes=4"), dir.path());
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(listing(dir.path()), vec!["s.csv"]);
}

#[test]
fn initial_condition_files_are_capped_regular_files() {
    // Issue 24: `--w0 /dev/zero` read until allocation failed (class 3);
    // a FIFO as --w0 or --v0 blocked forever (class 4).
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.csv");
    // Sparse: 17 MiB of zeros costs no disk.
    fs::File::create(&big).unwrap().set_len(17 << 20).unwrap();
    let fifo = dir.path().join("fifo.csv");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let sub = dir.path().join("sub");
    fs::create_dir(&sub).unwrap();
    for flag in ["--w0", "--v0"] {
        for (path, needle) in [
            (big.as_path(), "16 MiB"),
            (Path::new("/dev/zero"), "not a regular file"),
            (fifo.as_path(), "not a regular file"),
            (sub.as_path(), "not a regular file"),
        ] {
            let t0 = Instant::now();
            let mut c = Command::new(BIN);
            c.args(["response", "--tau", "0:1:0.5", flag])
                .arg(path)
                .stdin(Stdio::null());
            // A blocked open would never return: bound it from outside.
            let r = run_cmd_within(c, Duration::from_secs(30));
            assert_one_error(&r, 2, needle, &format!("{flag} {}", path.display()));
            assert!(r.stderr.contains(flag), "{}", r.stderr);
            assert!(t0.elapsed() < Duration::from_secs(30));
        }
    }
    assert_eq!(listing(dir.path()), vec!["big.csv", "fifo.csv", "sub"]);
}

/// Runs `c`, killing it if it has not ended within `limit`.
fn run_cmd_within(mut c: Command, limit: Duration) -> Run {
    let child = c
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let id = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        if rx.recv_timeout(limit).is_err() {
            let _ = Command::new("kill")
                .args(["-KILL", &id.to_string()])
                .status();
        }
    });
    let out = child.wait_with_output().unwrap();
    let _ = tx.send(());
    Run::lossy(out)
}
