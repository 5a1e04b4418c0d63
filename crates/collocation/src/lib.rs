//! # pipedyn-collocation: Chebyshev spectral collocation of the pipe equation
//!
//! An independent discretization of the dimensionless equation of motion
//! (docs/model.md §2)
//!
//! ```text
//!     w'''' + (Σ Γ_k²) w'' + 2 (Σ Γ_k √β_k) ∂²w/∂x∂τ + ∂²w/∂τ² + γ [(x − 1) w'' + w'] = 0
//! ```
//!
//! on x ∈ (0, 1) (x downward from the top), with any pair of end conditions
//! given as the same [`BoundaryCondition`] relations GITT uses. Where GITT
//! converges algebraically in the truncation order N_W, collocation
//! converges spectrally in its number of points, so a converged collocation
//! result is the reference that measures GITT's true truncation error.
//!
//! ## Principal types and functions
//!
//! - [`CollocationModel`]: the collocated system bound to a flow state
//!   (extra terms through their strong forms,
//!   [`CollocationModel::with_terms`]); it
//!   implements [`pipedyn_transform::SystemFamily`], so every analysis of
//!   `pipedyn-stability` (frequencies, slot patterns, events, sweeps) runs on
//!   it unchanged, through the solver's general (non-symmetric) path; its
//!   spectrum shows the Hamiltonian pairing, so neutral roots are decided
//!   (docs/model.md §12).
//! - [`critical_gamma`]: Γ_l,cr for a collocation model. The stability
//!   crate's `critical_gamma` reads the symmetric part of K, which is only
//!   valid for GITT's symmetric K; this one finds where det K(Γ_l) vanishes.
//! - [`resolved_frequencies`] / [`resolution_limit`]: the spurious-root rule.
//!
//! ## Method and limitations
//!
//! See docs/model.md §15: Chebyshev–Gauss–Lobatto nodes, boundary
//! rows replacing the equation at the two nodes nearest each end and
//! eliminated, spurious roots dropped above a stated |ω|. End conditions
//! whose relations depend on GITT's wavenumber μ are refused.

mod chebyshev;
mod critical;
mod error;
mod model;

pub use chebyshev::{differentiation, nodes};
pub use critical::{critical_gamma, resolution_limit, resolved_frequencies};
pub use error::CollocationError;
pub use model::{CollocationModel, DEFAULT_POINTS, MAX_POINTS, MIN_POINTS};

#[doc(no_inline)]
pub use pipedyn_eigen::BoundaryCondition;
