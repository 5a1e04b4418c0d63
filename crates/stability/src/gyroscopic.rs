//! The gyroscopic conservative family test behind the Kelvin–Tait–Chetaev
//! shortcut of [`crate::first_instability`] (docs/model.md §12).
//!
//! A system M q'' + C q' + K q = 0 with M = I, K = Kᵀ positive definite and
//! C = −Cᵀ is stable (Lagrange; the gyroscopic forces do no work): every
//! root ω is real and semisimple. When K stops being positive definite with
//! one eigenvalue through zero, det K < 0 just beyond and a root grows on
//! the imaginary axis (Kelvin–Tait–Chetaev: an odd instability index
//! cannot be stabilized gyroscopically). So for a family that keeps this
//! structure on all of [0, Γ_max], the first instability is the first
//! divergence, which [`crate::critical_gamma`] locates without any
//! eigensolve of the quadratic problem.
//!
//! The structure is a property of the matrices, never of names: it is
//! checked on the family at the same bracket points as the concavity
//! shortcut of [`crate::critical_gamma`] (0, Γ_max/4, …, Γ_max): each
//! system is gyroscopic ([`Structure::of`], [`crate::STRUCTURE_RTOL`]), M is
//! the same at every point, K is affine in Γ_l² and C affine in Γ_l (both
//! checked at the interior points). Then every K(Γ_l) on the interval is a
//! combination of two symmetric matrices and every C(Γ_l) of two skew ones:
//! the structure holds everywhere between the points, not only at them.

use crate::divergence::BRACKETS;
use crate::structure::{STRUCTURE_RTOL, Structure};
use pipedyn_transform::{SystemFamily, TruncatedSystem};

/// True if `model` is gyroscopic conservative on all of [0, `gamma_max`]:
/// M = I, K = Kᵀ and C = −Cᵀ at the bracket points, M constant, K affine
/// in Γ_l² and C affine in Γ_l (see the module's docs). False for a
/// non-finite system.
pub fn gyroscopic_family(model: &dyn SystemFamily, gamma_max: f64) -> bool {
    if !(gamma_max.is_finite() && gamma_max > 0.0) {
        return false;
    }
    let n = model.order();
    let systems: Vec<TruncatedSystem> = (0..=BRACKETS)
        .map(|k| {
            let mut sys = TruncatedSystem::zeros(n);
            model.system_into(gamma_max * k as f64 / BRACKETS as f64, &mut sys);
            sys
        })
        .collect();
    if !systems.iter().all(|s| Structure::of(s).is_gyroscopic()) {
        return false;
    }
    let (s0, s1) = (&systems[0], &systems[BRACKETS]);
    let k_tol = STRUCTURE_RTOL * s0.stiffness.norm_max().max(s1.stiffness.norm_max());
    let c_tol = STRUCTURE_RTOL * s0.damping.norm_max().max(s1.damping.norm_max());
    for (k, sys) in systems.iter().enumerate().skip(1).take(BRACKETS - 1) {
        let t = k as f64 / BRACKETS as f64;
        let s = t * t;
        for j in 0..n {
            for i in 0..n {
                let kk = s0.stiffness[(i, j)] + s * (s1.stiffness[(i, j)] - s0.stiffness[(i, j)]);
                let cc = s0.damping[(i, j)] + t * (s1.damping[(i, j)] - s0.damping[(i, j)]);
                if (sys.stiffness[(i, j)] - kk).abs() > k_tol
                    || (sys.damping[(i, j)] - cc).abs() > c_tol
                {
                    return false;
                }
            }
        }
    }
    systems
        .iter()
        .all(|s| (0..n).all(|j| (0..n).all(|i| s.mass[(i, j)] == s0.mass[(i, j)])))
}
