//! ω of the lowest orders over a grid of Γ_l ([`sweep`]): at each point
//! the mode orders (rank by Re ω; ω = Re + i·Im, Im ω < 0 is growth) with
//! their slots, branches (modes followed from the first point) and error
//! estimates, SI values, the points whose solve failed, and the stability
//! events in the range (docs/model.md §8, §17). The dimensionless core is
//! [`compute`] ([`SweepData`]); [`SweepReport::arrays`] gives the flat
//! arrays a binding hands over without JSON.
//!
//! Progress and cancellation go through a [`crate::run::Monitor`].

mod grid;
mod point;

use std::time::Instant;

use pipedyn_stability::{OrderFrequency, StabilityAnalyzer};
use pipedyn_transform::SystemFamily as _;
use serde::Serialize;

pub use grid::{SweepArrays, SweepData, compute};
pub use point::{ModeRoot, SweepOrder, SweepPoint, points};

use crate::accuracy::Discretization;
use crate::error::AnalysisError;
use crate::estimate;
use crate::events::{DEFAULT_RESOLUTION, EventReport, event_estimates, find_events};
use crate::map::{MAX_VALUES, parse_values};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary};
use crate::run::Monitor;
use crate::units::Units;

pub use crate::run::{ProgressFn, Tick};

/// The range of [`SweepOptions::gamma_l`]'s default (the paper's Figures
/// 5–14), as `A:B:STEP`.
pub const DEFAULT_GAMMA_L: &str = "0:15:0.05";

/// Width in Γ_l to which the events of a sweep are bracketed.
pub const EVENT_RESOLUTION: f64 = DEFAULT_RESOLUTION;

/// Bytes a sweep holds per root of each point's spectrum while it runs
/// (all 2·N roots of an order-N model, their orders and labels, and the
/// estimate's two companion spectra): measured 68–89 B per root from the
/// peak RSS of `sweep` at N_W = 10 and 60 (issue 24), taken as 128.
pub const ROOT_BYTES: f64 = 128.0;

/// Bytes a sweep holds per reported order at each point: the report's
/// root, SI values, branch, mode root and estimate, and one rendering of
/// them (the aligned table's cells, the CSV text, the figures' paths; the
/// JSON is written a point at a time): measured 360–460 B from the peak
/// RSS of `sweep` with 4, 10 and 60 orders (issue 24), taken as 640.
pub const ORDER_BYTES: f64 = 640.0;

/// The roots per point a sweep of `case` holds (2·N_W, or 2·points for
/// collocation; for `solver.modes = "auto"`, 2·N_W of the default N_W,
/// which [`sweep`] checks again once N_W is chosen).
pub fn roots_per_point(case: &crate::Case) -> usize {
    match case.method() {
        crate::case::Method::Collocation => 2 * case.points(),
        _ => 2 * case.n_w(),
    }
}

/// Checks the memory of a sweep of `points` Γ_l values, `k` orders and
/// `roots` roots per point against [`crate::memory::MEMORY_LIMIT_BYTES`],
/// before the work; `names` are the options of the points and the orders
/// as the caller spells them (`gamma_l`, `orders`; `--gamma-l`, `--orders`).
///
/// # Errors
///
/// [`AnalysisError::Input`]: `sweep: 100000 points × 200 orders (400 roots
/// each) needs about 18 GB, above the limit of 2 GiB; reduce …`.
pub fn check_memory(
    points: usize,
    k: usize,
    roots: usize,
    names: [&str; 2],
) -> Result<f64, AnalysisError> {
    let need = points as f64 * (roots as f64 * ROOT_BYTES + k as f64 * ORDER_BYTES);
    crate::memory::check(
        "sweep",
        &format!("{points} points × {k} orders ({roots} roots each)"),
        need,
        &format!("{} points, {} or solver.modes", names[0], names[1]),
    )
}

/// The options of [`sweep`].
#[derive(Clone, Debug, PartialEq)]
pub struct SweepOptions {
    /// The Γ_l of each point (–): 1 to 100000 values, each in [0, 1e6]
    /// (default [`DEFAULT_GAMMA_L`]).
    pub gamma_l: Vec<f64>,
    /// Number of lowest orders reported (default `solver.orders`), in
    /// [1, N_W].
    pub orders: Option<usize>,
    /// Search the range for stability events (default true).
    pub events: bool,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            gamma_l: parse_values(DEFAULT_GAMMA_L, MAX_VALUES).unwrap_or_default(),
            orders: None,
            events: true,
        }
    }
}

/// ω of a case's lowest orders at each Γ_l of a grid.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepReport {
    /// The case.
    pub case: CaseSummary,
    /// Number of orders reported at each point.
    pub orders: usize,
    /// The grid.
    pub gamma_l: Vec<f64>,
    /// Each point of the grid.
    pub points: Vec<SweepPoint>,
    /// Number of failed points.
    pub failed: usize,
    /// The stability events in the range (empty when not searched).
    pub events: Vec<EventReport>,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// The dimensionless data the points were made from (figures, arrays).
    #[serde(skip)]
    pub data: SweepData,
    /// Warnings (the worst estimate, failed points), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

impl SweepReport {
    /// The sweep as flat arrays ([`SweepData::arrays`]).
    pub fn arrays(&self) -> SweepArrays {
        self.data.arrays()
    }
}

/// ω of `prepared`'s lowest orders at each Γ_l of `options.gamma_l`, in
/// parallel, with the branches, estimates (compared order by order with
/// the ladder's companions), and the events in the range (searched on
/// [0, max Γ_l], every 0.05 in Γ_l or coarser for ranges beyond 1e4, and
/// kept from min Γ_l on). A point whose solve fails is reported, and
/// warned of, and does not stop the others. `monitor` is told the number
/// of points and the measured time of one ([`Tick::Start`]), then the
/// points done ([`Tick::Done`]); it stops the sweep between chunks of
/// points.
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range, a case the
/// discretization refuses, or a sweep whose memory ([`check_memory`])
/// would exceed the limit; [`AnalysisError::Compute`] if the estimates or
/// the event search fail.
pub fn sweep(
    prepared: &Prepared,
    options: &SweepOptions,
    monitor: &Monitor<'_>,
) -> Result<SweepReport, AnalysisError> {
    let case = &prepared.case;
    let grid = &options.gamma_l;
    options::grid_len("gamma_l", grid.len(), MAX_VALUES)?;
    options::gamma_l_values("gamma_l", grid)?;
    let k = match options.orders {
        Some(k) => options::order_count("orders", k)?,
        None => case.orders(),
    };
    options::orders_within_modes("orders", k, case.n_w())?;
    check_memory(grid.len(), k, roots_per_point(case), ["gamma_l", "orders"])?;
    let model = Discretization::of(case)?;
    // Again with the order N_W = "auto" chose.
    check_memory(grid.len(), k, 2 * model.order(), ["gamma_l", "orders"])?;
    let units = Units::of(case);
    if monitor.wants_progress() {
        // One point, timed, gives the estimate of the whole run.
        let t0 = Instant::now();
        let _ = StabilityAnalyzer::new(&model).orders(grid[0]);
        monitor.start("points", grid.len(), Some(t0.elapsed()), true);
    }
    let mut data = compute(&model, grid, k, monitor);
    monitor.check()?;
    let ladder = if prepared.estimate {
        let primary: Vec<Option<&[OrderFrequency]>> =
            data.points.iter().map(|p| p.as_deref().ok()).collect();
        let (ladder, errors) = estimate::sweep_errors(case, grid, &primary, k)?;
        data.errors = errors;
        Some(ladder)
    } else {
        None
    };
    let mut warnings = Vec::new();
    // (point, order) of every estimate; a label only for the one warned of.
    let items: Vec<(usize, usize)> = (0..grid.len())
        .flat_map(|p| {
            let n = data.points[p].as_ref().map_or(0, |o| o.len());
            (0..n).map(move |i| (p, i))
        })
        .collect();
    let estimates: Vec<_> = items.iter().map(|&(p, i)| data.error(p, i)).collect();
    estimate::check_worst_of(&mut warnings, prepared, &estimates, |k| {
        let (p, i) = items[k];
        format!("ω of order {} at Γ_l = {}", i + 1, data.gamma[p])
    });
    let events = if options.events {
        let hi = grid.iter().copied().fold(0.0_f64, f64::max);
        let lo = grid.iter().copied().fold(f64::INFINITY, f64::min);
        // The coarse step grows for very long ranges (at most 2e5 samples).
        let search = ((hi / 2e5).max(0.05), EVENT_RESOLUTION);
        let found: Vec<_> = find_events(&model, hi, k, search.0, search.1)?
            .0
            .into_iter()
            .filter(|e| e.change.gamma_l >= lo)
            .collect();
        let errors = event_estimates(prepared, hi, k, search, &found, &[])?.events;
        found
            .into_iter()
            .enumerate()
            .map(|(i, e)| EventReport::new(e, &units, errors.get(i).copied().flatten()))
            .collect()
    } else {
        Vec::new()
    };
    let failed = data.failures();
    if failed > 0 {
        warnings.push(format!(
            "{failed} of {} points failed (marked in the output)",
            grid.len()
        ));
    }
    Ok(SweepReport {
        case: CaseSummary::of(prepared),
        orders: k,
        gamma_l: data.gamma.clone(),
        points: points(&data, &units),
        failed,
        events,
        estimate: EstimateSummary::of(prepared, ladder.as_ref()),
        data,
        warnings,
    })
}
