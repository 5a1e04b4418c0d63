//! Signals and concurrent writers: SIGINT / SIGTERM mid-write, SIGKILL
//! leftovers swept, and the soak of 20 writers with kills (issue 13).

use super::*;

#[test]
fn sigint_mid_write_removes_every_temporary_file_and_exits_130() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("a.csv"), "old\n").unwrap();
    let child = Command::new(BIN)
        .current_dir(dir.path())
        .env("PIPEDYN_TEST_COMMIT_DELAY_MS", "20000")
        .args([
            "sweep",
            "--gamma-l",
            "0:1:0.5",
            "--no-events",
            "--out",
            "a.csv",
            "--plot",
            "b.svg",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until both outputs are staged (two temporary files exist).
    let t0 = Instant::now();
    while temp_files(dir.path()).len() < 2 {
        assert!(t0.elapsed() < Duration::from_secs(60), "never staged");
        sleep(Duration::from_millis(20));
    }
    kill(&child, "-INT");
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    // One line besides the results' estimate warnings, which come first.
    assert_eq!(
        stderr
            .lines()
            .filter(|l| !common::is_tolerance_warning(l))
            .count(),
        1,
        "{stderr}"
    );
    assert!(stderr.contains("interrupted"), "{stderr}");
    assert!(out.stdout.is_empty());
    assert_eq!(listing(dir.path()), vec!["a.csv"]);
    assert_eq!(
        fs::read_to_string(dir.path().join("a.csv")).unwrap(),
        "old\n"
    );
}

#[test]
fn sigterm_is_handled_like_sigint_and_sigkill_leftovers_are_swept() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "response",
        "--tau",
        "0:1:0.5",
        "--set",
        "solver.modes=4",
        "--out",
        "w.csv",
    ];
    let start = |delay: &str| {
        Command::new(BIN)
            .current_dir(dir.path())
            .env("PIPEDYN_TEST_COMMIT_DELAY_MS", delay)
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    let wait_staged = || {
        let t0 = Instant::now();
        while temp_files(dir.path()).is_empty() {
            assert!(t0.elapsed() < Duration::from_secs(60), "never staged");
            sleep(Duration::from_millis(20));
        }
    };
    let mut child = start("20000");
    wait_staged();
    kill(&child, "-TERM");
    assert_eq!(child.wait().unwrap().code(), Some(130));
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
    // SIGKILL cannot be handled: the temporary file stays ...
    let mut child = start("20000");
    wait_staged();
    kill(&child, "-KILL");
    let _ = child.wait();
    assert_eq!(temp_files(dir.path()).len(), 1);
    // ... until the next run writing the same output.
    let mut c = Command::new(BIN);
    c.current_dir(dir.path()).args(args);
    let r = run_cmd(c);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(listing(dir.path()), vec!["w.csv"]);
}

// -------------------------------------------------------------------- soak

/// A small deterministic generator for the kill moments (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
}

#[test]
fn soak_concurrent_writers_with_kills_leave_old_or_complete_output() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "response",
        "--tau",
        "0:50:0.01",
        "--set",
        "solver.modes=4",
        "--out",
        "w.csv",
    ];
    // The complete new output, from a clean run elsewhere.
    let reference = tempfile::tempdir().unwrap();
    let mut c = Command::new(BIN);
    c.current_dir(reference.path()).args(args);
    assert_eq!(run_cmd(c).code, 0);
    let complete = fs::read(reference.path().join("w.csv")).unwrap();
    let old = b"old contents\n".to_vec();
    fs::write(dir.path().join("w.csv"), &old).unwrap();

    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(1, |d| d.as_nanos() as u64)
        | 1;
    let mut rng = Rng(seed);
    let t0 = Instant::now();
    let mut children: Vec<(Child, u64, &str)> = (0..20)
        .map(|i| {
            // A random pause with every file staged widens the window in
            // which a kill finds temporary files.
            let pause = (rng.next() % 80).to_string();
            let child = Command::new(BIN)
                .current_dir(dir.path())
                .env("PIPEDYN_TEST_COMMIT_DELAY_MS", pause)
                .args(args)
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()
                .unwrap();
            // Every other writer is killed after a random delay, by SIGKILL or SIGINT.
            let delay = rng.next() % 400;
            let sig = match (i % 2, rng.next() % 2) {
                (0, _) => "",
                (_, 0) => "-KILL",
                _ => "-INT",
            };
            (child, delay, sig)
        })
        .collect();
    for (child, delay, sig) in &mut children {
        if sig.is_empty() {
            continue;
        }
        let due = Duration::from_millis(*delay);
        if let Some(left) = due.checked_sub(t0.elapsed()) {
            sleep(left);
        }
        let _ = Command::new("kill")
            .args([*sig, &child.id().to_string()])
            .stderr(Stdio::null())
            .status();
    }
    let mut statuses = Vec::new();
    for (child, _, sig) in &mut children {
        let status = child.wait().unwrap();
        statuses.push(status);
        if sig.is_empty() {
            assert_eq!(status.code(), Some(0), "seed {seed}");
        }
        // A killed writer either finished first (0), handled SIGINT (130),
        // or died (no code).
        assert!(
            matches!(status.code(), None | Some(0) | Some(130)),
            "seed {seed}: {status:?}"
        );
    }
    let now = fs::read(dir.path().join("w.csv")).unwrap();
    assert!(now == old || now == complete, "seed {seed}: a torn output");
    let codes: Vec<Option<i32>> = statuses.iter().map(|s| s.code()).collect();
    eprintln!(
        "soak: seed {seed}, exit codes {codes:?}, {} temporary files left by SIGKILL",
        temp_files(dir.path()).len()
    );
    // One more writer sweeps what SIGKILL left behind.
    let mut c = Command::new(BIN);
    c.current_dir(dir.path()).args(args);
    assert_eq!(run_cmd(c).code, 0);
    assert_eq!(listing(dir.path()), vec!["w.csv"], "seed {seed}");
    assert_eq!(fs::read(dir.path().join("w.csv")).unwrap(), complete);
    assert!(
        t0.elapsed() < Duration::from_secs(120),
        "{:?}",
        t0.elapsed()
    );
}

#[test]
fn sigint_during_reproduce_removes_the_directory_it_made() {
    let dir = tempfile::tempdir().unwrap();
    let child = Command::new(BIN)
        .current_dir(dir.path())
        .env("PIPEDYN_TEST_COMMIT_DELAY_MS", "20000")
        .args(["reproduce", "--table", "1", "--no-figures", "--out", "d"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while !dir.path().join("d").is_dir() || temp_files(&dir.path().join("d")).len() < 5 {
        assert!(t0.elapsed() < Duration::from_secs(120), "never staged");
        sleep(Duration::from_millis(20));
    }
    kill(&child, "-INT");
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(130));
    assert_eq!(String::from_utf8_lossy(&out.stderr).lines().count(), 1);
    assert!(listing(dir.path()).is_empty(), "{:?}", listing(dir.path()));
}
