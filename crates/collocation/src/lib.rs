//! # pipedyn-collocation: Chebyshev spectral integration of the pipe equation
//!
//! An independent discretization of the dimensionless equation of motion
//! (docs/model.md §2)
//!
//! ```text
//!     w'''' + (Σ Γ_k²) w'' + 2 (Σ Γ_k √β_k) ∂²w/∂x∂τ + ∂²w/∂τ² + γ [(x − 1) w'' + w'] + Σ terms = 0
//! ```
//!
//! on x ∈ (0, 1) (x downward from the top), with any pair of end conditions
//! given as the same [`BoundaryCondition`] relations GITT uses and every
//! term through its strong form (interior parts, end parts, point parts and
//! point supports). Where GITT converges algebraically in the truncation
//! order N_W, this converges spectrally in its number of points, so a
//! converged result is the reference that measures GITT's true truncation
//! error.
//!
//! ## Principal types and functions
//!
//! - [`CollocationModel`]: the discretized system bound to a flow state
//!   (extra terms through their strong forms,
//!   [`CollocationModel::with_terms`]); it implements
//!   [`pipedyn_transform::SystemFamily`] with identity mass in discrete
//!   modal coordinates, so every analysis of `pipedyn-stability`
//!   (frequencies, slot patterns, events, sweeps) runs on it unchanged.
//! - [`critical_gamma`], [`divergences`]: the zeros of det K(Γ_l) (the
//!   first one is Γ_l,cr), for any flow dependence of K.
//! - [`resolved_frequencies`] / [`resolution_limit`]: the spurious-root rule.
//!
//! ## Method and limitations
//!
//! See docs/model.md §15: the pipe split at the terms' interior points;
//! on each segment w'''' at Chebyshev points and a cubic, w⁽ᵐ⁾ by exact
//! spectral integration (bounded matrices); ends and junctions as rows;
//! the rows without a time derivative eliminated exactly, rows with a mass
//! part kept as equations; the pencil presented with M = I in the
//! eigenvectors of the bounded problem (K₀ + sM)⁻¹M. End conditions whose
//! relations depend on GITT's wavenumber μ are refused, as are term parts
//! this formulation cannot represent exactly (named in the error).

mod chebyshev;
mod critical;
mod error;
mod modal;
mod model;
mod pencil;
mod rows;
mod segments;

pub use critical::{critical_gamma, divergences, resolution_limit, resolved_frequencies};
pub use error::CollocationError;
pub use model::{CollocationModel, DEFAULT_POINTS, MAX_POINTS, MIN_POINTS};

#[doc(no_inline)]
pub use pipedyn_eigen::BoundaryCondition;
