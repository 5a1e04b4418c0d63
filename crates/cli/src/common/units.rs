//! SI values of dimensionless results for display, by `pipedyn_flow`'s own
//! conversions (`TwoPhaseState::liquid_velocity`, `omega_to_hz`, …): the
//! CLI derives no unit of its own.

use pipedyn::Case;
use pipedyn::flow::TwoPhaseState;

/// The display conversions of a case: each is `None` for a dimensionless
/// state, and for a velocity-dependent slip model, whose U_l and time scale
/// are not proportional to Γ_l and τ (the commands show `–` then rather
/// than mixing operating points in one column).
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

    /// U_l in m/s at Γ_l.
    pub fn u_l(&self, gamma_l: f64) -> Option<f64> {
        self.state?.liquid_velocity(gamma_l).ok()
    }

    /// U_l in m/s per unit Γ_l (the factor of a secondary axis).
    pub fn u_per_gamma(&self) -> Option<f64> {
        self.u_l(1.0)
    }

    /// Seconds per unit τ.
    pub fn time_scale(&self) -> Option<f64> {
        self.state?.time_scale().ok()
    }

    /// Re ω in Hz.
    pub fn hz(&self, omega: f64) -> Option<f64> {
        self.state?.omega_to_hz(omega).ok()
    }

    /// A rate (Im ω) in 1/s.
    pub fn per_s(&self, rate: f64) -> Option<f64> {
        self.state?.omega_to_rad_per_s(rate).ok()
    }

    /// τ in seconds.
    pub fn seconds(&self, tau: f64) -> Option<f64> {
        self.time_scale().map(|t| tau * t)
    }
}
