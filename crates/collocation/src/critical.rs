//! Γ_l,cr of a collocation model and the spurious-root rule.

use crate::error::CollocationError;
use crate::model::CollocationModel;
use faer::Mat;
use faer::c64;
use faer::linalg::solvers::Solve;
use pipedyn_numeric::{brent, faer_call};
use pipedyn_stability::{ComplexFrequency, MAX_GAMMA_L, SMALL_EIG_MAX, SmallEigen};

/// Relative size of Im ν below which an eigenvalue ν of −K₀⁻¹D̂₂ counts as
/// real (a real simple eigenvalue is returned exactly real by the real
/// Schur form; this only absorbs a close pair split into a complex one).
const REAL_RTOL: f64 = 1e-9;

/// Γ_l,cr: the smallest Γ_l in [0, `gamma_max`] at which K(Γ_l) becomes
/// singular (the first divergence, ω = 0; docs/model.md §8), or `None` if
/// it does not happen there. `Some(0.0)` if K(0) already has a real
/// eigenvalue ≤ 0.
///
/// K(Γ_l) = K₀ + s D̂₂ with s = ΣΓ_k² increasing in Γ_l. For s > 0,
/// det K = 0 exactly when 1/s is a real eigenvalue ν of −K₀⁻¹D̂₂, so the
/// first divergence is s* = 1/ν_max over the real positive ν: no scan, and
/// the largest ν is the best-resolved (spurious high-order modes give
/// ν → 0). Γ_l,cr then solves s(Γ_l) = s* by Brent's method to 1e-13.
pub fn critical_gamma(
    model: &CollocationModel,
    gamma_max: f64,
) -> Result<Option<f64>, CollocationError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0 && gamma_max <= MAX_GAMMA_L) {
        return Err(CollocationError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "a finite number in (0, 1e6]",
        });
    }
    let k0 = model.base_stiffness();
    let n = k0.nrows();
    let k0_eig = eigenvalues(k0)?;
    let scale = k0_eig.iter().fold(0.0_f64, |m, z| m.max(z.norm()));
    if k0_eig
        .iter()
        .any(|z| z.im.abs() <= REAL_RTOL * scale && z.re <= 0.0)
    {
        return Ok(Some(0.0));
    }
    let mut p = faer_call(|| k0.partial_piv_lu().solve(model.centrifugal()));
    for j in 0..n {
        for i in 0..n {
            p[(i, j)] = -p[(i, j)];
        }
    }
    if !p.is_all_finite() {
        return Err(CollocationError::NotFinite);
    }
    let nu = eigenvalues(&p)?;
    let nu_scale = nu.iter().fold(0.0_f64, |m, z| m.max(z.norm()));
    let nu_max = nu
        .iter()
        .filter(|z| z.re > 0.0 && z.im.abs() <= REAL_RTOL * nu_scale)
        .map(|z| z.re)
        .fold(0.0_f64, f64::max);
    if nu_max <= 0.0 {
        return Ok(None);
    }
    let s_star = 1.0 / nu_max;
    let s = |g: f64| model.loading(g).velocity_sq_sum - s_star;
    let f_hi = s(gamma_max);
    if f_hi < 0.0 {
        return Ok(None);
    }
    let f_lo = s(0.0);
    brent(s, 0.0, gamma_max, f_lo, f_hi, 1e-13)
        .map(Some)
        .map_err(|_| CollocationError::NoConvergence)
}

/// The eigenvalues of a square matrix: `SmallEigen` (Hessenberg reduction
/// and Francis QR, several times faster than faer's general solver at
/// these orders) up to [`SMALL_EIG_MAX`], faer above that or if the QR
/// does not converge.
fn eigenvalues(a: &Mat<f64>) -> Result<Vec<c64>, CollocationError> {
    let n = a.nrows();
    if n <= SMALL_EIG_MAX {
        let (mut wr, mut wi) = (vec![0.0; n], vec![0.0; n]);
        if SmallEigen::default().eigenvalues(n, |i, j| a[(i, j)], &mut wr, &mut wi) {
            return Ok(wr
                .into_iter()
                .zip(wi)
                .map(|(re, im)| c64::new(re, im))
                .collect());
        }
    }
    faer_call(|| a.eigenvalues()).map_err(|_| CollocationError::NoConvergence)
}

/// The spurious-root rule: the largest |ω| resolved with `points`
/// collocation points, Ω = (π (P − 8) / 4)², the beam frequency (nπ)² of
/// n = (P − 8)/4 half-waves (docs/model.md §15).
///
/// Roots above Ω are dropped; none below it is, whatever it is. Measured
/// against GITT at N_W = 60 on SS and CC, roots stay within 1e-6 relative
/// up to 2.4 Ω (P = 16) … 3.7 Ω (P = 64).
pub fn resolution_limit(points: usize) -> f64 {
    let q = std::f64::consts::PI * (points as f64 - 8.0).max(0.0) / 4.0;
    q * q
}

/// The roots of `freqs` with |ω| ≤ [`resolution_limit`]`(points)`, in their
/// order: everything above is dropped as unresolved or spurious.
pub fn resolved_frequencies(freqs: &[ComplexFrequency], points: usize) -> Vec<ComplexFrequency> {
    let limit = resolution_limit(points);
    freqs.iter().copied().filter(|w| w.abs() <= limit).collect()
}
