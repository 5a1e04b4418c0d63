//! Convergence in the truncation order ([`convergence`]): GITT's lowest
//! orders ω at one Γ_l and its Γ_l,cr for each N_W of a list, with their
//! absolute errors against a converged Chebyshev collocation reference
//! ([`crate::accuracy::reference`], checked against 8 more nodes), the
//! relative change of Re ω against the largest N_W and each row's own
//! error estimate ([`crate::estimate::truncation_estimate`]) — the
//! paper's Table 2, for any case (docs/model.md §17).
//!
//! The case's own `solver.modes` and `solver.method` are ignored: every
//! row is GITT at its N_W, the reference collocation at `solver.points`.
//! Everything is dimensionless (ω = Re + i·Im, Im ω < 0 is growth), with
//! SI values where the case has units ([`Units`]).

use std::sync::atomic::{AtomicUsize, Ordering};

use pipedyn_stability::OrderFrequency;
use serde::Serialize;

use crate::accuracy::{Reference, ReferencePoint, TruncationError, reference, truncation_errors};
use crate::error::AnalysisError;
use crate::estimate::{ErrorEstimate, TruncationEstimate, truncation_estimate};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, OrderOmega, estimate_value};
use crate::run::Monitor;
use crate::units::Units;

/// Γ_l of the study when [`ConvergenceOptions::gamma_l`] is `None` (the
/// paper's Table 2).
pub const DEFAULT_GAMMA_L: f64 = 4.0;

/// The truncation orders when [`ConvergenceOptions::n_w`] is `None` (the
/// paper's Table 2).
pub const DEFAULT_N_W: [usize; 4] = [6, 8, 10, 12];

/// Orders reported when [`ConvergenceOptions::orders`] is `None` (capped
/// at the smallest N_W).
pub const DEFAULT_ORDERS: usize = 4;

/// The options of [`convergence`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ConvergenceOptions {
    /// The liquid velocity Γ_l (–) at which ω is compared, in [0, 1e6]
    /// (default [`DEFAULT_GAMMA_L`]).
    pub gamma_l: Option<f64>,
    /// The truncation orders N_W, each an integer in [1, 200], in the
    /// order the rows are listed (default [`DEFAULT_N_W`]; the command
    /// line's `--modes`).
    pub n_w: Option<Vec<usize>>,
    /// Number of lowest orders reported, in [1, the smallest N_W]
    /// (default [`DEFAULT_ORDERS`], capped at the smallest N_W).
    pub orders: Option<usize>,
}

/// GITT's convergence in N_W against the collocation reference.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConvergenceReport {
    /// The case.
    pub case: CaseSummary,
    /// Γ_l (–) at which ω is compared.
    pub gamma_l: f64,
    /// U_l (m/s) at `gamma_l`, where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// The largest N_W whose row succeeded: what `relative_change` is
    /// measured against (`None` if every row failed).
    pub reference_modes: Option<usize>,
    /// The collocation reference the errors are measured against.
    pub reference: ConvergenceReference,
    /// One row per N_W, in the order asked for.
    pub rows: Vec<ConvergenceRow>,
    /// Number of lowest orders reported (not serialized: the rows'
    /// `relative_change` has this length).
    #[serde(skip)]
    pub orders: usize,
    /// Warnings (rows that failed), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

/// The collocation reference of a [`ConvergenceReport`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConvergenceReference {
    /// Always `collocation`.
    pub method: &'static str,
    /// At `solver.points`: what the errors are measured against.
    pub main: ReferenceValues,
    /// At `solver.points + 8` (capped at the largest number of points):
    /// `main`'s own convergence.
    pub check: ReferenceValues,
    /// The reference's own error estimate, max |check − main| over Γ_l,cr
    /// and the orders ([`Reference::self_error`]); `None` if infinite (a
    /// slot kind or the existence of Γ_l,cr differs).
    pub self_error: Option<f64>,
}

/// One collocation solve of the reference.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReferenceValues {
    /// Collocation points.
    pub points: usize,
    /// Γ_l,cr (–), the first divergence (`None`: none up to
    /// `solver.gamma_max`).
    pub gamma_l_cr: Option<f64>,
    /// Re ω (–) of the lowest orders at Γ_l.
    pub re: Vec<f64>,
    /// Im ω (–) of the same orders (Im ω < 0 is growth).
    pub im: Vec<f64>,
}

impl ReferenceValues {
    fn of(p: &ReferencePoint) -> ReferenceValues {
        ReferenceValues {
            points: p.points,
            gamma_l_cr: p.gamma_l_cr,
            re: p.orders.iter().map(|x| x.omega.re).collect(),
            im: p.orders.iter().map(|x| x.omega.im).collect(),
        }
    }
}

/// One truncation order N_W of a [`ConvergenceReport`]. A row that failed
/// has empty lists, `None` values and its `failure`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConvergenceRow {
    /// N_W (serialized as `modes`).
    #[serde(rename = "modes")]
    pub n_w: usize,
    /// The row's own error estimates, from its ladder N_W − 4, N_W − 2
    /// (their values `None` with estimates off or where they cannot be
    /// made); `None` for a failed row.
    pub error_estimate: Option<RowEstimates>,
    /// The lowest orders at Γ_l, with SI values.
    pub orders: Vec<OrderOmega>,
    /// Re ω (–) of each order.
    pub re: Vec<f64>,
    /// Im ω (–) of each order.
    pub im: Vec<f64>,
    /// Re ω in Hz of each order (`None` without units).
    pub re_hz: Vec<Option<f64>>,
    /// (Re ω − Re ω_ref) / Re ω_ref of each reported order against the row
    /// of N_W = `reference_modes` (`None` where either lacks the order or
    /// Re ω_ref = 0).
    pub relative_change: Vec<Option<f64>>,
    /// Γ_l,cr (–), GITT's first divergence (`None`: none up to
    /// `solver.gamma_max`).
    pub gamma_l_cr: Option<f64>,
    /// max |Δω| over the orders against the reference (`None` if infinite:
    /// a slot kind differs).
    pub error: Option<f64>,
    /// |ΔΓ_l,cr| against the reference (`None` if either has none).
    pub gamma_l_cr_error: Option<f64>,
    /// Why the row failed (`None` if it did not).
    pub failure: Option<String>,
    /// |ω − ω_ref| of each reported order against the reference's
    /// `main` (`None` where the slot kinds differ or either lacks the
    /// order); not serialized (the figure of error against N_W draws it).
    #[serde(skip)]
    pub order_errors: Vec<Option<f64>>,
}

/// The error estimates of a [`ConvergenceRow`] (serialized as numbers).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RowEstimates {
    /// Of ω: the largest over the orders.
    #[serde(serialize_with = "estimate_value")]
    pub omega: Option<ErrorEstimate>,
    /// Of Γ_l,cr.
    #[serde(serialize_with = "estimate_value")]
    pub gamma_l_cr: Option<ErrorEstimate>,
}

/// GITT's lowest orders at Γ_l and Γ_l,cr for each N_W, against the
/// collocation reference of `prepared` (its `solver.points`).
///
/// A row that fails is reported with its `failure` (and a warning), not
/// as an error. `monitor` is told the rows done (and their estimates);
/// cancelled, the rows not begun fail and the study returns
/// [`AnalysisError::Cancelled`].
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range (named as its
/// field: `gamma_l`, `n_w[i]`, `orders`) or an N_W the case refuses;
/// [`AnalysisError::Compute`] (or `Input`, for a case collocation refuses)
/// if the reference fails.
pub fn convergence(
    prepared: &Prepared,
    options: &ConvergenceOptions,
    monitor: &Monitor<'_>,
) -> Result<ConvergenceReport, AnalysisError> {
    let case = &prepared.case;
    let gamma_l = options::gamma_l("gamma_l", options.gamma_l.unwrap_or(DEFAULT_GAMMA_L))?;
    let list: Vec<usize> = options.n_w.clone().unwrap_or(DEFAULT_N_W.to_vec());
    options::n_w_values("n_w", &list)?;
    let smallest = list.iter().copied().min().unwrap_or(1);
    let k = match options.orders {
        Some(o) => {
            let o = options::order_count("orders", o)?;
            if o > smallest {
                return Err(AnalysisError::out_of_range(
                    "orders",
                    o,
                    &format!("<= the smallest N_W in n_w ({smallest})"),
                ));
            }
            o
        }
        None => DEFAULT_ORDERS.min(smallest),
    };
    // Validate every N_W before computing.
    for n in &list {
        case.with_override("solver.modes", &n.to_string())?;
    }
    let units = Units::of(case);
    // One unit per row, and one per row's own estimate.
    let total = list.len() * if prepared.estimate { 2 } else { 1 };
    monitor.start("truncation orders", total, None, true);
    let done = AtomicUsize::new(0);
    let tick = || monitor.tick(done.fetch_add(1, Ordering::Relaxed) + 1, total);
    let (reference, rows) = rayon::join(
        || reference(case, gamma_l, k),
        || truncation_errors(case, &list, gamma_l, k, &tick),
    );
    monitor.check()?;
    let reference = reference?;
    // Errors are measured against the reference, computed concurrently.
    let rows: Vec<Result<TruncationError, String>> = rows
        .into_iter()
        .map(|r| r.map(|t| t.against(&reference)).map_err(|e| e.to_string()))
        .collect();
    // Each row's own estimate (its ladder N_W − 4, N_W − 2), beside the
    // error measured against the reference: the estimator's check.
    let estimates: Vec<Option<TruncationEstimate>> = if prepared.estimate {
        use rayon::prelude::*;
        list.par_iter()
            .zip(&rows)
            .map(|(n, r)| {
                let t = r.as_ref().ok();
                let e = t.and_then(|t| {
                    truncation_estimate(case, *n, gamma_l, &t.orders, t.gamma_l_cr).ok()
                });
                tick();
                e
            })
            .collect()
    } else {
        vec![None; list.len()]
    };
    monitor.check()?;
    let mut warnings = Vec::new();
    let failed = rows.iter().filter(|r| r.is_err()).count();
    if failed > 0 {
        warnings.push(format!(
            "{failed} of {} truncation orders failed",
            rows.len()
        ));
    }
    // Relative change against the largest N_W that succeeded.
    let largest = list
        .iter()
        .zip(&rows)
        .filter_map(|(n, r)| r.as_ref().ok().map(|t| (*n, t.orders.clone())))
        .max_by_key(|(n, _)| *n);
    let rel = |o: &[OrderFrequency]| -> Vec<Option<f64>> {
        (0..k)
            .map(|i| {
                let (_, r) = largest.as_ref()?;
                let (a, b) = (o.get(i)?.omega.re, r.get(i)?.omega.re);
                (b != 0.0).then(|| (a - b) / b)
            })
            .collect()
    };
    let rows = list
        .iter()
        .zip(rows.iter().zip(&estimates))
        .map(|(&n_w, (r, est))| match r {
            Ok(t) => ConvergenceRow {
                n_w,
                error_estimate: Some(RowEstimates {
                    omega: est.and_then(|e| e.omega),
                    gamma_l_cr: est.and_then(|e| e.gamma_l_cr),
                }),
                orders: t
                    .orders
                    .iter()
                    .enumerate()
                    .map(|(i, x)| OrderOmega::new(i, x, &units))
                    .collect(),
                re: t.orders.iter().map(|x| x.omega.re).collect(),
                im: t.orders.iter().map(|x| x.omega.im).collect(),
                re_hz: t.orders.iter().map(|x| units.hz(x.omega.re)).collect(),
                relative_change: rel(&t.orders),
                gamma_l_cr: t.gamma_l_cr,
                error: finite(t.error),
                gamma_l_cr_error: t.gamma_l_cr_error,
                failure: None,
                order_errors: order_errors(&t.orders, &reference, k),
            },
            Err(e) => ConvergenceRow {
                n_w,
                error_estimate: None,
                orders: Vec::new(),
                re: Vec::new(),
                im: Vec::new(),
                re_hz: Vec::new(),
                relative_change: Vec::new(),
                gamma_l_cr: None,
                error: None,
                gamma_l_cr_error: None,
                failure: Some(e.clone()),
                order_errors: Vec::new(),
            },
        })
        .collect();
    Ok(ConvergenceReport {
        case: CaseSummary::of(prepared),
        gamma_l,
        u_l_m_per_s: units.u_l(gamma_l),
        reference_modes: largest.as_ref().map(|(n, _)| *n),
        reference: ConvergenceReference {
            method: "collocation",
            main: ReferenceValues::of(&reference.main),
            check: ReferenceValues::of(&reference.check),
            self_error: finite(reference.self_error()),
        },
        rows,
        orders: k,
        warnings,
    })
}

/// |ω_i − ω_ref,i| of the first `k` orders against the reference's main
/// point, `None` where the slots differ or an order is missing.
fn order_errors(orders: &[OrderFrequency], reference: &Reference, k: usize) -> Vec<Option<f64>> {
    (0..k)
        .map(|i| match (orders.get(i), reference.main.orders.get(i)) {
            (Some(a), Some(b)) if a.slot == b.slot => {
                Some((a.omega.re - b.omega.re).hypot(a.omega.im - b.omega.im))
            }
            _ => None,
        })
        .collect()
}

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}
