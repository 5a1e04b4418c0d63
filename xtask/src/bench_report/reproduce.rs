//! Timing `pipedyn reproduce --no-figures` as a whole process.

use super::*;

pub(super) enum Measured {
    No(String),
    Yes { runs: Vec<Duration>, exit_code: i32 },
}

impl Measured {
    pub(super) fn median_s(&self) -> Option<f64> {
        match self {
            Measured::No(_) => None,
            Measured::Yes { runs, .. } => Some(median(
                &runs.iter().map(Duration::as_secs_f64).collect::<Vec<_>>(),
            )),
        }
    }
}

/// Builds the CLI in release and times `pipedyn reproduce --no-figures`
/// as a whole process (one untimed warm-up run, then `runs` timed runs,
/// in a scratch directory, output discarded).
pub(super) fn time_reproduce(root: &Path, target: &Path, runs: usize) -> Measured {
    let built = Command::new(cargo())
        .current_dir(root)
        .args([
            "build",
            "--release",
            "-p",
            "pipedyn-cli",
            "--bin",
            "pipedyn",
        ])
        .status();
    match built {
        Ok(s) if s.success() => {}
        Ok(s) => {
            return Measured::No(format!(
                "`cargo build --release -p pipedyn-cli` failed ({s})"
            ));
        }
        Err(e) => return Measured::No(format!("cargo could not be started: {e}")),
    }
    let bin = target.join("release").join("pipedyn");
    if !bin.exists() {
        return Measured::No(format!("{} does not exist", bin.display()));
    }
    let help = Command::new(&bin).args(["reproduce", "--help"]).output();
    let has_flag = help.as_ref().is_ok_and(|o| {
        o.status.success()
            && String::from_utf8_lossy(&o.stdout)
                .chars()
                .chain(String::from_utf8_lossy(&o.stderr).chars())
                .collect::<String>()
                .contains("--no-figures")
    });
    if !has_flag {
        return Measured::No(
            "the CLI has no `pipedyn reproduce --no-figures` yet (`pipedyn reproduce --help` \
             does not list it)"
                .into(),
        );
    }
    let scratch = target.join("bench-baseline").join("reproduce-cwd");
    if let Err(e) = std::fs::create_dir_all(&scratch) {
        return Measured::No(format!("creating {}: {e}", scratch.display()));
    }
    // Exit 0: all entries within tolerance; 1: computed, some outside
    // tolerance (a timing all the same; the code is reported); else failure.
    let once = || -> Result<(Duration, i32), String> {
        let t0 = Instant::now();
        let status = Command::new(&bin)
            .current_dir(&scratch)
            .args(["reproduce", "--no-figures"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .map_err(|e| format!("starting {}: {e}", bin.display()))?;
        let dt = t0.elapsed();
        match status.code() {
            Some(c @ (0 | 1)) => Ok((dt, c)),
            _ => Err(format!(
                "`pipedyn reproduce --no-figures` failed ({status})"
            )),
        }
    };
    let exit_code = match once() {
        Ok((_, c)) => c,
        Err(e) => return Measured::No(e),
    };
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs {
        match once() {
            Ok((d, _)) => times.push(d),
            Err(e) => return Measured::No(e),
        }
    }
    Measured::Yes {
        runs: times,
        exit_code,
    }
}
