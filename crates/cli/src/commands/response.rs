//! `pipedyn response`: free vibration w(x, τ), solved exactly.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::Case;
use pipedyn::response::{ResponseError, free_response};
use pipedyn::stability::StabilityAnalyzer;
use serde_json::json;

use crate::common::{
    CaseArgs, CliError, EXIT_OK, OutFile, Table, Units, Values, case_header, case_json,
    check_distinct_outputs, check_out_file, csv_num, finite, fmt_opt, gamma_l_value,
    non_negative_values, num, print_json, unit_interval,
};
use crate::outputs::Outputs;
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
    /// Dimensionless liquid velocity Γ_l (–), finite, in [0, 1e6]
    #[arg(long = "gamma-l", value_name = "G", default_value = "4", value_parser = gamma_l_value,
          allow_hyphen_values = true)]
    gamma_l: f64,

    /// Dimensionless times τ (–): START:END:STEP (END included when on the grid), a single
    /// value, or a comma list; values >= 0, at most 100000
    #[arg(long, value_name = "A:B:STEP", default_value = "290:300:0.01",
          value_parser = non_negative_values, allow_hyphen_values = true)]
    tau: Values,

    /// Position X = x/L (–) in [0, 1] where w is evaluated
    #[arg(long, value_name = "X", default_value = "0.5", value_parser = unit_interval,
          allow_hyphen_values = true)]
    at: f64,

    /// Initial velocity amplitude v0 (–): ∂w/∂τ(x, 0) = v0 sin(πx)
    #[arg(long, value_name = "V0", default_value = "1", value_parser = finite,
          allow_hyphen_values = true)]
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

/// Relative rounding of a double (2⁻⁵²).
const EPS: f64 = f64::EPSILON;

/// Largest phase error (rad) of exp(iωτ) that the trace accepts.
pub const MAX_PHASE_ERROR: f64 = 1e-3;

/// Refuses τ so large that the phase ω·τ of the fastest eigenvalue is not
/// resolved to [`MAX_PHASE_ERROR`] rad in double precision (its rounding is
/// about |ω|·τ·ε): the result would be noise, whatever the stability.
pub fn check_precision(case: &Case, gamma_l: f64, taus: &[f64]) -> Result<(), CliError> {
    let tau_max = taus.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
    if tau_max == 0.0 {
        return Ok(());
    }
    let model = case.model()?;
    let freqs = StabilityAnalyzer::new(&model)
        .frequencies(gamma_l)?
        .to_vec();
    let fastest = freqs.iter().fold(0.0_f64, |m, w| m.max(w.abs()));
    let limit = MAX_PHASE_ERROR / (EPS * fastest.max(f64::MIN_POSITIVE));
    if tau_max > limit {
        return Err(CliError::Input(format!(
            "--tau up to {} loses precision: the fastest eigenvalue (|ω| = {}) turns by {} rad, \
             more than double precision resolves (τ must be <= {} here for a phase error below {MAX_PHASE_ERROR} rad)",
            num(tau_max),
            short(fastest),
            short(fastest * tau_max),
            short(limit)
        )));
    }
    Ok(())
}

/// Four significant digits: `1006`, `1.006e19`.
fn short(v: f64) -> String {
    num(format!("{v:.3e}").parse().unwrap_or(v))
}

/// True when every eigenvalue at Γ_l is stable (no growth beyond rounding).
fn is_stable(case: &Case, gamma_l: f64) -> bool {
    let Ok(model) = case.model() else {
        return false;
    };
    let mut an = StabilityAnalyzer::new(&model);
    an.orders(gamma_l)
        .is_ok_and(|o| o.iter().all(|x| x.slot == pipedyn::stability::Slot::Stable))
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
    check_precision(case, args.gamma_l, taus)?;
    let response = free_response(case, args.gamma_l, args.v0).map_err(response_error)?;
    let w = response.trace(args.at, taus).map_err(|e| match e {
        // Overflow at a stable Γ_l is lost precision, not growth.
        ResponseError::Overflow { tau } if is_stable(case, args.gamma_l) => {
            CliError::Compute(format!(
                "--tau {} loses all precision: at a stable Γ_l the response cannot overflow, \
             but rounding in exp(iωτ) at τ this large does; use smaller τ",
                num(tau)
            ))
        }
        e => response_error(e),
    })?;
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
    let mut files = Outputs::new();
    if let Some((f, s)) = &csv {
        files.stage(&f.0, s.as_bytes())?;
    }
    if let Some((f, svg)) = &svg_out {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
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
    out!("{}", case_header(&loaded));
    outln!(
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
    out!("{}", t.render());
    for (what, f) in [("CSV", &out), ("figure", &plot)] {
        if let Some(f) = f {
            outln!("wrote {what}: {}", f.0.display());
        }
    }
    Ok(EXIT_OK)
}
