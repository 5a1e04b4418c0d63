//! `pipedyn response`: free vibration w(x, τ), solved exactly.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::Case;
use pipedyn::response::{ResponseError, free_response};
use serde_json::json;

use crate::common::{
    CaseArgs, CliError, EXIT_OK, OutFile, Table, Units, Values, case_header, case_json,
    check_distinct_outputs, check_out_file, csv_num, finite, fmt_opt, non_negative,
    non_negative_values, print_json, unit_interval, write_atomic,
};
use crate::plot::{Panel, Secondary, Series, Style, figure, order_color};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Free vibration of the truncated system from w(x, 0) = 0, ∂w/∂τ(x, 0) =\n\
v0 sin(πx): the deflection w(X, τ) (–, w = deflection/L; also in m) at x/L = X over a range of τ\n\
(–, also in s). Solved exactly from the eigen-decomposition of the 2N × 2N state matrix (no time\n\
stepping), so τ = 300 is as accurate as τ = 1. Near a collision of eigenvalues (the onset of\n\
divergence or flutter) the eigenvector basis is nearly defective; the command then fails with\n\
exit code 3 instead of printing inaccurate numbers. The paper's Figure 3: Γ_l = 4, ε_g = 0.5,\n\
X = 1/2, τ ∈ [290, 300] (the defaults).";

/// w(X, τ) from w = 0, ∂w/∂τ = v0 sin(πx).
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct ResponseArgs {
    /// Dimensionless liquid velocity Γ_l (–), finite, >= 0
    #[arg(long = "gamma-l", value_name = "G", default_value = "4", value_parser = non_negative)]
    gamma_l: f64,

    /// Dimensionless times τ (–): START:END:STEP (END included when on the grid), a single
    /// value, or a comma list; values >= 0, at most 100000
    #[arg(long, value_name = "A:B:STEP", default_value = "290:300:0.01",
          value_parser = non_negative_values)]
    tau: Values,

    /// Position X = x/L (–) in [0, 1] where w is evaluated
    #[arg(long, value_name = "X", default_value = "0.5", value_parser = unit_interval)]
    at: f64,

    /// Initial velocity amplitude v0 (–): ∂w/∂τ(x, 0) = v0 sin(πx)
    #[arg(long, value_name = "V0", default_value = "1", value_parser = finite)]
    v0: f64,

    /// Write τ, t, w as CSV to FILE (atomically)
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,

    /// Write the time trace (like the paper's Figure 3) to FILE.svg
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,

    #[command(flatten)]
    case: CaseArgs,
}

/// w(X, τ) on `taus` for `case`.
pub fn trace(
    case: &Case,
    gamma_l: f64,
    v0: f64,
    at: f64,
    taus: &[f64],
) -> Result<Vec<f64>, CliError> {
    let r = free_response(case, gamma_l, v0).map_err(response_error)?;
    r.trace(at, taus).map_err(response_error)
}

/// Input errors stay input errors; numerical trouble is a computation error.
pub fn response_error(e: ResponseError) -> CliError {
    match e {
        ResponseError::OutOfRange { .. } | ResponseError::Case(_) => CliError::Input(e.to_string()),
        _ => CliError::Compute(e.to_string()),
    }
}

/// A time-trace panel.
pub fn trace_panel(
    caption: String,
    series: Vec<Series>,
    units: &Units,
    length: Option<f64>,
    at: f64,
) -> Panel {
    Panel {
        caption,
        x_label: "τ, dimensionless time (–)".into(),
        y_label: format!("w({at}, τ) (–)"),
        series,
        top: units.time_scale.map(|t| Secondary {
            label: "t (s)".into(),
            factor: t,
        }),
        right: length.map(|l| Secondary {
            label: "deflection w·L (mm)".into(),
            factor: 1000.0 * l,
        }),
        ..Default::default()
    }
}

/// w·L in m as a CSV field: as before for a case with a pipe, empty without.
fn csv_m(w: f64, length: Option<f64>) -> String {
    length.map_or(String::new(), |l| format!("{}", w * l))
}

/// Runs the subcommand.
pub fn run(args: &ResponseArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    check_distinct_outputs(&[("--out", &args.out), ("--plot", &args.plot)])?;
    let out = check_out_file("--out", &args.out, None)?;
    let plot = check_out_file("--plot", &args.plot, Some("svg"))?;
    let case = &loaded.case;
    let taus = &args.tau.0;
    let units = Units::of(case);
    // L in m; None for a [dimensionless] case, whose w·L columns are then empty.
    let length = case.pipe().map(|p| p.length);
    let response = free_response(case, args.gamma_l, args.v0).map_err(response_error)?;
    let w = response.trace(args.at, taus).map_err(response_error)?;
    let t_s: Vec<Option<f64>> = taus.iter().map(|t| units.seconds(*t)).collect();
    // Build every output before writing any, so a failure leaves no file.
    let csv = out.as_ref().map(|f| {
        let mut s = String::from("tau,t_s,w,w_m\n");
        for ((tau, t), wi) in taus.iter().zip(&t_s).zip(&w) {
            let _ = writeln!(s, "{tau},{},{wi},{}", csv_num(*t), csv_m(*wi, length));
        }
        (f, s)
    });
    let mut svg_out = None;
    if let Some(f) = &plot {
        let series = vec![Series {
            name: String::new(),
            color: order_color(0),
            style: Style::Line,
            points: taus.iter().copied().zip(w.iter().copied()).collect(),
        }];
        let title = format!(
            "Free response w(X, τ) at X = {}, Γ_l = {}, v0 = {} ({})",
            args.at,
            args.gamma_l,
            args.v0,
            super::sweep::case_label(case)
        );
        let panel = trace_panel(
            "from w = 0, ∂w/∂τ = v0 sin(πx) at τ = 0".into(),
            series,
            &units,
            length,
            args.at,
        );
        let svg = figure(&title, &[panel], 1000, 520).map_err(CliError::Compute)?;
        svg_out = Some((f, svg));
    }
    if let Some((f, s)) = &csv {
        write_atomic(&f.0, s.as_bytes())?;
    }
    if let Some((f, svg)) = &svg_out {
        write_atomic(&f.0, svg.as_bytes())?;
    }
    if args.case.json {
        print_json(&json!({
            "command": "response",
            "case": case_json(&loaded),
            "gamma_l": args.gamma_l,
            "u_l_m_per_s": units.u_l(args.gamma_l),
            "at": args.at,
            "v0": args.v0,
            "tau": taus,
            "t_s": t_s,
            "w": w,
            "w_m": w.iter().map(|x| length.map(|l| x * l)).collect::<Vec<_>>(),
            "residual": response.residual(),
            "cancellation": response.cancellation(),
            "files": {
                "csv": OutFile::shown(&out),
                "plot": OutFile::shown(&plot),
            },
        }));
        return Ok(EXIT_OK);
    }
    print!("{}", case_header(&loaded));
    println!(
        "\nw(X = {}, τ) at Γ_l = {} (U_l = {} m/s), from w = 0, ∂w/∂τ = {} sin(πx); \
modal solve residual {:.1e}, cancellation factor {:.1e}\n",
        args.at,
        args.gamma_l,
        fmt_opt(units.u_l(args.gamma_l), 4),
        args.v0,
        response.residual(),
        response.cancellation()
    );
    let mut t = Table::new(&["τ (–)", "t (s)", "w (–)", "w·L (m)"]);
    for ((tau, ts), wi) in taus.iter().zip(&t_s).zip(&w) {
        t.row(vec![
            format!("{tau}"),
            fmt_opt(*ts, 5),
            format!("{wi:.9e}"),
            length.map_or("–".into(), |l| format!("{:.6e}", wi * l)),
        ]);
    }
    print!("{}", t.render());
    for (what, f) in [("CSV", &out), ("figure", &plot)] {
        if let Some(f) = f {
            println!("wrote {what}: {}", f.0.display());
        }
    }
    Ok(EXIT_OK)
}
