//! `pipedyn convergence`: GITT's frequencies and Γ_l,cr against the
//! truncation order N_W, with their true errors against a converged
//! collocation reference (the paper's Table 2, for the case given).

use std::path::PathBuf;

use clap::Args;
use pipedyn::convergence::{ConvergenceOptions, ConvergenceReport, convergence};
use pipedyn::estimate::ErrorEstimate;
use pipedyn::run::Monitor;
use serde_json::json;

use crate::common::GammaLArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, ModeList, OutFile, Table, case_header, check_out_file,
    command_json, fmt, fmt_opt, mode_list, order_count, print_json, warn_all,
};
use crate::plot::{Panel, Series, Style, figure, order_color};
use crate::progress::Watch;

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Convergence in the truncation order: the lowest orders' complex frequencies\n\
ω (–, Re ω also in Hz) at one Γ_l and Γ_l,cr for each N_W of --modes (the paper's Table 2 uses\n\
Γ_l = 4 and N_W = 6, 8, 10, 12), with each N_W's absolute error against a converged Chebyshev\n\
collocation reference (solver.points nodes; its own convergence is shown against 8 more nodes)\n\
and the relative change of Re ω against the largest N_W. The case's own solver.modes and\n\
solver.method are ignored. --plot draws log10 of the errors against N_W.";

/// Re ω of the lowest orders at one Γ_l for several N_W.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct ConvergenceArgs {
    #[command(flatten)]
    velocity: GammaLArg,

    /// Truncation orders N_W: a comma list or START:END:STEP, integers in [1, 200]
    #[arg(long, value_name = "LIST", default_value = "6,8,10,12", value_parser = mode_list,
          allow_hyphen_values = true)]
    modes: ModeList,

    /// Number of lowest orders reported [default: 4, capped at the smallest N_W]
    #[arg(long, value_name = "K", value_parser = order_count,
          allow_hyphen_values = true)]
    orders: Option<usize>,

    /// Write the figure of error against N_W (SVG, log10 scale) to this file
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,

    #[command(flatten)]
    case: CaseArgs,
}

/// Runs the subcommand: `pipedyn::convergence::convergence`, rendered.
pub fn run(args: &ConvergenceArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let plot = check_out_file("--plot", &args.plot, Some("svg"))?;
    let list = &args.modes.0;
    // The facade checks this too, naming `orders`; the flag's message
    // names --orders and --modes.
    let smallest = list.iter().copied().min().unwrap_or(1);
    if let Some(o) = args.orders.filter(|&o| o > smallest) {
        return Err(CliError::Input(format!(
            "--orders = {o} is out of range: must be <= the smallest N_W in --modes ({smallest})"
        )));
    }
    let options = ConvergenceOptions {
        gamma_l: Some(args.velocity.gamma_l),
        n_w: Some(list.clone()),
        orders: args.orders,
    };
    let watch = Watch::new("convergence", args.case.json);
    let report = convergence(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    warn_all(&report.warnings);
    if let Some(f) = &plot {
        let svg = error_figure(&report)?;
        let mut files = crate::outputs::Outputs::new();
        files.stage(&f.0, svg.as_bytes())?;
        files.commit()?;
    }
    if args.case.json {
        let mut v = command_json("convergence", &report);
        v["plot"] = json!(OutFile::shown(&plot));
        print_json(v);
        return Ok(EXIT_OK);
    }
    let r = &report;
    let k = r.orders;
    let reference = &r.reference;
    out!("{}", case_header(&loaded));
    outln!(
        "\nRe ω of the lowest {k} orders at Γ_l = {} (U_l = {} m/s) against N_W; Δ is relative to N_W = {}:",
        r.gamma_l,
        fmt_opt(r.u_l_m_per_s, 4),
        r.reference_modes.map_or("–".into(), |n| n.to_string())
    );
    let mut headers = vec!["N_W".to_string()];
    for i in 1..=k {
        headers.push(format!("Re ω{i} (–)"));
        headers.push("(Hz)".to_string());
        headers.push(format!("Δ{i} (%)"));
    }
    headers.push("max |Δω| (–)".into());
    if loaded.estimate {
        headers.push("estimated".into());
    }
    headers.push("Γ_l,cr (–)".into());
    headers.push("|ΔΓ_l,cr| (–)".into());
    if loaded.estimate {
        headers.push("estimated".into());
    }
    let mut t = Table::new(&headers);
    for x in &r.rows {
        let mut row = vec![x.n_w.to_string()];
        match &x.failure {
            None => {
                for (i, o) in x.orders.iter().enumerate() {
                    row.push(fmt(o.re, 4));
                    row.push(fmt_opt(o.re_hz, 3));
                    row.push(fmt_opt(
                        x.relative_change
                            .get(i)
                            .copied()
                            .flatten()
                            .map(|v| 100.0 * v),
                        4,
                    ));
                }
                row.push(sci_opt(x.error));
                let est = x.error_estimate.unwrap_or_default();
                let shown = |e: Option<ErrorEstimate>| e.map_or("–".into(), |e| sci(e.error));
                if loaded.estimate {
                    row.push(shown(est.omega));
                }
                row.push(x.gamma_l_cr.map_or("none".into(), |g| format!("{g:.7}")));
                row.push(x.gamma_l_cr_error.map_or("–".into(), sci));
                if loaded.estimate {
                    row.push(shown(est.gamma_l_cr));
                }
            }
            Some(e) => row.push(format!("failed: {e}")),
        }
        t.row(row);
    }
    out!("{}", t.render());
    outln!(
        "\nErrors are absolute, against Chebyshev collocation ({} nodes); its own change with {} nodes: {}. \
         \"estimated\": each row's own estimate from N_W − 4 and N_W − 2 (docs/model.md §17).",
        reference.main.points,
        reference.check.points,
        sci_opt(reference.self_error)
    );
    let mut table =
        Table::new(&["reference", "Γ_l,cr (–)", "Re ω (–) of the lowest orders"]).left(0);
    for p in [&reference.main, &reference.check] {
        table.row(vec![
            format!("collocation, {} nodes", p.points),
            p.gamma_l_cr.map_or("none".into(), |g| format!("{g:.9}")),
            p.re.iter()
                .map(|re| format!("{re:.9}"))
                .collect::<Vec<_>>()
                .join(", "),
        ]);
    }
    out!("{}", table.render());
    if let Some(f) = &plot {
        outln!("figure: {}", f.0.display());
    }
    Ok(EXIT_OK)
}

fn sci(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.2e}")
    } else {
        "–".into()
    }
}

/// [`sci`] of a value that is `None` where it is not finite.
fn sci_opt(v: Option<f64>) -> String {
    v.map_or("–".into(), sci)
}

/// log10 of each quantity's error against N_W: Γ_l,cr, every order's |Δω|
/// and the reference's own error (dashed level as a flat line).
fn error_figure(report: &ConvergenceReport) -> Result<String, CliError> {
    let reference = &report.reference;
    let ok: Vec<_> = report.rows.iter().filter(|r| r.failure.is_none()).collect();
    let log = |v: Option<f64>| match v {
        Some(v) if v > 0.0 && v.is_finite() => v.log10(),
        _ => f64::NAN,
    };
    let mut series = vec![Series {
        name: "Γ_l,cr".into(),
        color: plotters::style::RGBColor(0, 0, 0),
        style: Style::Line,
        points: ok
            .iter()
            .map(|t| (t.n_w as f64, log(t.gamma_l_cr_error)))
            .collect(),
    }];
    for i in 0..report.orders {
        series.push(Series {
            name: format!("ω{} at Γ_l", i + 1),
            color: order_color(i),
            style: Style::Line,
            points: ok
                .iter()
                .map(|t| (t.n_w as f64, log(t.order_errors.get(i).copied().flatten())))
                .collect(),
        });
    }
    let lo = ok.first().map_or(0.0, |t| t.n_w as f64);
    let hi = ok.last().map_or(1.0, |t| t.n_w as f64);
    series.push(Series {
        name: format!(
            "reference's own error ({} vs {} nodes)",
            reference.main.points, reference.check.points
        ),
        color: plotters::style::RGBColor(150, 150, 150),
        style: Style::Points,
        points: vec![
            (lo, log(reference.self_error)),
            (hi, log(reference.self_error)),
        ],
    });
    let panel = Panel {
        caption: "absolute error against the collocation reference".into(),
        x_label: "N_W (GITT terms)".into(),
        y_label: "log10 error (–)".into(),
        series,
        ..Default::default()
    };
    figure("GITT truncation error against N_W", &[panel], 900, 560).map_err(CliError::Compute)
}
