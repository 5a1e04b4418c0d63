//! The machine: CPU, memory, toolchain, commit, load, and how much of it
//! other processes took (/proc).

use super::*;

pub(super) struct Machine {
    pub(super) cpu: String,
    pub(super) logical_cpus: usize,
    pub(super) available: usize,
    pub(super) memory: String,
    pub(super) kernel: String,
    pub(super) rustc: String,
    pub(super) date: String,
    pub(super) commit: String,
    pub(super) dirty: Vec<String>,
    pub(super) load_before: String,
    pub(super) load_after: String,
    pub(super) contention: Option<Contention>,
}

impl Machine {
    pub(super) fn read(root: &Path) -> Self {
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
pub(super) struct CpuSample {
    pub(super) busy: u64,
    pub(super) steal: u64,
    pub(super) total: u64,
    pub(super) children: u64,
}

impl CpuSample {
    pub(super) fn read() -> Option<Self> {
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
pub(super) struct Contention {
    /// CPU used by processes other than the benches, in cores (0..=ncpu).
    pub(super) other_cores: f64,
    /// Time the hypervisor took (steal), in cores.
    pub(super) steal_cores: f64,
    /// Length of the window, seconds.
    pub(super) seconds: f64,
}

impl Contention {
    pub(super) fn between(a: &CpuSample, b: &CpuSample) -> Self {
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
pub(super) fn wait_idle(limit: Duration) {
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

pub(super) fn read_loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}
