//! `pipedyn convergence`: frequencies against the truncation order N_W
//! (the paper's Table 2, for the case given).

use clap::Args;
use pipedyn::stability::{OrderFrequency, StabilityAnalyzer};
use rayon::prelude::*;
use serde_json::json;

use super::frequencies::order_json;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, ModeList, Table, Units, case_header, case_json, fmt, fmt_opt,
    gamma_l_value, mode_list, order_count, print_json, warn,
};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Convergence in the truncation order: the lowest orders' complex frequencies\n\
ω (–, Re ω also in Hz) at one Γ_l for each N_W of --modes (the paper's Table 2 uses Γ_l = 4 and\n\
N_W = 6, 8, 10, 12), with the relative change of Re ω against the largest N_W. The case's own\n\
solver.modes is ignored.";

/// Re ω of the lowest orders at one Γ_l for several N_W.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct ConvergenceArgs {
    /// Dimensionless liquid velocity Γ_l (–), finite, in [0, 1e6]
    #[arg(long = "gamma-l", value_name = "G", default_value = "4", value_parser = gamma_l_value,
          allow_hyphen_values = true)]
    gamma_l: f64,

    /// Truncation orders N_W: a comma list or START:END:STEP, integers in [1, 200]
    #[arg(long, value_name = "LIST", default_value = "6,8,10,12", value_parser = mode_list,
          allow_hyphen_values = true)]
    modes: ModeList,

    /// Number of lowest orders reported [default: 4, capped at the smallest N_W]
    #[arg(long, value_name = "K", value_parser = order_count,
          allow_hyphen_values = true)]
    orders: Option<usize>,

    #[command(flatten)]
    case: CaseArgs,
}

/// Runs the subcommand.
pub fn run(args: &ConvergenceArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let list = &args.modes.0;
    let smallest = list.iter().copied().min().unwrap_or(1);
    let k = args.orders.unwrap_or(4).min(smallest);
    if args.orders.is_some_and(|o| o > smallest) {
        return Err(CliError::Input(format!(
            "--orders = {} is out of range: must be <= the smallest N_W in --modes ({smallest})",
            args.orders.unwrap_or(0)
        )));
    }
    // Validate every N_W before computing.
    let cases = list
        .iter()
        .map(|n| loaded.case.with_override("solver.modes", &n.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    let units = Units::of(&loaded.case);
    let rows: Vec<Result<Vec<OrderFrequency>, String>> = cases
        .par_iter()
        .map(|c| {
            let model = c.model().map_err(|e| e.to_string())?;
            let mut o = StabilityAnalyzer::new(&model)
                .orders(args.gamma_l)
                .map_err(|e| e.to_string())?;
            o.truncate(k);
            Ok(o)
        })
        .collect();
    let failed = rows.iter().filter(|r| r.is_err()).count();
    if failed > 0 {
        warn(&format!(
            "{failed} of {} truncation orders failed",
            rows.len()
        ));
    }
    // Reference: the largest N_W that succeeded.
    let reference = list
        .iter()
        .zip(&rows)
        .filter_map(|(n, r)| r.as_ref().ok().map(|o| (*n, o.clone())))
        .max_by_key(|(n, _)| *n);
    let rel = |o: &[OrderFrequency]| -> Vec<Option<f64>> {
        (0..k)
            .map(|i| {
                let (_, r) = reference.as_ref()?;
                let (a, b) = (o.get(i)?.omega.re, r.get(i)?.omega.re);
                (b != 0.0).then(|| (a - b) / b)
            })
            .collect()
    };
    if args.case.json {
        let out: Vec<_> = list
            .iter()
            .zip(&rows)
            .map(|(n, r)| match r {
                Ok(o) => json!({
                    "modes": n,
                    "orders": o.iter().enumerate().map(|(i, x)| order_json(i, x, &units)).collect::<Vec<_>>(),
                    "re": o.iter().map(|x| x.omega.re).collect::<Vec<_>>(),
                    "im": o.iter().map(|x| super::frequencies::clean(x).im).collect::<Vec<_>>(),
                    "re_hz": o.iter().map(|x| units.hz(x.omega.re)).collect::<Vec<_>>(),
                    "relative_change": rel(o),
                    "error": null,
                }),
                Err(e) => json!({ "modes": n, "orders": [], "re": [], "im": [], "re_hz": [],
                                  "relative_change": [], "error": e }),
            })
            .collect();
        print_json(&json!({
            "command": "convergence",
            "case": case_json(&loaded),
            "gamma_l": args.gamma_l,
            "u_l_m_per_s": units.u_l(args.gamma_l),
            "reference_modes": reference.as_ref().map(|(n, _)| *n),
            "rows": out,
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nRe ω of the lowest {k} orders at Γ_l = {} (U_l = {} m/s) against N_W; Δ is relative to N_W = {}:",
        args.gamma_l,
        fmt_opt(units.u_l(args.gamma_l), 4),
        reference
            .as_ref()
            .map_or("–".into(), |(n, _)| n.to_string())
    );
    let mut headers = vec!["N_W".to_string()];
    for i in 1..=k {
        headers.push(format!("Re ω{i} (–)"));
        headers.push("(Hz)".to_string());
        headers.push(format!("Δ{i} (%)"));
    }
    let mut t = Table::new(&headers);
    for (n, r) in list.iter().zip(&rows) {
        let mut row = vec![n.to_string()];
        match r {
            Ok(o) => {
                let d = rel(o);
                for (i, x) in o.iter().enumerate() {
                    row.push(fmt(x.omega.re, 4));
                    row.push(fmt_opt(units.hz(x.omega.re), 3));
                    row.push(fmt_opt(d[i].map(|v| 100.0 * v), 4));
                }
            }
            Err(e) => row.push(format!("failed: {e}")),
        }
        t.row(row);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}
