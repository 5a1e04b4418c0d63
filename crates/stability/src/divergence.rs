//! The first divergence velocity Γ_l,cr: where K stops being positive definite.

use crate::error::StabilityError;
use faer::{Mat, Side};
use pipedyn_eigen::numeric::brent;
use pipedyn_transform::SystemFamily;

/// Smallest eigenvalue of the symmetric part of K(Γ_l).
pub fn min_stiffness_eigenvalue(
    model: &dyn SystemFamily,
    gamma_l: f64,
    work: &mut Mat<f64>,
) -> Result<f64, StabilityError> {
    model.stiffness_into(gamma_l, work);
    let n = work.nrows();
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * (work[(i, j)] + work[(j, i)]));
    if !sym.is_all_finite() {
        return Err(StabilityError::NotFinite);
    }
    let eig = sym.self_adjoint_eigenvalues(Side::Lower);
    pipedyn_eigen::numeric::clear_upper_vector_state();
    let eig = eig.map_err(|_| StabilityError::NoConvergence)?;
    Ok(eig[0])
}

/// Number of intervals used to bracket the first sign change. One would do
/// (see [`critical_gamma`]); a few guard against rounding near a tangency.
const BRACKETS: usize = 4;

/// Γ_l,cr: the smallest Γ_l in [0, `gamma_max`] at which K(Γ_l) loses
/// positive definiteness (model.md §8, Table 1), or `None` if it stays
/// positive definite. Located to 1e-12 absolute by Brent's method.
///
/// K = K₀ + s A with s = ΣΓ_k² increasing in Γ_l, and the smallest
/// eigenvalue of the symmetric part of an affine matrix family is concave
/// in s. A concave function positive at s = 0 crosses zero at most once for
/// s > 0, so a sign change on [0, Γ_max] brackets the only root: no grid
/// scan is needed, and none can miss a root.
pub fn critical_gamma(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<Option<f64>, StabilityError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0 && gamma_max <= crate::MAX_GAMMA_L) {
        return Err(StabilityError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "a finite number in (0, 1e6]",
        });
    }
    let mut work = Mat::zeros(model.order(), model.order());
    let mut f = |g: f64| min_stiffness_eigenvalue(model, g, &mut work);
    let mut a = 0.0;
    let mut fa = f(a)?;
    if fa <= 0.0 {
        return Ok(Some(0.0));
    }
    for k in 1..=BRACKETS {
        let b = gamma_max * k as f64 / BRACKETS as f64;
        let fb = f(b)?;
        if fb <= 0.0 {
            let mut failure = None;
            let root = brent(
                |g| match f(g) {
                    Ok(v) => v,
                    Err(e) => {
                        failure = Some(e);
                        f64::NAN
                    }
                },
                a,
                b,
                fa,
                fb,
                1e-12,
            );
            if let Some(e) = failure {
                return Err(e);
            }
            return root.map(Some).map_err(|_| StabilityError::NoConvergence);
        }
        a = b;
        fa = fb;
    }
    Ok(None)
}
