//! `pipedyn critical`: the first loss of stability Γ_l,cr, with its kind,
//! mode order and ω at onset.

use clap::Args;
use pipedyn::critical::{CriticalOptions, critical};
use pipedyn::run::Monitor;
use pipedyn::stability::InstabilityKind;

use crate::common::GammaMaxArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, case_header, command_json, fmt_opt, pm, print_json,
    warn_all,
};
use crate::progress::Watch;

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "First loss of stability Γ_l,cr (–): the smallest Γ_l at which any root ω of\n\
the system grows (Im ω < 0; docs/model.md §10), with its kind (divergence: Re ω = 0, e.g.\n\
buckling when K stops being positive definite, Table 1 of the paper; flutter: Re ω ≠ 0, e.g.\n\
the hanging cantilever), its mode order and ω at onset, and U_l,cr in m/s. For the paper's\n\
gyroscopic conservative pipe with K(0) > 0 this is the first divergence, found directly (the\n\
Kelvin–Tait–Chetaev shortcut, docs/model.md §12). The first divergence alone (det K = 0) is also\n\
reported. `null` / \"none\" if the system stays stable up to --gamma-max. Any other system is\n\
scanned every 0.05 in Γ_l before refining: an unstable window narrower than that can be\n\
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

/// Runs the subcommand: `pipedyn::critical::critical`, rendered.
pub fn run(args: &CriticalArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let options = CriticalOptions {
        gamma_max: args.search.gamma_max,
    };
    let watch = Watch::new("critical", args.case.json);
    let report = critical(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    warn_all(&report.warnings);
    if args.case.json {
        print_json(command_json("critical", &report));
        return Ok(EXIT_OK);
    }
    let r = &report;
    let e = &r.error_estimate;
    let gamma_max = r.gamma_max;
    let kind = r.kind.map(|k| match k {
        InstabilityKind::Divergence => "divergence",
        InstabilityKind::Flutter => "flutter",
    });
    out!("{}", case_header(&loaded));
    outln!();
    let mut t = Table::new(&["quantity", "value"]).left(0);
    t.row(vec![
        "Γ_l,cr (–)".into(),
        match (r.gamma_l_cr, r.decided) {
            (Some(g), _) => format!("{g:.6}{}", pm(&loaded, e.gamma_l_cr)),
            (None, true) => format!("none up to {gamma_max}"),
            (None, false) => "undecided (see the warning)".into(),
        },
    ]);
    t.row(vec!["U_l,cr (m/s)".into(), fmt_opt(r.u_l_cr_m_per_s, 5)]);
    if let (Some(order), Some(mode), Some(omega)) = (r.order, r.mode, r.omega) {
        t.row(vec![
            "kind at onset".into(),
            match r.coupled_with {
                Some(c) => format!(
                    "{} of modes {} and {} (coupled; order {order})",
                    kind.unwrap_or("–"),
                    mode.min(c),
                    mode.max(c),
                ),
                None => format!("{} of mode {mode} (order {order})", kind.unwrap_or("–")),
            },
        ]);
        let flutter = r.kind == Some(InstabilityKind::Flutter);
        t.row(vec![
            "ω at onset (–)".into(),
            format!(
                "{:.6} {:+.3e}i{}",
                omega.re,
                omega.im,
                if flutter {
                    pm(&loaded, e.omega)
                } else {
                    String::new()
                }
            ),
        ]);
    }
    t.row(vec![
        "first divergence Γ_l (–)".into(),
        r.gamma_l_divergence
            .map_or(format!("none up to {gamma_max}"), |g| {
                format!("{g:.6}{}", pm(&loaded, e.gamma_l_divergence))
            }),
    ]);
    t.row(vec!["searched Γ_l (–)".into(), format!("[0, {gamma_max}]")]);
    t.row(vec!["discretization".into(), r.discretization.clone()]);
    if let Some(est) = &r.estimate {
        t.row(vec!["error estimate from".into(), est.ladder.clone()]);
    }
    if let Some(a) = &loaded.auto {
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
