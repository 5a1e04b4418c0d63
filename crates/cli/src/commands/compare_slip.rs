//! `pipedyn compare-slip`: the first loss of stability Γ_l,cr against ε_g
//! for every registered slip model (`--divergence-only`: the first
//! divergence alone), computed by `pipedyn::compare_slip::compare_slip`
//! and rendered here as text, JSON, CSV and SVG.

use std::fmt::Write as _;

use clap::Args;
use pipedyn::compare_slip::{
    CompareSlipOptions, CompareSlipReport, DEFAULT_EPS_G, MAX_EPS_G, SlipCell, SlipModelRow,
    compare_slip,
};
use pipedyn::map::{Search, parse_values};
use pipedyn::run::Monitor;

use crate::common::onset::short;
use crate::common::{
    CliError, EXIT_COMPUTE, EXIT_OK, OnsetColumns, Table, case_header, command_json, csv_field,
    csv_num, print_json, warn_all,
};
use crate::common::{CriticalSearchArgs, OutFile, OutputFiles, files_json, report_written};
use crate::plot::{Panel, Series, Style, figure, order_color};
use crate::progress::Watch;

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "The first loss of stability Γ_l,cr (–) against the gas volume fraction ε_g for\n\
every registered slip model, on the case's pipe and end conditions (default: the paper's), in\n\
parallel, with its kind (D divergence, F flutter) and the mode that goes unstable; ω at onset in --json and\n\
--out. Each point is the case with fluid.slip = MODEL (the model's default parameters; the\n\
case's own slip_params for the case's own model) and fluid.eps_g = E, solved as `pipedyn\n\
critical` solves it. A model that needs parameters it has no default for (drift-flux) is listed\n\
as skipped unless it is the case's model. For a velocity-dependent model (woldesemayat-ghajar,\n\
drift-flux with V_gj ≠ 0) the flow state is evaluated at every Γ_l. --divergence-only: the\n\
first divergence alone (det K = 0), blind to flutter; a velocity-dependent Γ_l,cr is then\n\
checked by sampling λ_min(K) at 64 points below it where K is symmetric (a sign change there is\n\
reported as a failure, not hidden). Needs a case with [pipe] and [fluid] (a [dimensionless]\n\
case has no slip model: exit 2). Exit 3 if any point failed (after printing every result).";

/// The first loss of stability against ε_g for every slip model.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_max", |a| a.help(
    "Upper end of each search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case, 30]")))]
#[command(mut_arg("out", |a| a.help("Write the results as CSV (model, eps_g, gamma_l_cr, kind, order, omega_re, omega_im, error) to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help("Write the figure Γ_l,cr against ε_g to FILE.svg")))]
pub struct CompareSlipArgs {
    /// ε_g values: START:END:STEP or a comma list, each in (0, 1)
    #[arg(long = "eps-g", value_name = "A:B:STEP", default_value = DEFAULT_EPS_G,
          value_parser = eps_values)]
    eps_g: EpsValues,

    /// Search the first divergence alone (det K = 0, blind to flutter), as
    /// earlier versions did
    #[arg(long)]
    divergence_only: bool,

    #[command(flatten)]
    common: CriticalSearchArgs,
}

/// Parsed `--eps-g` values.
#[derive(Clone, Debug)]
pub struct EpsValues(Vec<f64>);

fn eps_values(s: &str) -> Result<EpsValues, String> {
    let values = parse_values(s, MAX_EPS_G).map_err(|e| e.to_string())?;
    if let Some(bad) = values.iter().find(|v| !(**v > 0.0 && **v < 1.0)) {
        return Err(format!(
            "ε_g = {bad} is out of range: each value must be in (0, 1)"
        ));
    }
    Ok(EpsValues(values))
}

/// The CSV: one line per model (not skipped) and ε_g; the onset's columns
/// for the first-instability search.
fn to_csv(report: &CompareSlipReport) -> String {
    let onset = (report.search == Search::FirstInstability).then(|| {
        OnsetColumns::of(
            report
                .models
                .iter()
                .flat_map(|r| r.cells.iter().filter_map(|c| c.onset.as_ref())),
        )
    });
    let mut s = format!(
        "model,eps_g,gamma_l_cr,error_estimate,{}error\n",
        onset.as_ref().map_or(String::new(), |c| c.header() + ",")
    );
    for row in shown(report) {
        for c in &row.cells {
            let estimate = c.error_estimate.map(|e| e.error);
            let cells = onset
                .as_ref()
                .map_or(String::new(), |o| o.row(c.onset.as_ref()) + ",");
            let error = c.error.as_deref().map_or(String::new(), csv_field);
            let _ = writeln!(
                s,
                "{},{},{},{},{cells}{error}",
                row.model,
                c.eps_g,
                csv_num(c.gamma_l_cr),
                csv_num(estimate)
            );
        }
    }
    s
}

/// The rows that were not skipped.
fn shown(report: &CompareSlipReport) -> impl Iterator<Item = &SlipModelRow> {
    report.models.iter().filter(|r| r.skipped.is_none())
}

/// The figure Γ_l,cr against ε_g, one line per model.
fn to_svg(report: &CompareSlipReport) -> Result<String, CliError> {
    let series: Vec<Series> = shown(report)
        .enumerate()
        .map(|(k, row)| Series {
            name: row.model.to_string(),
            color: order_color(k),
            style: Style::Line,
            points: row
                .cells
                .iter()
                .map(|c| (c.eps_g, c.gamma_l_cr.unwrap_or(f64::NAN)))
                .collect(),
        })
        .collect();
    let panel = Panel {
        x_label: "ε_g, gas volume fraction (–)".into(),
        y_label: "Γ_l,cr (–)".into(),
        series,
        ..Panel::default()
    };
    let what = match report.search {
        Search::FirstDivergence => "First divergence velocity",
        Search::FirstInstability => "First instability",
    };
    let title = format!(
        "{what} Γ_l,cr by slip model ({}, {}; N_W = {}, Γ_l ≤ {})",
        report.case.top, report.case.bottom, report.case.modes, report.gamma_max
    );
    figure(&title, &[panel], 900, 560).map_err(CliError::Compute)
}

/// A cell in the text table.
fn text_cell(c: &SlipCell) -> String {
    match (&c.error, &c.onset, c.gamma_l_cr) {
        (Some(_), _, _) => "failed".into(),
        (None, Some(f), _) => format!("{:.4} {}", f.gamma_l, short(f)),
        (None, None, Some(g)) => format!("{g:.4}"),
        (None, None, None) => "none".into(),
    }
}

/// Runs the subcommand: `pipedyn::compare_slip::compare_slip`, rendered.
pub fn run(args: &CompareSlipArgs) -> Result<u8, CliError> {
    let (loaded, OutputFiles { csv: out, plot }, gamma_max) = args.common.prepare()?;
    let options = CompareSlipOptions {
        eps_g: Some(args.eps_g.0.clone()),
        divergence_only: args.divergence_only,
        gamma_max: Some(gamma_max),
    };
    let watch = Watch::new("compare-slip", args.common.case.json);
    let report = compare_slip(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    warn_all(&report.warnings);
    let svg = plot.as_ref().map(|_| to_svg(&report)).transpose()?;
    // All or nothing: both files are staged, then renamed together.
    let mut files = crate::outputs::Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(&report).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    // Every result is printed; a failed point still fails the command.
    let code = if report.failed > 0 {
        EXIT_COMPUTE
    } else {
        EXIT_OK
    };
    if args.common.case.json {
        let mut v = command_json("compare-slip", &report);
        if let Some(obj) = v.as_object_mut() {
            obj.insert(
                "files".into(),
                files_json(&[("csv", &out), ("plot", &plot)]),
            );
        }
        print_json(v);
        return Ok(code);
    }
    render_text(&loaded, &report, &out, &plot);
    Ok(code)
}

/// The text output: the case, the table of Γ_l,cr by model and ε_g, the
/// skipped models and failed cells, the largest estimate, the files.
fn render_text(
    loaded: &pipedyn::Prepared,
    report: &CompareSlipReport,
    out: &Option<OutFile>,
    plot: &Option<OutFile>,
) {
    let gamma_max = report.gamma_max;
    out!("{}", case_header(loaded));
    if report.search == Search::FirstDivergence {
        outln!(
            "\nΓ_l,cr (–) on [0, {gamma_max}] by slip model; \"none\": no divergence; \"failed\": see below; * velocity-dependent"
        );
    } else {
        outln!(
            "\nΓ_l,cr (–) of the first instability on [0, {gamma_max}] by slip model; D divergence, \
             F flutter, with the mode that goes unstable, m1, m2, … (its order and ω at onset: --json, --out); \"none\": stable; \
             \"failed\": see below; * velocity-dependent"
        );
    }
    let rows: Vec<&SlipModelRow> = shown(report).collect();
    let mut headers = vec!["ε_g".to_string()];
    headers.extend(rows.iter().map(|r| {
        let star = if r.velocity_dependent == Some(true) {
            "*"
        } else {
            ""
        };
        format!("{}{star}", r.model)
    }));
    let mut t = Table::new(&headers);
    for (i, e) in report.eps_g.iter().enumerate() {
        let mut row = vec![format!("{e}")];
        row.extend(rows.iter().map(|r| text_cell(&r.cells[i])));
        t.row(row);
    }
    out!("{}", t.render());
    for r in &report.models {
        if let Some(why) = &r.skipped {
            outln!("  skipped {}: {why}", r.model);
        }
        for c in &r.cells {
            if let Some(err) = &c.error {
                outln!("  {} failed at ε_g = {}: {err}", r.model, c.eps_g);
            }
        }
    }
    if let Some(est) = &report.estimate {
        let worst = report
            .models
            .iter()
            .flat_map(|r| r.cells.iter().filter_map(|c| c.error_estimate))
            .map(|e| e.error)
            .fold(0.0, f64::max);
        outln!(
            "Largest estimated error of Γ_l,cr: {worst:.1e}; from {} (docs/model.md §17).",
            est.ladder
        );
    }
    report_written(&[("CSV", out), ("figure", plot)]);
}
