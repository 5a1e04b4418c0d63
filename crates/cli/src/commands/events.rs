//! `pipedyn events`: every change of the slot pattern up to Γ_max.

use clap::Args;
use pipedyn::accuracy::Discretization;
use pipedyn::paper::{StabilityEvent, label_events};
use pipedyn::stability::{
    EventOptions, InstabilityEvent, StabilityAnalyzer, instability_events, name_event_modes,
};
use pipedyn::transform::SystemFamily;
use serde_json::{Value, json};

use crate::progress::{announce, estimate, timed};

use crate::common::GammaMaxArg;
use crate::common::{
    CaseArgs, CliError, EXIT_OK, Table, Units, case_header, case_json, check_worst, estimate_json,
    fmt, fmt_opt, ladder_json, num, order_count, pm, positive, print_json, to_json,
};
use pipedyn::Prepared;
use pipedyn::estimate::{ErrorEstimate, Ladder, matched_errors};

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

/// Largest number of coarse samples of one event search.
pub const MAX_SAMPLES: f64 = 1e6;

/// Finds and labels the events of `model` on [0, gamma_max]; the flag says
/// whether the paper's rules applied (the system gyroscopic at every coarse
/// sample of the search).
pub fn find_events(
    model: &dyn SystemFamily,
    gamma_max: f64,
    orders: usize,
    step: f64,
    resolution: f64,
) -> Result<(Vec<StabilityEvent>, bool), CliError> {
    let options = EventOptions {
        orders,
        coarse_step: step,
        resolution,
    };
    let (changes, paper) =
        StabilityAnalyzer::new(model).events_and_structure(gamma_max, &options)?;
    let mut events = label_events(&changes);
    // The paper's names (V_cr1 … V_34) describe the slot patterns of its
    // gyroscopic conservative pipe: they are given only where the search
    // used those patterns (docs/model.md §12), never to a flutter of
    // another kind of system that happens to produce the same pattern.
    if !paper {
        for e in &mut events {
            e.labels.clear();
        }
    }
    Ok((events, paper))
}

/// An event as JSON: `label` is the first label (or null), `labels` all.
pub fn event_json(e: &StabilityEvent, units: &Units) -> Value {
    let labels: Vec<&str> = e.labels.iter().map(|l| l.name()).collect();
    json!({
        "gamma_l": e.change.gamma_l,
        "u_l_m_per_s": units.u_l(e.change.gamma_l),
        "from": e.change.from.to_string(),
        "to": e.change.to.to_string(),
        "label": labels.first(),
        "labels": labels,
    })
}

/// The error estimates of `events` and `generic` (found on the case's own
/// discretization): the same search on the ladder's two coarser
/// companions, each event matched with the nearest one of the same kind
/// there. Empty with `--no-estimate`.
pub fn event_estimates(
    loaded: &Prepared,
    gamma_max: f64,
    orders: usize,
    (step, resolution): (f64, f64),
    events: &[StabilityEvent],
    generic: &[InstabilityEvent],
) -> Result<EventEstimates, CliError> {
    if !loaded.estimate {
        return Ok((None, Vec::new(), Vec::new()));
    }
    let ladder = Ladder::of(&loaded.case, orders);
    let ((ea, ga), (eb, gb)) = ladder.on_companions(&loaded.case, |m| {
        let (ev, _) = find_events(m, gamma_max, orders, step, resolution)?;
        let ch: Vec<_> = ev.iter().map(|e| e.change.clone()).collect();
        let mut g = instability_events(&ch);
        name_event_modes(m, &mut g)?;
        Ok::<_, CliError>((ev, g))
    })?;
    let slot_key = |e: &StabilityEvent| {
        (
            (e.change.from.to_string(), e.change.to.to_string()),
            e.change.gamma_l,
        )
    };
    let generic_key = |g: &InstabilityEvent| {
        (
            (g.mode, to_json(&g.transition), to_json(&g.kind)),
            g.gamma_l,
        )
    };
    let keyed = |v: &[StabilityEvent]| v.iter().map(slot_key).collect::<Vec<_>>();
    let gkeyed = |v: &[InstabilityEvent]| v.iter().map(generic_key).collect::<Vec<_>>();
    let e_err = matched_errors(
        &ladder,
        &keyed(events),
        [&keyed(&ea), &keyed(&eb)],
        resolution,
    );
    let g_err = matched_errors(
        &ladder,
        &gkeyed(generic),
        [&gkeyed(&ga), &gkeyed(&gb)],
        resolution,
    );
    Ok((Some(ladder), e_err, g_err))
}

/// What [`event_estimates`] returns: the ladder, and one estimate per slot
/// event and per instability event.
pub type EventEstimates = (
    Option<Ladder>,
    Vec<Option<ErrorEstimate>>,
    Vec<Option<ErrorEstimate>>,
);

/// Runs the subcommand.
pub fn run(args: &EventsArgs) -> Result<u8, CliError> {
    let loaded = args.case.load()?;
    let gamma_max = args.search.gamma_max.unwrap_or(loaded.case.gamma_max());
    let orders = args.orders.unwrap_or(loaded.case.orders());
    if orders > loaded.case.n_w() {
        return Err(CliError::Input(format!(
            "--orders = {orders} is out of range: must be an integer in [1, {}] (solver.modes)",
            loaded.case.n_w()
        )));
    }
    if gamma_max / args.step > MAX_SAMPLES {
        return Err(CliError::Input(format!(
            "--gamma-max / --step = {} / {} needs more than {MAX_SAMPLES:e} samples; \
             use a larger --step or a smaller --gamma-max",
            num(gamma_max),
            num(args.step)
        )));
    }
    let model = Discretization::of(&loaded.case)?;
    let units = Units::of(&loaded.case);
    // Each coarse sample is one eigensolve: time one for the estimate.
    let samples = (gamma_max / args.step).ceil() + 1.0;
    let (_, per_sample) = timed(|| StabilityAnalyzer::new(&model).orders(gamma_max));
    announce(
        estimate(samples, per_sample, 1),
        &format!(
            "{samples} samples of Γ_l × {:.3} s each",
            per_sample.as_secs_f64()
        ),
        args.case.json,
    );
    let (events, paper) = find_events(&model, gamma_max, orders, args.step, args.resolution)?;
    // Onsets and restabilizations of each order, for any system (the paper's
    // labels above need its gyroscopic F f pairs; these do not).
    let changes: Vec<_> = events.iter().map(|e| e.change.clone()).collect();
    let mut generic: Vec<InstabilityEvent> = instability_events(&changes);
    name_event_modes(&model, &mut generic)?;
    let (ladder, event_errors, generic_errors) = event_estimates(
        &loaded,
        gamma_max,
        orders,
        (args.step, args.resolution),
        &events,
        &generic,
    )?;
    let e_of = |i: usize| event_errors.get(i).copied().flatten();
    let g_of = |i: usize| generic_errors.get(i).copied().flatten();
    check_worst(
        &loaded,
        &generic
            .iter()
            .enumerate()
            .map(|(i, g)| {
                (
                    format!("the {} at Γ_l = {:.4}", g.label, g.gamma_l),
                    g_of(i),
                )
            })
            .chain(events.iter().enumerate().map(|(i, e)| {
                (
                    format!(
                        "the change {} → {} at Γ_l = {:.4}",
                        e.change.from, e.change.to, e.change.gamma_l
                    ),
                    e_of(i),
                )
            }))
            .collect::<Vec<_>>(),
    );
    if args.case.json {
        print_json(json!({
            "command": "events",
            "case": case_json(&loaded),
            "gamma_max": gamma_max,
            "orders": orders,
            "events": events.iter().enumerate().map(|(i, e)| {
                let mut j = event_json(e, &units);
                j["error_estimate"] = estimate_json(e_of(i));
                j
            }).collect::<Vec<_>>(),
            "estimate": ladder_json(&loaded, ladder.as_ref()),
            "instabilities": generic.iter().enumerate().map(|(i, g)| json!({
                "gamma_l": g.gamma_l,
                "u_l_m_per_s": units.u_l(g.gamma_l),
                "order": g.order,
                "mode": g.mode,
                "transition": to_json(&g.transition),
                "kind": to_json(&g.kind),
                "label": g.label,
                "error_estimate": estimate_json(g_of(i)),
            })).collect::<Vec<_>>(),
        }));
        return Ok(EXIT_OK);
    }
    out!("{}", case_header(&loaded));
    outln!(
        "\nSlot-pattern changes of the lowest {orders} orders on Γ_l ∈ [0, {gamma_max}] \
(S stable, D divergence, F f flutter pair):"
    );
    let mut t = Table::new(&["Γ_l (–)", "U_l (m/s)", "from", "to", "label"]).left(4);
    for (i, e) in events.iter().enumerate() {
        let labels: Vec<&str> = e.labels.iter().map(|l| l.name()).collect();
        // Outside the paper's gyroscopic patterns a change that only
        // renumbers the orders (two roots crossing in Re ω) is no event.
        if !paper && !generic.iter().any(|g| g.gamma_l == e.change.gamma_l) {
            continue;
        }
        t.row(vec![
            format!("{}{}", fmt(e.change.gamma_l, 4), pm(&loaded, e_of(i))),
            fmt_opt(units.u_l(e.change.gamma_l), 4),
            e.change.from.to_string(),
            e.change.to.to_string(),
            if !labels.is_empty() {
                labels.join(", ")
            } else {
                let here: Vec<&str> = generic
                    .iter()
                    .filter(|g| g.gamma_l == e.change.gamma_l)
                    .map(|g| g.label.as_str())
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
        if let Some(l) = &ladder {
            outln!(
                "Errors estimated from {} (docs/model.md §17).",
                l.describe()
            );
        }
    }
    Ok(EXIT_OK)
}
