//! Parameter study of the paper's case (`pipedyn::study`): 10,000 samples
//! with ε_g uniform on [0.1, 0.9], r1 and r2 uniform on [0, 1] and the
//! slip model drawn among monette-pettigrew, homogeneous, zivi and smith,
//! each sample's first loss of stability with its error estimate (target:
//! under 5 s on 2 cores, issue 23).
//!
//! A plain timing main (`harness = false`, no criterion: one run of 10,000
//! samples is the measurement):
//!
//! ```text
//! cargo bench -p pipedyn --bench study                 # 10,000 samples, estimated
//! cargo bench -p pipedyn --bench study -- --samples 2000 --no-estimate
//! cargo bench -p pipedyn --bench study -- --compare 300  # shortcut vs full scan
//! ```
//!
//! `--compare-wide N` does the same on N dimensionless cases far from the
//! paper's (β_l in [0.05, 0.95], γ in [−5, 100], any r1, r2, N_W in
//! {4, 8, 12, 16}, a gas phase up to 2 % of the mass moving 1 to 3 times faster).
//!
//! `--compare N` checks, on the first N samples, that
//! `stability::first_instability` (with the Kelvin–Tait–Chetaev shortcut)
//! equals `first_instability_by_scan` (the growth scan) exactly, and times
//! both.

use std::time::{Duration, Instant};

use pipedyn::Prepared;
use pipedyn::accuracy::Discretization;
use pipedyn::stability::{first_instability, first_instability_by_scan};
use pipedyn::study::{SampleValue, Samples, StudyOptions, study};

const SLIPS: [&str; 4] = ["monette-pettigrew", "homogeneous", "zivi", "smith"];

/// A fixed-seed xorshift64* generator: the same samples on every run.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` samples of (ε_g, r1, r2, slip).
fn samples(n: usize) -> Samples {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let keys = [
        "fluid.eps_g",
        "boundary.top.r",
        "boundary.bottom.r",
        "fluid.slip",
    ];
    let rows = (0..n)
        .map(|_| {
            let eps = 0.1 + 0.8 * rng.uniform();
            let (r1, r2) = (rng.uniform(), rng.uniform());
            let slip = SLIPS[((rng.uniform() * 4.0) as usize).min(3)];
            vec![
                SampleValue::Number(eps),
                SampleValue::Number(r1),
                SampleValue::Number(r2),
                SampleValue::from(slip),
            ]
        })
        .collect();
    Samples::new(keys.iter().map(|k| k.to_string()).collect(), rows).expect("samples")
}

fn arg(name: &str) -> Option<String> {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

fn cpu_time() -> Duration {
    // utime + stime of this process from /proc (Linux), in clock ticks.
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let fields: Vec<&str> = stat
        .rsplit_once(')')
        .map_or(vec![], |(_, r)| r.split_whitespace().collect());
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|f| f.parse::<u64>().ok())
            .unwrap_or(0)
    };
    Duration::from_millis((ticks(11) + ticks(12)) * 10)
}

fn main() {
    if let Some(n) = arg("--compare") {
        compare(n.parse().expect("--compare N"));
        return;
    }
    if let Some(n) = arg("--compare-wide") {
        compare_wide(n.parse().expect("--compare-wide N"));
        return;
    }
    let n: usize = arg("--samples").map_or(10_000, |s| s.parse().expect("--samples N"));
    let estimate = !std::env::args().any(|a| a == "--no-estimate");
    let base = Prepared::paper();
    let s = samples(n);
    let options = StudyOptions {
        estimate: Some(estimate),
        ..StudyOptions::default()
    };
    let (t0, c0) = (Instant::now(), cpu_time());
    let report = study(&base, &s, &options, &pipedyn::run::Monitor::NONE).expect("study");
    let (wall, cpu) = (t0.elapsed(), cpu_time() - c0);
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!(
        "study/paper_case/{n}_samples{}: {:.3} s wall, {:.3} s CPU, {} threads, load average {}",
        if estimate { "_estimated" } else { "" },
        wall.as_secs_f64(),
        cpu.as_secs_f64(),
        rayon::current_num_threads(),
        load.split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" ")
    );
    let sm = &report.summary;
    println!(
        "  counts {:?}; Γ_l,cr quantiles {:?} at {:?}; largest estimate {:.1e}, {} missing",
        sm.counts, sm.quantiles, sm.quantile_levels, sm.max_error_estimate, sm.missing_estimates
    );
}

/// The shortcut against the full scan on the first `n` samples' models.
fn compare(n: usize) {
    let base = Prepared::paper();
    let s = samples(n);
    let (mut fast, mut full) = (Duration::ZERO, Duration::ZERO);
    for r in 0..n {
        let case = s.variant(&base.case, r).expect("variant");
        for level in [6, 8, 10] {
            let c = case
                .with_override("solver.modes", &level.to_string())
                .expect("level");
            let model = Discretization::of(&c).expect("model");
            let t = Instant::now();
            let a = first_instability(&model, 30.0);
            fast += t.elapsed();
            let t = Instant::now();
            let b = first_instability_by_scan(&model, 30.0);
            full += t.elapsed();
            assert_eq!(a, b, "row {} N_W = {level}: {:?}", r + 1, s.overrides(r));
        }
    }
    println!(
        "{} models identical; shortcut {:.1} µs, full scan {:.1} µs a model",
        3 * n,
        fast.as_secs_f64() * 1e6 / (3 * n) as f64,
        full.as_secs_f64() * 1e6 / (3 * n) as f64
    );
}

/// The shortcut against the full scan on `n` dimensionless cases.
fn compare_wide(n: usize) {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let (mut shortcut, mut same) = (0, 0);
    let (mut onsets, mut stable, mut failed, mut higher) = (0, 0, 0, 0);
    let mut gammas = Vec::new();
    for _ in 0..n {
        let beta = 0.05 + 0.9 * rng.uniform();
        let beta_g = (1.0 - beta) * 0.02 * rng.uniform();
        let gamma = -5.0 + 105.0 * rng.uniform();
        let ratio = 1.0 + 2.0 * rng.uniform();
        let (r1, r2) = (rng.uniform(), rng.uniform());
        let modes = [4, 8, 12, 16][((rng.uniform() * 4.0) as usize).min(3)];
        let text = format!(
            "[dimensionless]\nbeta = {beta}\nbeta_g = {beta_g}\ngamma = {gamma}\n\
             gas_velocity_ratio = {ratio}\n\
             [boundary.top]\nmodel = \"rotational-spring\"\nr = {r1}\n\
             [boundary.bottom]\nmodel = \"rotational-spring\"\nr = {r2}\n\
             [solver]\nmodes = {modes}\n"
        );
        let case = pipedyn::Case::from_toml_str(&text).expect("case");
        let model = Discretization::of(&case).expect("model");
        shortcut += pipedyn::stability::gyroscopic_family(&model, 30.0) as usize;
        let a = first_instability(&model, 30.0);
        let b = first_instability_by_scan(&model, 30.0);
        assert_eq!(a, b, "{text}");
        same += 1;
        match &a {
            Ok(Some(i)) => {
                onsets += 1;
                gammas.push(i.gamma_l);
                higher += (i.mode != 1) as usize;
            }
            Ok(None) => stable += 1,
            Err(e) => {
                failed += 1;
                println!("failed: {e}");
            }
        }
    }
    gammas.sort_by(f64::total_cmp);
    println!(
        "{same} dimensionless cases identical ({shortcut} took the shortcut): {onsets} onsets \
         (Γ_l,cr from {:.3} to {:.3}; {higher} of a mode other than 1), {stable} stable, {failed} failed",
        gammas.first().unwrap_or(&f64::NAN),
        gammas.last().unwrap_or(&f64::NAN)
    );
}
