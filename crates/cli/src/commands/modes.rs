//! `pipedyn modes`: the eigenvalues μ_i of the end conditions.

use clap::Args;
use pipedyn::modes::{ModesOptions, modes};

use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, case_header, command_json, fmt, fmt_opt, print_json,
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

/// Runs the subcommand: `pipedyn::modes::modes`, rendered.
pub fn run(args: &ModesArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let report = modes(&loaded, &ModesOptions::default())?;
    if args.case.json {
        print_json(command_json("modes", &report));
        return Ok(EXIT_OK);
    }
    let r = &report;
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
    for (i, m) in r.mu.iter().enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            fmt(*m, 10),
            fmt(r.mu_over_pi[i], 6),
            fmt(r.beam_omega[i], 4),
            fmt_opt(r.beam_hz[i], 3),
            match (r.estimate.is_some(), r.error_estimate[i]) {
                (false, _) => "–".into(),
                (true, Some(e)) => format!("{e:.1e}"),
                (true, None) => "?".into(),
            },
        ]);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}
