//! `pipedyn response`: free vibration w(x, τ), solved exactly.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::Case;
use pipedyn::response::{Energy, InitialShape, ResponseError, Samples, free_response_from};
use pipedyn::stability::StabilityAnalyzer;
use serde_json::json;

use crate::animate::{Animation, animated_svg};
use crate::common::{
    CaseArgs, CliError, EXIT_OK, OutFile, Table, Units, Values, case_header, case_json,
    check_estimate, check_out_file, csv_num, estimate_json, finite, fmt_opt, ladder_json,
    non_negative_values, num, pm, print_json, unit_interval,
};
use crate::common::{GammaLArg, OutputArgs, OutputFiles, files_json, report_written};
use crate::outputs::Outputs;
use crate::plot::{Panel, Secondary, Series, Style, figure, order_color};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Free vibration of the truncated system from w(x, 0) = 0, ∂w/∂τ(x, 0) =\n\
v0 sin(πx): the deflection w(X, τ) (–, w = deflection/L; also in m) at x/L = X over a range of τ\n\
(–, also in s). Solved exactly from the eigen-decomposition of the 2N × 2N state matrix (no time\n\
stepping), so τ = 300 is as accurate as τ = 1. Near a collision of eigenvalues (the onset of\n\
divergence or flutter) the eigenvector basis is nearly defective; the command then fails with\n\
exit code 3 instead of printing inaccurate numbers. The paper's Figure 3: Γ_l = 4, ε_g = 0.5,\n\
X = 1/2, τ ∈ [290, 300] (the defaults).\n\n\
Any initial condition: --w0 and --v0 each take a number A (A sin(πx)), zero, sin:K (sin(Kπx)),\n\
mode:K (the beam eigenfunction X̃_K of the case's ends) or a CSV file of (x/L, value) rows from\n\
x = 0 to x = 1 (linear between samples; a header line is allowed). The shape is projected on\n\
the N_W beam modes and the relative L² projection error (what the truncation cannot represent)\n\
is reported. The whole pipe: --field writes w(x, τ) on --points x values; --animate writes an\n\
animated SVG (SMIL, no script) of the pipe hanging from its top over the τ range. --energy adds\n\
the kinetic T = ½ w̄'ᵀw̄', strain V_s = ½ Σ μ_i⁴ w̄_i², gravity V_g = ½ γ w̄ᵀ sym(B + G) w̄ energies,\n\
their sum E and the work W the flow has done on the pipe since τ = 0 (E(τ) = E(0) + W(τ); W = 0\n\
with no flow, where E is constant).";

/// w(X, τ) from w = 0, ∂w/∂τ = v0 sin(πx).
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("out", |a| a.help("Write τ, t, w as CSV to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help("Write the time trace (like the paper's Figure 3) to FILE.svg")))]
pub struct ResponseArgs {
    #[command(flatten)]
    velocity: GammaLArg,

    /// Dimensionless times τ (–): START:END:STEP (END included when on the grid), a single
    /// value, or a comma list; values >= 0, at most 100000
    #[arg(long, value_name = "A:B:STEP", default_value = "290:300:0.01",
          value_parser = non_negative_values, allow_hyphen_values = true)]
    tau: Values,

    /// Position X = x/L (–) in [0, 1] where w is evaluated
    #[arg(long, value_name = "X", default_value = "0.5", value_parser = unit_interval,
          allow_hyphen_values = true)]
    at: f64,

    /// Initial velocity ∂w/∂τ(x, 0) (–): a number v0 (v0 sin(πx)), zero, sin:K, mode:K or a CSV
    /// file of (x, value)
    #[arg(
        long,
        value_name = "V0|SHAPE|FILE",
        default_value = "1",
        allow_hyphen_values = true
    )]
    v0: String,

    /// Initial displacement w(x, 0) (–): a number A (A sin(πx)), zero, sin:K, mode:K or a CSV
    /// file of (x, value)
    #[arg(
        long,
        value_name = "SHAPE|FILE",
        default_value = "zero",
        allow_hyphen_values = true
    )]
    w0: String,

    /// Write w(x, τ) on --points x values and every τ as CSV (tau,t_s,x,w) to FILE
    #[arg(long, value_name = "FILE.csv")]
    field: Option<PathBuf>,

    /// Write an animated SVG of the deflected pipe over the τ range (at most 300 frames)
    #[arg(long, value_name = "FILE.svg")]
    animate: Option<PathBuf>,

    /// Number of points x/L in [0, 1] for --field and --animate, 2..=100000
    #[arg(long, value_name = "N", default_value = "51", value_parser = super::shapes::points)]
    points: usize,

    /// Add the kinetic, strain and gravity energies, their sum and the flow's work to the
    /// table, CSV and JSON
    #[arg(long)]
    energy: bool,

    #[command(flatten)]
    output: OutputArgs,

    #[command(flatten)]
    case: CaseArgs,
}

/// w(X, τ) on `taus` for `case`, from w = 0, ∂w/∂τ = v0 sin(πx).
pub fn trace(
    case: &Case,
    gamma_l: f64,
    v0: f64,
    at: f64,
    taus: &[f64],
) -> Result<Vec<f64>, CliError> {
    let r = pipedyn::response::free_response(case, gamma_l, v0).map_err(response_error)?;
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
    // Before any GITT computation: collocation is refused, never replaced.
    case.require_gitt("the time response")?;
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

/// An initial shape from the command line: a number A (A sin(πx)), a named
/// shape, or a CSV file of (x, value) rows.
fn initial_shape(
    flag: &'static str,
    field: &'static str,
    spec: &str,
) -> Result<InitialShape, CliError> {
    if spec.trim().parse::<f64>().is_ok() {
        let a = finite(spec).map_err(|e| CliError::Input(format!("{flag} = {spec}: {e}")))?;
        return Ok(InitialShape::Sine { k: 1, amplitude: a });
    }
    let named =
        spec.trim() == "zero" || (spec.contains(':') && !std::path::Path::new(spec).exists());
    if named {
        return InitialShape::from_name(field, spec).map_err(|e| CliError::Input(format!("--{e}")));
    }
    let text = std::fs::read_to_string(spec).map_err(|e| {
        CliError::Input(format!(
            "{flag} = '{spec}': cannot read the file ({e}); must be a number, zero, sin:K, \
mode:K or a CSV file of (x, value)"
        ))
    })?;
    let (mut x, mut v) = (Vec::new(), Vec::new());
    let mut header = false;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed = match cells.as_slice() {
            [a, b] => a.parse::<f64>().ok().zip(b.parse::<f64>().ok()),
            _ => None,
        };
        match parsed {
            Some((a, b)) => {
                x.push(a);
                v.push(b);
            }
            // One header line before the data.
            None if x.is_empty() && !header => header = true,
            None => {
                return Err(CliError::Input(format!(
                    "{flag}: {spec} line {}: expected two numbers 'x,value'",
                    i + 1
                )));
            }
        }
    }
    Samples::new(x, v)
        .map(InitialShape::Samples)
        .map_err(|e| CliError::Input(format!("{flag}: {spec}: {e}")))
}

/// At most `max` frames, evenly picked from `taus` (first and last kept).
fn frame_taus(taus: &[f64], max: usize) -> Vec<f64> {
    if taus.len() <= max {
        return taus.to_vec();
    }
    (0..max)
        .map(|k| taus[k * (taus.len() - 1) / (max - 1)])
        .collect()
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
        top: units.time_scale().map(|t| Secondary {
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
    let OutputFiles { csv: out, plot } = args
        .output
        .check(&[("--field", &args.field), ("--animate", &args.animate)])?;
    let field = check_out_file("--field", &args.field, None)?;
    let animate = check_out_file("--animate", &args.animate, Some("svg"))?;
    let w0 = initial_shape("--w0", "w0", &args.w0)?;
    let v0 = initial_shape("--v0", "v0", &args.v0)?;
    // Today's default: w = 0, ∂w/∂τ = v0 sin(πx), and its unchanged report.
    let legacy_v0 = match (&w0, &v0) {
        (InitialShape::Zero, InitialShape::Sine { k: 1, amplitude }) => Some(*amplitude),
        _ => None,
    };
    let case = &loaded.case;
    let taus = &args.tau.0;
    let units = Units::of(case);
    // L in m; None for a [dimensionless] case, whose w·L columns are then empty.
    let length = case.pipe().map(|p| p.length);
    check_precision(case, args.velocity.gamma_l, taus)?;
    let response =
        free_response_from(case, args.velocity.gamma_l, &w0, &v0).map_err(response_error)?;
    let w = response.trace(args.at, taus).map_err(|e| match e {
        // Overflow at a stable Γ_l is lost precision, not growth.
        ResponseError::Overflow { tau } if is_stable(case, args.velocity.gamma_l) => {
            CliError::Compute(format!(
                "--tau {} loses all precision: at a stable Γ_l the response cannot overflow, \
             but rounding in exp(iωτ) at τ this large does; use smaller τ",
                num(tau)
            ))
        }
        e => response_error(e),
    })?;
    let error = loaded
        .estimate
        .then(|| {
            pipedyn::estimate::trace_error(
                case,
                args.velocity.gamma_l,
                (&w0, &v0),
                args.at,
                taus,
                &w,
            )
        })
        .flatten();
    check_estimate(&loaded, "the response w(X, τ)", error, !w.is_empty());
    let energy: Option<Vec<Energy>> = if args.energy {
        Some(response.energies(taus).map_err(response_error)?)
    } else {
        None
    };
    let xs: Vec<f64> = (0..args.points)
        .map(|j| j as f64 / (args.points - 1) as f64)
        .collect();
    let initial_text = match legacy_v0 {
        Some(a) => format!("from w = 0, ∂w/∂τ = {a} sin(πx)"),
        None => format!("from w = {}, ∂w/∂τ = {}", w0.describe(), v0.describe()),
    };
    let (err_w0, err_v0) = response.projection_errors();
    let t_s: Vec<Option<f64>> = taus.iter().map(|t| units.seconds(*t)).collect();
    // Build every output before writing any, so a failure leaves no file.
    let csv = out.as_ref().map(|f| {
        let mut s = String::from("tau,t_s,w,w_m");
        if energy.is_some() {
            s.push_str(",kinetic,strain,gravity,total,flow_work");
        }
        s.push('\n');
        for (i, ((tau, t), wi)) in taus.iter().zip(&t_s).zip(&w).enumerate() {
            let _ = write!(s, "{tau},{},{wi},{}", csv_num(*t), csv_m(*wi, length));
            if let Some(e) = &energy {
                let e = &e[i];
                let _ = write!(
                    s,
                    ",{},{},{},{},{}",
                    e.kinetic, e.strain, e.gravity, e.total, e.flow_work
                );
            }
            s.push('\n');
        }
        (f, s)
    });
    let needs_profiles = field.is_some() || animate.is_some();
    let field_taus = if field.is_some() {
        taus.clone()
    } else {
        frame_taus(taus, 300)
    };
    let profiles: Vec<(f64, Vec<f64>)> = if needs_profiles {
        field_taus
            .iter()
            .map(|&tau| Ok((tau, response.profile(&xs, tau).map_err(response_error)?)))
            .collect::<Result<_, CliError>>()?
    } else {
        Vec::new()
    };
    let field_csv = field.as_ref().map(|f| {
        let mut s = String::from("tau,t_s,x,w\n");
        for (tau, ws) in &profiles {
            let t = csv_num(units.seconds(*tau));
            for (x, wj) in xs.iter().zip(ws) {
                let _ = writeln!(s, "{tau},{t},{x},{wj}");
            }
        }
        (f, s)
    });
    let mut anim_out = None;
    if let Some(f) = &animate {
        let frames: Vec<(f64, Vec<f64>)> = if field.is_some() {
            let keep = frame_taus(taus, 300);
            profiles
                .iter()
                .filter(|(t, _)| keep.contains(t))
                .cloned()
                .collect()
        } else {
            profiles.clone()
        };
        let title = format!(
            "w(x, τ) at Γ_l = {} ({})",
            args.velocity.gamma_l,
            super::sweep::case_label(case)
        );
        let subtitle = format!(
            "U_l = {} m/s; {initial_text}",
            fmt_opt(units.u_l(args.velocity.gamma_l), 4)
        );
        let svg = animated_svg(&Animation {
            title: &title,
            subtitle: &subtitle,
            x: &xs,
            frames: &frames,
            units,
            frame_seconds: 0.05,
        })
        .map_err(CliError::Compute)?;
        anim_out = Some((f, svg));
    }
    let mut svg_out = None;
    if let Some(f) = &plot {
        let series = vec![Series {
            name: String::new(),
            color: order_color(0),
            style: Style::Line,
            points: taus.iter().copied().zip(w.iter().copied()).collect(),
        }];
        let (what, caption) = match legacy_v0 {
            Some(a) => (
                format!("v0 = {a}"),
                "from w = 0, ∂w/∂τ = v0 sin(πx) at τ = 0".to_string(),
            ),
            None => (
                format!("w0 = {}, v0 = {}", w0.describe(), v0.describe()),
                format!("{initial_text} at τ = 0"),
            ),
        };
        let title = format!(
            "Free response w(X, τ) at X = {}, Γ_l = {}, {what} ({})",
            args.at,
            args.velocity.gamma_l,
            super::sweep::case_label(case)
        );
        let panel = trace_panel(caption, series, &units, length, args.at);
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
    if let Some((f, s)) = &field_csv {
        files.stage(&f.0, s.as_bytes())?;
    }
    if let Some((f, svg)) = &anim_out {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if args.case.json {
        let mut value = json!({
            "command": "response",
            "case": case_json(&loaded),
            "gamma_l": args.velocity.gamma_l,
            "u_l_m_per_s": units.u_l(args.velocity.gamma_l),
            "at": args.at,
            "v0": legacy_v0.map_or_else(|| json!(args.v0), |a| json!(a)),
            "tau": taus,
            "t_s": t_s,
            "w": w,
            "w_m": w.iter().map(|x| length.map(|l| x * l)).collect::<Vec<_>>(),
            "residual": response.residual(),
            "cancellation": response.cancellation(),
            "error_estimate": estimate_json(error),
            "estimate": ladder_json(&loaded, loaded.estimate.then(|| pipedyn::estimate::Ladder::of(case, case.orders())).as_ref()),
            "files": files_json(&[("csv", &out), ("plot", &plot)]),
        });
        // Keys of the newer options appear only when they are used, so the
        // default report stays as it was.
        let obj = value.as_object_mut().expect("a JSON object");
        if legacy_v0.is_none() {
            obj.insert(
                "initial".into(),
                json!({
                    "w0": args.w0, "w0_shape": w0.describe(), "w0_projection_error": err_w0,
                    "v0": args.v0, "v0_shape": v0.describe(), "v0_projection_error": err_v0,
                }),
            );
        }
        if let Some(e) = &energy {
            obj.insert("energy".into(), json!(e));
        }
        if field.is_some() || animate.is_some() {
            let files = obj["files"].as_object_mut().expect("a JSON object");
            files.insert("field".into(), json!(OutFile::shown(&field)));
            files.insert("animation".into(), json!(OutFile::shown(&animate)));
        }
        print_json(value);
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nw(X = {}, τ) at Γ_l = {} (U_l = {} m/s), {initial_text}; \
modal solve residual {:.1e}, cancellation factor {:.1e}\n",
        args.at,
        args.velocity.gamma_l,
        fmt_opt(units.u_l(args.velocity.gamma_l), 4),
        response.residual(),
        response.cancellation()
    );
    if legacy_v0.is_none() {
        outln!(
            "projection on the {} beam modes: relative L² error {err_w0:.1e} (w0), {err_v0:.1e} (v0)\n",
            response.order()
        );
    }
    if loaded.estimate {
        outln!(
            "estimated error of w (max over τ){} (docs/model.md §17)\n",
            pm(&loaded, error)
        );
    }
    let mut headers = vec!["τ (–)", "t (s)", "w (–)", "w·L (m)"];
    if energy.is_some() {
        headers.extend(["T (–)", "V_s (–)", "V_g (–)", "E (–)", "W flow (–)"]);
    }
    let mut t = Table::new(headers.as_slice());
    for (i, ((tau, ts), wi)) in taus.iter().zip(&t_s).zip(&w).enumerate() {
        let mut row = vec![
            format!("{tau}"),
            fmt_opt(*ts, 5),
            format!("{wi:.9e}"),
            length.map_or("–".into(), |l| format!("{:.6e}", wi * l)),
        ];
        if let Some(e) = &energy {
            let e = &e[i];
            for v in [e.kinetic, e.strain, e.gravity, e.total, e.flow_work] {
                row.push(format!("{v:.9e}"));
            }
        }
        t.row(row);
    }
    out!("{}", t.render());
    report_written(&[
        ("CSV", &out),
        ("figure", &plot),
        ("field CSV", &field),
        ("animation", &animate),
    ]);
    Ok(EXIT_OK)
}
