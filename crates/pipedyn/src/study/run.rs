//! One sample of a study: its case, the scalar analysis on it, and the
//! error estimate of Γ_l,cr from the ladder's companions — the same
//! computation as [`crate::critical::critical`] (first instability) or the
//! first divergence of [`crate::map`], reduced to what a study reports.

use pipedyn_stability::{ComplexFrequency, Instability, StabilityError, first_instability};

use crate::accuracy::{Discretization, SolveError};
use crate::case::{Case, Method};
use crate::error::AnalysisError;
use crate::estimate::{ErrorEstimate, Ladder, scalar_error};
use crate::prepared::Prepared;
use crate::units::Units;

use super::StudyAnalysis;

/// What one sample found (its case valid).
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Outcome {
    /// The first instability (critical analysis).
    pub instability: Option<Instability>,
    /// The first divergence (divergence analysis).
    pub divergence: Option<f64>,
    /// The estimate of the onset's Γ_l.
    pub error: Option<ErrorEstimate>,
    /// U_l at the onset (m/s), where the case has units.
    pub u_l: Option<f64>,
}

/// `analysis` on `variant` on [0, `gamma_max`] (`None`: the variant's own
/// `solver.gamma_max`), estimated if `estimate`. As `critical` does, the
/// variant is prepared first ([`Prepared::new`]: `solver.gamma_max` checked,
/// `solver.modes = "auto"` resolved).
///
/// # Errors
///
/// The message of a failed sample: the preparation's, the solver's, or
/// that of a first instability that cannot be decided (never "stable").
pub(super) fn evaluate(
    variant: Case,
    analysis: StudyAnalysis,
    gamma_max: Option<f64>,
    estimate: bool,
) -> Result<Outcome, String> {
    let prepared = Prepared::new(variant, "", estimate).map_err(|e| e.to_string())?;
    let case = &prepared.case;
    let gamma_max = gamma_max.unwrap_or(case.gamma_max());
    let model = Discretization::of(case).map_err(|e| AnalysisError::from(e).to_string())?;
    match analysis {
        StudyAnalysis::Critical => critical(case, &model, gamma_max, estimate),
        StudyAnalysis::Divergence => divergence(case, &model, gamma_max, estimate),
    }
    .map_err(|e| e.to_string())
}

/// The first instability and its estimate, exactly as `critical` computes
/// them (the same calls in the same order, without the first divergence a
/// study does not report).
fn critical(
    case: &Case,
    model: &Discretization,
    gamma_max: f64,
    estimate: bool,
) -> Result<Outcome, AnalysisError> {
    let first = crate::critical::decided_first_instability(model, gamma_max)?;
    // `critical` also locates the first divergence here; on GITT that is
    // the computation `first_instability` starts with (its errors already
    // surfaced), on collocation its own test, which may fail on its own.
    if case.method() == Method::Collocation {
        model.critical_gamma(gamma_max)?;
    }
    let error = if estimate {
        critical_error(case, gamma_max, first.as_ref())?
    } else {
        None
    };
    Ok(Outcome {
        u_l: first.as_ref().and_then(|i| Units::of(case).u_l(i.gamma_l)),
        instability: first,
        divergence: None,
        error,
    })
}

/// The estimate of Γ_l,cr of `critical` (`estimate::critical_errors`):
/// the first instability on the ladder's two companions; `None` unless
/// both find the same kind and mode.
fn critical_error(
    case: &Case,
    gamma_max: f64,
    first: Option<&Instability>,
) -> Result<Option<ErrorEstimate>, AnalysisError> {
    let ladder = Ladder::of(case, case.orders());
    let (fa, fb) = ladder.on_companions(case, |m| {
        let first = match first_instability(m, gamma_max) {
            Ok(f) => f,
            // A rung that cannot decide, or whose onset is in its highest
            // mode, has no value to compare (docs/model.md §12).
            Err(StabilityError::Undecided { .. } | StabilityError::Unresolved { .. }) => None,
            Err(e) => return Err(SolveError::from(e)),
        };
        if case.method() == Method::Collocation {
            m.critical_gamma(gamma_max)?;
        }
        Ok(first)
    })?;
    let same = |c: &Option<Instability>| -> Option<Instability> {
        let (c, p) = (c.as_ref()?, first?);
        (c.kind == p.kind && c.mode == p.mode).then_some(*c)
    };
    Ok(match (first, same(&fa), same(&fb)) {
        (Some(p), Some(x), Some(y)) => Some(ladder.error_of(
            &p.gamma_l,
            &[x.gamma_l, y.gamma_l],
            |u, v| (u - v).abs(),
            p.gamma_l,
        )),
        _ => None,
    })
}

/// The first divergence (det K = 0) and its estimate, as `critical`
/// reports `gamma_l_divergence`.
fn divergence(
    case: &Case,
    model: &Discretization,
    gamma_max: f64,
    estimate: bool,
) -> Result<Outcome, AnalysisError> {
    let g = model.critical_gamma(gamma_max)?;
    let error = if estimate && g.is_some() {
        let ladder = Ladder::of(case, case.orders());
        let (a, b) = ladder.on_companions(case, |m| m.critical_gamma(gamma_max))?;
        scalar_error(&ladder, g, [a, b])
    } else {
        None
    };
    Ok(Outcome {
        instability: None,
        divergence: g,
        error,
        u_l: g.and_then(|g| Units::of(case).u_l(g)),
    })
}

/// ω at the onset, if the outcome has an instability.
pub(super) fn omega(o: &Outcome) -> Option<ComplexFrequency> {
    o.instability.as_ref().map(|i| i.omega)
}
