//! `pipedyn curve`: where the stability changes over one case parameter
//! (the stability curve, e.g. u_cf(β) of the cantilever).

use std::fmt::Write as _;

use clap::Args;
use pipedyn::curve::{CurveChange, CurveOptions, CurveScan, curve, curve_cost};
use pipedyn::map::Axis;
use pipedyn::run::Monitor;
use pipedyn::stability::{StabilityState, StabilityTransition};
use pipedyn::{AnalysisError, Case, Prepared};

use crate::commands::map::{key_label, key_symbol};
use crate::common::csv_num;
use crate::common::parse::{gamma_l_value, gamma_max_value};
use crate::common::{
    CaseArgs, CliError, EXIT_OK, OutputArgs, Table, case_header, command_json, csv_field,
    files_json, num, positive, print_json, report_written, warn_all,
};
use crate::outputs::Outputs;
use crate::plot::chart::{Fill, Mark, Region, StabilityChart, stability_chart};
use crate::progress::{announce, estimate, inc_on_done, progress, threads};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Where the stability of the case changes over one case parameter: for each\n\
value of --x (any case key, as for --set, e.g. dimensionless.beta), every Γ_l (–) on\n\
[0, --gamma-max] at which the pipe loses stability (onset), regains it (restabilization) or\n\
changes kind while unstable (divergence ↔ flutter), with the kind and ω of the root that\n\
changes; computed in parallel over the values. With --gamma-l G instead, Γ_l is held at G and\n\
each value of the key where the stability changes is located by bisection between grid values\n\
(to --resolution). Values: START:END:STEP, a single value, or a comma list. Every value is\n\
checked against the case before the run (an unknown key or a value out of range is bad input);\n\
a value that fails later is reported and does not stop the others (exit 3 at the end). The\n\
figure (--plot) is the stability chart: the unstable region of the (key, Γ_l) plane shaded,\n\
flutter and divergence distinguished.";

/// Stability changes over one case parameter.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct CurveArgs {
    /// The parameter: KEY=VALUES, e.g. dimensionless.beta=0.05:0.95:0.01
    #[arg(long, value_name = "KEY=A:B:STEP", value_parser = axis, allow_hyphen_values = true)]
    x: Axis,

    /// Upper end of each search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case]
    #[arg(long = "gamma-max", value_name = "G", value_parser = gamma_max_value,
          conflicts_with = "gamma_l", allow_hyphen_values = true)]
    gamma_max: Option<f64>,

    /// Hold Γ_l (–) at G, in [0, 1e6], and locate the key values where the stability changes
    #[arg(long = "gamma-l", value_name = "G", value_parser = gamma_l_value,
          allow_hyphen_values = true)]
    gamma_l: Option<f64>,

    /// With --gamma-l: width in the key's units to which each change is located
    /// [default: 1e-9 × max(1, max |value|)]
    #[arg(long, value_name = "R", value_parser = positive, requires = "gamma_l")]
    resolution: Option<f64>,

    #[command(flatten)]
    output: OutputArgs,

    #[command(flatten)]
    case: CaseArgs,
}

fn axis(s: &str) -> Result<Axis, String> {
    Axis::parse(s).map_err(|e| e.to_string())
}

/// Says how long the run will take (`pipedyn::curve::curve_cost`: one
/// value timed on the base case).
fn announce_cost(loaded: &Prepared, options: &CurveOptions, json: bool) {
    if json {
        return;
    }
    let Some(cost) = curve_cost(loaded, options) else {
        return;
    };
    let threads = threads();
    announce(
        estimate(cost.units as f64, cost.per_unit, threads),
        &format!(
            "{} values × {:.2} s on {threads} threads",
            cost.units,
            cost.per_unit.as_secs_f64()
        ),
        json,
    );
}

/// Runs the subcommand: `pipedyn::curve::curve`, rendered.
pub fn run(args: &CurveArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let files = args.output.check(&[])?;
    let (out, plot) = (files.csv, files.plot);
    let case = &loaded.case;
    let json = args.case.json;
    let key = &args.x.key;
    // Name the flag of a bad value before any work.
    args.x
        .check(case)
        .map_err(|e| CliError::Input(format!("--x: {e}")))?;
    let count = args.x.len();
    let options = CurveOptions {
        x: args.x.clone(),
        gamma_max: args.gamma_max,
        gamma_l: args.gamma_l,
        resolution: args.resolution,
    };
    announce_cost(&loaded, &options, json);
    let bar = progress(count, json, "curve values");
    let report = curve(&loaded, &options, &Monitor::new(&|t| inc_on_done(&bar, t)));
    bar.finish_and_clear();
    let report = report.map_err(|e| match e {
        AnalysisError::Input(m) => CliError::Input(format!("--x: {m}")),
        AnalysisError::Compute(m) => CliError::Compute(m),
        e @ AnalysisError::Cancelled => CliError::from(e),
    })?;
    warn_all(&report.warnings);
    let computed = &report.scan;
    let title = title(computed, case);
    let svg = plot
        .as_ref()
        .map(|_| figure(computed, &title))
        .transpose()?;
    let mut staged = Outputs::new();
    if let Some(f) = &out {
        staged.stage(&f.0, to_csv(computed).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &svg) {
        staged.stage(&f.0, svg.as_bytes())?;
    }
    staged.commit()?;
    if json {
        let mut v = command_json("curve", &report);
        if let Some(obj) = v.as_object_mut() {
            obj.insert(
                "files".into(),
                files_json(&[("csv", &out), ("plot", &plot)]),
            );
        }
        print_json(v);
    } else {
        out!("{}", case_header(&loaded));
        out!("{}", text(computed));
        report_written(&[("CSV", &out), ("stability chart", &plot)]);
    }
    let failed = computed.failures();
    if failed > 0 {
        return Err(CliError::Compute(format!(
            "{failed} of {count} values of {key} failed (marked in the output)"
        )));
    }
    Ok(EXIT_OK)
}

/// `Stability changes over β (N_W = 20, Γ_l ≤ 20)`.
fn title(c: &CurveScan, case: &Case) -> String {
    let d = crate::common::discretization_label(case);
    match c {
        CurveScan::Curve(r) => format!(
            "Stability chart: Γ_l of every stability change over {} ({d}, Γ_l ≤ {})",
            symbol(&r.key),
            num(r.gamma_max)
        ),
        CurveScan::Fixed(r) => format!(
            "Stability along {} at Γ_l = {} ({d})",
            symbol(&r.key),
            num(r.gamma_l)
        ),
    }
}

fn change_cells(c: &CurveChange) -> Vec<String> {
    vec![
        c.transition.name().to_string(),
        match c.mode {
            Some(m) => format!("{} (mode {m})", c.kind.name()),
            None => c.kind.name().to_string(),
        },
        format!("{} → {}", c.from, c.to),
        format!("{:.6}", c.omega.re),
        format!("{:.2e}", c.omega.im),
    ]
}

/// ` ± 1.2e-5` (`?` where not estimable) when the run made estimates.
fn pm_of(e: Option<f64>, estimated: bool) -> String {
    match (e, estimated) {
        (Some(e), _) => format!(" ± {e:.1e}"),
        (None, true) => " ± ?".into(),
        (None, false) => String::new(),
    }
}

/// The readable table.
fn text(c: &CurveScan) -> String {
    let mut s = String::new();
    match c {
        CurveScan::Curve(r) => {
            let _ = writeln!(
                s,
                "\nStability changes on Γ_l ∈ [0, {}] (–) for each value of {}; ω of the root that changes (Im ω < 0: growth)",
                num(r.gamma_max),
                r.key
            );
            let mut t = Table::new(&[
                r.key.as_str(),
                "Γ_l",
                "change",
                "kind",
                "states",
                "Re ω",
                "Im ω",
            ])
            .left(2)
            .left(3)
            .left(4);
            for p in &r.points {
                match &p.result {
                    Ok(res) if res.changes.is_empty() => {
                        let mut row = vec![num(p.value), "–".into(), "none".into(), "".into()];
                        row.push(format!("{} throughout", res.at_zero));
                        row.extend(["".into(), "".into()]);
                        t.row(row);
                    }
                    Ok(res) => {
                        for (i, ch) in res.changes.iter().enumerate() {
                            let e = p.errors.get(i).copied().flatten();
                            let mut row = vec![
                                num(p.value),
                                format!("{:.6}{}", ch.gamma_l, pm_of(e, !p.errors.is_empty())),
                            ];
                            let flat = CurveChange {
                                value: p.value,
                                gamma_l: ch.gamma_l,
                                transition: ch.transition,
                                kind: ch.kind,
                                from: ch.from,
                                to: ch.to,
                                omega: ch.omega,
                                mode: ch.mode,
                                error_estimate: e,
                            };
                            row.extend(change_cells(&flat));
                            t.row(row);
                        }
                    }
                    Err(_) => {
                        let mut row = vec![num(p.value), "–".into(), "failed".into()];
                        row.extend(["".into(), "(see below)".into(), "".into(), "".into()]);
                        t.row(row);
                    }
                }
            }
            s.push_str(&t.render());
            for p in &r.points {
                if let Err(e) = &p.result {
                    let _ = writeln!(s, "  failed at {} = {}: {e}", r.key, p.value);
                }
            }
        }
        CurveScan::Fixed(r) => {
            let _ = writeln!(
                s,
                "\nStability at Γ_l = {} (–) along {}: each change located to {:.1e}",
                num(r.gamma_l),
                r.key,
                r.resolution
            );
            let mut t = Table::new(&[r.key.as_str(), "change", "kind", "states", "Re ω", "Im ω"])
                .left(1)
                .left(2)
                .left(3);
            let estimated = r.changes.iter().any(|c| c.error_estimate.is_some());
            for ch in &r.changes {
                let mut row = vec![format!(
                    "{:.9}{}",
                    ch.value,
                    pm_of(ch.error_estimate, estimated)
                )];
                row.extend(change_cells(ch));
                t.row(row);
            }
            if r.changes.is_empty() {
                let state = r
                    .points
                    .iter()
                    .find_map(|p| p.state.as_ref().ok())
                    .map_or("unknown".to_string(), |s| format!("{s} throughout"));
                t.row(vec![
                    "–".into(),
                    "none".into(),
                    "".into(),
                    state,
                    "".into(),
                    "".into(),
                ]);
            }
            s.push_str(&t.render());
            for p in &r.points {
                if let Err(e) = &p.state {
                    let _ = writeln!(s, "  failed at {} = {}: {e}", r.key, p.value);
                }
            }
            for b in &r.failed_brackets {
                let _ = writeln!(s, "  failed between {} and {}: {}", b.lo, b.hi, b.error);
            }
        }
    }
    s
}

/// CSV: one row per change, one per value without a change (transition
/// `none`, its state in `from` and `to`), one per failed value.
fn to_csv(c: &CurveScan) -> String {
    let (key, fixed) = match c {
        CurveScan::Curve(r) => (&r.key, None),
        CurveScan::Fixed(r) => (&r.key, Some(r.gamma_l)),
    };
    let mut s = format!(
        "{},gamma_l,transition,kind,from,to,re_omega,im_omega,error_estimate,error\n",
        csv_field(key)
    );
    let change_row = |s: &mut String, ch: &CurveChange| {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{},",
            ch.value,
            ch.gamma_l,
            ch.transition.name(),
            ch.kind.name(),
            ch.from,
            ch.to,
            ch.omega.re,
            ch.omega.im,
            csv_num(ch.error_estimate)
        );
    };
    match c {
        CurveScan::Curve(r) => {
            let all = c.changes();
            for p in &r.points {
                match &p.result {
                    Ok(res) if res.changes.is_empty() => {
                        let z = res.at_zero;
                        let _ = writeln!(s, "{},,none,,{z},{z},,,,", p.value);
                    }
                    Ok(_) => {}
                    Err(e) => {
                        let _ = writeln!(s, "{},,,,,,,,,{}", p.value, csv_field(&e.to_string()));
                    }
                }
                for ch in all.iter().filter(|ch| ch.value == p.value) {
                    change_row(&mut s, ch);
                }
            }
        }
        CurveScan::Fixed(r) => {
            let g = fixed.unwrap_or(r.gamma_l);
            for ch in &r.changes {
                change_row(&mut s, ch);
            }
            if r.changes.is_empty()
                && let Some((v, st)) = r
                    .points
                    .iter()
                    .find_map(|p| p.state.as_ref().ok().map(|st| (p.value, *st)))
            {
                let _ = writeln!(s, "{v},{g},none,,{st},{st},,,,");
            }
            for p in &r.points {
                if let Err(e) = &p.state {
                    let _ = writeln!(s, "{},{g},,,,,,,,{}", p.value, csv_field(&e.to_string()));
                }
            }
            for b in &r.failed_brackets {
                let text = format!("between {} and {}: {}", b.lo, b.hi, b.error);
                let _ = writeln!(s, "{},{g},,,,,,,,{}", b.lo, csv_field(&text));
            }
        }
    }
    s
}

/// The axis title of a key: the map's labels, plus the `[dimensionless]`
/// groups.
fn label(key: &str) -> String {
    match key {
        "dimensionless.beta" => "β, liquid mass ratio (–)".into(),
        "dimensionless.gamma" => "γ, gravity parameter (–)".into(),
        "dimensionless.beta_g" => "β_g, gas mass ratio (–)".into(),
        _ => key_label(key),
    }
}

/// The short symbol of a key for titles.
fn symbol(key: &str) -> String {
    match key {
        "dimensionless.beta" => "β".into(),
        "dimensionless.gamma" => "γ".into(),
        "dimensionless.beta_g" => "β_g".into(),
        _ => key_symbol(key),
    }
}

fn fill(s: StabilityState) -> Fill {
    match s {
        StabilityState::Stable => Fill::Stable,
        StabilityState::Divergence => Fill::Divergence,
        StabilityState::Flutter => Fill::Flutter,
        StabilityState::DivergenceAndFlutter => Fill::Both,
    }
}

fn mark(t: StabilityTransition) -> Mark {
    match t {
        StabilityTransition::Onset => Mark::Onset,
        StabilityTransition::Restabilization => Mark::Restabilization,
        StabilityTransition::KindChange => Mark::KindChange,
    }
}

/// Column edges of sorted values: midpoints between neighbours, the ends
/// extended by half a spacing (one value: ± 0.5).
fn edges(v: &[f64]) -> Vec<f64> {
    match v.len() {
        0 => Vec::new(),
        1 => vec![v[0] - 0.5, v[0] + 0.5],
        n => {
            let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
            e.extend(v.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            e.push(v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]));
            e
        }
    }
}

/// The stability chart.
fn figure(c: &CurveScan, title: &str) -> Result<String, CliError> {
    let mut regions = Vec::new();
    let mut marks = Vec::new();
    let (key, x_range, y_range) = match c {
        CurveScan::Curve(r) => {
            let mut pts: Vec<_> = r.points.iter().collect();
            pts.sort_by(|a, b| a.value.total_cmp(&b.value));
            let xs: Vec<f64> = pts.iter().map(|p| p.value).collect();
            let e = edges(&xs);
            for (i, p) in pts.iter().enumerate() {
                let (x0, x1) = (e[i], e[i + 1]);
                match &p.result {
                    Ok(res) => {
                        let iv = res.intervals();
                        for (k, &(g0, st)) in iv.iter().enumerate() {
                            let g1 = iv.get(k + 1).map_or(r.gamma_max, |n| n.0);
                            regions.push(Region {
                                x0,
                                x1,
                                y0: g0,
                                y1: g1,
                                fill: fill(st),
                            });
                        }
                        for ch in &res.changes {
                            marks.push((p.value, ch.gamma_l, mark(ch.transition)));
                        }
                    }
                    Err(_) => regions.push(Region {
                        x0,
                        x1,
                        y0: 0.0,
                        y1: r.gamma_max,
                        fill: Fill::Failed,
                    }),
                }
            }
            (&r.key, (e[0], e[e.len() - 1]), (0.0, r.gamma_max))
        }
        CurveScan::Fixed(r) => {
            // A band around the fixed Γ_l, split at the changes.
            let xs: Vec<f64> = r.points.iter().map(|p| p.value).collect();
            let e = edges(&xs);
            // The band spans the values given (the key may have no meaning
            // beyond them, e.g. ε_g outside [0, 1]).
            let (lo, hi) = match xs.len() {
                1 => (e[0], e[1]),
                n => (xs[0], xs[n - 1]),
            };
            let top = (2.0 * r.gamma_l).max(1.0);
            let half = 0.04 * top;
            let (y0, y1) = (r.gamma_l - half, r.gamma_l + half);
            let first = r.points.iter().find_map(|p| p.state.as_ref().ok().copied());
            let mut start = lo;
            let mut state = r.changes.first().map(|c| c.from).or(first);
            for ch in &r.changes {
                if let Some(st) = state {
                    regions.push(Region {
                        x0: start,
                        x1: ch.value,
                        y0,
                        y1,
                        fill: fill(st),
                    });
                }
                start = ch.value;
                state = Some(ch.to);
                marks.push((ch.value, r.gamma_l, mark(ch.transition)));
            }
            if let Some(st) = state {
                regions.push(Region {
                    x0: start,
                    x1: hi,
                    y0,
                    y1,
                    fill: fill(st),
                });
            }
            for (i, p) in r.points.iter().enumerate() {
                if p.state.is_err() {
                    regions.push(Region {
                        x0: e[i],
                        x1: e[i + 1],
                        y0,
                        y1,
                        fill: Fill::Failed,
                    });
                }
            }
            (&r.key, (lo, hi), (0.0, top))
        }
    };
    let xl = label(key);
    stability_chart(&StabilityChart {
        title,
        x_label: &xl,
        y_label: "Γ_l, dimensionless liquid velocity (–)",
        x_range,
        y_range,
        regions: &regions,
        marks: &marks,
    })
    .map_err(CliError::Compute)
}
