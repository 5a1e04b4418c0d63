//! Symmetry of Galerkin blocks and the structure record of a system.
//!
//! The fast QEP path (a gyroscopic conservative system: M = I, K = Kᵀ,
//! C = −Cᵀ) is only correct when that structure holds. Terms declare the
//! symmetry of each block; [`crate::TruncatedModel`] checks every
//! declaration numerically when it binds the terms (tolerance
//! [`STRUCTURE_TOL`]) and refuses a block whose declaration is false, so a
//! [`Structure`] flag is never set on a system that does not have it.

use faer::Mat;

/// Relative tolerance of every symmetry check: |X_ij ∓ X_ji| ≤ tol · max|X|.
/// The quadrature computes the paper's operators to about 1e-14 of their
/// scale; a genuinely non-symmetric operator (a free end) is off by O(1).
pub const STRUCTURE_TOL: f64 = 1e-12;

/// The symmetry a term declares for one of its blocks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symmetry {
    /// X = Xᵀ.
    Symmetric,
    /// X = −Xᵀ.
    Skew,
    /// No claim.
    General,
}

impl Symmetry {
    /// Whether `m` has this symmetry to `tol` relative to its largest entry
    /// (always true for [`Symmetry::General`]; false for a non-square or
    /// non-finite matrix claiming one).
    pub fn holds(self, m: &Mat<f64>, tol: f64) -> bool {
        let sign = match self {
            Symmetry::General => return true,
            Symmetry::Symmetric => 1.0,
            Symmetry::Skew => -1.0,
        };
        let n = m.nrows();
        if m.ncols() != n || !m.is_all_finite() {
            return false;
        }
        let bound = tol * m.norm_max();
        (0..n).all(|j| (0..n).all(|i| (m[(i, j)] - sign * m[(j, i)]).abs() <= bound))
    }

    /// The symmetry `m` has to [`STRUCTURE_TOL`]: symmetric, else skew, else
    /// general. Used by terms whose symmetry depends on the end conditions
    /// (the paper's A, B + G and G are structured only when every mode
    /// vanishes at both ends).
    pub fn detect(m: &Mat<f64>) -> Self {
        if Symmetry::Symmetric.holds(m, STRUCTURE_TOL) {
            Symmetry::Symmetric
        } else if Symmetry::Skew.holds(m, STRUCTURE_TOL) {
            Symmetry::Skew
        } else {
            Symmetry::General
        }
    }
}

/// The structure record of a [`crate::TruncatedSystem`]: what its producer
/// guarantees. A `false` flag means "not guaranteed", never "known to fail".
///
/// [`crate::TruncatedModel`] sets the flags from its terms' verified block
/// declarations: `symmetric_stiffness` when every stiffness block is
/// symmetric, `skew_damping` when every damping block is skew, and
/// `identity_mass` when M is exactly the identity. Consumers that take a
/// fast path may trust these flags or re-check with [`Structure::measure`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Structure {
    /// M = I exactly.
    pub identity_mass: bool,
    /// K = Kᵀ (each contribution to [`STRUCTURE_TOL`] of its own scale).
    pub symmetric_stiffness: bool,
    /// C = −Cᵀ (each contribution to [`STRUCTURE_TOL`] of its own scale).
    pub skew_damping: bool,
}

impl Structure {
    /// Nothing guaranteed (the record of a system filled by hand).
    pub const UNKNOWN: Structure = Structure {
        identity_mass: false,
        symmetric_stiffness: false,
        skew_damping: false,
    };

    /// M = I, K = Kᵀ and C = −Cᵀ: a gyroscopic conservative system, for which
    /// the structure-preserving solver is valid.
    pub fn gyroscopic(&self) -> bool {
        self.identity_mass && self.symmetric_stiffness && self.skew_damping
    }

    /// The structure `sys` actually has, to `tol` relative to each matrix's
    /// largest entry (the identity check is exact).
    pub fn measure(sys: &crate::TruncatedSystem, tol: f64) -> Structure {
        let m = &sys.mass;
        let n = m.nrows();
        let identity_mass = m.ncols() == n
            && (0..n).all(|j| (0..n).all(|i| m[(i, j)] == if i == j { 1.0 } else { 0.0 }));
        Structure {
            identity_mass,
            symmetric_stiffness: Symmetry::Symmetric.holds(&sys.stiffness, tol),
            skew_damping: Symmetry::Skew.holds(&sys.damping, tol),
        }
    }

    /// Whether every flag set here also holds in `actual` (a declaration
    /// never claims more than the measured structure).
    pub fn is_implied_by(&self, actual: &Structure) -> bool {
        (!self.identity_mass || actual.identity_mass)
            && (!self.symmetric_stiffness || actual.symmetric_stiffness)
            && (!self.skew_damping || actual.skew_damping)
    }
}
