//! `pipedyn modes`: the eigenvalues μ_i of the end conditions.

use clap::Args;
use serde_json::json;

use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, case_header, case_json, fmt, fmt_opt, print_json,
};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Eigenvalues μ_i (–) of the auxiliary problem X'''' = μ⁴X on (0, 1) with the case's\n\
end conditions, i = 1..N_W (solver.modes). Also shown: μ_i/π, and the frequency μ_i² (–) of the\n\
bare beam (no flow, no gravity) with its value in Hz.";

/// Eigenvalues μ_i of X'''' = μ⁴X with the case's end conditions.
#[derive(Args, Debug)]
pub struct ModesArgs {
    #[command(flatten)]
    case: CaseArgs,
}

/// Runs the subcommand.
pub fn run(args: &ModesArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let modes = loaded.case.beam_modes()?;
    let units = Units::of(&loaded.case);
    let mu = modes.mu().to_vec();
    let beam: Vec<f64> = mu.iter().map(|m| m * m).collect();
    let hz: Vec<Option<f64>> = beam.iter().map(|w| units.hz(*w)).collect();
    let errors = if loaded.estimate {
        pipedyn::estimate::mode_errors(&loaded.case, &mu)
    } else {
        vec![None; mu.len()]
    };
    if args.case.json {
        print_json(json!({
            "command": "modes",
            "case": case_json(&loaded),
            "mu": mu,
            "mu_over_pi": mu.iter().map(|m| m / std::f64::consts::PI).collect::<Vec<_>>(),
            "beam_omega": beam,
            "beam_hz": hz,
            "error_estimate": errors,
            "estimate": loaded.estimate.then(|| json!({"method": "newton step on the characteristic determinant"})),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!();
    let mut t = Table::new(&[
        "i",
        "μ_i (–)",
        "μ_i/π (–)",
        "μ_i² (–)",
        "μ_i² in Hz (no flow, no gravity)",
        "± μ_i (–)",
    ]);
    for (i, m) in mu.iter().enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            fmt(*m, 10),
            fmt(m / std::f64::consts::PI, 6),
            fmt(beam[i], 4),
            fmt_opt(hz[i], 3),
            match (loaded.estimate, errors[i]) {
                (false, _) => "–".into(),
                (true, Some(e)) => format!("{e:.1e}"),
                (true, None) => "?".into(),
            },
        ]);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}
