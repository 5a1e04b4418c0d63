//! `cargo xtask bench-report`: runs the criterion benches and the NumPy
//! baseline, and writes `docs/benchmarks.md` (issue #5).
//!
//! Steps:
//!
//! 1. dumps the companion-form QEP of the default case at Γ_l = 4 for each
//!    N_W to `target/bench-baseline/matrices_N.json` (K, C, α, the companion
//!    matrix exactly as `QepSolver` forms it, and pipedyn's frequencies);
//! 2. `cargo bench -p pipedyn-suite --bench truncation --bench tables --bench sweep`;
//! 3. reads `target/criterion/**/new/{benchmark,estimates}.json` (median),
//!    and runs the 50 × 50 map and the `spin` calibration in back-to-back
//!    1-thread / 2-thread pairs as a cross-check of the parallel speed-up;
//! 4. runs `benches/baseline/qep_numpy.py` single-threaded, with
//!    `OPENBLAS_CORETYPE` and `OPENBLAS_L2_SIZE` removed from its environment;
//! 5. times `target/release/pipedyn reproduce --no-figures` as a whole
//!    process, if the CLI has that command;
//! 6. writes the report: medians, NumPy ratios, growth exponents, the targets
//!    of issue #5 with PASS/FAIL, and the machine.

use pipedyn::Case;
use pipedyn::map::{Axis, critical_map};
use pipedyn::stability::{ComplexFrequency, QepSolver, linspace};
use rayon::prelude::*;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant, SystemTime};

/// Truncation orders of the `truncation` bench and the baseline.
const ORDERS: [usize; 9] = [4, 6, 8, 10, 12, 16, 20, 30, 40];
/// Γ_l of the single-point QEP.
const GAMMA_L: f64 = 4.0;
/// Stages of the `truncation` bench, in pipeline order, with a description.
const STAGES: [(&str, &str); 6] = [
    ("eigen", "eigenvalues + eigenfunctions (`eigen::solve`)"),
    (
        "assembly",
        "GITT matrix assembly (`GittOperators::assemble`)",
    ),
    ("bind", "bind to the flow state (`GittOperators::bind`)"),
    (
        "qep_solve",
        "one QEP solve (`QepSolver::frequencies_into`: companion, eigenvalues only, sort)",
    ),
    (
        "analyzer_frequencies",
        "K(Γ_l), C(Γ_l) + one QEP solve (`StabilityAnalyzer::frequencies(4)`, reused analyzer)",
    ),
    (
        "frequencies",
        "complete evaluation from a parsed case: modes + assembly + bind + new analyzer + solve at Γ_l = 4",
    ),
];
/// Diagnostic pairs of the `truncation` bench: a stage, and the same with
/// `vzeroupper` before each call (see `benches/truncation.rs`).
const CLEAN_PAIRS: [(&str, &str); 2] = [("eigen", "eigen_clean"), ("assembly", "assembly_clean")];
/// Smallest N_W of the main exponent fit, and of the tail fit.
const FIT_FROM: usize = 8;
const TAIL_FROM: usize = 16;

const USAGE: &str =
    "usage: cargo xtask bench-report [--skip-bench] [--skip-baseline] [--runs N] [--wait-idle SECS]
    --skip-bench      reuse the criterion results already in target/criterion
    --skip-baseline   do not run the NumPy baseline
    --runs N          runs of `pipedyn reproduce --no-figures` to time (default 9)
    --wait-idle SECS  before benchmarking, wait up to SECS for the cores to be
                      ≥ 90 % idle over 2 s (other builds finished)";

struct Options {
    skip_bench: bool,
    skip_baseline: bool,
    runs: usize,
    wait_idle: Option<u64>,
}

pub fn run(args: &[String]) -> ExitCode {
    let mut opts = Options {
        skip_bench: false,
        skip_baseline: false,
        runs: 9,
        wait_idle: None,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--skip-bench" => opts.skip_bench = true,
            "--skip-baseline" => opts.skip_baseline = true,
            "--runs" => match it.next().and_then(|v| v.parse::<usize>().ok()) {
                Some(n) if n > 0 => opts.runs = n,
                _ => {
                    eprintln!("error: --runs needs a positive integer\n{USAGE}");
                    return ExitCode::from(2);
                }
            },
            "--wait-idle" => match it.next().and_then(|v| v.parse::<u64>().ok()) {
                Some(n) => opts.wait_idle = Some(n),
                None => {
                    eprintln!("error: --wait-idle needs a number of seconds\n{USAGE}");
                    return ExitCode::from(2);
                }
            },
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("error: unknown argument `{other}`\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    match report(&opts) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(1)
        }
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace root")
        .to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root.join(p) })
        .unwrap_or_else(|| root.join("target"))
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

fn report(opts: &Options) -> Result<(), String> {
    let root = workspace_root();
    let target = target_dir(&root);
    let baseline_dir = target.join("bench-baseline");
    std::fs::create_dir_all(&baseline_dir)
        .map_err(|e| format!("creating {}: {e}", baseline_dir.display()))?;

    let mut machine = Machine::read(&root);

    eprintln!(
        "bench-report: dumping companion matrices to {}",
        baseline_dir.display()
    );
    dump_matrices(&baseline_dir)?;

    if let Some(secs) = opts.wait_idle {
        wait_idle(Duration::from_secs(secs));
    }
    let bench_start = SystemTime::now();
    let cpu_start = CpuSample::read();
    if opts.skip_bench {
        eprintln!("bench-report: --skip-bench: using the results in target/criterion");
    } else {
        eprintln!("bench-report: running the criterion benches (a few minutes)");
        let status = Command::new(cargo())
            .current_dir(&root)
            .args([
                "bench",
                "-p",
                "pipedyn-suite",
                "--bench",
                "truncation",
                "--bench",
                "tables",
                "--bench",
                "sweep",
            ])
            .status()
            .map_err(|e| format!("running cargo bench: {e}"))?;
        if !status.success() {
            return Err(format!("cargo bench failed ({status})"));
        }
    }
    machine.load_after = read_loadavg();
    if !opts.skip_bench {
        machine.contention = cpu_start
            .zip(CpuSample::read())
            .map(|(a, b)| Contention::between(&a, &b));
    }
    let bench = read_criterion(&target.join("criterion"))?;

    eprintln!("bench-report: paired 1-/2-thread runs of the map and of the calibration");
    let paired = Paired::measure(PAIRS)?;

    let baseline = if opts.skip_baseline {
        Baseline::Skipped("skipped (--skip-baseline)".into())
    } else {
        eprintln!("bench-report: running the NumPy baseline");
        run_baseline(&root, &baseline_dir)
    };
    if let Baseline::Skipped(why) = &baseline {
        eprintln!("bench-report: NumPy baseline not run: {why}");
    }

    eprintln!("bench-report: timing `pipedyn reproduce --no-figures`");
    let reproduce = time_reproduce(&root, &target, opts.runs);
    if let Measured::No(why) = &reproduce {
        eprintln!("bench-report: reproduce not measured: {why}");
    }

    let md = render(
        &machine,
        &bench,
        bench_start,
        opts.skip_bench,
        &baseline,
        &reproduce,
        &paired,
    );
    let out = root.join("docs").join("benchmarks.md");
    std::fs::create_dir_all(out.parent().expect("docs/"))
        .map_err(|e| format!("creating docs/: {e}"))?;
    std::fs::write(&out, &md).map_err(|e| format!("writing {}: {e}", out.display()))?;
    eprintln!("bench-report: wrote {}", out.display());
    print_targets(&bench, &baseline, &reproduce, &paired);
    Ok(())
}

// ------------------------------------------------------------ matrices

/// Writes `matrices_N.json` for each N_W: K and C of `model.system(4)` of
/// the default case, α = √‖K‖_max, the companion [[0, I], [−K/α², −C/α]]
/// (the operations of `QepSolver::linearize`, mass = I) and pipedyn's own
/// frequencies at that point, all row-major.
fn dump_matrices(dir: &Path) -> Result<(), String> {
    for n in ORDERS {
        let case = Case::default_case()
            .with_override("solver.modes", &n.to_string())
            .map_err(|e| e.to_string())?;
        let model = case.model().map_err(|e| e.to_string())?;
        let sys = model.system(GAMMA_L);
        for i in 0..n {
            for j in 0..n {
                if sys.mass[(i, j)] != if i == j { 1.0 } else { 0.0 } {
                    return Err(format!("N_W = {n}: the mass matrix is not the identity"));
                }
            }
        }
        let rows = |m: &dyn Fn(usize, usize) -> f64, size: usize| -> Vec<Vec<f64>> {
            (0..size)
                .map(|i| (0..size).map(|j| m(i, j)).collect())
                .collect()
        };
        let k = rows(&|i, j| sys.stiffness[(i, j)], n);
        let c = rows(&|i, j| sys.damping[(i, j)], n);
        let k_norm = k.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
        let alpha = if k_norm > 0.0 { k_norm.sqrt() } else { 1.0 };
        let (sk, sc) = (1.0 / (alpha * alpha), 1.0 / alpha);
        let companion = rows(
            &|i, j| match (i < n, j < n) {
                (true, true) => 0.0,
                (true, false) => {
                    if j - n == i {
                        1.0
                    } else {
                        0.0
                    }
                }
                (false, true) => -k[i - n][j] * sk,
                (false, false) => -c[i - n][j - n] * sc,
            },
            2 * n,
        );
        let freqs: Vec<ComplexFrequency> = QepSolver::new(n)
            .frequencies(&sys)
            .map_err(|e| format!("N_W = {n}: {e}"))?;
        let doc = json!({
            "n": n,
            "gamma_l": GAMMA_L,
            "case": "default case (fixtures/fu2025.toml), solver.modes = n",
            "alpha": alpha,
            "stiffness": k,
            "damping": c,
            "companion": companion,
            "frequencies": freqs.iter().map(|w| [w.re, w.im]).collect::<Vec<_>>(),
        });
        let path = dir.join(format!("matrices_{n}.json"));
        std::fs::write(&path, doc.to_string())
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
    }
    Ok(())
}

// ------------------------------------------------------------ criterion

struct BenchResult {
    median_ns: f64,
    modified: Option<SystemTime>,
}

/// Every `<dir>/**/new/benchmark.json` with its `estimates.json`, by
/// criterion's full id (`truncation/qep_solve/10`).
fn read_criterion(dir: &Path) -> Result<BTreeMap<String, BenchResult>, String> {
    let mut out = BTreeMap::new();
    if !dir.exists() {
        return Ok(out);
    }
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = std::fs::read_dir(&d).map_err(|e| format!("{}: {e}", d.display()))?;
        for entry in entries.flatten() {
            let p = entry.path();
            if p.is_dir() {
                if p.file_name().is_some_and(|f| f == "new") {
                    if let Some((id, r)) = read_one(&p) {
                        out.insert(id, r);
                    }
                } else if p.file_name().is_some_and(|f| f != "report") {
                    stack.push(p);
                }
            }
        }
    }
    Ok(out)
}

fn read_one(new_dir: &Path) -> Option<(String, BenchResult)> {
    let bench: Value =
        serde_json::from_str(&std::fs::read_to_string(new_dir.join("benchmark.json")).ok()?)
            .ok()?;
    let est_path = new_dir.join("estimates.json");
    let est: Value = serde_json::from_str(&std::fs::read_to_string(&est_path).ok()?).ok()?;
    let id = bench.get("full_id")?.as_str()?.to_string();
    let median_ns = est.get("median")?.get("point_estimate")?.as_f64()?;
    let modified = std::fs::metadata(&est_path).and_then(|m| m.modified()).ok();
    Some((
        id,
        BenchResult {
            median_ns,
            modified,
        },
    ))
}

// ------------------------------------------------------------ NumPy

enum Baseline {
    Skipped(String),
    Ran(Value),
}

impl Baseline {
    /// NumPy eigvals seconds at N_W = n.
    fn eigvals_s(&self, n: usize) -> Option<f64> {
        self.result(n)?.get("eigvals_s")?.as_f64()
    }

    fn result(&self, n: usize) -> Option<&Value> {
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
const BASELINE_ENV: [(&str, &str); 3] = [
    ("OPENBLAS_NUM_THREADS", "1"),
    ("OMP_NUM_THREADS", "1"),
    ("MKL_NUM_THREADS", "1"),
];
const BASELINE_UNSET: [&str; 2] = ["OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"];

fn run_baseline(root: &Path, dir: &Path) -> Baseline {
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

// ------------------------------------------------------------ reproduce

enum Measured {
    No(String),
    Yes { runs: Vec<Duration>, exit_code: i32 },
}

impl Measured {
    fn median_s(&self) -> Option<f64> {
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
fn time_reproduce(root: &Path, target: &Path, runs: usize) -> Measured {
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

// ------------------------------------------------------------ paired

/// Pairs of 1-thread / 2-thread runs in [`Paired::measure`].
const PAIRS: usize = 5;
/// Map side and calibration size, as in `benches/sweep.rs`.
const MAP_SIDE: usize = 50;
const SPIN_STEPS: u32 = 100_000;

/// The calibration task of `benches/sweep.rs`.
fn spin(seed: usize) -> f64 {
    let mut x = 1.0 + seed as f64 * 1e-9;
    for _ in 0..SPIN_STEPS {
        x = std::hint::black_box(x) * 0.999_999_9 + 1e-7;
    }
    x
}

/// Back-to-back (1-thread, 2-thread) timings, seconds.
struct Paired {
    map: Vec<(f64, f64)>,
    spin: Vec<(f64, f64)>,
}

impl Paired {
    /// `pairs` pairs of the 50 × 50 map and of the calibration, each pair
    /// run back to back (order alternating), after one untimed run of each.
    fn measure(pairs: usize) -> Result<Self, String> {
        let case = Case::default_case();
        let r1 = Axis::new("boundary.top.r", linspace(0.0, 1.0, MAP_SIDE));
        let r2 = Axis::new("boundary.bottom.r", linspace(0.0, 1.0, MAP_SIDE));
        let gamma_max = case.gamma_max();
        let pools = [1, 2].map(|t| rayon::ThreadPoolBuilder::new().num_threads(t).build());
        let [Ok(p1), Ok(p2)] = pools else {
            return Err("could not build the rayon pools".into());
        };
        let run_map = |pool: &rayon::ThreadPool| -> Result<f64, String> {
            let t0 = Instant::now();
            let map = pool
                .install(|| critical_map(&case, &r1, &r2, gamma_max))
                .map_err(|e| e.to_string())?;
            let dt = t0.elapsed().as_secs_f64();
            if map.failures() > 0 {
                return Err(format!("{} map points failed", map.failures()));
            }
            Ok(dt)
        };
        let run_spin = |pool: &rayon::ThreadPool| -> Result<f64, String> {
            let t0 = Instant::now();
            let s: f64 = pool.install(|| (0..MAP_SIDE * MAP_SIDE).into_par_iter().map(spin).sum());
            std::hint::black_box(s);
            Ok(t0.elapsed().as_secs_f64())
        };
        let pair = |f: &dyn Fn(&rayon::ThreadPool) -> Result<f64, String>,
                    i: usize|
         -> Result<(f64, f64), String> {
            if i.is_multiple_of(2) {
                let a = f(&p1)?;
                Ok((a, f(&p2)?))
            } else {
                let b = f(&p2)?;
                Ok((f(&p1)?, b))
            }
        };
        let mut out = Self {
            map: Vec::new(),
            spin: Vec::new(),
        };
        run_map(&p1)?;
        run_map(&p2)?;
        for i in 0..pairs {
            out.map.push(pair(&run_map, i)?);
        }
        for i in 0..pairs {
            out.spin.push(pair(&run_spin, i)?);
        }
        Ok(out)
    }

    fn ratio(v: &[(f64, f64)]) -> f64 {
        median(&v.iter().map(|(a, b)| a / b).collect::<Vec<_>>())
    }

    fn map_ratio(&self) -> f64 {
        Self::ratio(&self.map)
    }

    fn spin_ratio(&self) -> f64 {
        Self::ratio(&self.spin)
    }

    fn list(&self, v: &[(f64, f64)]) -> String {
        v.iter()
            .map(|(a, b)| format!("{a:.2} s / {b:.2} s"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

// ------------------------------------------------------------ machine

struct Machine {
    cpu: String,
    logical_cpus: usize,
    available: usize,
    memory: String,
    kernel: String,
    rustc: String,
    date: String,
    commit: String,
    dirty: Vec<String>,
    load_before: String,
    load_after: String,
    contention: Option<Contention>,
}

impl Machine {
    fn read(root: &Path) -> Self {
        let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
        let cpu = cpuinfo
            .lines()
            .find_map(|l| l.strip_prefix("model name"))
            .map(|l| l.trim_start_matches([' ', '\t', ':']).trim().to_string())
            .unwrap_or_else(|| "unknown".into());
        let logical_cpus = cpuinfo
            .lines()
            .filter(|l| l.starts_with("processor"))
            .count();
        let memory = std::fs::read_to_string("/proc/meminfo")
            .ok()
            .and_then(|m| {
                m.lines()
                    .find_map(|l| l.strip_prefix("MemTotal:"))
                    .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
            })
            .map(|kb| format!("{:.1} GiB", kb / 1024.0 / 1024.0))
            .unwrap_or_else(|| "unknown".into());
        let run = |prog: &str, args: &[&str]| -> String {
            Command::new(prog)
                .current_dir(root)
                .args(args)
                .output()
                .ok()
                .filter(|o| o.status.success())
                .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
                .unwrap_or_else(|| "unknown".into())
        };
        let rustc = run("rustc", &["--version"]);
        let kernel = run("uname", &["-srm"]);
        let date = run("date", &["-u", "+%Y-%m-%d %H:%M UTC"]);
        let commit = run("git", &["log", "-1", "--format=%h %s"]);
        let commit = match commit.char_indices().nth(72) {
            Some((i, _)) => format!("{}…", &commit[..i]),
            None => commit,
        };
        let dirty = run("git", &["status", "--porcelain", "--untracked-files=no"]);
        let dirty = if dirty == "unknown" {
            Vec::new()
        } else {
            dirty.lines().map(|l| l.trim().to_string()).collect()
        };
        Self {
            cpu,
            logical_cpus,
            available: std::thread::available_parallelism().map_or(0, |n| n.get()),
            memory,
            kernel,
            rustc,
            date,
            commit,
            dirty,
            load_before: read_loadavg(),
            load_after: String::new(),
            contention: None,
        }
    }
}

/// Cumulative CPU times of the whole machine (/proc/stat, clock ticks) and
/// of this process's waited-for children (/proc/self/stat cutime + cstime).
#[derive(Clone, Copy)]
struct CpuSample {
    busy: u64,
    steal: u64,
    total: u64,
    children: u64,
}

impl CpuSample {
    fn read() -> Option<Self> {
        let stat = std::fs::read_to_string("/proc/stat").ok()?;
        let line = stat.lines().find(|l| l.starts_with("cpu "))?;
        let v: Vec<u64> = line
            .split_whitespace()
            .skip(1)
            .filter_map(|x| x.parse().ok())
            .collect();
        // user nice system idle iowait irq softirq steal
        let at = |i: usize| v.get(i).copied().unwrap_or(0);
        let steal = at(7);
        let busy = at(0) + at(1) + at(2) + at(5) + at(6);
        let total = busy + at(3) + at(4) + steal;
        let own = std::fs::read_to_string("/proc/self/stat").ok()?;
        let after = own.rsplit_once(')')?.1;
        let f: Vec<&str> = after.split_whitespace().collect();
        // Fields 16 and 17 of proc(5); `after` starts at field 3.
        let children = f.get(13)?.parse::<u64>().ok()? + f.get(14)?.parse::<u64>().ok()?;
        Some(Self {
            busy,
            steal,
            total,
            children,
        })
    }
}

/// How much of the machine other processes took while the benches ran.
#[derive(Clone, Copy)]
struct Contention {
    /// CPU used by processes other than the benches, in cores (0..=ncpu).
    other_cores: f64,
    /// Time the hypervisor took (steal), in cores.
    steal_cores: f64,
    /// Length of the window, seconds.
    seconds: f64,
}

impl Contention {
    fn between(a: &CpuSample, b: &CpuSample) -> Self {
        let cpus = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
        let total = b.total.saturating_sub(a.total).max(1) as f64;
        let busy = b.busy.saturating_sub(a.busy) as f64;
        let ours = b.children.saturating_sub(a.children) as f64;
        let steal = b.steal.saturating_sub(a.steal) as f64;
        // total counts ticks of every CPU: the window is total / cpus ticks.
        Self {
            other_cores: ((busy - ours).max(0.0) / total) * cpus,
            steal_cores: steal / total * cpus,
            seconds: total / cpus / 100.0,
        }
    }
}

/// Waits up to `limit` for the machine to be ≥ 90 % idle over 2 s.
fn wait_idle(limit: Duration) {
    let t0 = Instant::now();
    loop {
        let a = CpuSample::read();
        std::thread::sleep(Duration::from_secs(2));
        let b = CpuSample::read();
        let idle = a.zip(b).map(|(a, b)| {
            1.0 - b.busy.saturating_sub(a.busy) as f64
                / b.total.saturating_sub(a.total).max(1) as f64
        });
        match idle {
            Some(f) if f >= 0.9 => {
                eprintln!("bench-report: machine idle ({:.0} %), starting", f * 100.0);
                return;
            }
            None => return,
            Some(f) if t0.elapsed() >= limit => {
                eprintln!(
                    "bench-report: machine still busy ({:.0} % idle) after {} s; starting anyway",
                    f * 100.0,
                    limit.as_secs()
                );
                return;
            }
            Some(f) => eprintln!(
                "bench-report: waiting for an idle machine ({:.0} % idle)",
                f * 100.0
            ),
        }
    }
}

fn read_loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

// ------------------------------------------------------------ numbers

fn median(xs: &[f64]) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Least-squares slope of ln t against ln N over the points with N ≥ `from`.
fn growth_exponent(points: &[(usize, f64)], from: usize) -> Option<(f64, usize)> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|(n, t)| *n >= from && *t > 0.0)
        .map(|&(n, t)| ((n as f64).ln(), t.ln()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let k = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / k,
        pts.iter().map(|p| p.1).sum::<f64>() / k,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    Some((sxy / sxx, pts.len()))
}

/// A duration in ns, with a unit that keeps 3 significant digits.
fn fmt_ns(ns: f64) -> String {
    let (v, unit) = if ns < 1e3 {
        (ns, "ns")
    } else if ns < 1e6 {
        (ns / 1e3, "µs")
    } else if ns < 1e9 {
        (ns / 1e6, "ms")
    } else {
        (ns / 1e9, "s")
    };
    if v >= 100.0 {
        format!("{v:.0} {unit}")
    } else if v >= 10.0 {
        format!("{v:.1} {unit}")
    } else {
        format!("{v:.2} {unit}")
    }
}

fn opt_ns(x: Option<f64>) -> String {
    x.map_or_else(|| "—".into(), fmt_ns)
}

fn verdict(pass: Option<bool>) -> &'static str {
    match pass {
        Some(true) => "**PASS**",
        Some(false) => "**FAIL**",
        None => "not measured",
    }
}

struct Target {
    name: String,
    threshold: String,
    measured: String,
    pass: Option<bool>,
}

fn targets(
    bench: &BTreeMap<String, BenchResult>,
    baseline: &Baseline,
    reproduce: &Measured,
    paired: &Paired,
) -> Vec<Target> {
    let get = |id: &str| bench.get(id).map(|r| r.median_ns);
    let mut out = Vec::new();
    for (n, need, threshold) in [
        (10usize, 3.0, "≥ 3× faster than NumPy eigvals"),
        (40, 1.0, "at least as fast as NumPy eigvals (≥ 1×)"),
    ] {
        let ours = get(&format!("truncation/qep_solve/{n}"));
        let np = baseline.eigvals_s(n).map(|s| s * 1e9);
        let ratio = ours.zip(np).map(|(o, p)| p / o);
        out.push(Target {
            name: format!("One QEP solve at N_W = {n}"),
            threshold: threshold.into(),
            measured: match (ours, np, ratio) {
                (Some(o), Some(p), Some(r)) => {
                    format!("{r:.2}× ({} pipedyn vs {} NumPy)", fmt_ns(o), fmt_ns(p))
                }
                (Some(o), None, _) => format!("{} pipedyn; NumPy not run", fmt_ns(o)),
                _ => "not measured".into(),
            },
            pass: ratio.map(|r| r >= need),
        });
    }
    let t5 = get("tables/table5");
    out.push(Target {
        name: "Table 5, every event of all 25 boundary pairs".into(),
        threshold: "< 100 ms".into(),
        measured: opt_ns(t5),
        pass: t5.map(|t| t < 100e6),
    });
    let rep = reproduce.median_s();
    out.push(Target {
        name: "`pipedyn reproduce --no-figures`, whole process".into(),
        threshold: "< 0.5 s".into(),
        measured: match reproduce {
            Measured::No(why) => format!("not measured: {why}"),
            Measured::Yes { runs, exit_code } => format!(
                "{} (median of {} runs; exit code {exit_code})",
                fmt_ns(rep.unwrap_or(0.0) * 1e9),
                runs.len()
            ),
        },
        pass: rep.map(|t| t < 0.5),
    });
    let sw = get("sweep/sweep_1500/10");
    out.push(Target {
        name: "1500-point sweep, N_W = 10 (`sweep`, 2 threads)".into(),
        threshold: "< 50 ms".into(),
        measured: opt_ns(sw),
        pass: sw.map(|t| t < 50e6),
    });
    let (m1, m2) = (get("sweep/map_50x50/1"), get("sweep/map_50x50/2"));
    let speedup = m1.zip(m2).map(|(a, b)| a / b);
    let spin = get("sweep/spin/1")
        .zip(get("sweep/spin/2"))
        .map_or_else(String::new, |(a, b)| {
            format!(
                "; the machine's own speed-up then (`spin` calibration): {:.2}×",
                a / b
            )
        });
    let spin = format!("{spin}; paired cross-check: {:.2}×", paired.map_ratio());
    out.push(Target {
        name: "50 × 50 map: 1 thread / 2 threads".into(),
        threshold: "≥ 1.7×".into(),
        measured: match (m1, m2, speedup) {
            (Some(a), Some(b), Some(s)) => {
                format!(
                    "{s:.2}× ({} on 1 thread, {} on 2{spin})",
                    fmt_ns(a),
                    fmt_ns(b)
                )
            }
            _ => "not measured".into(),
        },
        pass: speedup.map(|s| s >= 1.7),
    });
    out
}

fn print_targets(
    bench: &BTreeMap<String, BenchResult>,
    baseline: &Baseline,
    reproduce: &Measured,
    paired: &Paired,
) {
    println!("targets of issue #5:");
    for t in targets(bench, baseline, reproduce, paired) {
        println!(
            "  {:<12} {} ({}): {}",
            verdict(t.pass).trim_matches('*'),
            t.name.replace('`', ""),
            t.threshold,
            t.measured.replace('`', "")
        );
    }
}

// ------------------------------------------------------------ report

fn render(
    m: &Machine,
    bench: &BTreeMap<String, BenchResult>,
    bench_start: SystemTime,
    skipped_bench: bool,
    baseline: &Baseline,
    reproduce: &Measured,
    paired: &Paired,
) -> String {
    let get = |id: &str| bench.get(id).map(|r| r.median_ns);
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(w, "# Benchmarks\n");
    let _ = writeln!(
        w,
        "Generated by `cargo xtask bench-report` on {} (issue #5). Do not edit by hand: \
         re-run the command. Times are criterion medians (per call) unless stated; \
         criterion's raw results are in `target/criterion/`.\n",
        m.date
    );

    // Targets.
    let _ = writeln!(w, "## Targets of issue #5\n");
    let _ = writeln!(w, "| target | threshold | measured | result |");
    let _ = writeln!(w, "| --- | --- | --- | --- |");
    for t in targets(bench, baseline, reproduce, paired) {
        let _ = writeln!(
            w,
            "| {} | {} | {} | {} |",
            t.name,
            t.threshold,
            t.measured,
            verdict(t.pass)
        );
    }
    let _ = writeln!(w);

    // Machine.
    let _ = writeln!(w, "## Machine\n");
    let _ = writeln!(w, "| | |\n| --- | --- |");
    let _ = writeln!(w, "| CPU | {} |", m.cpu);
    let _ = writeln!(
        w,
        "| cores | {} logical in /proc/cpuinfo, {} available to this process |",
        m.logical_cpus, m.available
    );
    let _ = writeln!(w, "| memory | {} |", m.memory);
    let _ = writeln!(w, "| kernel | {} |", m.kernel);
    let _ = writeln!(w, "| rustc | {} |", m.rustc);
    let _ = writeln!(
        w,
        "| profile | `bench` (= release, `debug = \"line-tables-only\"`) |"
    );
    let _ = writeln!(w, "| date | {} |", m.date);
    let dirty = if m.dirty.is_empty() {
        "clean work tree".to_string()
    } else {
        format!(
            "plus uncommitted changes to {}",
            m.dirty
                .iter()
                .map(|l| format!("`{}`", l.split_whitespace().last().unwrap_or(l)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let _ = writeln!(w, "| code measured | `{}`, {} |", m.commit, dirty);
    let _ = writeln!(
        w,
        "| load average (1, 5, 15 min) | {} before the benches, {} after |",
        m.load_before, m.load_after
    );
    if let Some(c) = m.contention {
        let _ = writeln!(
            w,
            "| other processes during the benches | {:.2} of {} cores on average over {:.0} s \
             (machine CPU time less the benches' own), hypervisor steal {:.2} cores |",
            c.other_cores, m.available, c.seconds, c.steal_cores
        );
    }
    if let Baseline::Ran(v) = baseline {
        let _ = writeln!(w, "| NumPy | {} |", numpy_line(v));
    }
    let _ = writeln!(w);
    let _ = writeln!(
        w,
        "The machine is shared: other engineers' builds may run during a benchmark, and \
         every figure here is a wall-clock time. The load average and the CPU taken by \
         other processes above say how busy it was; the `spin` calibration (section \
         *Sweep and map*) says how much parallel speed-up the machine itself gave. \
         Criterion's confidence intervals are in `target/criterion/*/…/new/estimates.json`.\n"
    );
    let stale: Vec<&str> = bench
        .iter()
        .filter(|(id, r)| {
            expected_ids().contains(id)
                && !skipped_bench
                && r.modified.is_some_and(|t| t < bench_start)
        })
        .map(|(id, _)| id.as_str())
        .collect();
    if skipped_bench {
        let _ = writeln!(
            w,
            "**Note:** this report was made with `--skip-bench`, from the criterion \
             results already on disk.\n"
        );
    }
    if !stale.is_empty() {
        let _ = writeln!(
            w,
            "**Warning:** these results predate this run: {}.\n",
            stale.join(", ")
        );
    }
    let missing: Vec<String> = expected_ids()
        .into_iter()
        .filter(|id| !bench.contains_key(id))
        .collect();
    if !missing.is_empty() {
        let _ = writeln!(
            w,
            "**Missing criterion results:** {}.\n",
            missing.join(", ")
        );
    }

    // Truncation.
    let _ = writeln!(w, "## Cost against the truncation order N_W\n");
    let _ = writeln!(
        w,
        "Bench `truncation` (`benches/truncation.rs`): the default case (Fu et al. 2025, \
         Table 3; r1 = r2 = 0.5, ε_g = 0.5) with `solver.modes = N_W`, at Γ_l = 4. \
         Stages:\n"
    );
    for (id, desc) in STAGES {
        let _ = writeln!(w, "- `{id}`: {desc}");
    }
    let _ = writeln!(w);
    let _ = write!(w, "| N_W |");
    for (id, _) in STAGES {
        let _ = write!(w, " `{id}` |");
    }
    let _ = writeln!(w);
    let _ = writeln!(w, "|{}", " ---: |".repeat(STAGES.len() + 1));
    for n in ORDERS {
        let _ = write!(w, "| {n} |");
        for (id, _) in STAGES {
            let _ = write!(w, " {} |", opt_ns(get(&format!("truncation/{id}/{n}"))));
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(w);

    // Exponents.
    let _ = writeln!(w, "### Growth exponent of cost against N_W\n");
    let _ = writeln!(
        w,
        "Least-squares slope p of ln t against ln N_W (t ∝ N_W^p), over N_W ∈ \
         {{{}}} and, for the asymptotic trend, over N_W ∈ {{{}}}.\n",
        fit_range(FIT_FROM),
        fit_range(TAIL_FROM)
    );
    let _ = writeln!(
        w,
        "| stage | p, N_W ≥ {FIT_FROM} | p, N_W ≥ {TAIL_FROM} |\n| --- | ---: | ---: |"
    );
    let fmt_p = |p: Option<(f64, usize)>| p.map_or_else(|| "—".into(), |(p, _)| format!("{p:.2}"));
    for (id, _) in STAGES {
        let pts: Vec<(usize, f64)> = ORDERS
            .iter()
            .filter_map(|&n| get(&format!("truncation/{id}/{n}")).map(|t| (n, t)))
            .collect();
        let _ = writeln!(
            w,
            "| `{id}` | {} | {} |",
            fmt_p(growth_exponent(&pts, FIT_FROM)),
            fmt_p(growth_exponent(&pts, TAIL_FROM))
        );
    }
    let np_pts: Vec<(usize, f64)> = ORDERS
        .iter()
        .filter_map(|&n| baseline.eigvals_s(n).map(|t| (n, t)))
        .collect();
    if !np_pts.is_empty() {
        let _ = writeln!(
            w,
            "| NumPy `eigvals` (baseline) | {} | {} |",
            fmt_p(growth_exponent(&np_pts, FIT_FROM)),
            fmt_p(growth_exponent(&np_pts, TAIL_FROM))
        );
    }
    let _ = writeln!(w);

    // Upper-state diagnostics.
    let _ = writeln!(w, "### Diagnostic: dirty AVX upper state\n");
    let _ = writeln!(
        w,
        "`*_clean` runs the same call with a `vzeroupper` before it. faer's hand-written \
         AVX-512 matmul kernels (crate private-gemm-x86) return without `vzeroupper`; the \
         dirty upper register state they leave slows every later SSE-encoded instruction \
         (the scalar code of this workspace is compiled for baseline x86-64, i.e. SSE2) \
         until something clears it, and a context switch does not. *penalty* = plain / \
         clean; ≈ 1 means no penalty. The plain columns are what the library costs in a \
         process that has run a matmul before (any sweep, table or map).\n"
    );
    let _ = write!(w, "| N_W |");
    for (plain, clean) in CLEAN_PAIRS {
        let _ = write!(w, " `{plain}` | `{clean}` | penalty |");
    }
    let _ = writeln!(w);
    let _ = writeln!(w, "|{}", " ---: |".repeat(3 * CLEAN_PAIRS.len() + 1));
    for n in ORDERS {
        let _ = write!(w, "| {n} |");
        for (plain, clean) in CLEAN_PAIRS {
            let (p, c) = (
                get(&format!("truncation/{plain}/{n}")),
                get(&format!("truncation/{clean}/{n}")),
            );
            let _ = write!(
                w,
                " {} | {} | {} |",
                opt_ns(p),
                opt_ns(c),
                p.zip(c)
                    .map_or_else(|| "—".into(), |(p, c)| format!("{:.2}×", p / c))
            );
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(w);

    // NumPy.
    let _ = writeln!(w, "## One QEP solve against NumPy\n");
    match baseline {
        Baseline::Skipped(why) => {
            let _ = writeln!(w, "**NumPy baseline not run:** {why}\n");
        }
        Baseline::Ran(v) => {
            let _ = writeln!(
                w,
                "`benches/baseline/qep_numpy.py` loads `target/bench-baseline/matrices_N.json`, \
                 which this command writes from `model.system(4.0)` of the same case: K, C, the \
                 scale α = √‖K‖_max and the 2N × 2N companion [[0, I], [−K/α², −C/α]] as \
                 `QepSolver` forms it. The script rebuilds the companion from K, C and α and \
                 checks it is bit-identical, then times `numpy.linalg.eigvals(companion)` with \
                 `timeit` (autorange loop count, median of {} repeats). *ratio* = NumPy time / \
                 pipedyn `qep_solve` time (> 1: pipedyn faster). pipedyn's figure includes \
                 forming the companion and sorting the spectrum; NumPy's `eigvals` column \
                 does not, the *build + eigvals* column adds forming it from K and C. \
                 *max |Δω|* compares NumPy's frequencies ω = −iαν with pipedyn's \
                 (nearest-match pairing), relative to max |ω|.\n",
                v.get("repeats").and_then(Value::as_u64).unwrap_or(0)
            );
            let _ = writeln!(
                w,
                "Run as `env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS=1 \
                 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 python3 benches/baseline/qep_numpy.py`: \
                 single-threaded BLAS/LAPACK, for a fair comparison with pipedyn's sequential \
                 solve. NumPy: {}.\n",
                numpy_line(v)
            );
            let _ = writeln!(
                w,
                "| N_W | 2N | pipedyn `qep_solve` | NumPy `eigvals` | NumPy build + eigvals | \
                 ratio | max \\|Δω\\| / max \\|ω\\| | companion identical |"
            );
            let _ = writeln!(
                w,
                "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
            );
            for n in ORDERS {
                let ours = get(&format!("truncation/qep_solve/{n}"));
                let r = baseline.result(n);
                let f = |k: &str| r.and_then(|r| r.get(k)).and_then(Value::as_f64);
                let np = f("eigvals_s").map(|s| s * 1e9);
                let _ = writeln!(
                    w,
                    "| {n} | {} | {} | {} | {} | {} | {} | {} |",
                    2 * n,
                    opt_ns(ours),
                    opt_ns(np),
                    opt_ns(f("build_and_eigvals_s").map(|s| s * 1e9)),
                    ours.zip(np)
                        .map_or_else(|| "—".into(), |(o, p)| format!("{:.2}×", p / o)),
                    f("max_rel_deviation").map_or_else(|| "—".into(), |d| format!("{d:.1e}")),
                    r.and_then(|r| r.get("companion_identical"))
                        .and_then(Value::as_bool)
                        .map_or("—", |b| if b { "yes" } else { "**no**" })
                );
            }
            let _ = writeln!(w);
        }
    }

    // Tables.
    let _ = writeln!(w, "## Paper tables end to end\n");
    let _ = writeln!(
        w,
        "Bench `tables`: `Table1::compute()`, `Table2::compute()`, `Table5::compute()` \
         (all 25 boundary pairs, every event up to Γ_l = 15), each as the library runs \
         it (rayon on the global pool, {} threads).\n",
        m.available
    );
    let _ = writeln!(w, "| table | median |\n| --- | ---: |");
    for (id, name) in [
        ("tables/table1", "Table 1"),
        ("tables/table2", "Table 2"),
        ("tables/table5", "Table 5"),
    ] {
        let _ = writeln!(w, "| {name} | {} |", opt_ns(get(id)));
    }
    let _ = writeln!(w);

    // Sweep and map.
    let _ = writeln!(w, "## Sweep and map\n");
    let _ = writeln!(
        w,
        "Bench `sweep`: 1500 points of Γ_l ∈ [0, 15] at N_W = 10, the lowest 4 orders \
         (`sweep`: rayon on the global pool; `sweep_serial`: one thread); and the 50 × 50 \
         map `pipedyn::map::critical_map` of Γ_l,cr over r1 × r2 (`boundary.top.r` × \
         `boundary.bottom.r`, each 50 values on [0, 1], Γ_l ≤ 30) in a rayon pool of 1 and \
         of 2 threads; and the calibration `spin` (2500 tasks of pure arithmetic in the same \
         pools).\n"
    );
    let _ = writeln!(w, "| bench | median | per point |\n| --- | ---: | ---: |");
    for (id, name, points) in [
        (
            "sweep/sweep_1500/10",
            "sweep, 1500 points (global pool)",
            1500.0,
        ),
        (
            "sweep/sweep_1500_serial/10",
            "sweep_serial, 1500 points",
            1500.0,
        ),
        (
            "sweep/spin/1",
            "calibration `spin`, 2500 tasks, 1 thread",
            2500.0,
        ),
        (
            "sweep/spin/2",
            "calibration `spin`, 2500 tasks, 2 threads",
            2500.0,
        ),
        ("sweep/map_50x50/1", "map 50 × 50, 1 thread", 2500.0),
        ("sweep/map_50x50/2", "map 50 × 50, 2 threads", 2500.0),
    ] {
        let t = get(id);
        let _ = writeln!(
            w,
            "| {name} | {} | {} |",
            opt_ns(t),
            opt_ns(t.map(|t| t / points))
        );
    }
    let _ = writeln!(w);
    let (m1, m2) = (get("sweep/map_50x50/1"), get("sweep/map_50x50/2"));
    if let (Some(a), Some(b)) = (m1, m2) {
        let _ = writeln!(w, "Map speed-up, 1 thread / 2 threads: **{:.2}×**.", a / b);
    }
    if let (Some(a), Some(b)) = (get("sweep/spin/1"), get("sweep/spin/2")) {
        let _ = writeln!(
            w,
            "Calibration `spin` (pure arithmetic, same pools, run just before the maps), \
             1 thread / 2 threads: {:.2}×: the speed-up the machine itself gave at that \
             moment (≈ 2 when idle; less when other processes use the cores).",
            a / b
        );
    }
    let _ = writeln!(
        w,
        "\nCross-check, less sensitive to other processes starting or stopping mid-bench: \
         {} back-to-back pairs, outside criterion, of the same map on 1 and on 2 threads \
         (order alternating), and likewise of the calibration. Median of the per-pair \
         ratios: map **{:.2}×** (pairs: {}), calibration {:.2}× (pairs: {}).\n",
        paired.map.len(),
        paired.map_ratio(),
        paired.list(&paired.map),
        paired.spin_ratio(),
        paired.list(&paired.spin)
    );
    if let (Some(a), Some(b)) = (
        get("sweep/sweep_1500_serial/10"),
        get("sweep/sweep_1500/10"),
    ) {
        let _ = writeln!(w, "Sweep speed-up, serial / parallel: {:.2}×.", a / b);
    }
    let _ = writeln!(w);

    // Reproduce.
    let _ = writeln!(
        w,
        "## `pipedyn reproduce --no-figures` as a whole process\n"
    );
    match reproduce {
        Measured::No(why) => {
            let _ = writeln!(w, "Not measured: {why}.\n");
        }
        Measured::Yes { runs, exit_code } => {
            let list: Vec<String> = runs
                .iter()
                .map(|d| format!("{:.3}", d.as_secs_f64()))
                .collect();
            let _ = writeln!(
                w,
                "`target/release/pipedyn reproduce --no-figures`, wall time from spawn to exit \
                 (`std::time::Instant`), output discarded, after one untimed warm-up run. \
                 Median **{:.3} s** of {} runs: {} s. Exit code {exit_code} ({}).\n",
                reproduce.median_s().unwrap_or(0.0),
                runs.len(),
                list.join(", "),
                if *exit_code == 0 {
                    "every entry within tolerance"
                } else {
                    "some entries outside tolerance"
                }
            );
        }
    }

    let _ = writeln!(w, "## How to run\n");
    let _ = writeln!(
        w,
        "```sh\ncargo xtask bench-report                 # everything (a few minutes on 2 cores)\n\
         cargo xtask bench-report --skip-bench    # re-render from target/criterion\n\
         cargo xtask bench-report --wait-idle 600 # first wait (≤ 10 min) for other builds to end\n\
         cargo bench -p pipedyn-suite --bench truncation   # one bench; also: tables, sweep\n\
         ```\n\nNumPy is optional: without it the report says so and keeps the Rust figures \
         (`pip install numpy threadpoolctl` to enable the baseline)."
    );
    s
}

fn numpy_line(v: &Value) -> String {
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

fn fit_range(from: usize) -> String {
    ORDERS
        .iter()
        .filter(|&&n| n >= from)
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn expected_ids() -> Vec<String> {
    let mut ids: Vec<String> = ORDERS
        .iter()
        .flat_map(|n| {
            STAGES
                .iter()
                .map(move |(s, _)| format!("truncation/{s}/{n}"))
        })
        .collect();
    ids.extend(
        [
            "tables/table1",
            "tables/table2",
            "tables/table5",
            "sweep/sweep_1500/10",
            "sweep/sweep_1500_serial/10",
            "sweep/spin/1",
            "sweep/spin/2",
            "sweep/map_50x50/1",
            "sweep/map_50x50/2",
        ]
        .map(String::from),
    );
    ids
}
