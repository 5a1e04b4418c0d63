//! The typed curve analysis: [`curve`] takes a [`Prepared`] case and
//! [`CurveOptions`] and returns a [`CurveReport`], whose serde form is the
//! `pipedyn curve --json` object (without the command line's `command` and
//! `files`): a curve over Γ_l ([`stability_curve_with`]) or, with a fixed
//! `gamma_l`, a key scan ([`key_changes`](super::key_changes)), with the
//! error estimates of every change and the warnings they raise. Also
//! [`curve_cost`], for a front's announcement.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use serde::Serialize;

use super::key_scan::key_changes_counted;
use super::{CurveChange, KeyScan, StabilityCurve, stability_curve_with};
use crate::accuracy::Discretization;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate, estimate_curve, estimate_key_scan};
use crate::map::{Axis, RunCost};
use crate::numeric::display_number_below;
use crate::options;
use crate::prepared::Prepared;
use crate::report::CaseSummary;
use crate::run::Monitor;
use crate::stability::{StabilityAnalyzer, stability_changes};

/// Echoed key values from this magnitude on are in scientific notation
/// (as in the command line's tables).
const ECHO_SCIENTIFIC_FROM: f64 = 1e12;

/// The options of [`curve`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CurveOptions {
    /// The parameter: a case key (as for an override, e.g.
    /// `dimensionless.beta`) and its values (at most
    /// [`MAX_VALUES`](crate::map::MAX_VALUES)).
    pub x: Axis,
    /// Upper end of each search in Γ_l (default: the case's
    /// `solver.gamma_max`), in (0, 1e6]; not with `gamma_l`.
    pub gamma_max: Option<f64>,
    /// Hold Γ_l (–) at this value, in [0, 1e6], and locate the key values
    /// where the stability changes (a key scan) instead of the curve over
    /// Γ_l.
    pub gamma_l: Option<f64>,
    /// With `gamma_l`: the width in the key's units to which each change
    /// is located, a finite number > 0 (default:
    /// [`default_resolution`](super::default_resolution)).
    pub resolution: Option<f64>,
}

/// Where the stability of a case changes over one case parameter.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CurveReport {
    /// The base case.
    pub case: CaseSummary,
    /// The curve or the key scan; its fields are the report's own
    /// (`mode`, `key`, `points`, `changes`, `failed`, …).
    #[serde(flatten)]
    pub scan: CurveScan,
    /// Warnings (the worst change's estimate above `solver.tolerance`, or
    /// the first change without one), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

/// The result of either mode of [`curve`].
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum CurveScan {
    /// Every change over [0, `gamma_max`] for each value
    /// (`mode: "gamma-max"`).
    Curve(StabilityCurve),
    /// The key values where the stability changes at a fixed Γ_l
    /// (`mode: "gamma-l"`).
    Fixed(KeyScan),
}

impl CurveScan {
    /// The dotted case key.
    pub fn key(&self) -> &str {
        match self {
            CurveScan::Curve(c) => &c.key,
            CurveScan::Fixed(s) => &s.key,
        }
    }

    /// Every change, flat: in point order then Γ_l for a curve, ascending
    /// in the key for a scan; each with its error estimate.
    pub fn changes(&self) -> Vec<CurveChange> {
        match self {
            CurveScan::Curve(c) => c.changes(),
            CurveScan::Fixed(s) => s.changes.clone(),
        }
    }

    /// Failed values (and, for a scan, failed brackets).
    pub fn failures(&self) -> usize {
        match self {
            CurveScan::Curve(c) => c.failures(),
            CurveScan::Fixed(s) => s.failures(),
        }
    }
}

/// The option checks a library or Python caller needs (the command line's
/// flags have the same ranges and exclusions).
fn check_options(o: &CurveOptions) -> Result<(), AnalysisError> {
    if let Some(g) = o.gamma_max {
        options::gamma_max("gamma_max", g)?;
    }
    if let Some(g) = o.gamma_l {
        options::gamma_l("gamma_l", g)?;
    }
    if let Some(r) = o.resolution {
        options::positive("resolution", r)?;
    }
    if o.gamma_max.is_some() && o.gamma_l.is_some() {
        return Err(AnalysisError::Input(
            "gamma_max and gamma_l cannot both be given: gamma_l holds Γ_l fixed \
             and scans the key instead of searching Γ_l up to gamma_max"
                .into(),
        ));
    }
    if o.resolution.is_some() && o.gamma_l.is_none() {
        return Err(AnalysisError::Input(
            "resolution needs gamma_l: it is the width to which a key scan at a fixed Γ_l \
             locates each change"
                .into(),
        ));
    }
    Ok(())
}

/// Where the stability of `prepared`'s case changes over the key of
/// `options.x`, computed in parallel over its values: every onset,
/// restabilization and change of kind on [0, `gamma_max`] for each value
/// ([`stability_curve_with`]), or, with `gamma_l`, each key value where
/// the stability at that fixed Γ_l changes ([`key_changes`](super::key_changes)).
/// With `prepared.estimate`, every change's error estimate (of Γ_l on a
/// curve, of the key value on a scan;
/// [`crate::estimate::estimate_curve`], [`crate::estimate::estimate_key_scan`]).
/// `monitor` is told (done, total) after each value (and, for a scan,
/// each located change; `total` grows once the changes to locate are
/// known); cancelled, the values not yet solved stop at their next eigen
/// solve and the curve returns [`AnalysisError::Cancelled`].
///
/// ```
/// use pipedyn::Prepared;
/// use pipedyn::curve::{CurveOptions, CurveScan, curve};
/// use pipedyn::map::Axis;
///
/// let mut prepared = Prepared::paper();
/// prepared.case = prepared.case.with_override("solver.modes", "6")?;
/// prepared.estimate = false;
/// let options = CurveOptions {
///     x: Axis::new("fluid.eps_g", vec![0.5]),
///     gamma_max: Some(10.0),
///     ..CurveOptions::default()
/// };
/// let report = curve(&prepared, &options, &pipedyn::run::Monitor::NONE).unwrap();
/// let CurveScan::Curve(c) = &report.scan else { unreachable!() };
/// let first = c.changes()[0];
/// assert!((first.gamma_l - 6.49).abs() < 0.02);
/// # Ok::<(), pipedyn::CaseError>(())
/// ```
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range, `gamma_max` with
/// `gamma_l`, `resolution` without it, no values or more than
/// [`MAX_VALUES`](crate::map::MAX_VALUES), a value the case rejects on
/// its own (`x: boundary.top.r = 1.5 is out of range …`), or a case the
/// discretization refuses as a whole. A value that fails later is kept
/// with its message in the report ([`CurveScan::failures`]).
pub fn curve(
    prepared: &Prepared,
    options: &CurveOptions,
    monitor: &Monitor<'_>,
) -> Result<CurveReport, AnalysisError> {
    check_options(options)?;
    let case = &prepared.case;
    let x = &options.x;
    x.check(case)
        .map_err(|e| AnalysisError::Input(format!("x: {e}")))?;
    let bad = |e: super::CurveError| AnalysisError::Input(e.to_string());
    let scan = match options.gamma_l {
        Some(g) => {
            let tick = |done: usize, total: usize| monitor.tick(done, total);
            let r = key_changes_counted(case, &x.key, &x.values, g, options.resolution, &tick);
            monitor.check()?;
            let mut r = r.map_err(bad)?;
            if prepared.estimate {
                estimate_key_scan(case, &mut r, &x.values);
            }
            CurveScan::Fixed(r)
        }
        None => {
            let gamma_max = options.gamma_max.unwrap_or(case.gamma_max());
            let done = AtomicUsize::new(0);
            let total = x.len();
            let r = stability_curve_with(case, &x.key, &x.values, gamma_max, || {
                monitor.tick(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            });
            monitor.check()?;
            let mut r = r.map_err(bad)?;
            if prepared.estimate {
                estimate_curve(case, &mut r);
            }
            CurveScan::Curve(r)
        }
    };
    let mut warnings = Vec::new();
    if prepared.estimate {
        let items: Vec<_> = scan
            .changes()
            .iter()
            .map(|c| {
                (
                    format!(
                        "the {} at {} = {}, Γ_l = {:.4}",
                        c.transition.name(),
                        x.key,
                        display_number_below(c.value, ECHO_SCIENTIFIC_FROM),
                        c.gamma_l
                    ),
                    c.error_estimate.map(|error| ErrorEstimate {
                        error,
                        converging: true,
                    }),
                )
            })
            .collect();
        estimate::check_worst(&mut warnings, prepared, &items);
    }
    Ok(CurveReport {
        case: CaseSummary::of(prepared),
        scan,
        warnings,
    })
}

/// The cost of [`curve`] with `options`: one value timed on the base case
/// (the search over Γ_l, or at a fixed Γ_l a case build and one solve,
/// about a thirtieth of a located change). `None` for a case the
/// discretization refuses.
pub fn curve_cost(prepared: &Prepared, options: &CurveOptions) -> Option<RunCost> {
    let case = &prepared.case;
    let model = Discretization::of(case).ok()?;
    let t0 = Instant::now();
    match options.gamma_l {
        None => {
            let _ = stability_changes(&model, options.gamma_max.unwrap_or(case.gamma_max()));
        }
        Some(gamma_l) => {
            let _ = Discretization::of(case).map(|m| {
                let mut an = StabilityAnalyzer::new(&m);
                an.frequencies(gamma_l).map(|f| f.len()).ok()
            });
        }
    }
    Some(RunCost {
        units: options.x.len(),
        per_unit: t0.elapsed(),
    })
}
