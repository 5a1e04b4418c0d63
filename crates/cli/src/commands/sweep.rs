//! `pipedyn sweep`: the lowest orders along a range of Γ_l, as a table, CSV
//! and figures (the paper's Figures 5–14, and an Argand diagram).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::Case;
use pipedyn::options::orders_within_modes;
use pipedyn::paper::StabilityEvent;
use pipedyn::run::Monitor;
use pipedyn::sweep::{SweepOptions, SweepPoint, points, sweep};

use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, Values, case_header, check_out_file, command_json,
    csv_field, csv_num, fmt, fmt_opt, gamma_values, order_count, pm, print_json_streaming,
    warn_all,
};
use crate::common::{OutputArgs, OutputFiles, discretization_label, files_json, report_written};
use crate::outputs::Outputs;
use crate::progress::Watch;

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
    /// comma list; values in [0, 1e6], at most 100000 points; points × (orders × 640 B + roots
    /// × 128 B) must fit the memory limit of 2 GiB, checked before the work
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

pub use pipedyn::sweep::SweepData;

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

/// The sweep as CSV ([`points_csv`] of the points of `data` under `units`).
pub fn to_csv(data: &SweepData, units: &Units) -> String {
    points_csv(&points(data, units), data.k)
}

/// The points of a sweep of `k` orders as CSV: one row per point, a failed
/// point's orders empty and its message in the last column.
pub fn points_csv(points: &[SweepPoint], k: usize) -> String {
    let mut s = String::from("gamma_l,u_l_m_per_s,pattern");
    for k in 1..=k {
        let _ = write!(
            s,
            ",slot_{k},branch_{k},re_{k},im_{k},re_hz_{k},im_per_s_{k},error_estimate_{k}"
        );
    }
    s.push_str(",error\n");
    for p in points {
        let _ = write!(s, "{},{}", p.gamma_l, csv_num(p.u_l_m_per_s));
        match &p.error {
            None => {
                let _ = write!(s, ",{}", p.pattern.as_deref().unwrap_or(""));
                for j in 0..k {
                    match p.orders.get(j) {
                        Some(x) => {
                            let w = &x.omega;
                            let _ = write!(
                                s,
                                ",{},{},{},{},{},{},{}",
                                w.slot,
                                x.branch.map_or(String::new(), |m| m.to_string()),
                                w.re,
                                w.im,
                                csv_num(w.re_hz),
                                csv_num(w.im_per_s),
                                csv_num(x.error_estimate.map(|e| e.error))
                            );
                        }
                        None => s.push_str(",,,,,,,"),
                    }
                }
                s.push_str(",\n");
            }
            Some(e) => {
                s.push(',');
                s.push_str(&",,,,,,,".repeat(k));
                let _ = writeln!(s, ",{}", csv_field(e));
            }
        }
    }
    s
}

/// Runs the subcommand: `pipedyn::sweep::sweep`, rendered.
pub fn run(args: &SweepArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let OutputFiles { csv: out, plot } = args.output.check(&[("--argand", &args.argand)])?;
    let argand = check_out_file("--argand", &args.argand, Some("svg"))?;
    let case = &loaded.case;
    let k = args.orders.unwrap_or(case.orders());
    // The facade checks this too, naming its option; here the flag.
    orders_within_modes("--orders", k, case.n_w())?;
    // Before the work, naming the flags (the facade checks it too).
    pipedyn::sweep::check_memory(
        args.gamma_l.0.len(),
        k,
        pipedyn::sweep::roots_per_point(case),
        ["--gamma-l", "--orders"],
    )?;
    let options = SweepOptions {
        gamma_l: args.gamma_l.0.clone(),
        orders: Some(k),
        events: !args.no_events,
    };
    let json = args.case.json;
    let watch = Watch::new("sweep", json);
    let result = sweep(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let mut report = result?;
    warn_all(&report.warnings);
    let units = Units::of(case);
    let events: Vec<StabilityEvent> = report.events.iter().map(|e| e.event.clone()).collect();
    let title = format!(
        "First {k} complex frequencies against Γ_l ({})",
        case_label(case)
    );
    let figure_svg = plot
        .as_ref()
        .map(|_| frequency_figure(&title, &report.data, &events, &units, Curves::Modes))
        .transpose()?;
    let argand_svg = argand
        .as_ref()
        .map(|_| {
            argand_figure(
                &format!("Argand diagram ({})", case_label(case)),
                &report.data,
                &units,
            )
        })
        .transpose()?;
    let mut files = Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, points_csv(&report.points, report.orders).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &figure_svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&argand, &argand_svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if json {
        // The points are written one at a time, never as one JSON value.
        let points = std::mem::take(&mut report.points);
        let mut j = command_json("sweep", &report);
        j["files"] = files_json(&[("csv", &out), ("plot", &plot), ("argand", &argand)]);
        print_json_streaming(j, "points", &points);
        return Ok(EXIT_OK);
    }
    let r = &report;
    out!("{}", case_header(&loaded));
    outln!();
    let mut headers = vec!["Γ_l (–)".to_string(), "U_l (m/s)".into(), "pattern".into()];
    for i in 1..=k {
        headers.push(format!("Re ω{i} (–)"));
        headers.push(format!("Im ω{i} (–)"));
    }
    if r.estimate.is_some() {
        headers.push("± max |Δω| (–)".into());
    }
    let mut t = Table::new(&headers).left(2);
    for p in &r.points {
        let mut row = vec![fmt(p.gamma_l, 4), fmt_opt(p.u_l_m_per_s, 4)];
        match &p.error {
            None => {
                row.push(p.pattern.clone().unwrap_or_default());
                for x in &p.orders {
                    row.push(fmt(x.omega.re, 4));
                    row.push(fmt(x.omega.im, 4));
                }
                if r.estimate.is_some() {
                    // The worst order's estimate; "?" if one could not be made.
                    let errs: Vec<_> = p.orders.iter().map(|x| x.error_estimate).collect();
                    row.push(if errs.iter().any(Option::is_none) {
                        "?".into()
                    } else {
                        let worst = errs.iter().flatten().map(|e| e.error).fold(0.0, f64::max);
                        format!("{worst:.1e}")
                    });
                }
            }
            Some(e) => row.push(format!("failed: {e}")),
        }
        t.row(row);
    }
    out!("{}", t.render());
    if !args.no_events {
        outln!("\nEvents in the range:");
        if r.events.is_empty() {
            outln!("  none");
        }
        for e in &r.events {
            let change = &e.event.change;
            outln!(
                "  Γ_l = {:.4}{}  {} → {}  {}",
                change.gamma_l,
                pm(&loaded, e.error_estimate),
                change.from,
                change.to,
                e.label_names().join(", ")
            );
        }
    }
    if let Some(e) = &r.estimate {
        outln!("\nErrors estimated from {} (docs/model.md §17).", e.ladder);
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
    use pipedyn::estimate::ErrorEstimate;
    use pipedyn::stability::{ComplexFrequency, OrderFrequency, RootKind, Slot};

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
