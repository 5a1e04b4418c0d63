//! SI values of dimensionless results for display, from `pipedyn_flow`'s
//! own conversions (`TwoPhaseState::liquid_velocity`, `time_scale`,
//! `omega_to_rad_per_s`): the CLI defines no unit of its own.
//!
//! Two scalings stay here, in the order of operations the outputs have
//! always had: U_l = Γ_l × U_l(1) and Hz = ω / (2π t). Calling
//! `liquid_velocity(Γ_l)` (Γ_l / a rather than Γ_l × (1 / a)) and
//! `omega_to_hz` ((ω / t) / 2π) instead changes the last binary digit of
//! some values: `cargo xtask same-output --base main` measured 9 of 39
//! outputs differing in the 16th–17th significant digit. Outputs must stay
//! byte-identical, so the two products keep their order.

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

    /// U_l in m/s at Γ_l: Γ_l × U_l(Γ_l = 1) (see the module docs).
    pub fn u_l(&self, gamma_l: f64) -> Option<f64> {
        self.u_per_gamma().map(|k| k * gamma_l)
    }

    /// U_l in m/s per unit Γ_l (also the factor of a secondary axis).
    pub fn u_per_gamma(&self) -> Option<f64> {
        self.state?.liquid_velocity(1.0).ok()
    }

    /// Seconds per unit τ.
    pub fn time_scale(&self) -> Option<f64> {
        self.state?.time_scale().ok()
    }

    /// Re ω in Hz: ω / (2π t) (see the module docs).
    pub fn hz(&self, omega: f64) -> Option<f64> {
        self.time_scale()
            .map(|t| omega / (2.0 * std::f64::consts::PI * t))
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
