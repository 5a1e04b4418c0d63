//! The NumPy baseline (`benches/baseline/qep_numpy.py`): running it and
//! describing its BLAS.

use super::*;

pub(super) enum Baseline {
    Skipped(String),
    Ran(Value),
}

impl Baseline {
    /// NumPy eigvals seconds at N_W = n.
    pub(super) fn eigvals_s(&self, n: usize) -> Option<f64> {
        self.result(n)?.get("eigvals_s")?.as_f64()
    }

    pub(super) fn result(&self, n: usize) -> Option<&Value> {
        match self {
            Baseline::Skipped(_) => None,
            Baseline::Ran(v) => v
                .get("results")?
                .as_array()?
                .iter()
                .find(|r| r.get("n").and_then(Value::as_u64) == Some(n as u64)),
        }
    }
}

/// The environment the baseline runs in: single-threaded BLAS, and the
/// OpenBLAS core-type overrides of this workplace removed (they slow a
/// current numpy; see the env notes).
pub(super) const BASELINE_ENV: [(&str, &str); 3] = [
    ("OPENBLAS_NUM_THREADS", "1"),
    ("OMP_NUM_THREADS", "1"),
    ("MKL_NUM_THREADS", "1"),
];
pub(super) const BASELINE_UNSET: [&str; 2] = ["OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"];

pub(super) fn run_baseline(root: &Path, dir: &Path) -> Baseline {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let script = root.join("benches").join("baseline").join("qep_numpy.py");
    let mut cmd = Command::new(&python);
    cmd.current_dir(root)
        .arg(&script)
        .arg("--dir")
        .arg(dir)
        .stderr(Stdio::inherit());
    for k in BASELINE_UNSET {
        cmd.env_remove(k);
    }
    for (k, v) in BASELINE_ENV {
        cmd.env(k, v);
    }
    let out = match cmd.output() {
        Ok(o) => o,
        Err(e) => {
            return Baseline::Skipped(format!(
                "`{python}` could not be started ({e}); install Python 3 and `pip install numpy`"
            ));
        }
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    let parsed: Option<Value> = serde_json::from_str(&stdout).ok();
    match (out.status.code(), parsed) {
        (Some(0), Some(v)) => Baseline::Ran(v),
        (Some(3), _) => Baseline::Skipped(format!(
            "numpy is not installed for `{python}`: run `pip install numpy` (optionally \
             `pip install threadpoolctl`) and re-run `cargo xtask bench-report`"
        )),
        (code, v) => Baseline::Skipped(format!(
            "the baseline script failed (exit {code:?}): {}",
            v.and_then(|v| v.get("error").and_then(Value::as_str).map(str::to_string))
                .unwrap_or_else(|| stdout.trim().chars().take(300).collect())
        )),
    }
}

pub(super) fn numpy_line(v: &Value) -> String {
    let b = v.get("blas");
    let get = |path: &[&str]| -> Option<String> {
        let mut cur = b?;
        for p in path {
            cur = cur.get(*p)?;
        }
        cur.as_str().map(str::to_string)
    };
    let mut parts = vec![format!(
        "numpy {} (Python {})",
        get(&["numpy"]).unwrap_or_else(|| "?".into()),
        get(&["python"]).unwrap_or_else(|| "?".into())
    )];
    if let Some(name) = get(&["blas", "name"]) {
        let ver = get(&["blas", "version"]).unwrap_or_default();
        parts.push(format!("BLAS {name} {ver}").trim().to_string());
    }
    match b.and_then(|b| b.get("threadpools")) {
        Some(Value::Array(pools)) => {
            for p in pools {
                let f = |k: &str| {
                    p.get(k).map_or_else(String::new, |v| match v {
                        Value::String(s) => s.clone(),
                        other => other.to_string(),
                    })
                };
                parts.push(format!(
                    "threadpoolctl: {} {} ({} kernel, {} thread(s))",
                    f("internal_api"),
                    f("version"),
                    f("architecture"),
                    f("num_threads")
                ));
            }
        }
        _ => parts.push("threadpoolctl not installed (BLAS kernel not read)".into()),
    }
    parts.push("OPENBLAS_NUM_THREADS=1, OPENBLAS_CORETYPE/OPENBLAS_L2_SIZE unset".into());
    parts.join("; ")
}
