//! Unit conversions of a case for display.

use pipedyn::Case;

/// Unit conversions of a case (all `None` for a dimensionless state).
#[derive(Clone, Copy, Debug)]
pub struct Units {
    /// U_l (m/s) per unit Γ_l.
    pub u_per_gamma: Option<f64>,
    /// Seconds per unit τ.
    pub time_scale: Option<f64>,
}

impl Units {
    /// The conversions of `case`.
    pub fn of(case: &Case) -> Self {
        let s = case.state();
        if !s.is_constant() {
            // U_l and the time scale are not proportional to Γ_l and τ then.
            return Self {
                u_per_gamma: None,
                time_scale: None,
            };
        }
        Self {
            u_per_gamma: s.liquid_velocity(1.0).ok(),
            time_scale: s.time_scale().ok(),
        }
    }

    /// U_l in m/s at Γ_l.
    pub fn u_l(&self, gamma_l: f64) -> Option<f64> {
        self.u_per_gamma.map(|k| k * gamma_l)
    }

    /// ω in Hz.
    pub fn hz(&self, omega: f64) -> Option<f64> {
        self.time_scale
            .map(|t| omega / (2.0 * std::f64::consts::PI * t))
    }

    /// A rate (Im ω) in 1/s.
    pub fn per_s(&self, rate: f64) -> Option<f64> {
        self.time_scale.map(|t| rate / t)
    }

    /// τ in seconds.
    pub fn seconds(&self, tau: f64) -> Option<f64> {
        self.time_scale.map(|t| tau * t)
    }
}
