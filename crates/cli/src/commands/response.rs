//! `pipedyn response`: free vibration w(x, τ), solved exactly.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::response::{InitialShape, ResponseOptions, ResponseReport, response};
use pipedyn::run::Monitor;
use serde_json::json;

use crate::animate::{Animation, animated_svg};
use crate::common::parse::point_count;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, OutFile, Table, Values, case_header, check_out_file, command_json,
    csv_num, fmt_opt, non_negative_values, pm, print_json, unit_interval, warn_all,
};
use crate::common::{GammaLArg, OutputArgs, OutputFiles, files_json, report_written};
use crate::outputs::Outputs;
use crate::plot::{Panel, Secondary, Series, Style, figure, order_color};
use crate::progress::Watch;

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
    /// file of (x, value), a regular file of at most 16 MiB
    #[arg(
        long,
        value_name = "V0|SHAPE|FILE",
        default_value = "1",
        allow_hyphen_values = true
    )]
    v0: String,

    /// Initial displacement w(x, 0) (–): a number A (A sin(πx)), zero, sin:K, mode:K or a CSV
    /// file of (x, value), a regular file of at most 16 MiB
    #[arg(
        long,
        value_name = "SHAPE|FILE",
        default_value = "zero",
        allow_hyphen_values = true
    )]
    w0: String,

    /// Write w(x, τ) on --points x values and every τ as CSV (tau,t_s,x,w) to FILE; the
    /// field (16 B per value) and the frames must fit the memory limit of 2 GiB, checked
    /// before the work
    #[arg(long, value_name = "FILE.csv")]
    field: Option<PathBuf>,

    /// Write an animated SVG of the deflected pipe over the τ range (at most 300 frames)
    #[arg(long, value_name = "FILE.svg")]
    animate: Option<PathBuf>,

    /// Number of points x/L in [0, 1] for --field and --animate, 2..=100000
    #[arg(long, value_name = "N", default_value = "51", value_parser = point_count)]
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

/// A time-trace panel: w(`at`, τ) against τ, with t in s on top where
/// `time_scale` (s per unit τ) is known and w·L in mm on the right where
/// the pipe's `length` (m) is.
pub fn trace_panel(
    caption: String,
    series: Vec<Series>,
    time_scale: Option<f64>,
    length: Option<f64>,
    at: f64,
) -> Panel {
    Panel {
        caption,
        x_label: "τ, dimensionless time (–)".into(),
        y_label: format!("w({at}, τ) (–)"),
        series,
        top: time_scale.map(|t| Secondary {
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

/// A number as a CSV field: as before for a case with a pipe, empty
/// without.
fn csv_m(w_m: Option<f64>) -> String {
    w_m.map_or(String::new(), |v| format!("{v}"))
}

/// The initial condition as the text and the animation say it.
fn initial_text(r: &ResponseReport) -> String {
    match (r.paper_v0(), &r.initial) {
        (Some(a), _) => format!("from w = 0, ∂w/∂τ = {a} sin(πx)"),
        (None, Some(i)) => format!("from w = {}, ∂w/∂τ = {}", i.w0_shape, i.v0_shape),
        (None, None) => String::new(),
    }
}

/// The CSV of `--out`: τ, t, w, w·L and the energies.
fn trace_csv(r: &ResponseReport) -> String {
    let mut s = String::from("tau,t_s,w,w_m");
    if r.energy.is_some() {
        s.push_str(",kinetic,strain,gravity,total,flow_work");
    }
    s.push('\n');
    for (i, ((tau, t), wi)) in r.tau.iter().zip(&r.t_s).zip(&r.w).enumerate() {
        let _ = write!(s, "{tau},{},{wi},{}", csv_num(*t), csv_m(r.w_m[i]));
        if let Some(e) = &r.energy {
            let e = &e[i];
            let _ = write!(
                s,
                ",{},{},{},{},{}",
                e.kinetic, e.strain, e.gravity, e.total, e.flow_work
            );
        }
        s.push('\n');
    }
    s
}

/// The CSV of `--field`: τ, t, x, w at every τ and x, written row by row
/// (up to 1e8 rows: never one string).
fn write_field_csv(
    field: &pipedyn::response::Field,
    w: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    w.write_all(b"tau,t_s,x,w\n")?;
    for p in &field.profiles {
        let t = csv_num(p.t_s);
        for (x, wj) in field.x.iter().zip(&p.w) {
            writeln!(w, "{},{t},{x},{wj}", p.tau)?;
        }
    }
    Ok(())
}

/// The figure of `--plot`: the time trace.
fn trace_figure(r: &ResponseReport, case_label: &str) -> Result<String, CliError> {
    let series = vec![Series {
        name: String::new(),
        color: order_color(0),
        style: Style::Line,
        points: r.tau.iter().copied().zip(r.w.iter().copied()).collect(),
    }];
    let (what, caption) = match (r.paper_v0(), &r.initial) {
        (Some(a), _) => (
            format!("v0 = {a}"),
            "from w = 0, ∂w/∂τ = v0 sin(πx) at τ = 0".to_string(),
        ),
        (None, i) => (
            i.as_ref().map_or(String::new(), |i| {
                format!("w0 = {}, v0 = {}", i.w0_shape, i.v0_shape)
            }),
            format!("{} at τ = 0", initial_text(r)),
        ),
    };
    let title = format!(
        "Free response w(X, τ) at X = {}, Γ_l = {}, {what} ({case_label})",
        r.at, r.gamma_l,
    );
    let panel = trace_panel(caption, series, r.time_scale_s, r.case.length_m, r.at);
    figure(&title, &[panel], 1000, 520).map_err(CliError::Compute)
}

/// Runs the subcommand: `pipedyn::response::response`, rendered.
pub fn run(args: &ResponseArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    // An initial condition read from a file is an input no output may replace.
    let w0 = InitialShape::parse("--w0", &args.w0)?;
    let v0 = InitialShape::parse("--v0", &args.v0)?;
    for (flag, shape, text) in [("--w0", &w0, &args.w0), ("--v0", &v0, &args.v0)] {
        if matches!(shape, InitialShape::Samples(_)) {
            crate::outputs::input_file(flag, std::path::Path::new(text));
        }
    }
    let OutputFiles { csv: out, plot } = args
        .output
        .check(&[("--field", &args.field), ("--animate", &args.animate)])?;
    let field = check_out_file("--field", &args.field, None)?;
    let animate = check_out_file("--animate", &args.animate, Some("svg"))?;
    // Before reading any file or doing any work (the facade checks it too).
    pipedyn::response::check_memory(
        args.tau.0.len(),
        args.points,
        field.is_some(),
        animate.is_some(),
        ["--tau", "--points"],
    )?;
    let options = ResponseOptions {
        gamma_l: Some(args.velocity.gamma_l),
        tau: args.tau.0.clone(),
        at: Some(args.at),
        w0,
        v0,
        w0_text: Some(args.w0.clone()),
        v0_text: Some(args.v0.clone()),
        points: Some(args.points),
        field: field.is_some(),
        frames: animate.is_some(),
        energy: args.energy,
    };
    let watch = Watch::new("response", args.case.json);
    let report = response(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    warn_all(&report.warnings);
    let r = &report;
    let case_label = super::sweep::case_label(&loaded.case);
    // Build every output before writing any, so a failure leaves no file.
    let csv = out.as_ref().map(|f| (f, trace_csv(r)));
    // The field is written straight to its temporary file below.
    let field_out = field.as_ref().zip(r.field.as_ref());
    let mut anim_out = None;
    if let (Some(f), Some(frames)) = (&animate, &r.frames) {
        let title = format!("w(x, τ) at Γ_l = {} ({case_label})", r.gamma_l);
        let subtitle = format!(
            "U_l = {} m/s; {}",
            fmt_opt(r.u_l_m_per_s, 4),
            initial_text(r)
        );
        let svg = animated_svg(&Animation {
            title: &title,
            subtitle: &subtitle,
            x: &frames.x,
            frames: &frames.profiles,
            frame_seconds: 0.05,
        })
        .map_err(CliError::Compute)?;
        anim_out = Some((f, svg));
    }
    let svg_out = match &plot {
        Some(f) => Some((f, trace_figure(r, &case_label)?)),
        None => None,
    };
    let mut files = Outputs::new();
    if let Some((f, s)) = &csv {
        files.stage(&f.0, s.as_bytes())?;
    }
    if let Some((f, svg)) = &svg_out {
        files.stage(&f.0, svg.as_bytes())?;
    }
    if let Some((f, data)) = field_out {
        files.stage_with(&f.0, |w| write_field_csv(data, w))?;
    }
    if let Some((f, svg)) = &anim_out {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if args.case.json {
        let mut value = command_json("response", r);
        if let Some(obj) = value.as_object_mut() {
            let mut written = files_json(&[("csv", &out), ("plot", &plot)]);
            // Keys of the newer options appear only when they are used, so
            // the default report stays as it was.
            if (field.is_some() || animate.is_some())
                && let Some(files) = written.as_object_mut()
            {
                files.insert("field".into(), json!(OutFile::shown(&field)));
                files.insert("animation".into(), json!(OutFile::shown(&animate)));
            }
            obj.insert("files".into(), written);
        }
        print_json(value);
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nw(X = {}, τ) at Γ_l = {} (U_l = {} m/s), {}; \
modal solve residual {:.1e}, cancellation factor {:.1e}\n",
        r.at,
        r.gamma_l,
        fmt_opt(r.u_l_m_per_s, 4),
        initial_text(r),
        r.residual,
        r.cancellation
    );
    if let Some(i) = &r.initial {
        outln!(
            "projection on the {} beam modes: relative L² error {:.1e} (w0), {:.1e} (v0)\n",
            r.n_w,
            i.w0_projection_error,
            i.v0_projection_error
        );
    }
    if loaded.estimate {
        outln!(
            "estimated error of w (max over τ){} (docs/model.md §17)\n",
            pm(&loaded, r.error_estimate)
        );
    }
    let mut headers = vec!["τ (–)", "t (s)", "w (–)", "w·L (m)"];
    if r.energy.is_some() {
        headers.extend(["T (–)", "V_s (–)", "V_g (–)", "E (–)", "W flow (–)"]);
    }
    let mut t = Table::new(headers.as_slice());
    for (i, ((tau, ts), wi)) in r.tau.iter().zip(&r.t_s).zip(&r.w).enumerate() {
        let mut row = vec![
            format!("{tau}"),
            fmt_opt(*ts, 5),
            format!("{wi:.9e}"),
            r.w_m[i].map_or("–".into(), |v| format!("{v:.6e}")),
        ];
        if let Some(e) = &r.energy {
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
