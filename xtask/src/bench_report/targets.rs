//! The targets of issue #5, measured and judged.

use super::*;

pub(super) struct Target {
    pub(super) name: String,
    pub(super) threshold: String,
    pub(super) measured: String,
    pub(super) pass: Option<bool>,
}

impl Target {
    /// A time target: the median `ns` (if measured) must be below
    /// `limit_ns`.
    fn time(name: &str, threshold: &str, ns: Option<f64>, limit_ns: f64) -> Self {
        Self {
            name: name.into(),
            threshold: threshold.into(),
            measured: opt_ns(ns),
            pass: ns.map(|t| t < limit_ns),
        }
    }
}

pub(super) fn targets(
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
    out.push(Target::time(
        "Table 5, every event of all 25 boundary pairs",
        "< 100 ms",
        get("tables/table5"),
        100e6,
    ));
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
    out.push(Target::time(
        "1500-point sweep, N_W = 10 (`sweep`, 2 threads)",
        "< 50 ms",
        get("sweep/sweep_1500/10"),
        50e6,
    ));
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

pub(super) fn print_targets(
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
