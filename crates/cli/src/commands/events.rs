//! `pipedyn events`: every change of the slot pattern up to Γ_max.

use clap::Args;
use pipedyn::events::{EventsOptions, events};
use pipedyn::options::{event_samples, orders_within_modes};
use pipedyn::run::Monitor;

use crate::common::GammaMaxArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, case_header, command_json, fmt, fmt_opt, order_count, pm,
    positive, print_json, warn_all,
};
use crate::progress::Watch;

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Every change of the slot pattern of the lowest orders on [0, --gamma-max]\n\
(docs/model.md §8: S stable, D divergence, F f coupled-mode flutter), e.g. SSSS → DSSS, located to\n\
--resolution, with the paper's labels (Table 5: V_cr1, V_cr1s, V_12, V_12d, V_23, V_12a, V_34;\n\
none where the paper has no name) and U_l in m/s. A change and its reversal inside one\n\
--step are not seen. At most 1e6 coarse samples (--gamma-max / --step).";

/// Every slot-pattern change of the lowest orders on [0, Γ_max].
#[derive(Args, Debug)]
#[command(allow_negative_numbers = true)]
#[command(mut_arg("gamma_max", |a| a.help(
    "Upper end of the search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case, 30; the paper's Table 5 uses 15]")))]
pub struct EventsArgs {
    #[command(flatten)]
    search: GammaMaxArg,

    /// Number of lowest orders whose pattern is tracked [default: solver.orders, 4]
    #[arg(long, value_name = "K", value_parser = order_count,
          allow_hyphen_values = true)]
    orders: Option<usize>,

    /// Coarse sampling step in Γ_l (–) before bisection
    #[arg(long, value_name = "S", default_value = "0.05", value_parser = positive,
          allow_hyphen_values = true)]
    step: f64,

    /// Width in Γ_l (–) to which each change is bracketed
    #[arg(long, value_name = "R", default_value = "2e-5", value_parser = positive,
          allow_hyphen_values = true)]
    resolution: f64,

    #[command(flatten)]
    case: CaseArgs,
}

/// Runs the subcommand: `pipedyn::events::events`, rendered.
pub fn run(args: &EventsArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let gamma_max = args.search.gamma_max.unwrap_or(loaded.case.gamma_max());
    let orders = args.orders.unwrap_or(loaded.case.orders());
    // The facade checks these too, naming its options; here the flags.
    orders_within_modes("--orders", orders, loaded.case.n_w())?;
    event_samples(("--gamma-max", "--step"), gamma_max, args.step)?;
    let options = EventsOptions {
        gamma_max: Some(gamma_max),
        orders: Some(orders),
        step: Some(args.step),
        resolution: Some(args.resolution),
    };
    let json = args.case.json;
    // Each coarse sample is one eigensolve: the facade times one.
    let watch = Watch::new("events", json);
    let report = events(&loaded, &options, &Monitor::new(&|t| watch.on(t)));
    watch.finish();
    let report = report?;
    warn_all(&report.warnings);
    if json {
        print_json(command_json("events", &report));
        return Ok(EXIT_OK);
    }
    let r = &report;
    out!("{}", case_header(&loaded));
    outln!(
        "\nSlot-pattern changes of the lowest {orders} orders on Γ_l ∈ [0, {gamma_max}] \
(S stable, D divergence, F f flutter pair):",
        orders = r.orders,
        gamma_max = r.gamma_max
    );
    let mut t = Table::new(&["Γ_l (–)", "U_l (m/s)", "from", "to", "label"]).left(4);
    for (i, e) in r.events.iter().enumerate() {
        // Outside the paper's gyroscopic patterns a change that only
        // renumbers the orders (two roots crossing in Re ω) is no event.
        if r.only_renumbers(i) {
            continue;
        }
        let labels = e.label_names();
        let change = &e.event.change;
        t.row(vec![
            format!(
                "{}{}",
                fmt(change.gamma_l, 4),
                pm(&loaded, e.error_estimate)
            ),
            fmt_opt(e.u_l_m_per_s, 4),
            change.from.to_string(),
            change.to.to_string(),
            if !labels.is_empty() {
                labels.join(", ")
            } else {
                let here: Vec<&str> = r
                    .instabilities_at(i)
                    .map(|g| g.event.label.as_str())
                    .collect();
                if here.is_empty() {
                    "–".into()
                } else {
                    here.join("; ")
                }
            },
        ]);
    }
    if t.is_empty() {
        outln!("  none: the pattern does not change.");
    } else {
        out!("{}", t.render());
        if let Some(e) = &r.estimate {
            outln!("Errors estimated from {} (docs/model.md §17).", e.ladder);
        }
    }
    Ok(EXIT_OK)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        events: EventsArgs,
    }

    #[test]
    fn flag_defaults_are_the_facades() {
        let cli = Cli::parse_from(["events"]);
        assert_eq!(cli.events.step, pipedyn::events::DEFAULT_STEP);
        assert_eq!(cli.events.resolution, pipedyn::events::DEFAULT_RESOLUTION);
    }
}
