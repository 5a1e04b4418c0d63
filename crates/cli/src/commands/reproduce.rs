//! `pipedyn reproduce`: the paper's Tables 1, 2 and 5 against the paper, and
//! its Figures 3 and 5–14.

use std::path::{Path, PathBuf};

use clap::Args;
use pipedyn::events::find_events;
use pipedyn::map::{Axis, MapOptions, Search};
use pipedyn::paper::{
    FIGURES, FigureSpec, Reproduction, TableId, figure3, figure10, paper_case, reproduce,
};
use pipedyn::stability::{StabilityAnalyzer, linspace};
use rayon::prelude::*;
use serde_json::json;

use super::{map, response, sweep};
use crate::common::{
    CliError, EXIT_OK, EXIT_TOLERANCE, Units, check_out_dir, join_lines, prepare_out_dir,
    print_json, to_json,
};
use crate::outputs::Outputs;
use crate::plot::{Panel, Series, Style, figure, order_color};
use crate::progress::{Progress, progress};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str =
    "Reproduces the paper's Tables 1, 2 and 5 from the library (the paper's values\n\
are built into the binary and used only for comparison) and prints, for every entry, the\n\
computed value, the paper's value and the deviation. Tolerances: Table 1 ±0.005, Table 2\n\
0.05 % relative, Table 5 ±0.015 (a \"-\" must have no such event). Always uses the paper's\n\
pipe (Table 3) with the settings of each table; it takes no case file.

With --out DIR it writes to DIR (created if missing; files are written atomically):
  tableN.md / tableN.csv / tableN.json  each table; reproduction.md, reproduction.json: all
  fig03.svg         Figure 3: w(1/2, τ), τ ∈ [290, 300], Γ_l = 4, ε_g = 0.5 (SS, CC, λ = 100)
  figNN.svg, .csv   Figures 5–9 and 11–14: Re ω, Im ω of the first four orders against Γ_l
  fig07-argand.svg  Argand diagram of Figure 7's sweep
  fig10.svg         Figure 10: Re ω against ε_g at Γ_l = 4, r1 = r2 = 0.3 and 0.5
  map-r1-r2.svg, .csv  Γ_l,cr over r1 × r2 (ε_g = 0.5)
Figures are SVG (this build has no bitmap backend, so no PNG).

Exit code: 0 if every entry is within tolerance, 1 if any entry is outside it, 2 on bad input,\n\
3 if a computation or a write fails.";

/// Tables 1, 2 and 5 against the paper, plus the figures.
#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// Which tables: 1, 2, 5 or all (comma list allowed, e.g. 1,5)
    #[arg(long, value_name = "1|2|5|all", default_value = "all", value_delimiter = ',',
          value_parser = table_id)]
    table: Vec<Tables>,

    /// Write the tables (Markdown, CSV, JSON) and the figures to DIR
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// With --out: write the tables only, no figures
    #[arg(long)]
    no_figures: bool,

    /// Print exactly one JSON object on stdout (nothing else) instead of the tables
    #[arg(long)]
    json: bool,
}

/// Parsed `--table` value.
#[derive(Clone, Debug, PartialEq)]
pub struct Tables(Vec<TableId>);

fn table_id(s: &str) -> Result<Tables, String> {
    match s.trim() {
        "all" => Ok(Tables(TableId::ALL.to_vec())),
        t => TableId::parse(t)
            .map(|id| Tables(vec![id]))
            .ok_or_else(|| "must be 1, 2, 5 or all".to_string()),
    }
}

fn table_name(id: TableId) -> &'static str {
    match id {
        TableId::One => "table1",
        TableId::Two => "table2",
        TableId::Five => "table5",
    }
}

/// Γ_l grid of Figures 5–14.
const FIGURE_GAMMA: (f64, f64, usize) = (0.0, 15.0, 1501);

fn paper_error(e: impl std::fmt::Display) -> CliError {
    CliError::Compute(join_lines(&e.to_string()))
}

/// Writes one Figure 5–14 (and its CSV); returns the files written.
fn frequency_figure(
    spec: &FigureSpec,
    dir: &Path,
    bar: &Progress,
    outs: &mut Outputs,
) -> Result<Vec<PathBuf>, CliError> {
    let case = spec.case()?;
    let model = case.model()?;
    let units = Units::of(&case);
    let (a, b, n) = FIGURE_GAMMA;
    let grid = linspace(a, b, n);
    let data = sweep::compute(&model, &grid, 4, &Progress::hidden());
    let (events, _) = find_events(&model, b, 4, 0.05, 2e-5)?;
    let svg = sweep::frequency_figure(spec.title, &data, &events, &units, sweep::Curves::Orders)?;
    let mut files = Vec::new();
    let p = dir.join(format!("{}.svg", spec.id));
    outs.stage(&p, svg.as_bytes())?;
    files.push(p);
    let p = dir.join(format!("{}.csv", spec.id));
    outs.stage(&p, sweep::to_csv(&data, &units).as_bytes())?;
    files.push(p);
    if spec.id == "fig07" {
        let svg = sweep::argand_figure(
            "Argand diagram of Figure 7 (ε_g = 0.5, r1 = r2 = 0.5, Γ_l ∈ [0, 15])",
            &data,
            &units,
        )?;
        let p = dir.join("fig07-argand.svg");
        outs.stage(&p, svg.as_bytes())?;
        files.push(p);
    }
    bar.inc(1);
    Ok(files)
}

/// Figure 10: Re ω of the first four orders against ε_g at Γ_l = 4.
fn figure10_svg(dir: &Path, bar: &Progress, outs: &mut Outputs) -> Result<Vec<PathBuf>, CliError> {
    let spec = figure10();
    let eps = &spec.eps_g;
    let mut panels = Vec::new();
    for panel in &spec.panels {
        let rows: Vec<Result<Vec<f64>, CliError>> = eps
            .par_iter()
            .map(|&e| {
                let case = spec.case(panel, e)?;
                let model = case.model()?;
                let o = StabilityAnalyzer::new(&model).orders(spec.gamma_l)?;
                Ok(o.iter().take(spec.orders).map(|x| x.omega.re).collect())
            })
            .collect();
        let rows = rows.into_iter().collect::<Result<Vec<_>, _>>()?;
        let series = (0..spec.orders)
            .map(|k| Series {
                name: super::sweep::order_name(k),
                color: order_color(k),
                style: Style::Line,
                points: eps
                    .iter()
                    .zip(&rows)
                    .map(|(e, row)| (*e, row.get(k).copied().unwrap_or(f64::NAN)))
                    .collect(),
            })
            .collect();
        panels.push(Panel {
            caption: panel.caption.clone(),
            x_label: "ε_g, gas volume fraction (–)".into(),
            y_label: "Re ω (–)".into(),
            series,
            x_range: Some((0.0, 1.0)),
            ..Default::default()
        });
    }
    let svg = figure(spec.title, &panels, 1000, 440).map_err(CliError::Compute)?;
    let p = dir.join(format!("{}.svg", spec.id));
    outs.stage(&p, svg.as_bytes())?;
    bar.inc(1);
    Ok(vec![p])
}

/// Figure 3: w(1/2, τ) on [290, 300] at Γ_l = 4, ε_g = 0.5.
fn figure3_svg(dir: &Path, bar: &Progress, outs: &mut Outputs) -> Result<Vec<PathBuf>, CliError> {
    let spec = figure3();
    let (t0, t1, n) = spec.tau;
    let taus = linspace(t0, t1, n);
    let mut panels = Vec::new();
    for panel in &spec.panels {
        let case = panel.case()?;
        let units = Units::of(&case);
        let w = pipedyn::response::trace(&case, spec.gamma_l, spec.v0, spec.x, &taus)?;
        let series = vec![Series {
            name: String::new(),
            color: order_color(0),
            style: Style::Line,
            points: taus.iter().copied().zip(w).collect(),
        }];
        panels.push(response::trace_panel(
            panel.caption.clone(),
            series,
            units.time_scale(),
            case.pipe().map(|p| p.length),
            spec.x,
        ));
    }
    let svg = figure(spec.title, &panels, 1000, 330).map_err(CliError::Compute)?;
    let p = dir.join(format!("{}.svg", spec.id));
    outs.stage(&p, svg.as_bytes())?;
    bar.inc(1);
    Ok(vec![p])
}

/// The first divergence Γ_l,cr over r1 × r2 at ε_g = 0.5.
fn critical_map(dir: &Path, bar: &Progress, outs: &mut Outputs) -> Result<Vec<PathBuf>, CliError> {
    let case = paper_case(0.5, 0.5, 0.5)?;
    let axis = |key: &str| Axis::new(key, linspace(0.0, 1.0, 21));
    // The paper's figure: its cells are compared with Table 1, not
    // estimated.
    let prepared = pipedyn::Prepared::new(case.clone(), "paper case", false)?;
    let options = MapOptions {
        x: axis("boundary.top.r"),
        y: axis("boundary.bottom.r"),
        gamma_max: Some(30.0),
        // The paper's quantity (Table 1), and the figure it has always been.
        search: Search::FirstDivergence,
    };
    let m = map::compute(&prepared, &options, true)?;
    let svg = map::map_figure(&m, &map::map_title(&m, &case))?;
    let p = dir.join("map-r1-r2.svg");
    outs.stage(&p, svg.as_bytes())?;
    let c = dir.join("map-r1-r2.csv");
    outs.stage(&c, map::to_csv(&m).as_bytes())?;
    bar.inc(1);
    Ok(vec![p, c])
}

fn write_tables(
    repro: &Reproduction,
    ids: &[TableId],
    dir: &Path,
    outs: &mut Outputs,
) -> Result<Vec<PathBuf>, CliError> {
    let mut files = Vec::new();
    let mut put = |name: String, text: String| -> Result<(), CliError> {
        let p = dir.join(name);
        outs.stage(&p, text.as_bytes())?;
        files.push(p);
        Ok(())
    };
    for id in ids {
        let name = table_name(*id);
        let (md, csv, js) = match id {
            TableId::One => match &repro.table1 {
                Some(t) => (t.to_markdown(), t.to_csv(), to_json(t)),
                None => continue,
            },
            TableId::Two => match &repro.table2 {
                Some(t) => (t.to_markdown(), t.to_csv(), to_json(t)),
                None => continue,
            },
            TableId::Five => match &repro.table5 {
                Some(t) => (t.to_markdown(), t.to_csv(), to_json(t)),
                None => continue,
            },
        };
        put(format!("{name}.md"), md)?;
        put(format!("{name}.csv"), csv)?;
        put(
            format!("{name}.json"),
            serde_json::to_string_pretty(&js).unwrap_or_default() + "\n",
        )?;
    }
    put("reproduction.md".into(), repro.to_markdown())?;
    put(
        "reproduction.json".into(),
        serde_json::to_string_pretty(&summary_json(repro, &[])).unwrap_or_default() + "\n",
    )?;
    Ok(files)
}

fn summary_json(repro: &Reproduction, files: &[PathBuf]) -> serde_json::Value {
    let mut v = to_json(repro);
    if let Some(obj) = v.as_object_mut() {
        obj.insert("failures".into(), json!(repro.failures()));
        obj.insert("within_tolerance".into(), json!(repro.failures() == 0));
        obj.insert(
            "tolerance".into(),
            json!({
                "table1_abs": pipedyn::paper::tolerance::TABLE1,
                "table2_rel": pipedyn::paper::tolerance::TABLE2,
                "table5_abs": pipedyn::paper::tolerance::TABLE5,
            }),
        );
        if !files.is_empty() {
            obj.insert(
                "files".into(),
                json!(
                    files
                        .iter()
                        .map(|f| f.display().to_string())
                        .collect::<Vec<_>>()
                ),
            );
        }
    }
    v
}

/// Stages every table and figure, then renames them all into `dir`.
fn write_all(
    repro: &Reproduction,
    ids: &[TableId],
    dir: &Path,
    args: &ReproduceArgs,
) -> Result<Vec<PathBuf>, CliError> {
    let mut outs = Outputs::new();
    let mut files = write_tables(repro, ids, dir, &mut outs)?;
    if !args.no_figures {
        let bar = progress(FIGURES.len() + 3, args.json, "figures");
        for spec in &FIGURES {
            files.extend(frequency_figure(spec, dir, &bar, &mut outs)?);
        }
        files.extend(figure10_svg(dir, &bar, &mut outs)?);
        files.extend(figure3_svg(dir, &bar, &mut outs)?);
        files.extend(critical_map(dir, &bar, &mut outs)?);
        bar.finish_and_clear();
    }
    outs.commit()?;
    Ok(files)
}

/// Runs the subcommand.
pub fn run(args: &ReproduceArgs) -> Result<u8, CliError> {
    let mut ids: Vec<TableId> = Vec::new();
    for t in &args.table {
        for id in &t.0 {
            if !ids.contains(id) {
                ids.push(*id);
            }
        }
    }
    ids.sort_by_key(|id| table_name(*id));
    if let Some(dir) = &args.out {
        // Checked before any work; created only when there is something to write.
        check_out_dir("--out", dir)?;
    }
    let bar = progress(ids.len(), args.json, "tables");
    let mut repro = Reproduction::default();
    for id in &ids {
        let one = reproduce(&[*id]).map_err(paper_error)?;
        repro.table1 = repro.table1.or(one.table1);
        repro.table2 = repro.table2.or(one.table2);
        repro.table5 = repro.table5.or(one.table5);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let mut files = Vec::new();
    if let Some(dir) = &args.out {
        let created = prepare_out_dir("--out", dir)?;
        crate::outputs::created_dir(created.then_some(dir.as_path()));
        let written = write_all(&repro, &ids, dir, args);
        crate::outputs::created_dir(None);
        match written {
            Ok(list) => files = list,
            Err(e) => {
                // Every temporary file is gone; so goes a directory made for them.
                if created {
                    let _ = std::fs::remove_dir(dir);
                }
                return Err(e);
            }
        }
    }
    let code = if repro.failures() == 0 {
        EXIT_OK
    } else {
        EXIT_TOLERANCE
    };
    if args.json {
        print_json(summary_json(&repro, &files));
        return Ok(code);
    }
    out!("{}", repro.to_markdown());
    if repro.failures() == 0 {
        outln!("All entries within tolerance.");
    } else {
        outln!(
            "{} entries outside tolerance (exit code 1).",
            repro.failures()
        );
    }
    if !files.is_empty() {
        outln!(
            "\nWrote {} files to {}:",
            files.len(),
            args.out
                .as_ref()
                .map_or(String::new(), |d| d.display().to_string())
        );
        for f in &files {
            outln!(
                "  {}",
                f.file_name()
                    .map_or(String::new(), |n| n.to_string_lossy().into_owned())
            );
        }
    }
    Ok(code)
}
