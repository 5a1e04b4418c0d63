//! Every change of stability over Γ_l ([`events`]): each change of the slot
//! pattern of the lowest orders on [0, Γ_max] (docs/model.md §8: S stable,
//! D divergence, F f coupled-mode flutter), located by bisection, with the
//! paper's names where its rules apply ([`find_events`], Table 5: V_cr1 …
//! V_34), the generic onsets and restabilizations of each order for any
//! system, U_l in m/s, and the error estimate of each located Γ_l
//! ([`event_estimates`], docs/model.md §17).

use std::time::Instant;

use pipedyn_stability::{
    EventOptions, InstabilityEvent, StabilityAnalyzer, instability_events, name_event_modes,
};
use pipedyn_transform::SystemFamily;
use serde::Serialize;

use crate::accuracy::Discretization;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate, Ladder, matched_errors};
use crate::options;
use crate::paper::{EventLabel, StabilityEvent, label_events};
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary, estimate_value};
use crate::run::{Monitor, Watched};
use crate::units::Units;

/// The default of [`EventsOptions::step`]: the coarse sampling step in Γ_l.
pub const DEFAULT_STEP: f64 = 0.05;

/// The default of [`EventsOptions::resolution`]: the width in Γ_l to which
/// each change is bracketed.
pub const DEFAULT_RESOLUTION: f64 = 2e-5;

/// The options of [`events`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventsOptions {
    /// Upper end of the search in Γ_l (default: the case's
    /// `solver.gamma_max`), in (0, 1e6].
    pub gamma_max: Option<f64>,
    /// Number of lowest orders whose pattern is tracked (default:
    /// `solver.orders`), in [1, N_W].
    pub orders: Option<usize>,
    /// Coarse sampling step in Γ_l before bisection (default
    /// [`DEFAULT_STEP`]), > 0; at most [`options::MAX_EVENT_SAMPLES`]
    /// samples (`gamma_max / step`).
    pub step: Option<f64>,
    /// Width in Γ_l to which each change is bracketed (default
    /// [`DEFAULT_RESOLUTION`]), > 0.
    pub resolution: Option<f64>,
}

/// Every slot-pattern change of a case's lowest orders on [0, Γ_max].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventsReport {
    /// The case.
    pub case: CaseSummary,
    /// The searched range is [0, `gamma_max`].
    pub gamma_max: f64,
    /// Number of orders whose pattern is tracked.
    pub orders: usize,
    /// Every pattern change, ascending in Γ_l.
    pub events: Vec<EventReport>,
    /// The onsets, restabilizations and changes of kind of each order at
    /// those changes, for any system.
    pub instabilities: Vec<InstabilityReport>,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// True if the paper's rules applied (the system gyroscopic at every
    /// coarse sample of the search), so that its names were given.
    #[serde(skip)]
    pub paper_rules: bool,
    /// Warnings (estimates above `solver.tolerance`, …), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

impl EventsReport {
    /// The instabilities found at the Γ_l of pattern change `i`.
    pub fn instabilities_at(&self, i: usize) -> impl Iterator<Item = &InstabilityReport> {
        let g = self.events.get(i).map(|e| e.event.change.gamma_l);
        self.instabilities
            .iter()
            .filter(move |x| Some(x.event.gamma_l) == g)
    }

    /// True if pattern change `i` only renumbers the orders (two roots
    /// crossing in Re ω, no order's stability changing): outside the
    /// paper's gyroscopic patterns such a change is no event.
    pub fn only_renumbers(&self, i: usize) -> bool {
        !self.paper_rules && self.instabilities_at(i).next().is_none()
    }
}

/// One slot-pattern change with its SI value and error estimate.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventReport {
    /// Where (`gamma_l`) and how (`from` → `to`) the pattern changes, and
    /// the paper's `labels` of it (empty where it has no name, or where
    /// its rules do not apply).
    #[serde(flatten)]
    pub event: StabilityEvent,
    /// U_l (m/s) at the change, where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// The first of the paper's labels.
    pub label: Option<EventLabel>,
    /// The estimated error of the located Γ_l (–).
    #[serde(serialize_with = "estimate_value")]
    pub error_estimate: Option<ErrorEstimate>,
}

impl EventReport {
    /// `event` with U_l under `units` and its estimate.
    pub fn new(event: StabilityEvent, units: &Units, error: Option<ErrorEstimate>) -> Self {
        EventReport {
            u_l_m_per_s: units.u_l(event.change.gamma_l),
            label: event.labels.first().copied(),
            event,
            error_estimate: error,
        }
    }

    /// The paper's names of this change, e.g. `["V_12d", "V_23"]`.
    pub fn label_names(&self) -> Vec<&'static str> {
        self.event.labels.iter().map(|l| l.name()).collect()
    }
}

/// One order's change of stability with its SI value and error estimate.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InstabilityReport {
    /// Where, which order and mode, onset or restabilization, the kind and
    /// its generic label ("flutter onset, mode 2 (order 3)").
    #[serde(flatten)]
    pub event: InstabilityEvent,
    /// U_l (m/s) at the change, where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// The estimated error of the located Γ_l (–).
    #[serde(serialize_with = "estimate_value")]
    pub error_estimate: Option<ErrorEstimate>,
}

/// Every slot-pattern change of `prepared`'s lowest orders on
/// [0, `gamma_max`], with the onsets of each order, their estimates and
/// a warning for the worst estimate. `monitor` is told the number of
/// coarse samples and the measured time of one before the search
/// ([`crate::run::Tick::Start`]), then how far in Γ_l the search has got
/// (in coarse samples); the search stops at the next eigen solve when it is
/// cancelled.
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range or a case the
/// discretization refuses; [`AnalysisError::Compute`] if a solve fails.
pub fn events(
    prepared: &Prepared,
    options: &EventsOptions,
    monitor: &Monitor<'_>,
) -> Result<EventsReport, AnalysisError> {
    let case = &prepared.case;
    let gamma_max = match options.gamma_max {
        Some(g) => options::gamma_max("gamma_max", g)?,
        None => case.gamma_max(),
    };
    let orders = match options.orders {
        Some(k) => options::order_count("orders", k)?,
        None => case.orders(),
    };
    options::orders_within_modes("orders", orders, case.n_w())?;
    let step = options::positive("step", options.step.unwrap_or(DEFAULT_STEP))?;
    let resolution = options::positive(
        "resolution",
        options.resolution.unwrap_or(DEFAULT_RESOLUTION),
    )?;
    options::event_samples(("gamma_max", "step"), gamma_max, step)?;
    let model = Discretization::of(case)?;
    let units = Units::of(case);
    // Each coarse sample is one eigensolve: time one for the estimate.
    let samples = (gamma_max / step).ceil() as usize + 1;
    let per_unit = monitor.wants_progress().then(|| {
        let t0 = Instant::now();
        let _ = StabilityAnalyzer::new(&model).orders(gamma_max);
        t0.elapsed()
    });
    monitor.start("samples of Γ_l", samples, per_unit, false);
    let watched = Watched::new(&model, monitor, step, samples);
    let (events, paper) = find_events(&watched, gamma_max, orders, step, resolution)?;
    monitor.check()?;
    // Onsets and restabilizations of each order, for any system (the paper's
    // labels above need its gyroscopic F f pairs; these do not).
    let changes: Vec<_> = events.iter().map(|e| e.change.clone()).collect();
    let mut generic: Vec<InstabilityEvent> = instability_events(&changes);
    name_event_modes(&model, &mut generic)?;
    let est = event_estimates(
        prepared,
        gamma_max,
        orders,
        (step, resolution),
        &events,
        &generic,
    )?;
    let e_of = |i: usize| est.events.get(i).copied().flatten();
    let g_of = |i: usize| est.instabilities.get(i).copied().flatten();
    let mut warnings = Vec::new();
    estimate::check_worst(
        &mut warnings,
        prepared,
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
    Ok(EventsReport {
        case: CaseSummary::of(prepared),
        gamma_max,
        orders,
        events: events
            .into_iter()
            .enumerate()
            .map(|(i, e)| EventReport::new(e, &units, e_of(i)))
            .collect(),
        instabilities: generic
            .into_iter()
            .enumerate()
            .map(|(i, g)| InstabilityReport {
                u_l_m_per_s: units.u_l(g.gamma_l),
                event: g,
                error_estimate: g_of(i),
            })
            .collect(),
        estimate: EstimateSummary::of(prepared, est.ladder.as_ref()),
        paper_rules: paper,
        warnings,
    })
}

/// Finds and labels the events of `model` on [0, `gamma_max`] for the
/// lowest `orders` orders, sampled every `step` and bracketed to
/// `resolution`; the flag says whether the paper's rules applied (the
/// system gyroscopic at every coarse sample of the search). Outside them
/// no event carries the paper's names.
///
/// # Errors
///
/// [`AnalysisError::Input`] for arguments out of range,
/// [`AnalysisError::Compute`] if a solve fails.
pub fn find_events(
    model: &dyn SystemFamily,
    gamma_max: f64,
    orders: usize,
    step: f64,
    resolution: f64,
) -> Result<(Vec<StabilityEvent>, bool), AnalysisError> {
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

/// What [`event_estimates`] returns.
#[derive(Clone, Debug, Default)]
pub struct EventEstimates {
    /// The ladder of the estimates (`None`: not estimated).
    pub ladder: Option<Ladder>,
    /// One estimate per slot event (empty when not estimated).
    pub events: Vec<Option<ErrorEstimate>>,
    /// One estimate per instability event (empty when not estimated).
    pub instabilities: Vec<Option<ErrorEstimate>>,
}

/// The error estimates of `events` and `generic` (found on `prepared`'s
/// own discretization by [`find_events`] with the same arguments): the same
/// search on the ladder's two coarser companions, each event matched with
/// the nearest one of the same kind there. Empty when `prepared` skips
/// estimates.
///
/// # Errors
///
/// As [`find_events`], on a companion discretization.
pub fn event_estimates(
    prepared: &Prepared,
    gamma_max: f64,
    orders: usize,
    (step, resolution): (f64, f64),
    events: &[StabilityEvent],
    generic: &[InstabilityEvent],
) -> Result<EventEstimates, AnalysisError> {
    if !prepared.estimate {
        return Ok(EventEstimates::default());
    }
    let case = &prepared.case;
    let ladder = Ladder::of(case, orders);
    let ((ea, ga), (eb, gb)) = ladder.on_companions(case, |m| {
        let (ev, _) = find_events(m, gamma_max, orders, step, resolution)?;
        let ch: Vec<_> = ev.iter().map(|e| e.change.clone()).collect();
        let mut g = instability_events(&ch);
        name_event_modes(m, &mut g)?;
        Ok::<_, AnalysisError>((ev, g))
    })?;
    let slot_key = |e: &StabilityEvent| {
        (
            (e.change.from.to_string(), e.change.to.to_string()),
            e.change.gamma_l,
        )
    };
    let generic_key = |g: &InstabilityEvent| ((g.mode, g.transition, g.kind), g.gamma_l);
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
    Ok(EventEstimates {
        ladder: Some(ladder),
        events: e_err,
        instabilities: g_err,
    })
}
