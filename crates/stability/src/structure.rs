//! Numerical detection of the gyroscopic conservative structure
//! (docs/model.md §12).
//!
//! The paper's system has M = I, K = Kᵀ and C = −Cᵀ: its spectrum is
//! Hamiltonian (roots in sets ω, −ω, ω̄, −ω̄), a stable root is exactly real
//! and coupled-mode flutter appears as the "F f" slot pair. A free end,
//! damping or a follower load breaks that structure; the analysis must then
//! take the general path. Structure is a property of the matrices, checked
//! here with a stated tolerance, never inferred from a model's name.

use pipedyn_transform::TruncatedSystem;
use serde::Serialize;

/// Relative tolerance of the structure check: an entry of K − Kᵀ, C + Cᵀ
/// or M − I larger than this times the largest |entry| of K, C or 1
/// respectively breaks the structure.
///
/// GITT assembles A, B + G and G by quadrature accurate to rounding, so a
/// truly gyroscopic system is symmetric / skew to a few ulps of its norm
/// (≈ 1e-15); a free end breaks symmetry at order 1 of the norm. 1e-12
/// separates the two by three orders of magnitude on either side.
pub const STRUCTURE_RTOL: f64 = 1e-12;

/// The structure of one system M q'' + C q' + K q = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Structure {
    /// M = I, K = Kᵀ, C = −Cᵀ within [`STRUCTURE_RTOL`]: a Hamiltonian
    /// spectrum (ω, −ω, ω̄, −ω̄), stable roots exactly neutral.
    Gyroscopic,
    /// Anything else (non-symmetric K, damping, non-identity M): roots come
    /// only in pairs ω, −ω̄; a stable root may be damped (Im ω > 0).
    General,
}

impl Structure {
    /// Checks `sys` with [`STRUCTURE_RTOL`]. A system with non-finite
    /// entries is [`Structure::General`] (the solver then reports it).
    pub fn of(sys: &TruncatedSystem) -> Self {
        let n = sys.order();
        let (k, c, m) = (&sys.stiffness, &sys.damping, &sys.mass);
        if m.nrows() != n || c.nrows() != n {
            return Structure::General;
        }
        let k_tol = STRUCTURE_RTOL * k.norm_max();
        let c_tol = STRUCTURE_RTOL * c.norm_max();
        let mut ok = k_tol.is_finite() && c_tol.is_finite();
        for j in 0..n {
            for i in 0..n {
                let eye = if i == j { 1.0 } else { 0.0 };
                ok &= (m[(i, j)] - eye).abs() <= STRUCTURE_RTOL
                    && 0.5 * (k[(i, j)] - k[(j, i)]).abs() <= k_tol
                    && 0.5 * (c[(i, j)] + c[(j, i)]).abs() <= c_tol;
                if !ok {
                    return Structure::General;
                }
            }
        }
        Structure::Gyroscopic
    }

    /// True for [`Structure::Gyroscopic`].
    pub fn is_gyroscopic(self) -> bool {
        self == Structure::Gyroscopic
    }
}

/// True if the N × N matrix `k` is symmetric within [`STRUCTURE_RTOL`] of
/// its largest |entry| (the check behind the concavity shortcut of
/// [`crate::critical_gamma`]).
pub fn is_symmetric(k: &faer::Mat<f64>) -> bool {
    let tol = STRUCTURE_RTOL * k.norm_max();
    let n = k.nrows();
    tol.is_finite()
        && k.ncols() == n
        && (0..n).all(|j| (0..j).all(|i| 0.5 * (k[(i, j)] - k[(j, i)]).abs() <= tol))
}
