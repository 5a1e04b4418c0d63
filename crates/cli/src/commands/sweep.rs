//! `pipedyn sweep`: the lowest orders along a range of Γ_l, as a table, CSV
//! and figures (the paper's Figures 5–14, and an Argand diagram).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::Case;
use pipedyn::accuracy::Discretization;
use pipedyn::stability::{
    ComplexFrequency, OrderFrequency, RootKind, StabilityAnalyzer, label_spectra, spectra,
};
use pipedyn::transform::SystemFamily;
use serde_json::json;

use super::events::{event_estimates, event_json, find_events};
use super::frequencies::{omega_json, order_json};
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, Values, case_header, case_json, check_out_file,
    check_worst_of, csv_field, csv_num, estimate_json, fmt, fmt_opt, gamma_values, ladder_json,
    order_count, pm, print_json, warn,
};
use crate::common::{OutputArgs, OutputFiles, discretization_label, files_json, report_written};
use crate::outputs::Outputs;
use crate::progress::{Progress, announce, estimate, progress, threads, timed};
use pipedyn::estimate::ErrorEstimate;

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Re ω and Im ω (–) of the lowest orders (docs/model.md §8) at each Γ_l of a range,\n\
computed in parallel; Re ω also in Hz, Im ω in 1/s, Γ_l also as U_l in m/s. A point whose solve\n\
fails is reported (error column / field) and does not stop the others. The stability events in\n\
the range are listed and drawn as dashed lines. Figures are SVG (no bitmap backend in this build).";

/// Re ω and Im ω of the lowest orders along Γ_l.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("out", |a| a.help("Write the sweep as CSV to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help(
    "Write the figure (a) Re ω, (b) Im ω against Γ_l, with event markers, to FILE.svg")))]
pub struct SweepArgs {
    /// Range of Γ_l (–): START:END:STEP (END included when on the grid), a single value, or a
    /// comma list; values in [0, 1e6], at most 100000 points
    #[arg(long = "gamma-l", value_name = "A:B:STEP", default_value = "0:15:0.05",
          value_parser = gamma_values, allow_hyphen_values = true)]
    gamma_l: Values,

    /// Number of lowest orders reported [default: solver.orders, 4]
    #[arg(long, value_name = "K", value_parser = order_count,
          allow_hyphen_values = true)]
    orders: Option<usize>,

    #[command(flatten)]
    output: OutputArgs,

    /// Write the Argand diagram (Im ω against Re ω along the sweep) to FILE.svg
    #[arg(long, value_name = "FILE.svg")]
    argand: Option<PathBuf>,

    /// Do not search for stability events (no markers, no "events" list)
    #[arg(long)]
    no_events: bool,

    #[command(flatten)]
    case: CaseArgs,
}

/// The lowest orders at each Γ_l of a grid (per-point errors kept), with
/// the branch (mode) of each root.
pub struct SweepData {
    /// Γ_l of each point.
    pub gamma: Vec<f64>,
    /// Orders 1..=k at each point, or the error message.
    pub points: Vec<Result<Vec<OrderFrequency>, String>>,
    /// The 1-based mode (branch, followed from the first point) of each
    /// listed order's root at each point; `None` where not labelled.
    pub branch: Vec<Vec<Option<usize>>>,
    /// Modes 1..=k at each point: the representative root and its kind
    /// ([`pipedyn::stability::LabelledSpectrum::mode_root`]); `None` where not labelled.
    pub modes: Vec<Vec<Option<(ComplexFrequency, RootKind)>>>,
    /// Number of orders.
    pub k: usize,
    /// The error estimate of each listed order at each point (empty rows
    /// with `--no-estimate`; `None` where it could not be made).
    pub errors: Vec<Vec<Option<ErrorEstimate>>>,
}

impl SweepData {
    /// Number of failed points.
    pub fn failures(&self) -> usize {
        self.points.iter().filter(|p| p.is_err()).count()
    }

    /// The estimate of order `i` (0-based) at point `p`.
    pub fn error(&self, p: usize, i: usize) -> Option<ErrorEstimate> {
        self.errors.get(p).and_then(|r| r.get(i)).copied().flatten()
    }
}

/// Points per call of [`spectra`]: the progress bar moves between calls,
/// and each call still has enough points to keep every worker busy.
const CHUNK: usize = 64;

/// Evaluates every root on `grid` with the library's parallel [`spectra`]
/// (ticking `bar` after each chunk of points), the lowest `k` orders from
/// them, then follows the branches through the points in grid order
/// ([`label_spectra`]).
pub fn compute(model: &dyn SystemFamily, grid: &[f64], k: usize, bar: &Progress) -> SweepData {
    let mut all = Vec::with_capacity(grid.len());
    for part in grid.chunks(CHUNK) {
        all.extend(spectra(model, part));
        bar.inc(part.len() as u64);
    }
    let points: Vec<Result<Vec<OrderFrequency>, String>> = all
        .iter()
        .map(|p| match p {
            Ok(p) => Ok(p.orders.iter().take(k).copied().collect()),
            Err(e) => Err(e.to_string()),
        })
        .collect();
    let labels = label_spectra(model, &all);
    let mut branch = Vec::with_capacity(grid.len());
    let mut modes = Vec::with_capacity(grid.len());
    for ((p, l), s) in points.iter().zip(&labels).zip(&all) {
        match (p, l, s) {
            (Ok(o), Some(l), Ok(s)) => {
                branch.push(o.iter().map(|x| l.mode_of(x.omega)).collect());
                modes.push((1..=k).map(|m| l.mode_root(m, &s.tol)).collect());
            }
            _ => {
                branch.push(vec![None; k]);
                modes.push(vec![None; k]);
            }
        }
    }
    SweepData {
        gamma: grid.to_vec(),
        points,
        branch,
        modes,
        k,
        errors: Vec::new(),
    }
}

/// `r1 = 0.5, r2 = 0.5`-style description of the end conditions.
pub fn ends_label(case: &Case) -> String {
    let short = |d: String, which: &str| -> String {
        match d.split_once("(r = ") {
            Some((_, rest)) => {
                let r = rest.split([',', ')']).next().unwrap_or(rest).trim();
                format!("{which} = {r}")
            }
            None => format!("{which}: {d}"),
        }
    };
    format!(
        "{}, {}",
        short(case.top().describe(), "r1"),
        short(case.bottom().describe(), "r2")
    )
}

/// `ε_g = 0.5, r1 = 0.5, r2 = 0.5, N_W = 10` (the discretization by
/// [`discretization_label`]).
pub fn case_label(case: &Case) -> String {
    let eps = case
        .state()
        .eps_g()
        .map_or(String::new(), |e| format!("ε_g = {e}, "));
    format!("{eps}{}, {}", ends_label(case), discretization_label(case))
}

pub use crate::plot::spectra::{Curves, argand_figure, frequency_figure, order_name};

/// The sweep as CSV.
pub fn to_csv(data: &SweepData, units: &Units) -> String {
    let mut s = String::from("gamma_l,u_l_m_per_s,pattern");
    for k in 1..=data.k {
        let _ = write!(
            s,
            ",slot_{k},branch_{k},re_{k},im_{k},re_hz_{k},im_per_s_{k},error_estimate_{k}"
        );
    }
    s.push_str(",error\n");
    for (row, ((g, p), b)) in data
        .gamma
        .iter()
        .zip(&data.points)
        .zip(&data.branch)
        .enumerate()
    {
        let _ = write!(s, "{g},{}", csv_num(units.u_l(*g)));
        match p {
            Ok(o) => {
                let pattern: String = o.iter().map(|x| x.slot.code()).collect();
                let _ = write!(s, ",{pattern}");
                for k in 0..data.k {
                    match o.get(k) {
                        Some(x) => {
                            let w = x.omega;
                            let _ = write!(
                                s,
                                ",{},{},{},{},{},{},{}",
                                x.slot.code(),
                                b.get(k)
                                    .copied()
                                    .flatten()
                                    .map_or(String::new(), |m| m.to_string()),
                                w.re,
                                w.im,
                                csv_num(units.hz(w.re)),
                                csv_num(units.per_s(w.im)),
                                csv_num(data.error(row, k).map(|e| e.error))
                            );
                        }
                        None => s.push_str(",,,,,,,"),
                    }
                }
                s.push_str(",\n");
            }
            Err(e) => {
                s.push(',');
                s.push_str(&",,,,,,,".repeat(data.k));
                let _ = writeln!(s, ",{}", csv_field(e));
            }
        }
    }
    s
}

/// Runs the subcommand.
pub fn run(args: &SweepArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let OutputFiles { csv: out, plot } = args.output.check(&[("--argand", &args.argand)])?;
    let argand = check_out_file("--argand", &args.argand, Some("svg"))?;
    let case = &loaded.case;
    let k = args.orders.unwrap_or(case.orders());
    if k > case.n_w() {
        return Err(CliError::Input(format!(
            "--orders = {k} is out of range: must be an integer in [1, {}] (solver.modes)",
            case.n_w()
        )));
    }
    let model = Discretization::of(case)?;
    let units = Units::of(case);
    let grid = &args.gamma_l.0;
    // One point, timed, gives the estimate of the whole run.
    let g0 = grid.first().copied().unwrap_or(0.0);
    let (_, per_point) = timed(|| StabilityAnalyzer::new(&model).orders(g0));
    let threads = threads();
    announce(
        estimate(grid.len() as f64, per_point, threads),
        &format!(
            "{} points × {:.2} s on {threads} threads",
            grid.len(),
            per_point.as_secs_f64()
        ),
        args.case.json,
    );
    let bar = progress(grid.len(), args.case.json, "sweep points");
    let mut data = compute(&model, grid, k, &bar);
    bar.finish_and_clear();
    let ladder = if loaded.estimate {
        let primary: Vec<Option<&[OrderFrequency]>> =
            data.points.iter().map(|p| p.as_deref().ok()).collect();
        let (ladder, errors) = pipedyn::estimate::sweep_errors(case, grid, &primary, k)?;
        data.errors = errors;
        Some(ladder)
    } else {
        None
    };
    // (point, order) of every estimate; a label only for the one warned of.
    let items: Vec<(usize, usize)> = (0..grid.len())
        .flat_map(|p| {
            let n = data.points[p].as_ref().map_or(0, |o| o.len());
            (0..n).map(move |i| (p, i))
        })
        .collect();
    let estimates: Vec<_> = items.iter().map(|&(p, i)| data.error(p, i)).collect();
    check_worst_of(&loaded, &estimates, |k| {
        let (p, i) = items[k];
        format!("ω of order {} at Γ_l = {}", i + 1, data.gamma[p])
    });
    let hi = grid.iter().copied().fold(0.0_f64, f64::max);
    let lo = grid.iter().copied().fold(f64::INFINITY, f64::min);
    // The coarse step grows for very long ranges (at most 2e5 samples).
    let search = ((hi / 2e5).max(0.05), 2e-5);
    let events: Vec<_> = if args.no_events {
        Vec::new()
    } else {
        find_events(&model, hi, k, search.0, search.1)?
            .0
            .into_iter()
            .filter(|e| e.change.gamma_l >= lo)
            .collect()
    };
    let (_, event_errors, _) = if args.no_events {
        (None, Vec::new(), Vec::new())
    } else {
        event_estimates(&loaded, hi, k, search, &events, &[])?
    };
    let event_error = |i: usize| event_errors.get(i).copied().flatten();
    if data.failures() > 0 {
        warn(&format!(
            "{} of {} points failed (marked in the output)",
            data.failures(),
            grid.len()
        ));
    }
    let title = format!(
        "First {k} complex frequencies against Γ_l ({})",
        case_label(case)
    );
    let figure_svg = plot
        .as_ref()
        .map(|_| frequency_figure(&title, &data, &events, &units, Curves::Modes))
        .transpose()?;
    let argand_svg = argand
        .as_ref()
        .map(|_| {
            argand_figure(
                &format!("Argand diagram ({})", case_label(case)),
                &data,
                &units,
            )
        })
        .transpose()?;
    let mut files = Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(&data, &units).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &figure_svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&argand, &argand_svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if args.case.json {
        let points: Vec<_> = data
            .gamma
            .iter()
            .zip(&data.points)
            .zip(data.branch.iter().zip(&data.modes))
            .enumerate()
            .map(|(row, ((g, p), (b, modes)))| match p {
                Ok(o) => json!({
                    "gamma_l": g,
                    "u_l_m_per_s": units.u_l(*g),
                    "pattern": o.iter().map(|x| x.slot.code()).collect::<String>(),
                    "orders": o.iter().enumerate().map(|(i, x)| {
                        let mut j = order_json(i, x, &units);
                        j["branch"] = json!(b.get(i).copied().flatten());
                        j["error_estimate"] = estimate_json(data.error(row, i));
                        j
                    }).collect::<Vec<_>>(),
                    "modes": modes.iter().enumerate().map(|(m, r)| match r {
                        Some((w, kind)) => {
                            let mut j = omega_json(w, &units);
                            j["mode"] = json!(m + 1);
                            j["kind"] = json!(kind);
                            j
                        }
                        None => json!({"mode": m + 1, "re": null, "im": null, "kind": null}),
                    }).collect::<Vec<_>>(),
                    "error": null,
                }),
                Err(e) => json!({
                    "gamma_l": g,
                    "u_l_m_per_s": units.u_l(*g),
                    "pattern": null,
                    "orders": [],
                    "modes": [],
                    "error": e,
                }),
            })
            .collect();
        print_json(json!({
            "command": "sweep",
            "case": case_json(&loaded),
            "orders": k,
            "gamma_l": data.gamma,
            "points": points,
            "failed": data.failures(),
            "events": events.iter().enumerate().map(|(i, e)| {
                let mut j = event_json(e, &units);
                j["error_estimate"] = estimate_json(event_error(i));
                j
            }).collect::<Vec<_>>(),
            "estimate": ladder_json(&loaded, ladder.as_ref()),
            "files": files_json(&[("csv", &out), ("plot", &plot), ("argand", &argand)]),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!();
    let mut headers = vec!["Γ_l (–)".to_string(), "U_l (m/s)".into(), "pattern".into()];
    for i in 1..=k {
        headers.push(format!("Re ω{i} (–)"));
        headers.push(format!("Im ω{i} (–)"));
    }
    if ladder.is_some() {
        headers.push("± max |Δω| (–)".into());
    }
    let mut t = Table::new(&headers).left(2);
    for (row_index, (g, p)) in data.gamma.iter().zip(&data.points).enumerate() {
        let mut row = vec![fmt(*g, 4), fmt_opt(units.u_l(*g), 4)];
        match p {
            Ok(o) => {
                row.push(o.iter().map(|x| x.slot.code()).collect());
                for x in o {
                    let w = x.omega;
                    row.push(fmt(w.re, 4));
                    row.push(fmt(w.im, 4));
                }
                if ladder.is_some() {
                    // The worst order's estimate; "?" if one could not be made.
                    let errs: Vec<_> = (0..o.len()).map(|i| data.error(row_index, i)).collect();
                    row.push(if errs.iter().any(Option::is_none) {
                        "?".into()
                    } else {
                        let worst = errs.iter().flatten().map(|e| e.error).fold(0.0, f64::max);
                        format!("{worst:.1e}")
                    });
                }
            }
            Err(e) => row.push(format!("failed: {e}")),
        }
        t.row(row);
    }
    out!("{}", t.render());
    if !args.no_events {
        outln!("\nEvents in the range:");
        if events.is_empty() {
            outln!("  none");
        }
        for (i, e) in events.iter().enumerate() {
            let labels: Vec<&str> = e.labels.iter().map(|l| l.name()).collect();
            outln!(
                "  Γ_l = {:.4}{}  {} → {}  {}",
                e.change.gamma_l,
                pm(&loaded, event_error(i)),
                e.change.from,
                e.change.to,
                labels.join(", ")
            );
        }
    }
    if let Some(l) = &ladder {
        outln!(
            "\nErrors estimated from {} (docs/model.md §17).",
            l.describe()
        );
    }
    report_written(&[
        ("CSV", &out),
        ("figure", &plot),
        ("Argand diagram", &argand),
    ]);
    Ok(EXIT_OK)
}

#[cfg(test)]
mod tests {
    use super::*;
    use pipedyn::stability::{ComplexFrequency, Slot};

    fn data() -> SweepData {
        let s = |re| OrderFrequency {
            slot: Slot::Stable,
            omega: ComplexFrequency::new(re, 0.25),
        };
        SweepData {
            gamma: vec![0.0, 1.0],
            points: vec![Ok(vec![s(1.0), s(2.0)]), Err("did not converge".into())],
            branch: vec![vec![Some(1), Some(2)], vec![None, None]],
            modes: vec![
                vec![
                    Some((ComplexFrequency::new(1.0, 0.25), RootKind::Stable)),
                    Some((ComplexFrequency::new(2.0, 0.25), RootKind::Stable)),
                ],
                vec![None, None],
            ],
            k: 2,
            errors: vec![
                vec![
                    Some(ErrorEstimate {
                        error: 1e-6,
                        converging: true,
                    }),
                    None,
                ],
                Vec::new(),
            ],
        }
    }

    #[test]
    fn failed_points_are_rows_marked_with_their_error() {
        // The paper's pipe: U_l(Γ_l) by the flow crate's conversion.
        let case = Case::default_case();
        let units = Units::of(&case);
        let u1 = units.u_l(1.0).expect("a pipe case has U_l");
        let d = data();
        assert_eq!(d.failures(), 1);
        let csv = to_csv(&d, &units);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 3);
        let cols = lines[0].split(',').count();
        assert!(lines.iter().all(|l| l.split(',').count() == cols), "{csv}");
        // slot, branch, Re ω, Im ω (as computed: damping is kept).
        assert!(lines[1].starts_with("0,0,SS,S,1,1,0.25,"), "{csv}");
        // Each order's estimate, empty where none could be made.
        let first: Vec<&str> = lines[1].split(',').collect();
        assert_eq!((first[9], first[16]), ("0.000001", ""), "{csv}");
        assert!(
            lines[2].starts_with(&format!("1,{u1},,")) && lines[2].ends_with(",did not converge")
        );
        // The figure leaves a gap at the failed point.
        let svg = frequency_figure("t", &d, &[], &units, Curves::Modes).unwrap();
        assert!(svg.starts_with("<svg"));
    }

    #[test]
    fn orders_are_named_in_english_ordinals() {
        let names: Vec<String> = [0, 1, 2, 3, 10, 11, 12, 20, 21, 101, 111]
            .into_iter()
            .map(order_name)
            .collect();
        assert_eq!(
            names,
            [
                "1st order",
                "2nd order",
                "3rd order",
                "4th order",
                "11th order",
                "12th order",
                "13th order",
                "21st order",
                "22nd order",
                "102nd order",
                "112th order"
            ]
        );
    }

    #[test]
    fn ends_are_labelled_by_their_factors() {
        let case = Case::default_case();
        assert_eq!(ends_label(&case), "r1 = 0.5, r2 = 0.5");
        let c = case.with_override("boundary.top.model", "clamped").unwrap();
        assert_eq!(ends_label(&c), "r1: clamped, r2 = 0.5");
    }
}
