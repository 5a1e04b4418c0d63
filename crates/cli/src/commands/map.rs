//! `pipedyn map`: the first loss of stability Γ_l,cr over a grid of two
//! case parameters (`--divergence-only`: the first divergence alone).

use std::fmt::Write as _;

use clap::Args;
use pipedyn::Case;
use pipedyn::accuracy::Discretization;
use pipedyn::case::Method;
use pipedyn::map::{
    Axis, CriticalMap, MAX_MAP_POINTS, MapPoint, Search, critical_map_estimated, critical_map_with,
    override_text,
};
use pipedyn::stability::InstabilityKind;
use serde_json::json;

use crate::common::onset::short;
use crate::common::{
    CliError, EXIT_COMPUTE, EXIT_OK, OnsetColumns, Table, Units, add_onset, case_header, case_json,
    check_worst_of, csv_field, csv_num, estimate_json, ladder_json, num, print_json, warn,
};
use crate::common::{
    CriticalSearchArgs, OutputFiles, discretization_label, files_json, report_written,
};
use crate::outputs::Outputs;
use crate::plot::{Cell, HeatMap, heat_map};
use crate::progress::{announce, estimate, progress, threads, timed};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "The first loss of stability Γ_l,cr (–) over a grid of two case parameters, in\n\
parallel: each point is the case with --x and --y applied as --set overrides (any two case keys,\n\
e.g. boundary.top.r × boundary.bottom.r, fluid.eps_g × boundary.bottom.r, or\n\
dimensionless.beta × dimensionless.gamma). At each point: the smallest Γ_l at which any root\n\
grows, as `pipedyn critical` computes it, with its kind (divergence D or flutter F), mode order\n\
and ω at onset (JSON, CSV; hatched cells in the heat map are flutter). For the paper's pinned or\n\
spring-held pipe this is the first divergence; a cantilever (free bottom) flutters. A point\n\
whose first instability cannot be decided fails with the reason, never \"none\".\n\
--divergence-only: the first divergence alone (det K = 0), blind to flutter, with the output\n\
of earlier versions. Axis values: START:END:STEP (END included when on the grid), a single\n\
value, or a comma list; at most 40000 grid points. Every axis value is checked against the\n\
case before the run (an unknown key or a value out of range is bad input); a point that fails\n\
later is reported and does not stop the others. \"none\": stable up to --gamma-max (no\n\
divergence, with --divergence-only). The heat map is SVG.";

/// The first loss of stability over a two-parameter grid.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_max", |a| a.help(
    "Upper end of each search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case, 30]")))]
#[command(mut_arg("out", |a| a.help("Write the grid as CSV (one row per point) to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help("Write the heat map to FILE.svg")))]
pub struct MapArgs {
    /// x axis: KEY=VALUES, e.g. boundary.top.r=0:1:0.05
    #[arg(long, value_name = "KEY=A:B:STEP", default_value = "boundary.top.r=0:1:0.1",
          value_parser = axis,
          allow_hyphen_values = true)]
    x: Axis,

    /// y axis: KEY=VALUES, e.g. boundary.bottom.r=0:1:0.05 or fluid.eps_g=0,0.1,0.5,0.9
    #[arg(long, value_name = "KEY=A:B:STEP", default_value = "boundary.bottom.r=0:1:0.1",
          value_parser = axis,
          allow_hyphen_values = true)]
    y: Axis,

    /// Search the first divergence alone (det K = 0, blind to flutter), as
    /// earlier versions did, with their output
    #[arg(long)]
    divergence_only: bool,

    #[command(flatten)]
    common: CriticalSearchArgs,
}

fn axis(s: &str) -> Result<Axis, String> {
    Axis::parse(s).map_err(|e| e.to_string())
}

/// An axis title with unit for a case key.
pub fn key_label(key: &str) -> String {
    let known = match key {
        "boundary.top.r" => "r1, rotational stiffness factor at the top (–)",
        "boundary.bottom.r" => "r2, rotational stiffness factor at the bottom (–)",
        "boundary.top.t" => "t1, translational stiffness factor at the top (–)",
        "boundary.bottom.t" => "t2, translational stiffness factor at the bottom (–)",
        "dimensionless.beta" => "β_l, liquid mass ratio (–)",
        "dimensionless.beta_g" => "β_g, gas mass ratio (–)",
        "dimensionless.gamma" => "γ, gravity parameter (–)",
        "boundary.top.lambda" => "λ1 = k1 L/EI (–)",
        "boundary.bottom.lambda" => "λ2 = k2 L/EI (–)",
        "boundary.top.stiffness" => "k1, top spring (N·m/rad)",
        "boundary.bottom.stiffness" => "k2, bottom spring (N·m/rad)",
        "fluid.eps_g" => "ε_g, gas volume fraction (–)",
        "fluid.rho_gas" => "ρ_g (kg/m³)",
        "fluid.rho_liquid" => "ρ_l (kg/m³)",
        "pipe.ei" => "EI (N·m²)",
        "pipe.length" => "L (m)",
        "pipe.mass_per_length" => "m, pipe mass per length (kg/m)",
        "pipe.inner_diameter" => "D, inner diameter (m)",
        "pipe.gravity" => "g (m/s²)",
        "solver.modes" => "N_W, truncation order (–)",
        _ => "",
    };
    if known.is_empty() {
        key.to_string()
    } else {
        known.to_string()
    }
}

/// The heat-map cells of a map.
pub fn cells(map: &CriticalMap) -> Vec<Cell> {
    map.points
        .iter()
        .map(|p| match (p.gamma_l_cr(), p.instability()) {
            (Ok(Some(g)), Some(i)) if i.kind == InstabilityKind::Flutter => Cell::Marked(g),
            (Ok(Some(g)), _) => Cell::Value(g),
            (Ok(None), _) => Cell::Empty,
            (Err(_), _) => Cell::Failed,
        })
        .collect()
}

/// The short symbol of a case key (`r1`, `ε_g`, …), or the key.
pub fn key_symbol(key: &str) -> String {
    let label = key_label(key);
    if label == key {
        return label;
    }
    label.split([',', ' ']).next().unwrap_or(key).to_string()
}

/// `First divergence velocity Γ_l,cr over r1 × r2 (N_W = 10, Γ_l ≤ 30)`,
/// or `First instability Γ_l,cr over …` for [`Search::FirstInstability`].
pub fn map_title(map: &CriticalMap, case: &Case) -> String {
    let mut context = Vec::new();
    if let Some(e) = case.state().eps_g()
        && map.x.key != "fluid.eps_g"
        && map.y.key != "fluid.eps_g"
    {
        context.push(format!("ε_g = {e}"));
    }
    // The discretization, unless an axis varies the key it names.
    let named = match case.method() {
        Method::Gitt => "solver.modes",
        Method::Collocation => "solver.points",
    };
    if map.x.key != named && map.y.key != named {
        context.push(discretization_label(case));
    }
    context.push(format!("Γ_l ≤ {}", map.gamma_max));
    let what = match map.search {
        Search::FirstDivergence => "First divergence velocity",
        Search::FirstInstability => "First instability",
    };
    format!(
        "{what} Γ_l,cr over {} × {} ({})",
        key_symbol(&map.x.key),
        key_symbol(&map.y.key),
        context.join(", ")
    )
}

/// The heat map of a map.
pub fn map_figure(map: &CriticalMap, title: &str) -> Result<String, CliError> {
    let xl = key_label(&map.x.key);
    let yl = key_label(&map.y.key);
    let cells = cells(map);
    let (note, value_label) = match map.search {
        Search::FirstDivergence => (
            format!("no divergence up to Γ_l = {}", map.gamma_max),
            "Γ_l,cr, first divergence velocity (–)",
        ),
        Search::FirstInstability => (
            format!("stable up to Γ_l = {}", map.gamma_max),
            "Γ_l,cr, first loss of stability (–)",
        ),
    };
    heat_map(&HeatMap {
        title,
        x_label: &xl,
        y_label: &yl,
        value_label,
        empty_note: &note,
        marked_note: "flutter onset (Re ω ≠ 0); unhatched: divergence",
        xs: &map.x.values,
        ys: &map.y.values,
        cells: &cells,
    })
    .map_err(CliError::Compute)
}

/// Computes a map with a progress bar; bad axes are input errors.
pub fn compute(
    case: &Case,
    x: &Axis,
    y: &Axis,
    gamma_max: f64,
    search: Search,
    json: bool,
    with_estimates: bool,
) -> Result<CriticalMap, CliError> {
    // Name the flag of a bad axis value before the library checks the grid.
    for (flag, a) in [("--x", x), ("--y", y)] {
        for &v in &a.values {
            case.with_override(&a.key, &override_text(v))
                .map_err(|e| CliError::Input(format!("{flag}: {e}")))?;
        }
    }
    let count = x.len().saturating_mul(y.len());
    if count <= MAX_MAP_POINTS {
        // One search, timed on the base case, gives the estimate.
        if let Ok(model) = Discretization::of(case) {
            let (_, per_point) = timed(|| match search {
                Search::FirstDivergence => model.critical_gamma(gamma_max).map(|_| ()),
                Search::FirstInstability => {
                    pipedyn::stability::first_instability(&model, gamma_max)
                        .map(|_| ())
                        .map_err(Into::into)
                }
            });
            let threads = threads();
            announce(
                estimate(count as f64, per_point, threads),
                &format!(
                    "{count} grid points × {:.2} s on {threads} threads",
                    per_point.as_secs_f64()
                ),
                json,
            );
        }
    }
    let bar = progress(count.min(MAX_MAP_POINTS), json, "map grid points");
    let map = if with_estimates {
        critical_map_estimated(case, x, y, gamma_max, search, || bar.inc(1))
    } else {
        critical_map_with(case, x, y, gamma_max, search, || bar.inc(1))
    }
    .map_err(|e| CliError::Input(format!("--x/--y: {e}")));
    bar.finish_and_clear();
    map
}

fn u_cr(case: &Case, map: &CriticalMap, xv: f64, yv: f64, g: Option<f64>) -> Option<f64> {
    let g = g?;
    let variant = case
        .with_overrides(&[
            (map.x.key.clone(), override_text(xv)),
            (map.y.key.clone(), override_text(yv)),
        ])
        .ok()?;
    Units::of(&variant).u_l(g)
}

/// The map as CSV, one row per point: the axes, Γ_l,cr, U_l,cr, then (for
/// [`Search::FirstInstability`]) the onset's kind, order, ω and any other
/// field of `Instability`, then the error.
pub fn to_csv(case: &Case, map: &CriticalMap) -> String {
    let onset = (map.search == Search::FirstInstability)
        .then(|| OnsetColumns::of(map.points.iter().filter_map(MapPoint::instability)));
    let mut s = format!(
        "{},{},gamma_l_cr,error_estimate,u_l_cr_m_per_s,{}error\n",
        csv_field(&map.x.key),
        csv_field(&map.y.key),
        onset.as_ref().map_or(String::new(), |c| c.header() + ",")
    );
    for p in &map.points {
        let onset = onset
            .as_ref()
            .map_or(String::new(), |c| c.row(p.instability()) + ",");
        match p.gamma_l_cr() {
            Ok(g) => {
                let _ = writeln!(
                    s,
                    "{},{},{},{},{},{onset}",
                    p.x,
                    p.y,
                    csv_num(g),
                    csv_num(p.error_estimate.map(|e| e.error)),
                    csv_num(u_cr(case, map, p.x, p.y, g))
                );
            }
            Err(e) => {
                let _ = writeln!(s, "{},{},,,,{onset}{}", p.x, p.y, csv_field(&e.to_string()));
            }
        }
    }
    s
}

/// Runs the subcommand.
pub fn run(args: &MapArgs) -> Result<u8, CliError> {
    let (loaded, OutputFiles { csv: out, plot }, gamma_max) = args.common.prepare()?;
    let case = &loaded.case;
    let search = if args.divergence_only {
        Search::FirstDivergence
    } else {
        Search::FirstInstability
    };
    let map = compute(
        case,
        &args.x,
        &args.y,
        gamma_max,
        search,
        args.common.case.json,
        loaded.estimate,
    )?;
    // One warning for the worst cell (or the first one without an estimate).
    let onsets: Vec<&MapPoint> = map
        .points
        .iter()
        .filter(|p| matches!(p.gamma_l_cr(), Ok(Some(_))))
        .collect();
    let estimates: Vec<_> = onsets.iter().map(|p| p.error_estimate).collect();
    check_worst_of(&loaded, &estimates, |i| {
        let p = onsets[i];
        format!("Γ_l,cr at {} = {}, {} = {}", map.x.key, p.x, map.y.key, p.y)
    });
    if map.failures() > 0 {
        warn(&format!(
            "{} of {} grid points failed (marked in the output; exit 3)",
            map.failures(),
            map.points.len()
        ));
    }
    // A cell that failed or could not be decided is never "stable": the
    // outputs mark it, and the exit status says the map is incomplete.
    let code = if map.failures() > 0 {
        EXIT_COMPUTE
    } else {
        EXIT_OK
    };
    // The ladder of the base case; each cell has its own (the same rungs
    // unless an axis is solver.modes).
    let ladder = loaded
        .estimate
        .then(|| pipedyn::estimate::Ladder::of(case, case.orders()));
    let title = map_title(&map, case);
    let svg = plot
        .as_ref()
        .map(|_| map_figure(&map, &title))
        .transpose()?;
    let mut files = Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(case, &map).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if args.common.case.json {
        let grid: Vec<Vec<Option<f64>>> = (0..map.y.len())
            .map(|iy| {
                (0..map.x.len())
                    .map(|ix| map.get(ix, iy).and_then(|p| p.gamma_l_cr().ok().flatten()))
                    .collect()
            })
            .collect();
        let points: Vec<_> = map
            .points
            .iter()
            .map(|p| {
                let g = p.gamma_l_cr().ok().flatten();
                let mut v = json!({
                    "x": p.x,
                    "y": p.y,
                    "gamma_l_cr": g,
                    "error_estimate": estimate_json(p.error_estimate),
                    "u_l_cr_m_per_s": u_cr(case, &map, p.x, p.y, g),
                    "error": p.gamma_l_cr().err().map(|e| e.to_string()),
                });
                if search == Search::FirstInstability {
                    add_onset(&mut v, p.instability());
                }
                v
            })
            .collect();
        let mut v = json!({
            "command": "map",
            "case": case_json(&loaded),
            "gamma_max": gamma_max,
            "x": { "key": map.x.key, "values": map.x.values },
            "y": { "key": map.y.key, "values": map.y.values },
            "gamma_l_cr": grid,
            "points": points,
            "failed": map.failures(),
            "estimate": ladder_json(&loaded, ladder.as_ref()),
            "files": files_json(&[("csv", &out), ("plot", &plot)]),
        });
        // --divergence-only prints exactly what earlier versions printed.
        if search == Search::FirstInstability
            && let Some(obj) = v.as_object_mut()
        {
            obj.insert("search".into(), json!("first_instability"));
            let kinds: Vec<Vec<Option<&str>>> = (0..map.y.len())
                .map(|iy| {
                    (0..map.x.len())
                        .map(|ix| map.get(ix, iy)?.instability().map(|i| i.kind.name()))
                        .collect()
                })
                .collect();
            obj.insert("kind".into(), json!(kinds));
        }
        print_json(v);
        return Ok(code);
    }
    out!("{}", case_header(&loaded));
    match search {
        Search::FirstDivergence => outln!(
            "\nΓ_l,cr (–) on [0, {}]; rows: {} (y), columns: {} (x); \"none\": no divergence; \"failed\": see below",
            num(gamma_max),
            map.y.key,
            map.x.key
        ),
        Search::FirstInstability => outln!(
            "\nΓ_l,cr (–) of the first instability on [0, {}]; rows: {} (y), columns: {} (x); \
             D divergence, F flutter, with the mode that goes unstable, m1, m2, … (its order and ω at onset: --json, --out); \
             \"none\": stable; \"failed\": see below",
            num(gamma_max),
            map.y.key,
            map.x.key
        ),
    }
    let mut headers = vec!["y \\ x".to_string()];
    headers.extend(map.x.values.iter().map(|v| num(*v)));
    let mut t = Table::new(&headers);
    for (iy, yv) in map.y.values.iter().enumerate() {
        let mut row = vec![num(*yv)];
        for ix in 0..map.x.len() {
            let p = map.get(ix, iy);
            row.push(
                match (
                    p.map(MapPoint::gamma_l_cr),
                    p.and_then(MapPoint::instability),
                ) {
                    (Some(Ok(Some(g))), Some(i)) => format!("{g:.4} {}", short(i)),
                    (Some(Ok(Some(g))), None) => format!("{g:.4}"),
                    (Some(Ok(None)), _) => "none".into(),
                    _ => "failed".into(),
                },
            );
        }
        t.row(row);
    }
    out!("{}", t.render());
    for p in &map.points {
        if let Err(e) = p.gamma_l_cr() {
            outln!("  failed at x = {}, y = {}: {e}", p.x, p.y);
        }
    }
    if let Some(l) = &ladder {
        let worst = map
            .points
            .iter()
            .filter_map(|p| p.error_estimate.map(|e| (e.error, p.x, p.y)))
            .max_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((e, xv, yv)) = worst {
            outln!(
                "Largest estimated error of Γ_l,cr: {e:.1e} (at {} = {}, {} = {}); from {} (docs/model.md §17).",
                map.x.key,
                num(xv),
                map.y.key,
                num(yv),
                l.describe()
            );
        }
    }
    report_written(&[("CSV", &out), ("heat map", &plot)]);
    Ok(code)
}
