//! # pipedyn-stability: complex frequencies, divergence and flutter
//!
//! Solves the gyroscopic quadratic eigenvalue problem of the truncated GITT
//! system (model.md §7) and classifies its spectrum into the stability events
//! of the paper (model.md §8, Fu et al. 2025, Tables 1 and 5).
//!
//! ## Conventions
//!
//! w̄ = a e^(iωτ), so (−ω²M + iωC + K) a = 0. A [`ComplexFrequency`] is
//! ω = re + i·im: `re` is the dimensionless frequency, **im < 0 means
//! growth** (instability). Spectra are returned sorted ascending in Re ω,
//! ties by Im ω (faer's own order is unspecified).
//!
//! ## Principal types and functions
//!
//! - [`QepSolver`]: eigenvalues of the QEP with reused workspaces. For the
//!   gyroscopic systems of this model (K = Kᵀ, C = −Cᵀ, M = I) it uses the
//!   structure-preserving square-reduced method on an N × N matrix
//!   ([`GyroscopicEigen`]: stable roots exactly real, divergent exactly
//!   imaginary); otherwise the scaled companion [[0, I], [−K, −C]] by a small
//!   dense Francis QR ([`SmallEigen`], 2N ≤ 48) or faer's eigensolver.
//!   [`QepSolver::modes`] adds eigenvectors (faer). [`scaled_residual`]
//!   checks an eigenpair.
//! - [`critical_gamma`]: Γ_l,cr, the smallest Γ_l at which K loses positive
//!   definiteness, by bracketing and Brent's method.
//! - [`orders`] / [`pattern`]: the slot classification S / D / F f of
//!   model.md §8 with scale-aware tolerance [`CLASSIFY_RTOL`].
//! - [`StabilityAnalyzer`]: one model at many Γ_l; [`StabilityAnalyzer::events`]
//!   finds every pattern change on [0, Γ_max] by sampling and recursive
//!   bisection; [`label_events`] names them (V_cr1, V_cr1s, V_12, …).
//! - [`sweep`]: the lowest orders over a grid of Γ_l, in parallel.
//!
//! ## Limitations
//!
//! - The event search samples patterns every `coarse_step` (default 0.05):
//!   a change *and its reversal* both inside one step (an excursion
//!   narrower than the step) is not seen. Changes closer than the step
//!   but not returning to the same pattern are all found.
//! - The classification tolerance assumes eigenvalue errors near a double
//!   root of order √ε × spectral scale; at N_W beyond ~100 it may need care.

mod analyzer;
mod divergence;
mod error;
mod hamiltonian;
mod labels;
mod pattern;
mod qep;
mod small_eig;
mod sweep;

pub use analyzer::{
    EventOptions, MAX_EVENT_SAMPLES, MAX_GAMMA_L, PatternChange, StabilityAnalyzer,
};
pub use divergence::{critical_gamma, min_stiffness_eigenvalue};
pub use error::StabilityError;
pub use hamiltonian::GyroscopicEigen;
pub use labels::{EventLabel, StabilityEvent, find_label, label_events};
pub use pattern::{CLASSIFY_RTOL, OrderFrequency, Slot, SlotPattern, orders, pattern};
pub use qep::{ComplexFrequency, QepMode, QepSolver, scaled_residual, sort_frequencies};
pub use small_eig::{SMALL_EIG_MAX, SmallEigen};
pub use sweep::{SweepPoint, linspace, sweep, sweep_serial};
