//! `pipedyn shapes`: complex mode shapes w_k(x) at one Γ_l.

use std::fmt::Write as _;

use clap::Args;
use pipedyn::run::Monitor;
use pipedyn::shapes::{ShapesOptions, ShapesReport, shapes};
use plotters::style::RGBColor;

use crate::commands::frequencies::{order_row, order_table};
use crate::common::parse::point_count;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, case_header, command_json, fmt, fmt_opt,
    order_count, pm, print_json, warn_all,
};
use crate::common::{GammaLArg, OutputArgs, OutputFiles, files_json, report_written};
use crate::plot::{Panel, Series, Style, figure};
use crate::progress::Watch;

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Complex mode shapes w_k(x) = Σ_i a_i X̃_i(x) of the lowest orders at one liquid\n\
velocity Γ_l: a is the eigenvector of the quadratic eigenproblem (−ω² + iωC + K) a = 0 and X̃_i\n\
the beam eigenfunctions of the case's end conditions (any ends). The motion is\n\
w(x, τ) = Re[w_k(x) e^(iωτ)]. Each shape is normalized to max |w_k| = 1, real and positive where\n\
|w_k| is largest. Orders are numbered as the slots of `frequencies` (S stable, D divergent, F f\n\
flutter). A real shape is a standing wave; a phase arg w_k(x) that varies along the pipe is a\n\
travelling wave (cantilever flutter). The figure draws Re w and Im w of each order and, for a\n\
complex (flutter or damped) mode, the envelope ±|w| and snapshots Re[w e^(iθ)] over one period.\n\
x is x/L (–), w is dimensionless.";

/// Complex mode shapes w_k(x) of the lowest orders at one Γ_l.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("out", |a| a.help("Write x and Re, Im of each shape as CSV to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help("Write the figure (Re, Im, envelope of each order) to FILE.svg")))]
pub struct ShapesArgs {
    #[command(flatten)]
    velocity: GammaLArg,

    /// Number of lowest mode orders K, 1..=200 (at most about solver.modes; default:
    /// solver.orders)
    #[arg(long, value_name = "K", value_parser = order_count)]
    orders: Option<usize>,

    /// Number of equally spaced points x/L in [0, 1], 2..=100000
    #[arg(long, value_name = "N", default_value = "51", value_parser = point_count)]
    points: usize,

    #[command(flatten)]
    output: OutputArgs,

    #[command(flatten)]
    case: CaseArgs,
}

const RE_COLOR: RGBColor = RGBColor(0, 0, 0);
const IM_COLOR: RGBColor = RGBColor(214, 39, 40);
const ENVELOPE_COLOR: RGBColor = RGBColor(140, 140, 140);
const SNAPSHOT_COLOR: RGBColor = RGBColor(160, 190, 225);

/// The points (x_j, y_j) of one curve.
fn curve(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y.iter().copied()).collect()
}

/// One panel per order.
fn panels(r: &ShapesReport) -> Vec<Panel> {
    r.shapes
        .iter()
        .map(|s| {
            let mut series = Vec::new();
            if s.is_complex() {
                for k in 0..8 {
                    let theta = k as f64 * std::f64::consts::PI / 4.0;
                    series.push(Series {
                        name: "Re[w e^(iθ)], θ = 0, π/4, …".into(),
                        color: SNAPSHOT_COLOR,
                        style: Style::Line,
                        points: curve(&r.x, &s.snapshot(theta)),
                    });
                }
                let modulus = s.modulus();
                for sign in [1.0, -1.0] {
                    let y: Vec<f64> = modulus.iter().map(|m| sign * m).collect();
                    series.push(Series {
                        name: "envelope ±|w| over one period".into(),
                        color: ENVELOPE_COLOR,
                        style: Style::Line,
                        points: curve(&r.x, &y),
                    });
                }
            }
            series.push(Series {
                name: "Re w".into(),
                color: RE_COLOR,
                style: Style::Line,
                points: curve(&r.x, &s.re),
            });
            series.push(Series {
                name: "Im w".into(),
                color: IM_COLOR,
                style: Style::Line,
                points: curve(&r.x, &s.im),
            });
            Panel {
                caption: format!(
                    "order {} ({}): ω = {} {} {}i",
                    s.order,
                    s.slot.code(),
                    fmt(s.omega.re, 5),
                    if s.omega.im < 0.0 { '−' } else { '+' },
                    fmt(s.omega.im.abs(), 5)
                ),
                x_label: "x/L, from the top (–)".into(),
                y_label: "w_k(x) (–)".into(),
                series,
                x_range: Some((0.0, 1.0)),
                y_range: Some((-1.1, 1.1)),
                ..Default::default()
            }
        })
        .collect()
}

/// The CSV of `--out`: x and Re, Im of each order.
fn shapes_csv(r: &ShapesReport) -> String {
    let mut s = String::from("x");
    for sh in &r.shapes {
        let _ = write!(s, ",re_{0},im_{0}", sh.order);
    }
    s.push('\n');
    for (j, x) in r.x.iter().enumerate() {
        let _ = write!(s, "{x}");
        for sh in &r.shapes {
            let _ = write!(s, ",{},{}", sh.re[j], sh.im[j]);
        }
        s.push('\n');
    }
    s
}

/// Runs the subcommand: `pipedyn::shapes::shapes`, rendered.
pub fn run(args: &ShapesArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let OutputFiles { csv: out, plot } = args.output.check(&[])?;
    let case = &loaded.case;
    // The flag's own message (the library names `orders`).
    let count = args.orders.unwrap_or(case.orders());
    if count > case.n_w() {
        return Err(CliError::Input(format!(
            "--orders = {count} is out of range: must be an integer in [1, solver.modes = {}]",
            case.n_w()
        )));
    }
    let options = ShapesOptions {
        gamma_l: Some(args.velocity.gamma_l),
        orders: args.orders,
        points: Some(args.points),
    };
    let watch = Watch::new("shapes", args.case.json);
    let report = shapes(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    warn_all(&report.warnings);
    let r = &report;
    // Build every output before writing any, so a failure leaves no file.
    let csv = out.as_ref().map(|f| (f, shapes_csv(r)));
    let mut svg_out = None;
    if let Some(f) = &plot {
        let title = format!(
            "Mode shapes at Γ_l = {} ({})",
            r.gamma_l,
            super::sweep::case_label(case)
        );
        let svg = figure(&title, &panels(r), 900, 300).map_err(CliError::Compute)?;
        svg_out = Some((f, svg));
    }
    // All or nothing: both files are staged, then renamed together.
    let mut files = crate::outputs::Outputs::new();
    if let Some((f, s)) = &csv {
        files.stage(&f.0, s.as_bytes())?;
    }
    if let Some((f, svg)) = &svg_out {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if args.case.json {
        let mut value = command_json("shapes", r);
        if let Some(obj) = value.as_object_mut() {
            obj.insert(
                "files".into(),
                files_json(&[("csv", &out), ("plot", &plot)]),
            );
        }
        print_json(value);
        return Ok(EXIT_OK);
    }
    // The order table's Hz columns (`frequencies::order_row`).
    let units = Units::of(case);
    out!("{}", case_header(&loaded));
    outln!(
        "\nMode shapes w_k(x) at Γ_l = {} (U_l = {} m/s), normalized to max |w| = 1, real at the \
maximum\n",
        r.gamma_l,
        fmt_opt(r.u_l_m_per_s, 4)
    );
    let mut t = order_table("x_max (–)");
    for s in &r.shapes {
        t.row(order_row(s.order, s.slot, s.omega, &units, fmt(s.x_max, 4)));
    }
    out!("{}", t.render());
    if let Some(est) = &r.estimate {
        for s in &r.shapes {
            let e = &s.error_estimate;
            outln!(
                "  order {}: ω{}, w(x){}",
                s.order,
                pm(&loaded, e.omega),
                pm(&loaded, e.shape)
            );
        }
        outln!("Errors estimated from {} (docs/model.md §17).", est.ladder);
    }
    outln!();
    let mut headers = vec!["x (–)".to_string()];
    for s in &r.shapes {
        headers.push(format!("Re w_{}", s.order));
        headers.push(format!("Im w_{}", s.order));
    }
    let mut t = Table::new(headers.as_slice());
    for (j, x) in r.x.iter().enumerate() {
        let mut row = vec![fmt(*x, 4)];
        for s in &r.shapes {
            row.push(format!("{:.6}", s.re[j]));
            row.push(format!("{:.6}", s.im[j]));
        }
        t.row(row);
    }
    out!("{}", t.render());
    report_written(&[("CSV", &out), ("figure", &plot)]);
    Ok(EXIT_OK)
}
