//! One point of a map: what it searches ([`Search`]), what it found
//! ([`Onset`]) or why it failed ([`MapPointError`]).

use serde::Serialize;

use super::{Axis, override_text};
use crate::accuracy::{Discretization, SolveError};
use crate::case::{Case, CaseError, Method};
use crate::estimate::{ErrorEstimate, Ladder};
use crate::stability::{Instability, StabilityError, critical_gamma, first_instability};
use crate::units::Units;

/// What each point of a map searches for on [0, `gamma_max`]; serialized
/// as `first_instability` or `first_divergence`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Search {
    /// The first loss of stability of any kind (divergence or flutter):
    /// [`first_instability`] on the point's [`Discretization`], with kind,
    /// order and ω at onset (docs/model.md §12, "First instability").
    #[default]
    FirstInstability,
    /// The first divergence alone, det K = 0: [`critical_gamma`] (GITT) or
    /// `pipedyn_collocation::critical_gamma`; a flutter onset is not seen.
    FirstDivergence,
}

impl Search {
    /// "first instability" or "first divergence".
    pub fn name(self) -> &'static str {
        match self {
            Search::FirstInstability => "first instability",
            Search::FirstDivergence => "first divergence",
        }
    }
}

/// What one grid point found. (Not `Copy`: [`Instability`] may gain
/// fields that are not.)
#[derive(Clone, Debug, PartialEq)]
pub enum Onset {
    /// The first instability of any kind ([`Search::FirstInstability`]),
    /// exactly as [`first_instability`] returns it.
    Instability(Instability),
    /// The first divergence Γ_l,cr (–) alone ([`Search::FirstDivergence`]).
    Divergence(f64),
}

impl Onset {
    /// Γ_l,cr (–), where the onset is.
    pub fn gamma_l(&self) -> f64 {
        match self {
            Onset::Instability(i) => i.gamma_l,
            Onset::Divergence(g) => *g,
        }
    }

    /// The instability with kind, order and ω, if the search gave one.
    pub fn instability(&self) -> Option<&Instability> {
        match self {
            Onset::Instability(i) => Some(i),
            Onset::Divergence(_) => None,
        }
    }
}

/// Why one grid point has no result.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MapPointError {
    /// The case rejected the combination of overrides, or its eigen solve
    /// failed.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The search failed, or (for [`Search::FirstInstability`],
    /// [`StabilityError::Undecided`]) could not decide whether a root
    /// grows: never reported as stable.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// The discretization could not be built or solved (collocation,
    /// `solver.modes = "auto"`).
    #[error(transparent)]
    Solve(SolveError),
}

impl From<SolveError> for MapPointError {
    fn from(e: SolveError) -> Self {
        match e {
            SolveError::Case(e) => Self::Case(e),
            SolveError::Stability(e) => Self::Stability(e),
            other => Self::Solve(other),
        }
    }
}

/// What one grid point found, as [`point`] returns it.
pub(super) struct Found {
    /// The onset, `None` if stable, or why the point failed.
    pub onset: Result<Option<Onset>, MapPointError>,
    /// The onset's error estimate, where made.
    pub error_estimate: Option<ErrorEstimate>,
    /// U_l,cr (m/s) on the point's own case, where it has units.
    pub u_l_cr_m_per_s: Option<f64>,
}

/// One grid point: `search` on `case` with `x` = `xv` and `y` = `yv`, and,
/// with `estimate`, the onset's error estimate on the same variant.
pub(super) fn point(
    case: &Case,
    (x, y): (&Axis, &Axis),
    (xv, yv): (f64, f64),
    gamma_max: f64,
    search: Search,
    estimate: bool,
) -> Found {
    // A cancelled map skips the points not begun (building a variant's
    // model alone can take longer than the 0.5 s a stop may take).
    if pipedyn_numeric::cancel::requested() {
        return Found {
            onset: Err(StabilityError::Cancelled.into()),
            error_estimate: None,
            u_l_cr_m_per_s: None,
        };
    }
    let variant = match case.with_overrides(&[
        (x.key.clone(), override_text(xv)),
        (y.key.clone(), override_text(yv)),
    ]) {
        Ok(v) => v,
        Err(e) => {
            return Found {
                onset: Err(e.into()),
                error_estimate: None,
                u_l_cr_m_per_s: None,
            };
        }
    };
    let onset = search_case(&variant, gamma_max, search);
    let error_estimate = match (&onset, estimate) {
        (Ok(Some(o)), true) => onset_error(&variant, gamma_max, search, Some(o)),
        _ => None,
    };
    let u_l_cr_m_per_s = match &onset {
        Ok(Some(o)) => Units::of(&variant).u_l(o.gamma_l()),
        _ => None,
    };
    Found {
        onset,
        error_estimate,
        u_l_cr_m_per_s,
    }
}

/// `search` on one case (its own solver.method and solver.modes).
pub(super) fn search_case(
    case: &Case,
    gamma_max: f64,
    search: Search,
) -> Result<Option<Onset>, MapPointError> {
    match search {
        // As `pipedyn critical`: the case's own discretization
        // (solver.method, solver.modes), every root's growth.
        Search::FirstInstability => {
            let model = Discretization::of(case)?;
            Ok(first_instability(&model, gamma_max)?.map(Onset::Instability))
        }
        Search::FirstDivergence => divergence(case, gamma_max),
    }
}

/// The error estimate of the onset `primary` that `search` found on
/// `variant` (a map point or a compare-slip cell): the same search on the
/// ladder's two coarser companions ([`crate::estimate`]). `None` if there
/// is no onset, or a companion finds none, another kind or another mode
/// first, or fails.
pub fn onset_error(
    variant: &Case,
    gamma_max: f64,
    search: Search,
    primary: Option<&Onset>,
) -> Option<ErrorEstimate> {
    let primary = primary?;
    let ladder = Ladder::of(variant, variant.orders());
    let at = |level: usize| -> Option<Onset> {
        let c = ladder.case_at(variant, level).ok()?;
        search_case(&c, gamma_max, search).ok()?
    };
    let (oa, ob) = ladder.both(at);
    let (oa, ob) = (oa?, ob?);
    let same = |o: &Onset| match (o.instability(), primary.instability()) {
        (Some(x), Some(p)) => x.kind == p.kind && x.mode == p.mode,
        (None, None) => true,
        _ => false,
    };
    (same(&oa) && same(&ob)).then(|| {
        ladder.error_of(
            &primary.gamma_l(),
            &[oa.gamma_l(), ob.gamma_l()],
            |x, y| (x - y).abs(),
            primary.gamma_l(),
        )
    })
}

/// The first det K = 0 by the case's own method (solver.method):
/// collocation finds it by its own test (pipedyn_collocation::critical_gamma).
fn divergence(variant: &Case, gamma_max: f64) -> Result<Option<Onset>, MapPointError> {
    let gamma = if variant.method() == Method::Collocation {
        let model = variant.collocation_model()?;
        pipedyn_collocation::critical_gamma(&model, gamma_max)
            .map_err(|e| MapPointError::Case(CaseError::from(e)))?
    } else {
        critical_gamma(&variant.model()?, gamma_max)?
    };
    Ok(gamma.map(Onset::Divergence))
}
