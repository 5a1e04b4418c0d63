//! `pipedyn map`: the first loss of stability Γ_l,cr over a grid of two
//! case parameters (`--divergence-only`: the first divergence alone).

use std::fmt::Write as _;

use clap::Args;
use pipedyn::case::Method;
use pipedyn::map::{Axis, MAX_MAP_POINTS, MapOptions, MapReport, Search, map, map_cost};
use pipedyn::run::Monitor;
use pipedyn::stability::InstabilityKind;
use pipedyn::{AnalysisError, Case, Prepared};

use crate::common::onset::short;
use crate::common::{
    CliError, EXIT_COMPUTE, EXIT_OK, OnsetColumns, Table, case_header, command_json, csv_field,
    csv_num, num, print_json, warn, warn_all,
};
use crate::common::{
    CriticalSearchArgs, OutputFiles, discretization_label, files_json, report_written,
};
use crate::outputs::Outputs;
use crate::plot::{Cell, HeatMap, heat_map};
use crate::progress::{announce, estimate, inc_on_done, progress, threads};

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
pub fn cells(map: &MapReport) -> Vec<Cell> {
    map.points
        .iter()
        .map(|p| match (p.failed(), p.gamma_l_cr, p.kind()) {
            (true, _, _) => Cell::Failed,
            (false, Some(g), Some(InstabilityKind::Flutter)) => Cell::Marked(g),
            (false, Some(g), _) => Cell::Value(g),
            (false, None, _) => Cell::Empty,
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
pub fn map_title(map: &MapReport, case: &Case) -> String {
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
pub fn map_figure(map: &MapReport, title: &str) -> Result<String, CliError> {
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

/// Computes a map (`pipedyn::map::map`) with its cost announced and a
/// progress bar; a bad axis value names its flag, any other bad input
/// `--x/--y`.
pub fn compute(loaded: &Prepared, options: &MapOptions, json: bool) -> Result<MapReport, CliError> {
    // Name the flag of a bad axis value before the library checks the grid.
    for (flag, a) in [("--x", &options.x), ("--y", &options.y)] {
        a.check(&loaded.case)
            .map_err(|e| CliError::Input(format!("{flag}: {e}")))?;
    }
    // One search, timed on the base case, gives the estimate (not needed
    // where nothing is announced).
    if !json && let Some(cost) = map_cost(loaded, options) {
        let threads = threads();
        announce(
            estimate(cost.units as f64, cost.per_unit, threads),
            &format!(
                "{} grid points × {:.2} s on {threads} threads",
                cost.units,
                cost.per_unit.as_secs_f64()
            ),
            json,
        );
    }
    let count = options.x.len().saturating_mul(options.y.len());
    let bar = progress(count.min(MAX_MAP_POINTS), json, "map grid points");
    let report = map(loaded, options, &Monitor::new(&|t| inc_on_done(&bar, t)));
    bar.finish_and_clear();
    report.map_err(|e| match e {
        AnalysisError::Input(m) => CliError::Input(format!("--x/--y: {m}")),
        AnalysisError::Compute(m) => CliError::Compute(m),
        e @ AnalysisError::Cancelled => CliError::from(e),
    })
}

/// The map as CSV, one row per point: the axes, Γ_l,cr, U_l,cr, then (for
/// [`Search::FirstInstability`]) the onset's kind, order, ω and any other
/// field of `Instability`, then the error.
pub fn to_csv(map: &MapReport) -> String {
    let onset = (map.search == Search::FirstInstability)
        .then(|| OnsetColumns::of(map.points.iter().filter_map(|p| p.instability.as_ref())));
    let mut s = format!(
        "{},{},gamma_l_cr,error_estimate,u_l_cr_m_per_s,{}error\n",
        csv_field(&map.x.key),
        csv_field(&map.y.key),
        onset.as_ref().map_or(String::new(), |c| c.header() + ",")
    );
    for p in &map.points {
        let onset = onset
            .as_ref()
            .map_or(String::new(), |c| c.row(p.instability.as_ref()) + ",");
        match &p.error {
            None => {
                let _ = writeln!(
                    s,
                    "{},{},{},{},{},{onset}",
                    p.x,
                    p.y,
                    csv_num(p.gamma_l_cr),
                    csv_num(p.error_estimate.map(|e| e.error)),
                    csv_num(p.u_l_cr_m_per_s)
                );
            }
            Some(e) => {
                let _ = writeln!(s, "{},{},,,,{onset}{}", p.x, p.y, csv_field(e));
            }
        }
    }
    s
}

/// Runs the subcommand: `pipedyn::map::map`, rendered.
pub fn run(args: &MapArgs) -> Result<u8, CliError> {
    let (loaded, OutputFiles { csv: out, plot }, _) = args.common.prepare()?;
    let json = args.common.case.json;
    let options = MapOptions {
        x: args.x.clone(),
        y: args.y.clone(),
        gamma_max: args.common.search.gamma_max,
        search: if args.divergence_only {
            Search::FirstDivergence
        } else {
            Search::FirstInstability
        },
    };
    let map = compute(&loaded, &options, json)?;
    warn_all(&map.warnings);
    if map.failed > 0 {
        warn(&format!(
            "{} of {} grid points failed (marked in the output; exit 3)",
            map.failed,
            map.points.len()
        ));
    }
    // A cell that failed or could not be decided is never "stable": the
    // outputs mark it, and the exit status says the map is incomplete.
    let code = if map.failed > 0 {
        EXIT_COMPUTE
    } else {
        EXIT_OK
    };
    let title = map_title(&map, &loaded.case);
    let svg = plot
        .as_ref()
        .map(|_| map_figure(&map, &title))
        .transpose()?;
    let mut files = Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(&map).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if json {
        let mut v = command_json("map", &map);
        if let Some(obj) = v.as_object_mut() {
            obj.insert(
                "files".into(),
                files_json(&[("csv", &out), ("plot", &plot)]),
            );
        }
        print_json(v);
        return Ok(code);
    }
    out!("{}", case_header(&loaded));
    match map.search {
        Search::FirstDivergence => outln!(
            "\nΓ_l,cr (–) on [0, {}]; rows: {} (y), columns: {} (x); \"none\": no divergence; \"failed\": see below",
            num(map.gamma_max),
            map.y.key,
            map.x.key
        ),
        Search::FirstInstability => outln!(
            "\nΓ_l,cr (–) of the first instability on [0, {}]; rows: {} (y), columns: {} (x); \
             D divergence, F flutter, with the mode that goes unstable, m1, m2, … (its order and ω at onset: --json, --out); \
             \"none\": stable; \"failed\": see below",
            num(map.gamma_max),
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
            row.push(match map.get(ix, iy) {
                Some(p) if !p.failed() => match (p.gamma_l_cr, &p.instability) {
                    (Some(g), Some(i)) => format!("{g:.4} {}", short(i)),
                    (Some(g), None) => format!("{g:.4}"),
                    (None, _) => "none".into(),
                },
                _ => "failed".into(),
            });
        }
        t.row(row);
    }
    out!("{}", t.render());
    for p in &map.points {
        if let Some(e) = &p.error {
            outln!("  failed at x = {}, y = {}: {e}", p.x, p.y);
        }
    }
    if let (Some(est), Some(worst)) = (&map.estimate, map.largest_error())
        && let Some(e) = worst.error_estimate
    {
        outln!(
            "Largest estimated error of Γ_l,cr: {:.1e} (at {} = {}, {} = {}); from {} (docs/model.md §17).",
            e.error,
            map.x.key,
            num(worst.x),
            map.y.key,
            num(worst.y),
            est.ladder
        );
    }
    report_written(&[("CSV", &out), ("heat map", &plot)]);
    Ok(code)
}
