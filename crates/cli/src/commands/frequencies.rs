//! `pipedyn frequencies`: the complex frequencies at one Γ_l.

use clap::Args;
use pipedyn::frequencies::{FrequenciesOptions, frequencies};
use pipedyn::report::OrderOmega;
use pipedyn::stability::{ComplexFrequency, OrderFrequency, Slot};

use crate::common::GammaLArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, case_header, command_json, fmt, fmt_opt, print_json,
    warn_all,
};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Complex frequencies ω (–) of w̄ ∝ e^(iωτ) at one dimensionless liquid velocity\n\
Γ_l: the eigenvalues with Re ω >= 0, ascending in Re ω, ties by Im ω (Im ω < 0 means growth).\n\
Each root is shown as computed: damping is never rounded away. Only a spectrum that is provably\n\
conservative-gyroscopic (checked structure, or the Hamiltonian pairing of its roots) has the\n\
rounding of its neutral roots put on the axis (docs/model.md §12). Also the\n\
mode orders (slots S = stable, D = divergence, F f = coupled-mode flutter) of docs/model.md §8, with\n\
Re ω in Hz and Im ω in 1/s.";

/// Complex frequencies ω at one Γ_l.
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_l", |a| a.help(
    "Dimensionless liquid velocity Γ_l (–), finite, in [0, 1e6] [default: 4, the paper's working velocity]")))]
pub struct FrequenciesArgs {
    #[command(flatten)]
    velocity: GammaLArg,

    #[command(flatten)]
    case: CaseArgs,
}

/// The table of mode orders that `frequencies` and `shapes` print: order,
/// slot, Re ω and Im ω (–), Re ω (Hz), then the command's own `last` column.
pub fn order_table(last: &str) -> Table {
    Table::new(&["order", "slot", "Re ω (–)", "Im ω (–)", "Re ω (Hz)", last])
}

/// A row of [`order_table`]: the 1-based `order`, the slot's code, Re ω and
/// Im ω to 6 significant digits, Re ω in Hz to 4 (`–` without a pipe),
/// then `last`.
pub fn order_row(
    order: usize,
    slot: Slot,
    omega: ComplexFrequency,
    units: &Units,
    last: String,
) -> Vec<String> {
    let o = OrderFrequency { slot, omega };
    order_omega_row(&OrderOmega::new(order - 1, &o, units), last)
}

/// [`order_row`] of an order as reports give it (`pipedyn::report::OrderOmega`).
pub fn order_omega_row(o: &OrderOmega, last: String) -> Vec<String> {
    vec![
        o.order.to_string(),
        o.slot.clone(),
        fmt(o.re, 6),
        fmt(o.im, 6),
        fmt_opt(o.re_hz, 4),
        last,
    ]
}

/// Runs the subcommand: `pipedyn::frequencies::frequencies`, rendered.
pub fn run(args: &FrequenciesArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let options = FrequenciesOptions {
        gamma_l: Some(args.velocity.gamma_l),
    };
    let report = frequencies(&loaded, &options)?;
    warn_all(&report.warnings);
    if args.case.json {
        print_json(command_json("frequencies", &report));
        return Ok(EXIT_OK);
    }
    let r = &report;
    let k = r.reported;
    out!("{}", case_header(&loaded));
    outln!(
        "\nΓ_l = {} (U_l = {} m/s); pattern of the lowest {k} orders: {}\n",
        r.gamma_l,
        fmt_opt(r.u_l_m_per_s, 4),
        r.pattern
    );
    outln!("Mode orders (S stable, D divergence, F f flutter pair):");
    let mut t = order_table("Im ω (1/s)");
    if loaded.estimate {
        t = Table::new(&[
            "order",
            "slot",
            "Re ω (–)",
            "Im ω (–)",
            "Re ω (Hz)",
            "Im ω (1/s)",
            "± |Δω| (–)",
        ]);
    }
    for (i, o) in r.orders.iter().enumerate() {
        let mut row = order_omega_row(&o.omega, fmt_opt(o.omega.im_per_s, 4));
        if loaded.estimate {
            // "?": not estimable for a reported order (warned); "–": an
            // order above the companions' own.
            let none = if i < k { "?" } else { "–" };
            row.push(
                o.error_estimate
                    .map_or(none.into(), |e| format!("{:.1e}", e.error)),
            );
        }
        t.row(row);
    }
    out!("{}", t.render());
    if let Some(e) = &r.estimate {
        outln!("Errors estimated from {} (docs/model.md §17).", e.ladder);
    }
    outln!("\nEigenvalues with Re ω >= 0 (ascending Re ω, ties by Im ω):");
    let mut t = Table::new(&["#", "Re ω (–)", "Im ω (–)", "Re ω (Hz)", "Im ω (1/s)"]);
    for (i, w) in r.omega.iter().enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            fmt(w.re, 6),
            fmt(w.im, 6),
            fmt_opt(w.re_hz, 4),
            fmt_opt(w.im_per_s, 4),
        ]);
    }
    out!("{}", t.render());
    Ok(EXIT_OK)
}
