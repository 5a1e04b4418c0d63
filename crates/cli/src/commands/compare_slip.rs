//! `pipedyn compare-slip`: Γ_l,cr against ε_g for every registered slip model.

use std::fmt::Write as _;

use clap::Args;
use pipedyn::Case;
use pipedyn::flow::slip_models;
use pipedyn::map::parse_values;
use pipedyn::stability::{critical_gamma, min_stiffness_eigenvalue};
use pipedyn::transform::GittOperators;
use rayon::prelude::*;
use serde_json::json;
use toml::Value;

use crate::common::{
    CliError, EXIT_OK, Table, case_header, case_json, csv_field, csv_num, print_json, warn,
};
use crate::common::{CriticalSearchArgs, OutputFiles, files_json, report_written};
use crate::plot::{Panel, Series, Style, figure, order_color};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "The first divergence velocity Γ_l,cr (–) against the gas volume fraction ε_g for\n\
every registered slip model, on the case's pipe and end conditions (default: the paper's),\n\
in parallel. Each point is the case with fluid.slip = MODEL (the model's default parameters;\n\
the case's own slip_params for the case's own model) and fluid.eps_g = E. A model that needs\n\
parameters it has no default for (drift-flux) is listed as skipped unless it is the case's\n\
model. For a velocity-dependent model (woldesemayat-ghajar, drift-flux with V_gj ≠ 0) the\n\
flow state is evaluated at every Γ_l, and Γ_l,cr is checked by sampling λ_min(K) at 64\n\
points below it (a sign change there is reported as a failure, not hidden).";

/// Γ_l,cr against ε_g for every slip model.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_max", |a| a.help(
    "Upper end of each search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case, 30]")))]
#[command(mut_arg("out", |a| a.help("Write the results as CSV (model, eps_g, gamma_l_cr, error) to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help("Write the figure Γ_l,cr against ε_g to FILE.svg")))]
pub struct CompareSlipArgs {
    /// ε_g values: START:END:STEP or a comma list, each in (0, 1)
    #[arg(long = "eps-g", value_name = "A:B:STEP", default_value = "0.05:0.95:0.05",
          value_parser = eps_values)]
    eps_g: EpsValues,

    #[command(flatten)]
    common: CriticalSearchArgs,
}

/// Parsed `--eps-g` values.
#[derive(Clone, Debug)]
pub struct EpsValues(Vec<f64>);

fn eps_values(s: &str) -> Result<EpsValues, String> {
    let values = parse_values(s, 1000).map_err(|e| e.to_string())?;
    if let Some(bad) = values.iter().find(|v| !(**v > 0.0 && **v < 1.0)) {
        return Err(format!(
            "ε_g = {bad} is out of range: each value must be in (0, 1)"
        ));
    }
    Ok(EpsValues(values))
}

/// One model's row: Γ_l,cr (or why not) at each ε_g.
struct ModelRow {
    name: &'static str,
    constant: Option<bool>,
    skipped: Option<String>,
    points: Vec<Result<Option<f64>, String>>,
}

/// The case with slip model `name` and ε_g = `eps_g`.
fn variant(case: &Case, name: &str, eps_g: f64) -> Result<Case, String> {
    let mut raw = case.table().clone();
    let Some(Value::Table(fluid)) = raw.get_mut("fluid") else {
        return Err("the case has no [fluid] table".into());
    };
    let own = fluid.get("slip").and_then(Value::as_str) == Some(name);
    if !own {
        fluid.remove("slip_params");
        fluid.insert("slip".into(), Value::String(name.into()));
    }
    for key in ["quality", "mass_flow_gas", "mass_flow_liquid"] {
        fluid.remove(key);
    }
    fluid.insert("eps_g".into(), Value::Float(eps_g));
    Case::from_table(raw).map_err(|e| e.to_string())
}

/// Samples below a velocity-dependent Γ_l,cr that must all be positive.
const CHECK_SAMPLES: usize = 64;

fn point(
    case: &Case,
    operators: &GittOperators,
    name: &str,
    eps_g: f64,
    gamma_max: f64,
) -> Result<Option<f64>, String> {
    let variant = variant(case, name, eps_g)?;
    let state = variant.state().clone();
    let constant = state.is_constant();
    let model = operators.bind(state);
    let cr = critical_gamma(&model, gamma_max).map_err(|e| e.to_string())?;
    if !constant {
        // critical_gamma's single-crossing argument needs K affine in ΣΓ²;
        // with γ varying along Γ_l it does not hold, so look for a missed
        // earlier crossing.
        let end = cr.unwrap_or(gamma_max);
        // Any N × N matrix will do as the work buffer.
        let mut work = model.system(0.0).stiffness;
        for k in 0..CHECK_SAMPLES {
            let g = end * k as f64 / CHECK_SAMPLES as f64;
            let lambda =
                min_stiffness_eigenvalue(&model, g, &mut work).map_err(|e| e.to_string())?;
            if lambda <= 0.0 {
                return Err(format!(
                    "K is not positive definite at Γ_l = {g} below the root found; \
                     the divergence is not single-crossing"
                ));
            }
        }
    }
    Ok(cr)
}

fn compute(case: &Case, eps: &[f64], gamma_max: f64) -> Result<Vec<ModelRow>, CliError> {
    let operators = GittOperators::assemble(&case.beam_modes()?);
    let rows: Vec<ModelRow> = slip_models()
        .collect::<Vec<_>>()
        .into_par_iter()
        .map(|entry| {
            let probe = variant(case, entry.name, eps[0]);
            if let Err(e) = &probe
                && (e.contains("fluid.slip_params") || e.contains("invalid parameters"))
            {
                return ModelRow {
                    name: entry.name,
                    constant: None,
                    skipped: Some(e.clone()),
                    points: Vec::new(),
                };
            }
            let constant = probe.as_ref().ok().map(|c| c.state().is_constant());
            let points = eps
                .par_iter()
                .map(|&e| point(case, &operators, entry.name, e, gamma_max))
                .collect();
            ModelRow {
                name: entry.name,
                constant,
                skipped: None,
                points,
            }
        })
        .collect();
    Ok(rows)
}

fn to_csv(rows: &[ModelRow], eps: &[f64]) -> String {
    let mut s = String::from("model,eps_g,gamma_l_cr,error\n");
    for row in rows.iter().filter(|r| r.skipped.is_none()) {
        for (e, p) in eps.iter().zip(&row.points) {
            match p {
                Ok(g) => {
                    let _ = writeln!(s, "{},{e},{},", row.name, csv_num(*g));
                }
                Err(err) => {
                    let _ = writeln!(s, "{},{e},,{}", row.name, csv_field(err));
                }
            }
        }
    }
    s
}

fn to_svg(rows: &[ModelRow], eps: &[f64], case: &Case, gamma_max: f64) -> Result<String, CliError> {
    let series: Vec<Series> = rows
        .iter()
        .filter(|r| r.skipped.is_none())
        .enumerate()
        .map(|(k, row)| Series {
            name: row.name.to_string(),
            color: order_color(k),
            style: Style::Line,
            points: eps
                .iter()
                .zip(&row.points)
                .map(|(&e, p)| (e, p.clone().ok().flatten().unwrap_or(f64::NAN)))
                .collect(),
        })
        .collect();
    let panel = Panel {
        x_label: "ε_g, gas volume fraction (–)".into(),
        y_label: "Γ_l,cr (–)".into(),
        series,
        ..Panel::default()
    };
    let title = format!(
        "First divergence velocity Γ_l,cr by slip model ({}, {}; N_W = {}, Γ_l ≤ {gamma_max})",
        case.top().describe(),
        case.bottom().describe(),
        case.n_w()
    );
    figure(&title, &[panel], 900, 560).map_err(CliError::Compute)
}

/// Runs the subcommand.
pub fn run(args: &CompareSlipArgs) -> Result<u8, CliError> {
    let (loaded, OutputFiles { csv: out, plot }, gamma_max) = args.common.prepare()?;
    let case = &loaded.case;
    let eps = &args.eps_g.0;
    let rows = compute(case, eps, gamma_max)?;
    let failed: usize = rows
        .iter()
        .map(|r| r.points.iter().filter(|p| p.is_err()).count())
        .sum();
    if failed > 0 {
        warn(&format!("{failed} points failed (marked in the output)"));
    }
    let svg = plot
        .as_ref()
        .map(|_| to_svg(&rows, eps, case, gamma_max))
        .transpose()?;
    // All or nothing: both files are staged, then renamed together.
    let mut files = crate::outputs::Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(&rows, eps).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    if args.common.case.json {
        let models: Vec<_> = rows
            .iter()
            .map(|r| {
                json!({
                    "model": r.name,
                    "velocity_dependent": r.constant.map(|c| !c),
                    "skipped": r.skipped,
                    "gamma_l_cr": r.points.iter().map(|p| p.clone().ok().flatten()).collect::<Vec<_>>(),
                    "errors": r.points.iter().map(|p| p.clone().err()).collect::<Vec<_>>(),
                })
            })
            .collect();
        print_json(json!({
            "command": "compare-slip",
            "case": case_json(&loaded),
            "gamma_max": gamma_max,
            "eps_g": eps,
            "models": models,
            "failed": failed,
            "files": files_json(&[("csv", &out), ("plot", &plot)]),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nΓ_l,cr (–) on [0, {gamma_max}] by slip model; \"none\": no divergence; \"failed\": see below; * velocity-dependent"
    );
    let shown: Vec<&ModelRow> = rows.iter().filter(|r| r.skipped.is_none()).collect();
    let mut headers = vec!["ε_g".to_string()];
    headers.extend(shown.iter().map(|r| {
        let star = if r.constant == Some(false) { "*" } else { "" };
        format!("{}{star}", r.name)
    }));
    let mut t = Table::new(&headers);
    for (i, e) in eps.iter().enumerate() {
        let mut row = vec![format!("{e}")];
        row.extend(shown.iter().map(|r| match &r.points[i] {
            Ok(Some(g)) => format!("{g:.4}"),
            Ok(None) => "none".into(),
            Err(_) => "failed".into(),
        }));
        t.row(row);
    }
    out!("{}", t.render());
    for r in &rows {
        if let Some(why) = &r.skipped {
            outln!("  skipped {}: {why}", r.name);
        }
        for (e, p) in eps.iter().zip(&r.points) {
            if let Err(err) = p {
                outln!("  {} failed at ε_g = {e}: {err}", r.name);
            }
        }
    }
    report_written(&[("CSV", &out), ("figure", &plot)]);
    Ok(EXIT_OK)
}
