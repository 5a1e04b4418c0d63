//! # pipedyn-eigen: beam eigenfunctions under pluggable end conditions
//!
//! Solves the auxiliary problem of the GITT expansion (Fu et al. 2025,
//! model.md §5): X'''' = μ⁴X on (0, 1), with one [`BoundaryCondition`] at each
//! end, and returns the first N eigenvalues μ_i with their normalized
//! eigenfunctions X̃_i (∫₀¹ X̃_i² dx = 1). All quantities are dimensionless
//! (x = x*/L).
//!
//! ## Principal types and functions
//!
//! - [`BoundaryCondition`]: one end of the beam as two linear relations among
//!   X, X', X'', X''' (outward coordinate). Models: [`SimplySupported`],
//!   [`Clamped`], [`RotationalSpring`] (r = λ/(λ+3) ∈ [0, 1]).
//! - [`solve`]`(top, bottom, n)` → [`ModeSet`]: eigenvalues, coefficients and
//!   derivatives X̃^(k)(x), k ≤ 4.
//! - Registry: [`BoundaryModelEntry`] (via `inventory`), [`boundary_model`]
//!   builds a model by name from a TOML table, [`boundary_models`] lists them.
//! - [`numeric`]: Gauss–Legendre quadrature and Brent's root finder, shared
//!   with the downstream crates.
//!
//! ## Method
//!
//! X = a0 sin μx + a1 cos μx + a2 e^(−μx) + a3 e^(−μ(1−x)): the exponentials
//! decay away from their own end, so every entry of the 4 × 4 characteristic
//! matrix is O(1) at any μ (the sinh/cosh form loses all digits past μ ≈ 30).
//! Roots of the row-scaled determinant are bracketed on a π/8 grid and
//! polished with Brent's method; the mode shape is the cofactor null vector.
//!
//! ## Limitations
//!
//! - μ = 0 is excluded: rigid-body modes (free–free, pinned–free) are not
//!   represented. The scan starts at [`MU_SCAN_START`].
//! - At most [`MAX_MODES`] modes.
//! - End conditions must give simple eigenvalues spaced more than π/8 apart
//!   (true for all separated self-adjoint beam conditions).
//!
//! ## Plugins
//!
//! A new end condition is a type implementing [`BoundaryCondition`] plus an
//! `inventory::submit!` of a [`BoundaryModelEntry`], in any crate. Because the
//! linker drops crates nothing references, a binary using a plugin crate must
//! reference it (`use my_plugin as _;`).
//!
//! ## References
//!
//! - Fu, Jiao, Zhang, Wang, Wang, Sun, Su, *Dynamic Behavior of a Rotationally
//!   Restrained Pipe Conveying Gas–Liquid Two-Phase Flow*, J. Mar. Sci. Eng.
//!   2025, 13, 1524.
//! - Blevins, *Formulas for Natural Frequency and Mode Shape* (CC, clamped–pinned roots).

mod boundary;
mod error;
mod modes;
pub mod numeric;
mod small;

pub use boundary::classic::{Clamped, RotationalSpring, SimplySupported};
pub use boundary::elastic::{Elastic, Free, Guided};
pub use boundary::linear::Linear;
pub use boundary::{
    BoundaryCondition, BoundaryModelEntry, BuildContext, BuildFn, boundary_model, boundary_models,
    parse_params,
};
pub use error::EigenError;
pub use modes::{
    MAX_MODES, MU_SCAN_START, ModeBasis, ModeSet, ORTHONORMALITY_TOL, characteristic_determinant,
    solve,
};
pub use small::RIGID_TOL;

// Re-exported so plugin crates register with the same `inventory` version.
pub use inventory;
