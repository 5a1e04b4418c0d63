//! `pipedyn study`: one scalar analysis (the first loss of stability, or
//! the first divergence) over the samples of a CSV file, in parallel
//! (`pipedyn::study::study`, rendered).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::run::Monitor;
use pipedyn::study::{Samples, StudyAnalysis, StudyOptions, StudyReport, study};

use crate::common::{
    CaseArgs, CliError, EXIT_COMPUTE, EXIT_OK, GammaMaxArg, Table, case_header, check_out_file,
    command_json, csv_field, csv_num, files_json, num, print_json, report_written, warn_all,
};
use crate::outputs::Outputs;
use crate::progress::{announce, estimate, inc_on_done, progress, threads, timed};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "A parameter study: one scalar analysis on every sample of a CSV file, in parallel.\n\
The header of --samples names case keys (any key --set takes, e.g. fluid.eps_g, boundary.top.r,\n\
boundary.bottom.r, fluid.slip); each following row is one sample, the case with those values\n\
applied as --set overrides (numbers, or bare or quoted strings such as a slip model's name).\n\
--analysis critical (default): each sample's first loss of stability Γ_l,cr, its kind\n\
(divergence or flutter), order, mode, ω at onset and error estimate, exactly as `pipedyn critical`\n\
computes them; --analysis divergence: the first divergence alone (det K = 0), blind to flutter.\n\
Text: the share of each kind and the 5/25/50/75/95 % quantiles of Γ_l,cr (NumPy's linear\n\
definition) over the samples with an onset; --json: every sample's values and the summary;\n\
--out: one CSV row per sample. Every value is checked against the case before the run (rows\n\
are counted from 1, after the header): an unknown key, a value out of range or of the wrong\n\
type is bad input (exit 2, nothing written). A sample that fails later is kind \"failed\" with\n\
its message, never \"stable\", does not stop the others, and makes the exit status 3.";

/// One scalar analysis over the samples of a CSV file.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_max", |a| a.help(
    "Upper end of each search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of each sample, 30]")))]
pub struct StudyArgs {
    /// The samples: CSV with a header of case keys and one row per sample
    #[arg(long, value_name = "FILE.csv")]
    samples: PathBuf,

    /// What each sample computes: `critical` (the first loss of stability of any kind) or
    /// `divergence` (the first det K = 0 alone)
    #[arg(long, value_name = "ANALYSIS", default_value = "critical", value_parser = analysis)]
    analysis: StudyAnalysis,

    #[command(flatten)]
    search: GammaMaxArg,

    /// Write one CSV row per sample to FILE (atomically): the sample's values, gamma_l_cr,
    /// kind, order, mode, omega_re, omega_im, error_estimate, u_l_cr_m_per_s, message
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,

    #[command(flatten)]
    case: CaseArgs,
}

fn analysis(s: &str) -> Result<StudyAnalysis, String> {
    match s {
        "critical" => Ok(StudyAnalysis::Critical),
        "divergence" => Ok(StudyAnalysis::Divergence),
        _ => Err(format!(
            "`{s}` is not an analysis; expected `critical` or `divergence`"
        )),
    }
}

/// Reads and parses `--samples`.
fn read_samples(path: &std::path::Path) -> Result<Samples, CliError> {
    let shown = path.display();
    // A regular file of at most 16 MiB, like a case file (issue 24).
    let text =
        pipedyn::input_file::read_text(path, "a samples file").map_err(|e| match e.as_str() {
            "not UTF-8 text" => CliError::Input(format!("--samples `{shown}` is not UTF-8 text")),
            _ => CliError::Input(format!("cannot read --samples `{shown}`: {e}")),
        })?;
    Samples::from_csv(&text).map_err(|e| CliError::Input(format!("--samples `{shown}`: {e}")))
}

/// Runs the subcommand.
pub fn run(args: &StudyArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    crate::outputs::input_file("--samples", &args.samples);
    let out = check_out_file("--out", &args.out, None)?;
    let samples = read_samples(&args.samples)?;
    let options = StudyOptions {
        analysis: args.analysis,
        gamma_max: args.search.gamma_max,
        estimate: None,
    };
    let json = args.case.json;
    // One sample, timed on the base case, gives the estimate.
    let count = samples.len();
    if count > 1
        && let Ok(one) = Samples::new(samples.keys().to_vec(), vec![samples.rows()[0].clone()])
    {
        let (_, per_sample) = timed(|| study(&loaded, &one, &options, &Monitor::NONE));
        let threads = threads();
        announce(
            estimate(count as f64, per_sample, threads),
            &format!(
                "{count} samples × {:.2} ms on {threads} threads",
                per_sample.as_secs_f64() * 1e3
            ),
            json,
        );
    }
    let bar = progress(count, json, "samples");
    let report = study(
        &loaded,
        &samples,
        &options,
        &Monitor::new(&|t| inc_on_done(&bar, t)),
    );
    bar.finish_and_clear();
    let report = report.map_err(|e| match e {
        pipedyn::AnalysisError::Input(m) => {
            CliError::Input(format!("--samples `{}`: {m}", args.samples.display()))
        }
        pipedyn::AnalysisError::Compute(m) => CliError::Compute(m),
        e @ pipedyn::AnalysisError::Cancelled => CliError::from(e),
    })?;
    warn_all(&report.warnings);
    let code = if report.summary.counts.failed > 0 {
        EXIT_COMPUTE
    } else {
        EXIT_OK
    };
    let mut files = Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(&report).as_bytes())?;
    }
    files.commit()?;
    if json {
        let mut v = command_json("study", &report);
        if let Some(obj) = v.as_object_mut() {
            obj.insert("files".into(), files_json(&[("csv", &out)]));
        }
        print_json(v);
        return Ok(code);
    }
    out!("{}", case_header(&loaded));
    outln!();
    out!("{}", render(&report, &loaded));
    report_written(&[("CSV", &out)]);
    Ok(code)
}

/// The text summary: what was run, the kinds, the quantiles.
fn render(r: &StudyReport, loaded: &pipedyn::Prepared) -> String {
    let s = &r.summary;
    let mut text = String::new();
    let what = match r.analysis {
        StudyAnalysis::Critical => "first loss of stability",
        StudyAnalysis::Divergence => "first divergence (det K = 0)",
    };
    let _ = writeln!(
        text,
        "study: {} samples of {}; {what} on [0, {}]\n",
        s.samples,
        r.samples.keys().join(", "),
        num(r.gamma_max)
    );
    let mut kinds = Table::new(&["kind", "samples", "share"]).left(0);
    let c = &s.counts;
    let p = &s.probability;
    let rows: Vec<(&str, usize, f64)> = match r.analysis {
        StudyAnalysis::Critical => vec![
            ("divergence", c.divergence, p.divergence),
            ("flutter", c.flutter, p.flutter),
            ("stable", c.stable, p.stable),
            ("failed", c.failed, p.failed),
        ],
        StudyAnalysis::Divergence => vec![
            ("divergence", c.divergence, p.divergence),
            ("no divergence", c.no_divergence, p.no_divergence),
            ("failed", c.failed, p.failed),
        ],
    };
    for (name, n, share) in rows {
        kinds.row(vec![name.into(), n.to_string(), format!("{share:.4}")]);
    }
    text.push_str(&kinds.render());
    if s.onsets == 0 {
        let _ = writeln!(
            text,
            "\nno sample has an onset up to Γ_l = {}",
            num(r.gamma_max)
        );
        return text;
    }
    let _ = writeln!(
        text,
        "\nΓ_l,cr (–) over the {} samples with an onset:",
        s.onsets
    );
    let mut q = Table::new(&["quantity", "Γ_l,cr (–)"]).left(0);
    for (level, value) in s.quantile_levels.iter().zip(&s.quantiles) {
        q.row(vec![
            format!("{} % quantile", num(level * 100.0)),
            format!("{value:.6}"),
        ]);
    }
    q.row(vec!["min".into(), format!("{:.6}", s.min)]);
    q.row(vec!["mean".into(), format!("{:.6}", s.mean)]);
    q.row(vec!["max".into(), format!("{:.6}", s.max)]);
    if loaded.estimate {
        q.row(vec![
            "largest error estimate".into(),
            if s.max_error_estimate.is_nan() {
                "–".into()
            } else {
                format!("{:.1e}", s.max_error_estimate)
            },
        ]);
        if s.missing_estimates > 0 {
            q.row(vec![
                "onsets without an estimate".into(),
                s.missing_estimates.to_string(),
            ]);
        }
    }
    text.push_str(&q.render());
    if let Some(e) = &r.estimate {
        let _ = writeln!(text, "error estimates from {}", e.ladder);
    }
    text
}

/// One CSV row per sample: its values, then the results.
pub fn to_csv(r: &StudyReport) -> String {
    let mut s = String::new();
    for k in r.samples.keys() {
        s.push_str(&csv_field(k));
        s.push(',');
    }
    s.push_str(
        "gamma_l_cr,kind,order,mode,omega_re,omega_im,error_estimate,u_l_cr_m_per_s,message\n",
    );
    let some = |v: f64| (!v.is_nan()).then_some(v);
    let index = |v: usize| if v == 0 { String::new() } else { v.to_string() };
    for (i, row) in r.samples.rows().iter().enumerate() {
        for v in row {
            s.push_str(&csv_field(&v.to_string()));
            s.push(',');
        }
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{}",
            csv_num(some(r.gamma_l_cr[i])),
            r.kind[i].name(),
            index(r.order[i]),
            index(r.mode[i]),
            csv_num(some(r.omega_re[i])),
            csv_num(some(r.omega_im[i])),
            csv_num(some(r.error_estimate[i])),
            csv_num(some(r.u_l_cr_m_per_s[i])),
            r.message[i].as_deref().map_or(String::new(), csv_field),
        );
    }
    s
}
