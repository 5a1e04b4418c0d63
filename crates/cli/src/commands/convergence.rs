//! `pipedyn convergence`: GITT's frequencies and Γ_l,cr against the
//! truncation order N_W, with their true errors against a converged
//! collocation reference (the paper's Table 2, for the case given).

use std::path::PathBuf;

use clap::Args;
use pipedyn::accuracy::{Reference, TruncationError, reference, truncation_errors};
use pipedyn::estimate::{ErrorEstimate, TruncationEstimate, truncation_estimate};
use pipedyn::stability::OrderFrequency;
use serde_json::json;

use super::frequencies::order_json;
use crate::common::GammaLArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, ModeList, OutFile, Table, Units, case_header, case_json,
    check_out_file, estimate_json, fmt, fmt_opt, mode_list, order_count, print_json, warn,
};
use crate::plot::{Panel, Series, Style, figure, order_color};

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

/// Runs the subcommand.
pub fn run(args: &ConvergenceArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let plot = check_out_file("--plot", &args.plot, Some("svg"))?;
    let list = &args.modes.0;
    let smallest = list.iter().copied().min().unwrap_or(1);
    let k = args.orders.unwrap_or(4).min(smallest);
    if args.orders.is_some_and(|o| o > smallest) {
        return Err(CliError::Input(format!(
            "--orders = {} is out of range: must be <= the smallest N_W in --modes ({smallest})",
            args.orders.unwrap_or(0)
        )));
    }
    // Validate every N_W before computing.
    for n in list {
        loaded.case.with_override("solver.modes", &n.to_string())?;
    }
    let units = Units::of(&loaded.case);
    let (reference, rows) = rayon::join(
        || reference(&loaded.case, args.velocity.gamma_l, k),
        || truncation_errors(&loaded.case, list, args.velocity.gamma_l, k),
    );
    let reference = reference?;
    // Errors are measured against the reference, computed concurrently.
    let rows: Vec<Result<TruncationError, String>> = rows
        .into_iter()
        .map(|r| r.map(|t| t.against(&reference)).map_err(|e| e.to_string()))
        .collect();
    // Each row's own estimate (its ladder N_W − 4, N_W − 2), beside the
    // error measured against the reference: the estimator's check.
    let estimates: Vec<Option<TruncationEstimate>> = if loaded.estimate {
        use rayon::prelude::*;
        list.par_iter()
            .zip(&rows)
            .map(|(n, r)| {
                let t = r.as_ref().ok()?;
                truncation_estimate(
                    &loaded.case,
                    *n,
                    args.velocity.gamma_l,
                    &t.orders,
                    t.gamma_l_cr,
                )
                .ok()
            })
            .collect()
    } else {
        vec![None; list.len()]
    };
    let failed = rows.iter().filter(|r| r.is_err()).count();
    if failed > 0 {
        warn(&format!(
            "{failed} of {} truncation orders failed",
            rows.len()
        ));
    }
    // Relative change against the largest N_W that succeeded.
    let largest = list
        .iter()
        .zip(&rows)
        .filter_map(|(n, r)| r.as_ref().ok().map(|t| (*n, t.orders.clone())))
        .max_by_key(|(n, _)| *n);
    let rel = |o: &[OrderFrequency]| -> Vec<Option<f64>> {
        (0..k)
            .map(|i| {
                let (_, r) = largest.as_ref()?;
                let (a, b) = (o.get(i)?.omega.re, r.get(i)?.omega.re);
                (b != 0.0).then(|| (a - b) / b)
            })
            .collect()
    };
    if let Some(f) = &plot {
        let svg = error_figure(&rows, list, &reference, k)?;
        let mut files = crate::outputs::Outputs::new();
        files.stage(&f.0, svg.as_bytes())?;
        files.commit()?;
    }
    let ref_json = |p: &pipedyn::accuracy::ReferencePoint| {
        json!({
            "points": p.points,
            "gamma_l_cr": p.gamma_l_cr,
            "re": p.orders.iter().map(|x| x.omega.re).collect::<Vec<_>>(),
            "im": p.orders.iter().map(|x| x.omega.im).collect::<Vec<_>>(),
        })
    };
    if args.case.json {
        let out: Vec<_> = list
            .iter()
            .zip(rows.iter().zip(&estimates))
            .map(|(n, (r, est))| match r {
                Ok(t) => json!({
                    "modes": n,
                    "error_estimate": {
                        "omega": estimate_json(est.and_then(|e| e.omega)),
                        "gamma_l_cr": estimate_json(est.and_then(|e| e.gamma_l_cr)),
                    },
                    "orders": t.orders.iter().enumerate().map(|(i, x)| order_json(i, x, &units)).collect::<Vec<_>>(),
                    "re": t.orders.iter().map(|x| x.omega.re).collect::<Vec<_>>(),
                    "im": t.orders.iter().map(|x| x.omega.im).collect::<Vec<_>>(),
                    "re_hz": t.orders.iter().map(|x| units.hz(x.omega.re)).collect::<Vec<_>>(),
                    "relative_change": rel(&t.orders),
                    "gamma_l_cr": t.gamma_l_cr,
                    "error": finite(t.error),
                    "gamma_l_cr_error": t.gamma_l_cr_error,
                    "failure": null,
                }),
                Err(e) => json!({ "modes": n, "error_estimate": null, "orders": [], "re": [], "im": [], "re_hz": [],
                                  "relative_change": [], "gamma_l_cr": null, "error": null,
                                  "gamma_l_cr_error": null, "failure": e }),
            })
            .collect();
        print_json(json!({
            "command": "convergence",
            "case": case_json(&loaded),
            "gamma_l": args.velocity.gamma_l,
            "u_l_m_per_s": units.u_l(args.velocity.gamma_l),
            "reference_modes": largest.as_ref().map(|(n, _)| *n),
            "reference": {
                "method": "collocation",
                "main": ref_json(&reference.main),
                "check": ref_json(&reference.check),
                "self_error": finite(reference.self_error()),
            },
            "plot": OutFile::shown(&plot),
            "rows": out,
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nRe ω of the lowest {k} orders at Γ_l = {} (U_l = {} m/s) against N_W; Δ is relative to N_W = {}:",
        args.velocity.gamma_l,
        fmt_opt(units.u_l(args.velocity.gamma_l), 4),
        largest.as_ref().map_or("–".into(), |(n, _)| n.to_string())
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
    for ((n, r), est) in list.iter().zip(&rows).zip(&estimates) {
        let mut row = vec![n.to_string()];
        match r {
            Ok(x) => {
                let d = rel(&x.orders);
                for (i, o) in x.orders.iter().enumerate() {
                    row.push(fmt(o.omega.re, 4));
                    row.push(fmt_opt(units.hz(o.omega.re), 3));
                    row.push(fmt_opt(d[i].map(|v| 100.0 * v), 4));
                }
                row.push(sci(x.error));
                let shown = |e: Option<ErrorEstimate>| e.map_or("–".into(), |e| sci(e.error));
                if loaded.estimate {
                    row.push(shown(est.and_then(|e| e.omega)));
                }
                row.push(x.gamma_l_cr.map_or("none".into(), |g| format!("{g:.7}")));
                row.push(x.gamma_l_cr_error.map_or("–".into(), sci));
                if loaded.estimate {
                    row.push(shown(est.and_then(|e| e.gamma_l_cr)));
                }
            }
            Err(e) => row.push(format!("failed: {e}")),
        }
        t.row(row);
    }
    out!("{}", t.render());
    outln!(
        "\nErrors are absolute, against Chebyshev collocation ({} nodes); its own change with {} nodes: {}. \
         \"estimated\": each row's own estimate from N_W − 4 and N_W − 2 (docs/model.md §17).",
        reference.main.points,
        reference.check.points,
        sci(reference.self_error())
    );
    let mut r = Table::new(&["reference", "Γ_l,cr (–)", "Re ω (–) of the lowest orders"]).left(0);
    for p in [&reference.main, &reference.check] {
        r.row(vec![
            format!("collocation, {} nodes", p.points),
            p.gamma_l_cr.map_or("none".into(), |g| format!("{g:.9}")),
            p.orders
                .iter()
                .map(|o| format!("{:.9}", o.omega.re))
                .collect::<Vec<_>>()
                .join(", "),
        ]);
    }
    out!("{}", r.render());
    if let Some(f) = &plot {
        outln!("figure: {}", f.0.display());
    }
    Ok(EXIT_OK)
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

fn sci(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.2e}")
    } else {
        "–".into()
    }
}

/// log10 of each quantity's error against N_W: Γ_l,cr, every order's |Δω|
/// and the reference's own error (dashed level as a flat line).
fn error_figure(
    rows: &[Result<TruncationError, String>],
    list: &[usize],
    reference: &Reference,
    k: usize,
) -> Result<String, CliError> {
    let ok: Vec<(usize, &TruncationError)> = list
        .iter()
        .zip(rows)
        .filter_map(|(n, r)| r.as_ref().ok().map(|t| (*n, t)))
        .collect();
    let log = |v: f64| {
        if v > 0.0 && v.is_finite() {
            v.log10()
        } else {
            f64::NAN
        }
    };
    let mut series = vec![Series {
        name: "Γ_l,cr".into(),
        color: plotters::style::RGBColor(0, 0, 0),
        style: Style::Line,
        points: ok
            .iter()
            .map(|(n, t)| (*n as f64, t.gamma_l_cr_error.map_or(f64::NAN, log)))
            .collect(),
    }];
    for i in 0..k {
        series.push(Series {
            name: format!("ω{} at Γ_l", i + 1),
            color: order_color(i),
            style: Style::Line,
            points: ok
                .iter()
                .map(|(n, t)| {
                    let e = match (t.orders.get(i), reference.main.orders.get(i)) {
                        (Some(a), Some(b)) if a.slot == b.slot => {
                            (a.omega.re - b.omega.re).hypot(a.omega.im - b.omega.im)
                        }
                        _ => f64::NAN,
                    };
                    (*n as f64, log(e))
                })
                .collect(),
        });
    }
    let lo = ok.first().map_or(0.0, |p| p.0 as f64);
    let hi = ok.last().map_or(1.0, |p| p.0 as f64);
    series.push(Series {
        name: format!(
            "reference's own error ({} vs {} nodes)",
            reference.main.points, reference.check.points
        ),
        color: plotters::style::RGBColor(150, 150, 150),
        style: Style::Points,
        points: vec![
            (lo, log(reference.self_error())),
            (hi, log(reference.self_error())),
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
