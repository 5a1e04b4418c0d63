//! `pipedyn compare-slip`: the first loss of stability Γ_l,cr against ε_g
//! for every registered slip model (`--divergence-only`: the first
//! divergence alone).

use std::fmt::Write as _;

use clap::Args;
use pipedyn::Case;
use pipedyn::accuracy::Discretization;
use pipedyn::estimate::ErrorEstimate;
use pipedyn::flow::slip_models;
use pipedyn::map::{Onset, Search, onset_error, parse_values};
use pipedyn::stability::{
    Instability, critical_gamma, first_instability, is_symmetric, min_stiffness_eigenvalue,
};
use pipedyn::transform::{GittOperators, TruncatedModel};
use rayon::prelude::*;
use serde_json::json;
use toml::Value;

use crate::common::onset::short;
use crate::common::{
    CliError, EXIT_COMPUTE, EXIT_OK, OnsetColumns, Table, case_header, case_json, check_worst,
    csv_field, csv_num, estimate_json, ladder_json, onset_json, print_json, warn,
};
use crate::common::{CriticalSearchArgs, OutputFiles, files_json, report_written};
use crate::plot::{Panel, Series, Style, figure, order_color};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "The first loss of stability Γ_l,cr (–) against the gas volume fraction ε_g for\n\
every registered slip model, on the case's pipe and end conditions (default: the paper's), in\n\
parallel, with its kind (D divergence, F flutter) and the mode that goes unstable; ω at onset in --json and\n\
--out. Each point is the case with fluid.slip = MODEL (the model's default parameters; the\n\
case's own slip_params for the case's own model) and fluid.eps_g = E, solved as `pipedyn\n\
critical` solves it. A model that needs parameters it has no default for (drift-flux) is listed\n\
as skipped unless it is the case's model. For a velocity-dependent model (woldesemayat-ghajar,\n\
drift-flux with V_gj ≠ 0) the flow state is evaluated at every Γ_l. --divergence-only: the\n\
first divergence alone (det K = 0), blind to flutter; a velocity-dependent Γ_l,cr is then\n\
checked by sampling λ_min(K) at 64 points below it where K is symmetric (a sign change there is\n\
reported as a failure, not hidden). Needs a case with [pipe] and [fluid] (a [dimensionless]\n\
case has no slip model: exit 2). Exit 3 if any point failed (after printing every result).";

/// The first loss of stability against ε_g for every slip model.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_max", |a| a.help(
    "Upper end of each search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case, 30]")))]
#[command(mut_arg("out", |a| a.help("Write the results as CSV (model, eps_g, gamma_l_cr, kind, order, omega_re, omega_im, error) to FILE (atomically)")))]
#[command(mut_arg("plot", |a| a.help("Write the figure Γ_l,cr against ε_g to FILE.svg")))]
pub struct CompareSlipArgs {
    /// ε_g values: START:END:STEP or a comma list, each in (0, 1)
    #[arg(long = "eps-g", value_name = "A:B:STEP", default_value = "0.05:0.95:0.05",
          value_parser = eps_values)]
    eps_g: EpsValues,

    /// Search the first divergence alone (det K = 0, blind to flutter), as
    /// earlier versions did
    #[arg(long)]
    divergence_only: bool,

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

/// One model's row: the onset (or why not) at each ε_g.
struct ModelRow {
    name: &'static str,
    constant: Option<bool>,
    skipped: Option<String>,
    points: Vec<Result<Option<Onset>, String>>,
    /// The estimated error of each point's Γ_l,cr (empty without
    /// estimates).
    errors: Vec<Option<ErrorEstimate>>,
}

/// Γ_l,cr of a point's result.
fn gamma(p: &Result<Option<Onset>, String>) -> Option<f64> {
    p.as_ref().ok()?.as_ref().map(Onset::gamma_l)
}

/// The first instability of a point's result, if it has one.
fn instability(p: &Result<Option<Onset>, String>) -> Option<&Instability> {
    p.as_ref().ok()?.as_ref()?.instability()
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

/// The first instability at one point, by the case's own discretization
/// (its solver.method, solver.modes and [[terms]]), as `pipedyn critical`.
fn first_onset(variant: &Case, gamma_max: f64) -> Result<Option<Onset>, String> {
    let model = Discretization::of(variant).map_err(|e| e.to_string())?;
    let first = first_instability(&model, gamma_max).map_err(|e| e.to_string())?;
    Ok(first.map(Onset::Instability))
}

/// The first divergence at one point (`--divergence-only`), on the case's
/// GITT operators.
fn divergence(
    variant: &Case,
    operators: &GittOperators,
    gamma_max: f64,
) -> Result<Option<Onset>, String> {
    let state = variant.state().clone();
    let constant = state.is_constant();
    let model = operators.bind(state);
    let cr = critical_gamma(&model, gamma_max).map_err(|e| e.to_string())?;
    if !constant {
        check_single_crossing(&model, cr.unwrap_or(gamma_max))?;
    }
    Ok(cr.map(Onset::Divergence))
}

/// critical_gamma's single-crossing argument needs K symmetric and affine
/// in ΣΓ²; with γ varying along Γ_l it does not hold, so look for a missed
/// earlier crossing: λ_min(K) at [`CHECK_SAMPLES`] points below `end`.
/// Where K is not symmetric (a free end, docs/model.md §10.3) λ_min of its
/// symmetric part says nothing about det K = 0, and critical_gamma took
/// its det K scan (every 0.05 in Γ_l, no concavity argument): no check.
fn check_single_crossing(model: &TruncatedModel, end: f64) -> Result<(), String> {
    // Any N × N matrix will do as the work buffer.
    let mut work = model.system(0.0).stiffness;
    for k in 0..CHECK_SAMPLES {
        let g = end * k as f64 / CHECK_SAMPLES as f64;
        model.stiffness_into(g, &mut work);
        if !is_symmetric(&work) {
            return Ok(());
        }
        let lambda = min_stiffness_eigenvalue(model, g, &mut work).map_err(|e| e.to_string())?;
        if lambda <= 0.0 {
            return Err(format!(
                "K is not positive definite at Γ_l = {g} below the root found; \
                 the divergence is not single-crossing"
            ));
        }
    }
    Ok(())
}

fn compute(
    case: &Case,
    eps: &[f64],
    gamma_max: f64,
    divergence_only: bool,
    with_estimates: bool,
) -> Result<Vec<ModelRow>, CliError> {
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
                    errors: Vec::new(),
                };
            }
            let constant = probe.as_ref().ok().map(|c| c.state().is_constant());
            let search = if divergence_only {
                Search::FirstDivergence
            } else {
                Search::FirstInstability
            };
            let (points, errors): (Vec<_>, Vec<_>) = eps
                .par_iter()
                .map(|&e| {
                    let v = match variant(case, entry.name, e) {
                        Ok(v) => v,
                        Err(why) => return (Err(why), None),
                    };
                    let p = if divergence_only {
                        divergence(&v, &operators, gamma_max)
                    } else {
                        first_onset(&v, gamma_max)
                    };
                    // The same search on the ladder's coarser companions.
                    let err = match (&p, with_estimates) {
                        (Ok(Some(o)), true) => onset_error(&v, gamma_max, search, Some(o)),
                        _ => None,
                    };
                    (p, err)
                })
                .unzip();
            ModelRow {
                name: entry.name,
                constant,
                skipped: None,
                points,
                errors: if with_estimates { errors } else { Vec::new() },
            }
        })
        .collect();
    Ok(rows)
}

fn to_csv(rows: &[ModelRow], eps: &[f64], divergence_only: bool) -> String {
    let onset = (!divergence_only).then(|| {
        OnsetColumns::of(
            rows.iter()
                .flat_map(|r| r.points.iter().filter_map(instability)),
        )
    });
    let mut s = format!(
        "model,eps_g,gamma_l_cr,error_estimate,{}error\n",
        onset.as_ref().map_or(String::new(), |c| c.header() + ",")
    );
    for row in rows.iter().filter(|r| r.skipped.is_none()) {
        for (i, (e, p)) in eps.iter().zip(&row.points).enumerate() {
            let estimate = row.errors.get(i).copied().flatten().map(|e| e.error);
            let cells = onset
                .as_ref()
                .map_or(String::new(), |c| c.row(instability(p)) + ",");
            let error = p.as_ref().err().map_or(String::new(), |e| csv_field(e));
            let _ = writeln!(
                s,
                "{},{e},{},{},{cells}{error}",
                row.name,
                csv_num(gamma(p)),
                csv_num(estimate)
            );
        }
    }
    s
}

fn to_svg(
    rows: &[ModelRow],
    eps: &[f64],
    case: &Case,
    gamma_max: f64,
    divergence_only: bool,
) -> Result<String, CliError> {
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
                .map(|(&e, p)| (e, gamma(p).unwrap_or(f64::NAN)))
                .collect(),
        })
        .collect();
    let panel = Panel {
        x_label: "ε_g, gas volume fraction (–)".into(),
        y_label: "Γ_l,cr (–)".into(),
        series,
        ..Panel::default()
    };
    let what = if divergence_only {
        "First divergence velocity"
    } else {
        "First instability"
    };
    let title = format!(
        "{what} Γ_l,cr by slip model ({}, {}; N_W = {}, Γ_l ≤ {gamma_max})",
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
    if case.pipe().is_none() {
        return Err(CliError::Input(
            "compare-slip needs a case with [pipe] and [fluid]: a [dimensionless] case gives \
             the groups β and γ directly and has no slip model to compare"
                .into(),
        ));
    }
    let eps = &args.eps_g.0;
    let only = args.divergence_only;
    let rows = compute(case, eps, gamma_max, only, loaded.estimate)?;
    check_worst(
        &loaded,
        &rows
            .iter()
            .flat_map(|r| {
                eps.iter().enumerate().filter_map(move |(i, e)| {
                    gamma(r.points.get(i)?)?;
                    Some((
                        format!("Γ_l,cr of {} at ε_g = {e}", r.name),
                        r.errors.get(i).copied().flatten(),
                    ))
                })
            })
            .collect::<Vec<_>>(),
    );
    let failed: usize = rows
        .iter()
        .map(|r| r.points.iter().filter(|p| p.is_err()).count())
        .sum();
    if failed > 0 {
        warn(&format!("{failed} points failed (marked in the output)"));
    }
    let ladder = loaded
        .estimate
        .then(|| pipedyn::estimate::Ladder::of(case, case.orders()));
    let svg = plot
        .as_ref()
        .map(|_| to_svg(&rows, eps, case, gamma_max, only))
        .transpose()?;
    // All or nothing: both files are staged, then renamed together.
    let mut files = crate::outputs::Outputs::new();
    if let Some(f) = &out {
        files.stage(&f.0, to_csv(&rows, eps, only).as_bytes())?;
    }
    if let (Some(f), Some(svg)) = (&plot, &svg) {
        files.stage(&f.0, svg.as_bytes())?;
    }
    files.commit()?;
    // Every result is printed; a failed point still fails the command.
    let code = if failed > 0 { EXIT_COMPUTE } else { EXIT_OK };
    if args.common.case.json {
        let models: Vec<_> = rows
            .iter()
            .map(|r| {
                let mut m = json!({
                    "model": r.name,
                    "velocity_dependent": r.constant.map(|c| !c),
                    "skipped": r.skipped,
                    "gamma_l_cr": r.points.iter().map(gamma).collect::<Vec<_>>(),
                    "errors": r.points.iter().map(|p| p.clone().err()).collect::<Vec<_>>(),
                    "error_estimate": (0..r.points.len())
                        .map(|i| estimate_json(r.errors.get(i).copied().flatten()))
                        .collect::<Vec<_>>(),
                });
                if !only && let Some(obj) = m.as_object_mut() {
                    // One object per ε_g: kind, order, ω and every other
                    // field of the onset (null without one).
                    let onsets: Vec<_> = r
                        .points
                        .iter()
                        .map(|p| onset_json(instability(p)))
                        .collect();
                    obj.insert("onset".into(), json!(onsets));
                    let kinds: Vec<_> = r
                        .points
                        .iter()
                        .map(|p| instability(p).map(|i| i.kind.name()))
                        .collect();
                    obj.insert("kind".into(), json!(kinds));
                }
                m
            })
            .collect();
        print_json(json!({
            "command": "compare-slip",
            "case": case_json(&loaded),
            "gamma_max": gamma_max,
            "search": if only { "first_divergence" } else { "first_instability" },
            "eps_g": eps,
            "models": models,
            "failed": failed,
            "estimate": ladder_json(&loaded, ladder.as_ref()),
            "files": files_json(&[("csv", &out), ("plot", &plot)]),
        }));
        return Ok(code);
    }
    out!("{}", case_header(&loaded));
    if only {
        outln!(
            "\nΓ_l,cr (–) on [0, {gamma_max}] by slip model; \"none\": no divergence; \"failed\": see below; * velocity-dependent"
        );
    } else {
        outln!(
            "\nΓ_l,cr (–) of the first instability on [0, {gamma_max}] by slip model; D divergence, \
             F flutter, with the mode that goes unstable, m1, m2, … (its order and ω at onset: --json, --out); \"none\": stable; \
             \"failed\": see below; * velocity-dependent"
        );
    }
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
            Ok(Some(Onset::Instability(f))) => format!("{:.4} {}", f.gamma_l, short(f)),
            Ok(Some(o)) => format!("{:.4}", o.gamma_l()),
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
    if let Some(l) = &ladder {
        let worst = rows
            .iter()
            .flat_map(|r| r.errors.iter().flatten().map(|e| e.error))
            .fold(0.0, f64::max);
        outln!(
            "Largest estimated error of Γ_l,cr: {worst:.1e}; from {} (docs/model.md §17).",
            l.describe()
        );
    }
    report_written(&[("CSV", &out), ("figure", &plot)]);
    Ok(code)
}
