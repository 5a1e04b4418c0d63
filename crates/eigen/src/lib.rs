//! # pipedyn-eigen: beam eigenfunctions under pluggable end conditions
//!
//! Solves the auxiliary problem of the GITT expansion (Fu et al. 2025,
//! docs/model.md §5): X'''' = μ⁴X on (0, 1), with one [`BoundaryCondition`] at each
//! end, and returns the first N eigenvalues μ_i with their normalized
//! eigenfunctions X̃_i (∫₀¹ X̃_i² dx = 1). All quantities are dimensionless
//! (x = x*/L).
//!
//! ## Principal types and functions
//!
//! - [`BoundaryCondition`]: one end of the beam as two linear relations among
//!   X, X', X'', X''' (outward coordinate; docs/model.md §3 Boundary
//!   conditions). Models: [`SimplySupported`], [`Clamped`],
//!   [`RotationalSpring`] (r = λ/(λ+3) ∈ [0, 1]), [`Free`], [`Guided`],
//!   [`Elastic`] (translational and rotational springs, factors t, r ∈ [0, 1]
//!   whose corners are exactly free, pinned, clamped and guided) and
//!   [`Linear`] (two numeric rows from the case file).
//! - [`solve`]`(top, bottom, n)` → [`BeamModes`]: eigenvalues (rigid-body
//!   modes at μ = 0 first), coefficients and derivatives X̃^(k)(x), k ≤ 4;
//!   the basis is checked orthonormal ([`ORTHONORMALITY_TOL`]).
//! - Registry: [`BoundaryModelEntry`] (via `inventory`), [`boundary_model`]
//!   builds a model by name from its [`Params`], [`boundary_models`] lists them.
//! - Quadrature and root finding come from `pipedyn-numeric` (use that
//!   crate directly; this one does not re-export it).
//!
//! ## Method
//!
//! X = a0 sin μx + a1 cos μx + a2 e^(−μx) + a3 e^(−μ(1−x)): the exponentials
//! decay away from their own end, so every entry of the 4 × 4 characteristic
//! matrix is O(1) at any μ (the sinh/cosh form loses all digits past μ ≈ 30).
//! Roots of the row-scaled determinant are bracketed on a π/8 grid from
//! [`MU_SCAN_START`] and polished with Brent's method; the mode shape is the
//! cofactor null vector.
//!
//! Below [`MU_SCAN_START`] that basis degenerates, and the solver adds a
//! scan up to [`KRYLOV_MU_MAX`] in the Krylov functions F_j(μ⁴, x) (1, x, x²/2, x³/6 at μ = 0; see
//! [`ModeBasis`]): rigid-body modes are the null space of the relations on
//! the cubics (free–free: 1 and √12(x − ½); pinned–free: √3 x), and low
//! roots of soft springs are found on a geometric grid in μ⁴ down to 0 with
//! a determinant deflated by the rigid-body directions.
//!
//! Every pair of modes is checked orthogonal (exactly, from the end values
//! of the modes), so ends that are not self-adjoint are refused
//! ([`EigenError::NotOrthonormal`]) instead of giving a wrong GITT basis.
//!
//! ## Limitations
//!
//! - At most [`MAX_MODES`] modes.
//! - Real eigenvalues μ⁴ ≥ 0 only: ends must store non-negative energy
//!   ([`Linear`] checks its rows).
//! - Above [`KRYLOV_MU_MAX`], end conditions must give simple eigenvalues
//!   spaced more than π/8 apart (true for all separated self-adjoint beam
//!   conditions); below it, roots at least a factor 2 apart in μ⁴ (true for
//!   springs on free and guided ends, whose low roots are ≥ 3 apart).
//! - The small-μ scan (μ ≤ [`KRYLOV_MU_MAX`]) uses the relations at μ = 0.

//! ## Plugins
//!
//! A new end condition is a type implementing [`BoundaryCondition`] plus an
//! `inventory::submit!` of a [`BoundaryModelEntry`], in any crate. Because the
//! linker drops crates nothing references, a binary using a plugin crate must
//! reference it (`use my_plugin as _;`). [`BoundaryModelEntry`] has a complete,
//! tested example.
//!
//! ## References
//!
//! - Fu, Jiao, Zhang, Wang, Wang, Sun, Su, *Dynamic Behavior of a Rotationally
//!   Restrained Pipe Conveying Gas–Liquid Two-Phase Flow*, J. Mar. Sci. Eng.
//!   2025, 13, 1524.
//! - Blevins, *Formulas for Natural Frequency and Mode Shape*, Table 8-1
//!   (frequency equations of single-span beams with any classical ends).

mod boundary;
mod error;
mod minors;
mod modes;
mod small;

pub use boundary::classic::{Clamped, RotationalSpring, SimplySupported};
pub use boundary::elastic::{Elastic, Free, Guided};
pub use boundary::linear::Linear;
pub use boundary::{
    BoundaryCondition, BoundaryModelEntry, BuildContext, BuildFn, boundary_alternatives,
    boundary_model, boundary_models, parse_params,
};
pub use error::EigenError;
pub use modes::{
    BeamModes, MAX_MODES, ModeBasis, ORTHONORMALITY_TOL, characteristic_determinant, solve,
};
pub use pipedyn_params::{Alternatives, ParamError, Params, Value as ParamValue};
pub use small::{KRYLOV_MU_MAX, MU_SCAN_START, RIGID_TOL};

// Re-exported so plugin crates register with the same `inventory` version.
pub use inventory;
