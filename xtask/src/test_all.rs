//! `cargo xtask test`: the project's one test command — the Rust tests, then
//! the Python package's tests and its example notebook.
//!
//! The Python half builds a virtual environment (default `target/py-venv`),
//! installs maturin, pytest, NumPy and matplotlib into it from the package
//! registry, installs the package with `pip install ./crates/python` (the
//! README's install command, timed: it prints the wheel's build time), runs
//! `pytest crates/python/tests` against the
//! `pipedyn` binary of the Rust half, and runs `examples/notebook.py`
//! headless (matplotlib's Agg backend), checking that its PNGs exist and
//! are not empty, then `examples/dask_study.py` on a 2-worker LocalCluster
//! (identical to the serial study), and finally rebuilds the module with
//! the `example-plugins` feature (docs/plugins.md) and runs its pytest.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

const USAGE: &str = "usage: cargo xtask test [--rust-only | --python-only] [--venv DIR]";

/// Python packages the test half needs, besides the package itself.
const PY_TOOLS: &[&str] = &[
    "maturin>=1.9,<2",
    "pytest>=7",
    "numpy>=1.21",
    "matplotlib>=3.5",
    // examples/dask_study.py on a LocalCluster.
    "dask[distributed]>=2023.1",
];

/// `python -m pip install`, quietly and without the version check.
const PIP_INSTALL: &[&str] = &[
    "-m",
    "pip",
    "install",
    "--quiet",
    "--disable-pip-version-check",
];

/// PNGs the example notebook must write.
const NOTEBOOK_PNGS: &[&str] = &["fig05.png", "map-r1-r2.png"];

/// Runs the task.
pub fn run(args: &[String]) -> ExitCode {
    let (mut rust, mut python) = (true, true);
    let mut venv: Option<PathBuf> = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--rust-only" => python = false,
            "--python-only" => rust = false,
            "--venv" => match it.next() {
                Some(d) => venv = Some(PathBuf::from(d)),
                None => return usage("--venv needs a directory"),
            },
            other => return usage(&format!("unknown argument `{other}`")),
        }
    }
    if !rust && !python {
        return usage("--rust-only and --python-only exclude each other");
    }
    let root = workspace_root();
    if rust {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        if let Err(e) = step(
            "cargo test --workspace --locked",
            Command::new(cargo)
                .args(["test", "--workspace", "--locked"])
                .current_dir(&root),
        ) {
            return fail(&e);
        }
    }
    if python {
        let venv = venv.unwrap_or_else(|| root.join("target").join("py-venv"));
        if let Err(e) = python_tests(&root, &venv) {
            return fail(&e);
        }
    }
    ExitCode::SUCCESS
}

fn python_tests(root: &Path, venv: &Path) -> Result<(), String> {
    let py = venv.join("bin").join("python");
    // The venv's tools (maturin, called by pip's build backend) come first
    // on PATH, as after `activate`.
    let path = match std::env::var_os("PATH") {
        Some(p) => {
            let mut dirs = vec![venv.join("bin")];
            dirs.extend(std::env::split_paths(&p));
            std::env::join_paths(dirs).map_err(|e| format!("PATH: {e}"))?
        }
        None => venv.join("bin").into_os_string(),
    };
    if !py.exists() {
        let system = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
        step(
            "python3 -m venv",
            Command::new(system).arg("-m").arg("venv").arg(venv),
        )?;
    }
    step(
        "pip install maturin pytest numpy matplotlib dask[distributed]",
        Command::new(&py).args(PIP_INSTALL).args(PY_TOOLS),
    )?;
    // The README's install command; without build isolation so that the
    // maturin just installed is used (no second download). Timed: issue 14
    // wants the wheel built in under 10 minutes on CI's 2 cores.
    let wheel_start = Instant::now();
    step(
        "pip install ./crates/python",
        Command::new(&py)
            .env("PATH", &path)
            .env("VIRTUAL_ENV", venv)
            .args(PIP_INSTALL)
            .args(["--no-build-isolation", "--force-reinstall", "--no-deps"])
            .arg("./crates/python")
            .current_dir(root),
    )?;
    println!(
        "wheel: built and installed in {:.1} s (release profile, target dir {})",
        wheel_start.elapsed().as_secs_f64(),
        cargo_target_dir(root).display()
    );
    let bin = root.join("target").join("debug").join("pipedyn");
    if !bin.exists() {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        step(
            "cargo build -p pipedyn-cli",
            Command::new(cargo)
                .args(["build", "-p", "pipedyn-cli", "--locked"])
                .current_dir(root),
        )?;
    }
    step(
        "pytest crates/python/tests",
        Command::new(&py)
            .args(["-m", "pytest", "-q", "crates/python/tests"])
            .env("PIPEDYN_BIN", &bin)
            .current_dir(root),
    )?;
    let out = root.join("target").join("notebook-output");
    for png in NOTEBOOK_PNGS {
        let _ = std::fs::remove_file(out.join(png));
    }
    step(
        "examples/notebook.py (headless)",
        Command::new(&py)
            .arg("examples/notebook.py")
            .arg(&out)
            .env("MPLBACKEND", "Agg")
            .current_dir(root),
    )?;
    for png in NOTEBOOK_PNGS {
        let path = out.join(png);
        let len = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        if len == 0 {
            return Err(format!(
                "examples/notebook.py did not write {} (or it is empty)",
                path.display()
            ));
        }
        println!("ok: {} ({len} bytes)", path.display());
    }
    // Issue 23: a study chunked over a dask.distributed LocalCluster of 2
    // workers equals the serial study exactly (the script exits 1 if not).
    step(
        "examples/dask_study.py (LocalCluster, 2 workers, 2000 samples)",
        Command::new(&py)
            .args([
                "examples/dask_study.py",
                "--samples",
                "2000",
                "--workers",
                "2",
                "--chunks",
                "8",
            ])
            .current_dir(root),
    )?;
    // Issue 23: a user's plugin crate reaches Python through the documented
    // template (docs/plugins.md): the module rebuilt with the example
    // plugins linked in, one pytest per plugin kind.
    step(
        "pip install ./crates/python --features example-plugins",
        Command::new(&py)
            .env("PATH", &path)
            .env("VIRTUAL_ENV", venv)
            .env("MATURIN_PEP517_ARGS", "--features example-plugins")
            .args(PIP_INSTALL)
            .args(["--no-build-isolation", "--force-reinstall", "--no-deps"])
            .arg("./crates/python")
            .current_dir(root),
    )?;
    step(
        "pytest crates/python/tests/test_plugins_feature.py",
        Command::new(&py)
            .args([
                "-m",
                "pytest",
                "-q",
                "crates/python/tests/test_plugins_feature.py",
            ])
            .env("PIPEDYN_BIN", &bin)
            .env("PIPEDYN_EXPECT_PLUGINS", "1")
            .current_dir(root),
    )?;
    println!("python: all passed");
    Ok(())
}

/// Runs one step with inherited output; an error names the step.
fn step(name: &str, cmd: &mut Command) -> Result<(), String> {
    println!("== {name}");
    let start = Instant::now();
    let status = cmd.status();
    // The wall time of each step, so that a CI log shows where its time goes.
    println!("== {name}: {:.1} s", start.elapsed().as_secs_f64());
    match status {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!("{name} failed ({s})")),
        Err(e) => Err(format!("{name} could not start: {e}")),
    }
}

/// Where cargo (and so maturin) builds: `CARGO_TARGET_DIR` or `<root>/target`.
/// What it already holds decides how much of the wheel build is reused.
fn cargo_target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
}

fn workspace_root() -> PathBuf {
    // xtask/ sits directly under the workspace root.
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

fn usage(msg: &str) -> ExitCode {
    eprintln!("error: {msg}; {USAGE}");
    ExitCode::from(2)
}

fn fail(msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(1)
}
