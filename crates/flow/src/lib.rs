//! Gas–liquid two-phase flow in a pipe: slip models, the validated flow state
//! and the dimensionless groups of the equation of motion of a vertical pipe
//! conveying two-phase flow (Fu et al. 2025; the model is restated, with signs
//! and conventions, in docs/model.md §2 and §4).
//!
//! # Principal types and functions
//!
//! - [`Pipe`] and [`Fluid`]: the inputs, in SI units, as in a case file.
//! - [`TwoPhaseState`]: the validated state. [`TwoPhaseState::new`] computes,
//!   once, the slip ratio K, the void fraction α, the phase masses per length
//!   M_l and M_g, the mass ratios β_l and β_g, the gravity parameter γ and the
//!   ratio Γ_g / Γ_l. [`TwoPhaseState::dimensionless`] builds a state from the
//!   groups directly (classical limits, tests).
//! - [`TwoPhaseState::loading`]: the flow coefficients [`FlowLoading`] of the
//!   dimensionless equation at a liquid velocity Γ_l.
//! - Unit conversions on states with a pipe: U_l ↔ Γ_l
//!   ([`TwoPhaseState::gamma_l_from_velocity`], [`TwoPhaseState::liquid_velocity`]),
//!   ω ↔ rad/s ↔ Hz ([`TwoPhaseState::omega_to_hz`], ...).
//! - [`SlipModel`] with the built-in [`MonettePettigrew`], [`Homogeneous`],
//!   [`Zivi`], [`Smith`], [`Chisholm`], [`Armand`], [`DriftFlux`] and
//!   [`WoldesemayatGhajar`], looked up by name with [`slip_model`] from a
//!   registry that other crates can extend (see the [`slip`] module for how
//!   to write a plugin).
//! - Velocity-dependent slip ([`SlipModel::is_constant`] `false`): the state
//!   is evaluated at each Γ_l ([`TwoPhaseState::operating_point`]; the
//!   independent variable is defined in docs/model.md §14).
//! - The flow given as rates: [`FlowSpec`], [`quality_from_eps_g`],
//!   [`eps_g_from_quality`], [`mass_flows`].
//! - [`FlowError`]: every error names the offending input by its case-file key,
//!   e.g. `pipe.ei = -1 is out of range: must be a finite number > 0`.
//!
//! # Conventions and units
//!
//! Inputs are SI: EI in N·m², L and D in m, m, M_l, M_g in kg/m, densities in
//! kg/m³, g in m/s², velocities in m/s. The dimensionless groups are
//!
//! ```text
//! Γ_k = U_k L sqrt(M_k / EI)        β_k = M_k / (M_l + M_g + m)
//! γ   = g L³ (M_l + M_g + m) / EI   τ   = t / (L² sqrt((M_l + M_g + m) / EI))
//! ```
//!
//! with α = ε_g / (ε_g + K (1 − ε_g)), M_l = ρ_l A (1 − α), M_g = ρ_g A α,
//! A = π D² / 4 and Γ_g = K Γ_l sqrt(M_g / M_l). Γ_l, "the flow velocity" of
//! the paper, is the independent variable and is not part of the state.
//! ε_g = 0 is single-phase liquid: K = 1, α = 0, β_g = 0, Γ_g = 0.
//!
//! ```
//! use std::sync::Arc;
//! use pipedyn_flow::{Fluid, MonettePettigrew, Pipe, TwoPhaseState};
//!
//! // Table 3 of Fu et al. (2025), ε_g = 0.5.
//! let pipe = Pipe { ei: 0.003, length: 0.547, mass_per_length: 0.0657, inner_diameter: 0.00925, gravity: 9.81 };
//! let fluid = Fluid { rho_gas: 1.2, rho_liquid: 1000.0, eps_g: 0.5, slip: Arc::new(MonettePettigrew) };
//! let state = TwoPhaseState::new(pipe, fluid)?;
//! assert!((state.gamma() - 53.1663).abs() < 1e-3);
//! let loading = state.loading(4.0);
//! assert!(loading.velocity_sq_sum > 16.0);
//! # Ok::<(), pipedyn_flow::FlowError>(())
//! ```
//!
//! # Limitations
//!
//! - Constant slip models are algebraic in ε_g (and the densities);
//!   velocity-dependent ones also depend on the mixture velocity j and the
//!   pipe (D, g, the downward inclination θ = −π/2). The flow is steady, uniform along the pipe and incompressible: ε_g, α, the densities
//!   and the velocities do not vary with x or t, and there is no friction or
//!   pressurization term.
//! - Validation is strict: NaN and infinities are rejected everywhere.
//!   Gravity may have either sign: g > 0 (γ > 0) hangs the pipe from its
//!   support x = 0, g = 0 is a horizontal pipe (γ = 0), g < 0 (γ < 0) stands
//!   it on that support, its weight in compression and its flow upward.
//! - A dimensionless-only state has no pipe or densities: its masses and ε_g
//!   are `None`, its void fraction is NaN when it has gas, and its unit
//!   conversions fail with [`FlowError::NoPipe`].
//! - [`TwoPhaseState::loading`] does not check Γ_l; use [`validate_gamma_l`].
//!
//! # References
//!
//! - G. Fu, H. Jiao, A. Zhang, X. Wang, B. Wang, B. Sun, J. Su, "Dynamic
//!   Behavior of a Rotationally Restrained Pipe Conveying Gas-Liquid Two-Phase
//!   Flow", *J. Mar. Sci. Eng.* **13** (2025) 1524,
//!   <https://doi.org/10.3390/jmse13081524>.
//! - C. Monette, M. J. Pettigrew, "Fluidelastic instability of flexible tubes
//!   subjected to two-phase internal flow", *J. Fluids Struct.* **19** (2004)
//!   (the slip ratio K = sqrt(ε_g / (1 − ε_g))).

mod correlations;
mod drift;
mod error;
mod operating;
mod pipe;
mod rates;
pub mod slip;
mod state;

/// Re-exported so that plugin crates can `pipedyn_flow::inventory::submit!` a
/// [`SlipModelEntry`] without depending on a matching `inventory` version.
pub use inventory;

pub use correlations::{ARMAND_COEFFICIENT, Armand, Chisholm, Smith, Zivi};
pub use drift::{DriftClosure, DriftFlux, P_ATM, WoldesemayatGhajar};
pub use error::FlowError;
pub use operating::{GAMMA_LIMIT, OperatingPoint, SAMPLES as OPERATING_POINT_SAMPLES};
pub use pipe::{Fluid, Pipe};
pub use pipedyn_params::{Alternatives, ParamError, Params, Value as ParamValue};
pub use rates::{FlowSpec, eps_g_from_quality, mass_flows, quality_from_eps_g};
pub use slip::{
    FlowConditions, Homogeneous, MonettePettigrew, SlipModel, SlipModelEntry, parse_params,
    slip_alternatives, slip_model, slip_models,
};
pub use state::{FlowLoading, TwoPhaseState, validate_gamma_l};
