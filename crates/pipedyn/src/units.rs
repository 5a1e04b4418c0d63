//! SI values of dimensionless results, for reports: thin calls of
//! `pipedyn_flow::TwoPhaseState`'s conversions (`liquid_velocity`,
//! `liquid_velocity_per_gamma_l`, `time_scale`, `omega_to_hz`,
//! `omega_to_rad_per_s`, `tau_to_seconds`). The facade computes no unit of its
//! own; what it adds is only the policy of when SI values are shown (every
//! front uses this one policy).

use crate::Case;
use pipedyn_flow::TwoPhaseState;

/// The display conversions of a case: each is `None` for a dimensionless
/// state, and for a velocity-dependent slip model, whose U_l and time scale
/// are not proportional to Γ_l and τ (reports give `None` then rather
/// than mixing operating points in one column), and where flow refuses the
/// value (a non-finite input or result).
#[derive(Clone, Copy, Debug)]
pub struct Units<'a> {
    /// The state whose conversions apply; `None` if they do not.
    state: Option<&'a TwoPhaseState>,
}

impl<'a> Units<'a> {
    /// The conversions of `case`.
    pub fn of(case: &'a Case) -> Self {
        let s = case.state();
        Self {
            state: s.is_constant().then_some(s),
        }
    }

    /// U_l in m/s at Γ_l ([`TwoPhaseState::liquid_velocity`]).
    pub fn u_l(&self, gamma_l: f64) -> Option<f64> {
        self.state?.liquid_velocity(gamma_l).ok()
    }

    /// U_l in m/s per unit Γ_l, the factor of a secondary axis
    /// ([`TwoPhaseState::liquid_velocity_per_gamma_l`]).
    pub fn u_per_gamma(&self) -> Option<f64> {
        self.state?.liquid_velocity_per_gamma_l().ok()
    }

    /// Seconds per unit τ ([`TwoPhaseState::time_scale`]).
    pub fn time_scale(&self) -> Option<f64> {
        self.state?.time_scale().ok()
    }

    /// Re ω in Hz ([`TwoPhaseState::omega_to_hz`]).
    pub fn hz(&self, omega: f64) -> Option<f64> {
        self.state?.omega_to_hz(omega).ok()
    }

    /// A rate (Im ω) in 1/s ([`TwoPhaseState::omega_to_rad_per_s`]).
    pub fn per_s(&self, rate: f64) -> Option<f64> {
        self.state?.omega_to_rad_per_s(rate).ok()
    }

    /// τ in seconds ([`TwoPhaseState::tau_to_seconds`]).
    pub fn seconds(&self, tau: f64) -> Option<f64> {
        self.state?.tau_to_seconds(tau).ok()
    }
}
