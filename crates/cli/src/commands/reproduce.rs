//! `pipedyn reproduce`: the paper's Tables 1, 2 and 5 against the paper, and
//! its Figures 3 and 5–14.

use std::path::{Path, PathBuf};

use clap::Args;
use pipedyn::paper::{
    Figure3Data, Figure10Data, FigureData, FrequencyFigure, MapFigure, ReproduceOptions,
    ReproduceReport, TableId, parse_tables, reproduce_report,
};
use pipedyn::run::Monitor;
use pipedyn::units::Units;
use serde_json::json;

use super::{map, response, sweep};
use crate::common::{
    CliError, EXIT_OK, EXIT_TOLERANCE, check_out_dir, prepare_out_dir, print_json, to_json,
};
use crate::outputs::Outputs;
use crate::plot::{Panel, Series, Style, figure, order_color};
use crate::progress::Watch;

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
    parse_tables(s)
        .map(Tables)
        .ok_or_else(|| "must be 1, 2, 5 or all".to_string())
}

fn table_name(id: TableId) -> &'static str {
    match id {
        TableId::One => "table1",
        TableId::Two => "table2",
        TableId::Five => "table5",
    }
}

/// Stages one Figure 5–14 (and its CSV); returns the files.
fn frequency_figure(
    fig: &FrequencyFigure,
    dir: &Path,
    outs: &mut Outputs,
) -> Result<Vec<PathBuf>, CliError> {
    let spec = &fig.spec;
    let units = Units::of(&fig.case);
    let data = &fig.sweep;
    let svg =
        sweep::frequency_figure(spec.title, data, &fig.events, &units, sweep::Curves::Orders)?;
    let mut files = Vec::new();
    let p = dir.join(format!("{}.svg", spec.id));
    outs.stage(&p, svg.as_bytes())?;
    files.push(p);
    let p = dir.join(format!("{}.csv", spec.id));
    outs.stage(&p, sweep::to_csv(data, &units).as_bytes())?;
    files.push(p);
    if spec.id == "fig07" {
        let svg = sweep::argand_figure(
            "Argand diagram of Figure 7 (ε_g = 0.5, r1 = r2 = 0.5, Γ_l ∈ [0, 15])",
            data,
            &units,
        )?;
        let p = dir.join("fig07-argand.svg");
        outs.stage(&p, svg.as_bytes())?;
        files.push(p);
    }
    Ok(files)
}

/// Figure 10: Re ω of the first four orders against ε_g at Γ_l = 4.
fn figure10_svg(
    fig: &Figure10Data,
    dir: &Path,
    outs: &mut Outputs,
) -> Result<Vec<PathBuf>, CliError> {
    let spec = &fig.spec;
    let eps = &spec.eps_g;
    let mut panels = Vec::new();
    for panel in &fig.panels {
        let series = panel
            .re
            .iter()
            .enumerate()
            .map(|(k, re)| Series {
                name: super::sweep::order_name(k),
                color: order_color(k),
                style: Style::Line,
                points: eps.iter().copied().zip(re.iter().copied()).collect(),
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
    Ok(vec![p])
}

/// Figure 3: w(1/2, τ) on [290, 300] at Γ_l = 4, ε_g = 0.5.
fn figure3_svg(
    fig: &Figure3Data,
    dir: &Path,
    outs: &mut Outputs,
) -> Result<Vec<PathBuf>, CliError> {
    let spec = &fig.spec;
    let mut panels = Vec::new();
    for panel in &fig.panels {
        let series = vec![Series {
            name: String::new(),
            color: order_color(0),
            style: Style::Line,
            points: fig
                .tau
                .iter()
                .copied()
                .zip(panel.w.iter().copied())
                .collect(),
        }];
        panels.push(response::trace_panel(
            panel.caption.clone(),
            series,
            panel.time_scale,
            panel.length,
            spec.x,
        ));
    }
    let svg = figure(spec.title, &panels, 1000, 330).map_err(CliError::Compute)?;
    let p = dir.join(format!("{}.svg", spec.id));
    outs.stage(&p, svg.as_bytes())?;
    Ok(vec![p])
}

/// The first divergence Γ_l,cr over r1 × r2 at ε_g = 0.5.
fn critical_map(fig: &MapFigure, dir: &Path, outs: &mut Outputs) -> Result<Vec<PathBuf>, CliError> {
    let m = &fig.map;
    let svg = map::map_figure(m, &map::map_title(m, &fig.case))?;
    let p = dir.join("map-r1-r2.svg");
    outs.stage(&p, svg.as_bytes())?;
    let c = dir.join("map-r1-r2.csv");
    outs.stage(&c, map::to_csv(m).as_bytes())?;
    Ok(vec![p, c])
}

fn write_tables(
    report: &ReproduceReport,
    dir: &Path,
    outs: &mut Outputs,
) -> Result<Vec<PathBuf>, CliError> {
    let repro = &report.tables;
    let mut files = Vec::new();
    let mut put = |name: String, text: String| -> Result<(), CliError> {
        let p = dir.join(name);
        outs.stage(&p, text.as_bytes())?;
        files.push(p);
        Ok(())
    };
    for id in &report.requested {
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
        serde_json::to_string_pretty(&summary_json(report, &[])).unwrap_or_default() + "\n",
    )?;
    Ok(files)
}

/// The report's JSON, with the `files` written (where any).
fn summary_json(report: &ReproduceReport, files: &[PathBuf]) -> serde_json::Value {
    let mut v = to_json(report);
    if let Some(obj) = v.as_object_mut()
        && !files.is_empty()
    {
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
    v
}

/// Stages every table and figure, then renames them all into `dir`.
fn write_all(report: &ReproduceReport, dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let mut outs = Outputs::new();
    let mut files = write_tables(report, dir, &mut outs)?;
    if let Some(FigureData {
        frequency,
        figure10,
        figure3,
        map,
    }) = &report.figures
    {
        for fig in frequency {
            files.extend(frequency_figure(fig, dir, &mut outs)?);
        }
        files.extend(figure10_svg(figure10, dir, &mut outs)?);
        files.extend(figure3_svg(figure3, dir, &mut outs)?);
        files.extend(critical_map(map, dir, &mut outs)?);
    }
    outs.commit()?;
    Ok(files)
}

/// Runs the subcommand: `pipedyn::paper::reproduce_report`, rendered.
pub fn run(args: &ReproduceArgs) -> Result<u8, CliError> {
    if let Some(dir) = &args.out {
        // Checked before any work; created only when there is something to write.
        check_out_dir("--out", dir)?;
    }
    let options = ReproduceOptions {
        tables: args
            .table
            .iter()
            .flat_map(|t| t.0.iter().copied())
            .collect(),
        figures: args.out.is_some() && !args.no_figures,
    };
    // One indicator per stage: "tables", then "figures".
    let watch = Watch::new("", args.json);
    let report = reproduce_report(&options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    let mut files = Vec::new();
    if let Some(dir) = &args.out {
        let created = prepare_out_dir("--out", dir)?;
        crate::outputs::created_dir(created.then_some(dir.as_path()));
        // Still recorded while the files wait for the run's end, so that a
        // failure or a signal before the renames removes the directory too.
        let written = write_all(&report, dir);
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
    let code = if report.within_tolerance {
        EXIT_OK
    } else {
        EXIT_TOLERANCE
    };
    if args.json {
        print_json(summary_json(&report, &files));
        return Ok(code);
    }
    out!("{}", report.tables.to_markdown());
    if report.within_tolerance {
        outln!("All entries within tolerance.");
    } else {
        outln!(
            "{} entries outside tolerance (exit code 1).",
            report.failures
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
