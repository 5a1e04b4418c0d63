//! `pipedyn critical`: the first loss of stability Γ_l,cr, with its kind,
//! mode order and ω at onset.

use clap::Args;
use pipedyn::accuracy::Discretization;
use pipedyn::stability::{InstabilityKind, StabilityError, first_instability};
use serde_json::json;

use crate::common::GammaMaxArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, auto_json, case_header, case_json, check_estimate,
    estimate_json, fmt_opt, ladder_json, pm, print_json,
};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "First loss of stability Γ_l,cr (–): the smallest Γ_l at which any root ω of\n\
the system grows (Im ω < 0; docs/model.md §10), with its kind (divergence: Re ω = 0, e.g.\n\
buckling when K stops being positive definite, Table 1 of the paper; flutter: Re ω ≠ 0, e.g.\n\
the hanging cantilever), its mode order and ω at onset, and U_l,cr in m/s. For the paper's\n\
gyroscopic conservative pipe this is the first divergence. The first divergence alone (det K = 0)\n\
is also reported. `null` / \"none\" if the system stays stable up to --gamma-max. The growth\n\
scan samples every 0.05 in Γ_l before refining: an unstable window narrower than that can be\n\
missed. A system whose neutral roots cannot be classified is refused (exit 3), never guessed.";

/// First loss of stability Γ_l,cr.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct CriticalArgs {
    #[command(flatten)]
    search: GammaMaxArg,

    #[command(flatten)]
    case: CaseArgs,
}

/// Runs the subcommand.
pub fn run(args: &CriticalArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let gamma_max = args.search.gamma_max.unwrap_or(loaded.case.gamma_max());
    // `solver.modes = "auto"` was resolved when the case was loaded.
    let model = Discretization::of(&loaded.case)?;
    let auto = loaded.auto.as_ref();
    let units = Units::of(&loaded.case);
    // Neutral roots whose sign of Im ω cannot be decided are refused
    // (exit 3), never reported as "stable": a script must not read them so.
    let first = match first_instability(&model, gamma_max) {
        Ok(first) => first,
        Err(e @ StabilityError::Undecided { .. }) => {
            return Err(CliError::Compute(format!(
                "the first loss of stability cannot be decided for this system ({e}); \
                 try more modes (solver.modes) or another solver.method"
            )));
        }
        Err(e) => return Err(e.into()),
    };
    let decided = true;
    let divergence = model.critical_gamma(gamma_max)?;
    let errors = if loaded.estimate {
        Some(pipedyn::estimate::critical_errors(
            &loaded.case,
            gamma_max,
            first.as_ref(),
            divergence,
        )?)
    } else {
        None
    };
    let (e_cr, e_omega, e_div) = errors.map_or((None, None, None), |e| {
        (e.gamma_l_cr, e.omega, e.gamma_l_divergence)
    });
    let cr = first.as_ref().map(|i| i.gamma_l);
    check_estimate(&loaded, "Γ_l,cr", e_cr, cr.is_some());
    let flutter = first
        .as_ref()
        .is_some_and(|i| i.kind == InstabilityKind::Flutter);
    check_estimate(&loaded, "ω at onset", e_omega, flutter);
    check_estimate(&loaded, "the first divergence", e_div, divergence.is_some());
    let u = cr.and_then(|g| units.u_l(g));
    let kind = first.as_ref().map(|i| match i.kind {
        InstabilityKind::Divergence => "divergence",
        InstabilityKind::Flutter => "flutter",
    });
    if args.case.json {
        print_json(json!({
            "command": "critical",
            "case": case_json(&loaded),
            "gamma_max": gamma_max,
            "gamma_l_cr": cr,
            "u_l_cr_m_per_s": u,
            "kind": kind,
            "decided": decided,
            "order": first.as_ref().map(|i| i.order),
            "mode": first.as_ref().map(|i| i.mode),
            "coupled_with": first.as_ref().and_then(|i| i.coupled_with),
            "omega": first.as_ref().map(|i| json!({"re": i.omega.re, "im": i.omega.im})),
            "gamma_l_divergence": divergence,
            "discretization": model.describe(),
            "auto_modes": auto.map(auto_json),
            "error_estimate": json!({
                "gamma_l_cr": estimate_json(e_cr),
                "omega": estimate_json(e_omega),
                "gamma_l_divergence": estimate_json(e_div),
            }),
            "estimate": ladder_json(&loaded, errors.as_ref().map(|e| &e.ladder)),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!();
    let mut t = Table::new(&["quantity", "value"]).left(0);
    t.row(vec![
        "Γ_l,cr (–)".into(),
        match (cr, decided) {
            (Some(g), _) => format!("{g:.6}{}", pm(&loaded, e_cr)),
            (None, true) => format!("none up to {gamma_max}"),
            (None, false) => "undecided (see the warning)".into(),
        },
    ]);
    t.row(vec!["U_l,cr (m/s)".into(), fmt_opt(u, 5)]);
    if let Some(i) = &first {
        t.row(vec![
            "kind at onset".into(),
            match i.coupled_with {
                Some(c) => format!(
                    "{} of modes {} and {} (coupled; order {})",
                    kind.unwrap_or("–"),
                    i.mode.min(c),
                    i.mode.max(c),
                    i.order
                ),
                None => format!(
                    "{} of mode {} (order {})",
                    kind.unwrap_or("–"),
                    i.mode,
                    i.order
                ),
            },
        ]);
        t.row(vec![
            "ω at onset (–)".into(),
            format!(
                "{:.6} {:+.3e}i{}",
                i.omega.re,
                i.omega.im,
                if flutter {
                    pm(&loaded, e_omega)
                } else {
                    String::new()
                }
            ),
        ]);
    }
    t.row(vec![
        "first divergence Γ_l (–)".into(),
        divergence.map_or(format!("none up to {gamma_max}"), |g| {
            format!("{g:.6}{}", pm(&loaded, e_div))
        }),
    ]);
    t.row(vec!["searched Γ_l (–)".into(), format!("[0, {gamma_max}]")]);
    t.row(vec!["discretization".into(), model.describe()]);
    if let Some(e) = &errors {
        t.row(vec!["error estimate from".into(), e.ladder.describe()]);
    }
    if let Some(a) = auto {
        t.row(vec![
            "solver.modes = \"auto\"".into(),
            format!(
                "{} (estimated error {:.2e} on {})",
                a.case_label(),
                a.estimate,
                a.quantity
            ),
        ]);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}
