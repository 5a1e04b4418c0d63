//! The beam eigenvalues μ_i of the case's ends ([`modes`]): the roots of
//! the auxiliary problem X'''' = μ⁴X on (0, 1) with the case's end
//! conditions, i = 1..N_W (`solver.modes`), with μ_i/π, the bare beam's
//! frequency μ_i² (no flow, no gravity) in Hz, and the error estimate of
//! each root (docs/model.md §3, §17).

use serde::Serialize;

use crate::error::AnalysisError;
use crate::estimate;
use crate::prepared::Prepared;
use crate::report::CaseSummary;
use crate::units::Units;

/// How [`modes`] estimates the error of each μ_i (the JSON's
/// `estimate.method`).
pub const MODES_ESTIMATE_METHOD: &str = "newton step on the characteristic determinant";

/// The options of [`modes`] (none yet: the case says everything).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ModesOptions {}

/// The beam eigenvalues of a case's end conditions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModesReport {
    /// The case.
    pub case: CaseSummary,
    /// μ_i (–), ascending, i = 1..N_W.
    pub mu: Vec<f64>,
    /// μ_i/π (–).
    pub mu_over_pi: Vec<f64>,
    /// The bare beam's frequency μ_i² (–).
    pub beam_omega: Vec<f64>,
    /// μ_i² in Hz, where the case has units and constant slip.
    pub beam_hz: Vec<Option<f64>>,
    /// The estimated error of each μ_i (one Newton step,
    /// [`estimate::mode_errors`]); `None` where it could not be made, and
    /// every entry `None` when not estimated.
    pub error_estimate: Vec<Option<f64>>,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<ModesEstimate>,
}

/// How the μ_i estimates of a [`ModesReport`] were made.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct ModesEstimate {
    /// [`MODES_ESTIMATE_METHOD`].
    pub method: &'static str,
}

/// The beam eigenvalues μ_i of `prepared`'s end conditions.
///
/// # Errors
///
/// [`AnalysisError::Input`] if the eigenproblem of the ends cannot be
/// solved for the case's N_W (the message names the key).
pub fn modes(prepared: &Prepared, _options: &ModesOptions) -> Result<ModesReport, AnalysisError> {
    let case = &prepared.case;
    let beam = case.beam_modes()?;
    let units = Units::of(case);
    let mu = beam.mu().to_vec();
    let beam_omega: Vec<f64> = mu.iter().map(|m| m * m).collect();
    let error_estimate = if prepared.estimate {
        estimate::mode_errors(case, &mu)
    } else {
        vec![None; mu.len()]
    };
    Ok(ModesReport {
        case: CaseSummary::of(prepared),
        mu_over_pi: mu.iter().map(|m| m / std::f64::consts::PI).collect(),
        beam_hz: beam_omega.iter().map(|w| units.hz(*w)).collect(),
        beam_omega,
        mu,
        error_estimate,
        estimate: prepared.estimate.then_some(ModesEstimate {
            method: MODES_ESTIMATE_METHOD,
        }),
    })
}
