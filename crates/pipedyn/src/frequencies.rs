//! The complex frequencies at one Γ_l ([`frequencies`]): every root ω of
//! w̄ ∝ e^(iωτ) with Re ω ≥ 0 (ω = Re + i·Im, Im ω < 0 is growth), the
//! lowest mode orders with their slots (S stable, D divergence, F f
//! coupled-mode flutter; docs/model.md §8), SI values, and the error
//! estimate of each order (docs/model.md §17).

use pipedyn_stability::{
    ComplexFrequency, RootTolerance, StabilityAnalyzer, orders_within, sort_frequencies,
};
use serde::Serialize;

use crate::accuracy::Discretization;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary, Omega, OrderOmega, estimate_value};
use crate::units::Units;

/// Γ_l of [`FrequenciesOptions::gamma_l`]'s default: the paper's working
/// velocity.
pub const DEFAULT_GAMMA_L: f64 = 4.0;

/// The options of [`frequencies`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrequenciesOptions {
    /// The dimensionless liquid velocity Γ_l (–), in [0, 1e6] (default
    /// [`DEFAULT_GAMMA_L`]).
    pub gamma_l: Option<f64>,
}

/// The complex frequencies of a case at one Γ_l.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrequenciesReport {
    /// The case.
    pub case: CaseSummary,
    /// Γ_l (–).
    pub gamma_l: f64,
    /// U_l (m/s) at Γ_l, where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// Every eigenvalue with Re ω ≥ 0, ascending in Re ω, ties by Im ω
    /// ([`non_negative_half`]).
    pub omega: Vec<Omega>,
    /// Every mode order (rank by Re ω), with its error estimate.
    pub orders: Vec<EstimatedOrder>,
    /// The slot codes of the lowest [`Self::reported`] orders (`SSSS`, …).
    pub pattern: String,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// The orders reported and checked against `solver.tolerance`:
    /// `solver.orders`, or fewer if the spectrum has fewer.
    #[serde(skip)]
    pub reported: usize,
    /// Warnings (estimates above `solver.tolerance`, …), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

/// One mode order with its error estimate.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EstimatedOrder {
    /// The order's ω with SI values.
    #[serde(flatten)]
    pub omega: OrderOmega,
    /// The estimated error |Δω| (–); `None` where not estimated, or where a
    /// coarser companion lacks the order or gives it another slot kind.
    #[serde(serialize_with = "estimate_value")]
    pub error_estimate: Option<ErrorEstimate>,
}

/// The complex frequencies of `prepared` at Γ_l = `options.gamma_l`.
///
/// Every listed order gets its estimate where the ladder's companions,
/// which have fewer modes, have it too; the reported ones
/// (`solver.orders`) are checked against `solver.tolerance` (a warning for
/// the worst).
///
/// # Errors
///
/// [`AnalysisError::Input`] for Γ_l out of range or a case the
/// discretization refuses; [`AnalysisError::Compute`] if the eigensolve
/// fails.
pub fn frequencies(
    prepared: &Prepared,
    options: &FrequenciesOptions,
) -> Result<FrequenciesReport, AnalysisError> {
    let gamma_l = options::gamma_l("gamma_l", options.gamma_l.unwrap_or(DEFAULT_GAMMA_L))?;
    let case = &prepared.case;
    let model = Discretization::of(case)?;
    let units = Units::of(case);
    let mut analyzer = StabilityAnalyzer::new(&model);
    let (all, tol) = analyzer.frequencies_with_tolerance(gamma_l)?;
    let all = all.to_vec();
    let half = non_negative_half(&all, &tol);
    let ords = orders_within(&all, &tol);
    let k = case.orders().min(ords.len());
    let pattern: String = ords.iter().take(k).map(|o| o.slot.code()).collect();
    let (ladder, errors) = if prepared.estimate {
        let (l, e) = estimate::order_errors(case, gamma_l, &ords, k)?;
        (Some(l), e)
    } else {
        (None, Vec::new())
    };
    let error_of = |i: usize| errors.get(i).copied().flatten();
    let mut warnings = Vec::new();
    estimate::check_worst(
        &mut warnings,
        prepared,
        &(0..k)
            .map(|i| {
                (
                    format!("ω of order {} at Γ_l = {gamma_l}", i + 1),
                    error_of(i),
                )
            })
            .collect::<Vec<_>>(),
    );
    Ok(FrequenciesReport {
        case: CaseSummary::of(prepared),
        gamma_l,
        u_l_m_per_s: units.u_l(gamma_l),
        omega: half.iter().map(|&w| Omega::new(w, &units)).collect(),
        orders: ords
            .iter()
            .enumerate()
            .map(|(i, o)| EstimatedOrder {
                omega: OrderOmega::new(i, o, &units),
                error_estimate: error_of(i),
            })
            .collect(),
        pattern,
        estimate: EstimateSummary::of(prepared, ladder.as_ref()),
        reported: k,
        warnings,
    })
}

/// The eigenvalues with Re ω >= 0 in the ordering rule (ascending Re, ties
/// by Im), as [`RootTolerance::reported`] gives them: exactly as computed,
/// except that a provably Hamiltonian spectrum has its neutral roots put on
/// the real axis and its axis roots on the imaginary one.
pub fn non_negative_half(freqs: &[ComplexFrequency], tol: &RootTolerance) -> Vec<ComplexFrequency> {
    let mut out: Vec<ComplexFrequency> = freqs
        .iter()
        .map(|&w| tol.reported(w))
        .filter(|w| w.re >= 0.0 || (w.re.abs() <= tol.re_at(*w)))
        .map(|w| {
            if w.re < 0.0 {
                ComplexFrequency::new(0.0, w.im)
            } else {
                w
            }
        })
        .collect();
    sort_frequencies(&mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    use pipedyn_stability::Structure;

    #[test]
    fn half_spectrum_keeps_the_axis_and_sorts() {
        let f = vec![
            ComplexFrequency::new(-2.0, 0.0),
            ComplexFrequency::new(-1e-15, 3.0),
            ComplexFrequency::new(1e-15, -3.0),
            ComplexFrequency::new(2.0, 1e-14),
        ];
        // A gyroscopic spectrum: neutral rounding is put on the axes.
        let tol = RootTolerance::new(&f, Structure::Gyroscopic);
        let h = non_negative_half(&f, &tol);
        assert_eq!(h.len(), 3);
        assert_eq!(h[0], ComplexFrequency::new(0.0, -3.0));
        assert_eq!(h[1], ComplexFrequency::new(0.0, 3.0));
        assert_eq!(h[2], ComplexFrequency::new(2.0, 0.0));
    }

    #[test]
    fn half_spectrum_of_a_damped_system_keeps_every_im_as_computed() {
        // docs/model.md §12: outside a Hamiltonian spectrum nothing is
        // rounded away, however small.
        let f = vec![
            ComplexFrequency::new(-2.0, 1e-7),
            ComplexFrequency::new(0.0, 3.0),
            ComplexFrequency::new(2.0, 1e-7),
        ];
        let tol = RootTolerance::new(&f, Structure::General);
        assert!(!tol.paired);
        let h = non_negative_half(&f, &tol);
        assert_eq!(h, vec![f[1], f[2]]);
    }
}
