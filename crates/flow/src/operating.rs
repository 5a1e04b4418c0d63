//! The flow state at one operating point, and how a velocity-dependent
//! state finds the operating point of a given Γ_l (docs/model.md §14).
//!
//! # The independent variable
//!
//! Γ_l = U_l L sqrt(M_l / EI) stays the independent variable, with M_l the
//! liquid mass per length *at that operating point*. For a constant slip
//! model M_l is fixed and Γ_l ∝ U_l. For a velocity-dependent one, α and so
//! M_l depend on the mixture velocity j, and the operating point of a Γ_l is
//! the j > 0 that solves
//!
//! ```text
//! Γ_l(j) = c (1 − ε_g) j / sqrt(1 − α(j)) = Γ_l,    c = L sqrt(ρ_l A / EI)
//! ```
//!
//! (U_l = U_sl / (1 − α) = (1 − ε_g) j / (1 − α)). Γ_l(j) >= c (1 − ε_g) j,
//! so the root lies in (0, Γ_l / (c (1 − ε_g))]. It is found by bisection
//! after sampling Γ_l(j) at [`SAMPLES`] points of that bracket; more than
//! one sign change is an error (the operating point would not be unique),
//! never a silent choice.

use crate::error::is_positive;
use crate::slip::FlowConditions;
use crate::{FlowError, FlowLoading, Fluid, Pipe};

/// Samples of the residual on the bracket before bisection.
pub const SAMPLES: usize = 32;

/// The dimensionless groups of one slip ratio: what
/// [`TwoPhaseState::new`](crate::TwoPhaseState::new) computes once for a
/// constant model, and [`operating_point`](crate::TwoPhaseState::operating_point)
/// at every Γ_l for a velocity-dependent one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Groups {
    pub slip_ratio: f64,
    pub void_fraction: f64,
    pub liquid_mass: f64,
    pub gas_mass: f64,
    pub beta_l: f64,
    pub beta_g: f64,
    pub gamma: f64,
    pub time_scale: f64,
    pub gamma_l_per_u_l: f64,
    pub gas_velocity_ratio: f64,
}

/// `Ok(value)` if `ok(value)`, else an out-of-range error for a derived quantity.
pub(crate) fn derived(
    field: &str,
    value: f64,
    ok: impl Fn(f64) -> bool,
    expected: &'static str,
) -> Result<f64, FlowError> {
    if ok(value) {
        Ok(value)
    } else {
        Err(FlowError::out_of_range(field, value, expected))
    }
}

fn is_non_negative(value: f64) -> bool {
    value.is_finite() && value >= 0.0
}

/// Largest |γ| a state may have. The system matrices hold γ (B + G) with
/// entries up to about γ μ_N² (μ_N² ≈ 4e5 at N_W = 200), and the
/// eigensolver scales and multiplies them further: at γ ≈ 1e306 they
/// overflow (`pipe.ei = 2.2e-308` failed with "the system matrices are not
/// finite", issue 24 class 11). 1e300 leaves that margin; no physical pipe
/// comes near it (the paper's γ is 53).
pub const GAMMA_LIMIT: f64 = 1e300;

/// Whether γ is finite with |γ| <= [`GAMMA_LIMIT`].
pub(crate) fn within_gamma_limit(gamma: f64) -> bool {
    gamma.is_finite() && gamma.abs() <= GAMMA_LIMIT
}

/// The error for a γ = g L³ (M_l + M_g + m) / EI beyond [`GAMMA_LIMIT`],
/// naming the input furthest from 1 in orders of magnitude (L counts
/// thrice): the key the user most likely set to an extreme value.
fn gamma_input_error(pipe: &Pipe) -> FlowError {
    let decades = |v: f64| v.abs().log10().abs();
    let candidates = [
        (
            "pipe.ei",
            pipe.ei,
            decades(pipe.ei),
            "must be large enough that the gravity parameter gamma = g L^3 (M_l + M_g + m) / EI \
             stays within +-1e300 (with pipe.gravity, pipe.length and the masses)",
        ),
        (
            "pipe.length",
            pipe.length,
            3.0 * decades(pipe.length),
            "must be small enough that the gravity parameter gamma = g L^3 (M_l + M_g + m) / EI \
             stays within +-1e300 (with pipe.gravity, pipe.ei and the masses)",
        ),
        (
            "pipe.gravity",
            pipe.gravity,
            decades(pipe.gravity),
            "must be small enough that the gravity parameter gamma = g L^3 (M_l + M_g + m) / EI \
             stays within +-1e300 (with pipe.length, pipe.ei and the masses)",
        ),
    ];
    let (field, value, _, expected) = candidates
        .into_iter()
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .unwrap_or(("pipe.ei", pipe.ei, 0.0, "gamma must stay within +-1e300"));
    FlowError::out_of_range(field, value, expected)
}

/// The flow area A = π D² / 4, checked.
pub(crate) fn area(pipe: &Pipe) -> Result<f64, FlowError> {
    derived(
        "flow area A",
        pipe.flow_area(),
        is_positive,
        "must be finite and > 0; A = pi D^2 / 4 from pipe.inner_diameter",
    )
}

/// The groups of slip ratio `slip_ratio` (docs/model.md §4). The expressions are
/// those of the original constructor, in the same order, so constant
/// models keep their values bit for bit.
pub(crate) fn groups(
    pipe: &Pipe,
    fluid: &Fluid,
    area: f64,
    slip_ratio: f64,
) -> Result<Groups, FlowError> {
    crate::error::positive("slip ratio", slip_ratio)?;
    let eps_g = fluid.eps_g;
    let void_fraction = eps_g / (eps_g + slip_ratio * (1.0 - eps_g));
    if !(0.0..1.0).contains(&void_fraction) {
        return Err(FlowError::out_of_range(
            "slip ratio",
            slip_ratio,
            "must not be so small that the void fraction rounds to 1 (no liquid left)",
        ));
    }

    let liquid_mass = derived(
        "liquid mass per length M_l",
        fluid.rho_liquid * area * (1.0 - void_fraction),
        is_positive,
        "must be finite and > 0; M_l = rho_l A (1 - alpha) from fluid.rho_liquid, \
         pipe.inner_diameter and the void fraction",
    )?;
    let gas_mass = derived(
        "gas mass per length M_g",
        fluid.rho_gas * area * void_fraction,
        is_non_negative,
        "must be finite; M_g = rho_g A alpha from fluid.rho_gas, pipe.inner_diameter \
         and the void fraction",
    )?;
    let total_mass = derived(
        "total mass per length M_l + M_g + m",
        liquid_mass + gas_mass + pipe.mass_per_length,
        is_positive,
        "must be finite; check pipe.mass_per_length, fluid.rho_liquid, fluid.rho_gas \
         and pipe.inner_diameter",
    )?;

    let gamma = pipe.gravity * pipe.length.powi(3) * total_mass / pipe.ei;
    // Either sign: γ < 0 is a standing pipe (pipe.gravity < 0).
    if !within_gamma_limit(gamma) {
        return Err(gamma_input_error(pipe));
    }
    let time_scale = derived(
        "time scale t/tau",
        pipe.length * pipe.length * (total_mass / pipe.ei).sqrt(),
        is_positive,
        "must be finite and > 0; t/tau = L^2 sqrt((M_l + M_g + m) / EI) from \
         pipe.length, pipe.ei and the masses",
    )?;
    let gamma_l_per_u_l = derived(
        "velocity scale Gamma_l/U_l",
        pipe.length * (liquid_mass / pipe.ei).sqrt(),
        is_positive,
        "must be finite and > 0; Gamma_l/U_l = L sqrt(M_l / EI) from pipe.length, \
         pipe.ei and the liquid mass",
    )?;
    let gas_velocity_ratio = derived(
        "gas velocity ratio Gamma_g/Gamma_l",
        slip_ratio * (gas_mass / liquid_mass).sqrt(),
        is_non_negative,
        "must be finite; Gamma_g/Gamma_l = K sqrt(M_g / M_l) from the slip ratio, \
         fluid.rho_gas and fluid.rho_liquid",
    )?;
    Ok(Groups {
        slip_ratio,
        void_fraction,
        liquid_mass,
        gas_mass,
        beta_l: liquid_mass / total_mass,
        beta_g: gas_mass / total_mass,
        gamma,
        time_scale,
        gamma_l_per_u_l,
        gas_velocity_ratio,
    })
}

/// The flow state at one operating point, in SI units and dimensionless
/// groups ([`TwoPhaseState::operating_point`](crate::TwoPhaseState::operating_point)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatingPoint {
    /// The dimensionless liquid velocity Γ_l.
    pub gamma_l: f64,
    /// Mixture velocity j = U_sg + U_sl, m/s.
    pub mixture_velocity: f64,
    /// Liquid velocity U_l = Γ_l / (L sqrt(M_l / EI)), m/s.
    pub liquid_velocity: f64,
    /// Gas velocity U_g = K U_l, m/s.
    pub gas_velocity: f64,
    /// Slip ratio K = U_g / U_l.
    pub slip_ratio: f64,
    /// Void fraction α.
    pub void_fraction: f64,
    /// M_l, kg/m.
    pub liquid_mass_per_length: f64,
    /// M_g, kg/m.
    pub gas_mass_per_length: f64,
    /// β_l.
    pub beta_l: f64,
    /// β_g.
    pub beta_g: f64,
    /// γ = g L³ (M_l + M_g + m) / EI.
    pub gamma: f64,
    /// Γ_g / Γ_l = K sqrt(M_g / M_l).
    pub gas_velocity_ratio: f64,
    /// t / τ = L² sqrt((M_l + M_g + m) / EI) at this point, s.
    pub time_scale: f64,
}

impl OperatingPoint {
    /// Assembles a point from its groups, Γ_l and ε_g.
    pub(crate) fn from_groups(g: &Groups, gamma_l: f64, eps_g: f64) -> Self {
        let liquid_velocity = gamma_l / g.gamma_l_per_u_l;
        Self {
            gamma_l,
            mixture_velocity: (1.0 - g.void_fraction) * liquid_velocity / (1.0 - eps_g),
            liquid_velocity,
            gas_velocity: g.slip_ratio * liquid_velocity,
            slip_ratio: g.slip_ratio,
            void_fraction: g.void_fraction,
            liquid_mass_per_length: g.liquid_mass,
            gas_mass_per_length: g.gas_mass,
            beta_l: g.beta_l,
            beta_g: g.beta_g,
            gamma: g.gamma,
            gas_velocity_ratio: g.gas_velocity_ratio,
            time_scale: g.time_scale,
        }
    }

    /// The coefficients of the dimensionless equation at this point
    /// (the same formulas as [`TwoPhaseState::loading`](crate::TwoPhaseState::loading)).
    pub fn loading(&self) -> FlowLoading {
        let gamma_g = self.gas_velocity_ratio * self.gamma_l;
        FlowLoading {
            velocity_sq_sum: self.gamma_l * self.gamma_l + gamma_g * gamma_g,
            coriolis_sum: self.gamma_l * self.beta_l.sqrt() + gamma_g * self.beta_g.sqrt(),
            gravity: self.gamma,
        }
    }
}

/// The groups of `fluid` in `pipe` at mixture velocity `j` (m/s), asking the
/// slip model with the pipe's flow conditions.
pub(crate) fn groups_at_mixture_velocity(
    pipe: &Pipe,
    fluid: &Fluid,
    area: f64,
    j: f64,
) -> Result<Groups, FlowError> {
    let slip_ratio = if fluid.eps_g == 0.0 {
        1.0
    } else {
        let flow = FlowConditions::in_pipe(pipe, j);
        fluid
            .slip
            .slip_ratio_in_flow(fluid.eps_g, fluid.rho_gas, fluid.rho_liquid, &flow)?
    };
    groups(pipe, fluid, area, slip_ratio)
}

/// The j in [0, `j_hi`] where `residual(j)` changes sign, given
/// `residual(0) < 0 <= residual(j_hi)`. Errors of `residual` pass through;
/// more than one sign change on the [`SAMPLES`]-point grid is an error
/// naming `what`.
pub(crate) fn solve_mixture_velocity(
    what: &str,
    target: f64,
    j_hi: f64,
    mut residual: impl FnMut(f64) -> Result<f64, FlowError>,
) -> Result<f64, FlowError> {
    let mut bracket = None;
    let mut changes = 0;
    let mut prev = (0.0, -1.0);
    for k in 1..=SAMPLES {
        let j = j_hi * k as f64 / SAMPLES as f64;
        let r = residual(j)?;
        if (prev.1 < 0.0) != (r < 0.0) {
            changes += 1;
            if bracket.is_none() {
                bracket = Some((prev.0, j));
            }
        }
        prev = (j, r);
    }
    let Some((mut lo, mut hi)) = bracket else {
        return Err(FlowError::out_of_range(
            what,
            target,
            "has no operating point: the velocity-dependent slip model gives no \
             mixture velocity j with this value",
        ));
    };
    if changes > 1 {
        return Err(FlowError::out_of_range(
            what,
            target,
            "has more than one operating point (the velocity-dependent slip model \
             makes Gamma_l(j) non-monotone); refusing to choose one",
        ));
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if residual(mid)? < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}

#[cfg(test)]
mod tests {
    use crate::{Fluid, Pipe, TwoPhaseState};

    /// Issue 24 class 11: `pipe.ei = 2.2e-308` is a finite number > 0, but
    /// it makes γ ≈ 7e307 and the system matrices overflow. It is refused
    /// when the state is built, naming `pipe.ei`; so is a dimensionless γ
    /// beyond the same limit. The paper's pipe (Table 3) is the base.
    #[test]
    fn a_gamma_beyond_the_limit_names_the_key_given() {
        let pipe = Pipe {
            ei: 2.2e-308,
            length: 0.547,
            mass_per_length: 0.0657,
            inner_diameter: 0.00925,
            gravity: 9.81,
        };
        let fluid = Fluid {
            rho_gas: 1.2,
            rho_liquid: 1000.0,
            eps_g: 0.5,
            slip: std::sync::Arc::new(crate::slip::Homogeneous),
        };
        let e = TwoPhaseState::new(pipe.clone(), fluid.clone())
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("pipe.ei = 2.2e-308 is out of range"), "{e}");
        assert!(e.contains("1e300"), "{e}");
        let e = TwoPhaseState::new(
            Pipe {
                ei: 0.003,
                length: 1e102,
                ..pipe.clone()
            },
            fluid.clone(),
        )
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("pipe.length = 1e102 "), "{e}");
        // 1e-300 gives γ ≈ 1.6e301... also beyond; 1e-290 (γ ≈ 1.6e291) is not.
        assert!(
            TwoPhaseState::new(
                Pipe {
                    ei: 1e-290,
                    ..pipe.clone()
                },
                fluid
            )
            .is_ok()
        );
        let e = TwoPhaseState::dimensionless(0.5, 0.0, -1e301, 0.0)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("gamma = -1e301 is out of range"), "{e}");
        assert!(TwoPhaseState::dimensionless(0.5, 0.0, 1e300, 0.0).is_ok());
    }
}
