//! The first loss of stability Γ_l,cr ([`critical`]): the smallest Γ_l at
//! which any root ω of the system grows (Im ω < 0; docs/model.md §10), with
//! its kind, mode order and ω at onset, U_l,cr in m/s, the first divergence
//! (det K = 0) and the error estimate of each (docs/model.md §17).

use pipedyn_stability::{
    ComplexFrequency, Instability, InstabilityKind, SCAN_STEP, StabilityError, first_instability,
};
use pipedyn_transform::SystemFamily;
use serde::Serialize;

use crate::accuracy::Discretization;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{AutoSummary, CaseSummary, EstimateSummary, estimate_value};
use crate::run::{Monitor, Watched};
use crate::units::Units;

/// The options of [`critical`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CriticalOptions {
    /// Upper end of the search in Γ_l (default: the case's
    /// `solver.gamma_max`), in (0, 1e6].
    pub gamma_max: Option<f64>,
}

/// The first loss of stability of a case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CriticalReport {
    /// The case.
    pub case: CaseSummary,
    /// The searched range is [0, `gamma_max`].
    pub gamma_max: f64,
    /// Γ_l,cr (–), `None` if stable up to `gamma_max`.
    pub gamma_l_cr: Option<f64>,
    /// U_l,cr (m/s), where the case has units and constant slip.
    pub u_l_cr_m_per_s: Option<f64>,
    /// Divergence (Re ω = 0) or flutter (Re ω ≠ 0) at onset.
    pub kind: Option<InstabilityKind>,
    /// Always true: a first instability that cannot be decided is an
    /// error, never a report.
    pub decided: bool,
    /// Order (rank by |Re ω|) of the root that goes unstable.
    pub order: Option<usize>,
    /// The mode (shape identity) that goes unstable.
    pub mode: Option<usize>,
    /// The mode it coalesces with, at a coupled onset.
    pub coupled_with: Option<usize>,
    /// ω at onset (Im ω < 0 is growth).
    pub omega: Option<ComplexFrequency>,
    /// The first divergence Γ_l (det K = 0), which may lie beyond a
    /// flutter onset.
    pub gamma_l_divergence: Option<f64>,
    /// The discretization computed with.
    pub discretization: String,
    /// What `solver.modes = "auto"` picked.
    pub auto_modes: Option<AutoSummary>,
    /// The error estimate of each value.
    pub error_estimate: CriticalEstimates,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// Warnings (estimates above `solver.tolerance`, …), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

/// The error estimates of a [`CriticalReport`] (serialized as numbers).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CriticalEstimates {
    /// Of Γ_l,cr.
    #[serde(serialize_with = "estimate_value")]
    pub gamma_l_cr: Option<ErrorEstimate>,
    /// Of ω at a flutter onset.
    #[serde(serialize_with = "estimate_value")]
    pub omega: Option<ErrorEstimate>,
    /// Of the first divergence.
    #[serde(serialize_with = "estimate_value")]
    pub gamma_l_divergence: Option<ErrorEstimate>,
}

/// [`first_instability`] on `model`, with neutral roots whose sign of
/// Im ω cannot be decided refused as a failed computation — never
/// reported as "stable" (a script must not read them so).
pub(crate) fn decided_first_instability(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<Option<Instability>, AnalysisError> {
    match first_instability(model, gamma_max) {
        Ok(first) => Ok(first),
        Err(e @ StabilityError::Undecided { .. }) => Err(AnalysisError::Compute(format!(
            "the first loss of stability cannot be decided for this system ({e}); \
             try more modes (solver.modes) or another solver.method"
        ))),
        Err(e) => Err(e.into()),
    }
}

/// The first loss of stability of `prepared` on [0, `gamma_max`].
/// `monitor` is told how far in Γ_l the scan has got (in scan steps of
/// [`pipedyn_stability::SCAN_STEP`]), and stops it at the next eigen
/// solve.
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range or a case the
/// discretization refuses; [`AnalysisError::Compute`] if the search fails,
/// or if neutral roots cannot be classified (never guessed "stable").
pub fn critical(
    prepared: &Prepared,
    options: &CriticalOptions,
    monitor: &Monitor<'_>,
) -> Result<CriticalReport, AnalysisError> {
    let gamma_max = match options.gamma_max {
        Some(g) => options::gamma_max("gamma_max", g)?,
        None => prepared.case.gamma_max(),
    };
    let model = Discretization::of(&prepared.case)?;
    let units = Units::of(&prepared.case);
    let steps = (gamma_max / SCAN_STEP).ceil().max(1.0) as usize;
    monitor.start("scan steps of Γ_l", steps, None, false);
    let first =
        decided_first_instability(&Watched::new(&model, monitor, SCAN_STEP, steps), gamma_max);
    monitor.check()?;
    let first = first?;
    let divergence = model.critical_gamma(gamma_max)?;
    let errors = if prepared.estimate {
        Some(estimate::critical_errors(
            &prepared.case,
            gamma_max,
            first.as_ref(),
            divergence,
        )?)
    } else {
        None
    };
    let error_estimate =
        errors
            .as_ref()
            .map_or(CriticalEstimates::default(), |e| CriticalEstimates {
                gamma_l_cr: e.gamma_l_cr,
                omega: e.omega,
                gamma_l_divergence: e.gamma_l_divergence,
            });
    let cr = first.as_ref().map(|i| i.gamma_l);
    let flutter = first
        .as_ref()
        .is_some_and(|i| i.kind == InstabilityKind::Flutter);
    let mut warnings = Vec::new();
    estimate::check(
        &mut warnings,
        prepared,
        "Γ_l,cr",
        error_estimate.gamma_l_cr,
        cr.is_some(),
    );
    estimate::check(
        &mut warnings,
        prepared,
        "ω at onset",
        error_estimate.omega,
        flutter,
    );
    estimate::check(
        &mut warnings,
        prepared,
        "the first divergence",
        error_estimate.gamma_l_divergence,
        divergence.is_some(),
    );
    Ok(CriticalReport {
        case: CaseSummary::of(prepared),
        gamma_max,
        gamma_l_cr: cr,
        u_l_cr_m_per_s: cr.and_then(|g| units.u_l(g)),
        kind: first.as_ref().map(|i| i.kind),
        decided: true,
        order: first.as_ref().map(|i| i.order),
        mode: first.as_ref().map(|i| i.mode),
        coupled_with: first.as_ref().and_then(|i| i.coupled_with),
        omega: first.as_ref().map(|i| i.omega),
        gamma_l_divergence: divergence,
        discretization: model.describe(),
        auto_modes: prepared.auto.as_ref().map(AutoSummary::of),
        error_estimate,
        estimate: EstimateSummary::of(prepared, errors.as_ref().map(|e| &e.ladder)),
        warnings,
    })
}
