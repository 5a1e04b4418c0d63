//! `pipedyn critical`: the first divergence velocity Γ_l,cr.

use clap::Args;
use pipedyn::accuracy::Discretization;
use serde_json::json;

use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, case_header, case_json, fmt_opt, gamma_max_value,
    print_json,
};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "First divergence (buckling) velocity Γ_l,cr (–): the smallest Γ_l at which the\n\
stiffness matrix K stops being positive definite (Table 1 of the paper), located to 1e-12 by\n\
Brent's method, with the liquid velocity U_l,cr in m/s. `null` / \"none\" if K stays positive\n\
definite up to --gamma-max.";

/// First divergence velocity Γ_l,cr.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct CriticalArgs {
    /// Upper end of the search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case,
    /// 30]
    #[arg(long = "gamma-max", value_name = "G", value_parser = gamma_max_value,
          allow_hyphen_values = true)]
    gamma_max: Option<f64>,

    #[command(flatten)]
    case: CaseArgs,
}

/// Runs the subcommand.
pub fn run(args: &CriticalArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let gamma_max = args.gamma_max.unwrap_or(loaded.case.gamma_max());
    let (model, auto) = Discretization::resolve(&loaded.case)?;
    let units = Units::of(&loaded.case);
    let cr = model.critical_gamma(gamma_max)?;
    let u = cr.and_then(|g| units.u_l(g));
    if args.case.json {
        print_json(&json!({
            "command": "critical",
            "case": case_json(&loaded),
            "gamma_max": gamma_max,
            "gamma_l_cr": cr,
            "u_l_cr_m_per_s": u,
            "discretization": model.describe(),
            "auto_modes": auto.as_ref().map(|a| json!({
                "n_w": a.n_w, "estimate": a.estimate, "quantity": a.quantity,
                "reference_error": a.reference_error,
            })),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!();
    let mut t = Table::new(&["quantity", "value"]).left(0);
    t.row(vec![
        "Γ_l,cr (–)".into(),
        cr.map_or(format!("none up to {gamma_max}"), |g| format!("{g:.6}")),
    ]);
    t.row(vec!["U_l,cr (m/s)".into(), fmt_opt(u, 5)]);
    t.row(vec!["searched Γ_l (–)".into(), format!("[0, {gamma_max}]")]);
    t.row(vec!["discretization".into(), model.describe()]);
    if let Some(a) = &auto {
        t.row(vec![
            "solver.modes = \"auto\"".into(),
            format!(
                "N_W = {} (estimated error {:.2e} on {})",
                a.n_w, a.estimate, a.quantity
            ),
        ]);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}
