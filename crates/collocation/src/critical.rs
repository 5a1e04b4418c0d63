//! Divergences (zeros of det K(Γ_l)) of a collocation model and the
//! spurious-root rule (docs/model.md §15).

use crate::error::CollocationError;
use crate::model::CollocationModel;
use faer::Mat;
use pipedyn_numeric::brent;
use pipedyn_stability::{ComplexFrequency, MAX_GAMMA_L, MAX_SCAN_SAMPLES, SCAN_STEP};
use pipedyn_transform::SystemFamily;

/// Γ_l,cr: the smallest Γ_l in [0, `gamma_max`] at which K(Γ_l) becomes
/// singular (the first divergence, ω = 0; docs/model.md §8), or `None` if
/// it does not happen there; `Some(0.0)` if K(0) already has a resolved
/// real eigenvalue ≤ 0 (e.g. a standing pipe past Greenhill's load). The
/// first entry of [`divergences`].
pub fn critical_gamma(
    model: &CollocationModel,
    gamma_max: f64,
) -> Result<Option<f64>, CollocationError> {
    Ok(divergences(model, gamma_max)?.first().copied())
}

/// Every divergence on [0, `gamma_max`], increasing: 0 first if K(0) has a
/// resolved real eigenvalue ≤ 0 (|Λ| within the model's frequency limit
/// squared, Λ ≤ 1e-12 of the largest resolved |Λ|), then every Γ_l where
/// det K(Γ_l) changes sign (an odd number of real eigenvalues of K through
/// zero).
///
/// K need not be affine in anything: γ may vary with Γ_l (velocity-
/// dependent slip) and terms may add any flow-dependent parts. det K is
/// sampled every [`SCAN_STEP`] in Γ_l (the grid of
/// `pipedyn_stability::critical_gamma`'s general path) as a sign and a
/// logarithm (LU with partial pivoting of the modal K, which is M⁻¹K in
/// the eigenvectors of the static pencil: the same zeros as det K); each
/// sign change is located by Brent's method to 1e-13 on det K scaled by
/// |det K| at the left end of its bracket (of order one there). Two zeros
/// inside one step (no sign change) are missed, as is a zero where det K
/// touches zero without changing sign.
pub fn divergences(model: &CollocationModel, gamma_max: f64) -> Result<Vec<f64>, CollocationError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0 && gamma_max <= MAX_GAMMA_L) {
        return Err(CollocationError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "a finite number in (0, 1e6]",
        });
    }
    let steps = (gamma_max / SCAN_STEP).ceil().max(1.0);
    if steps > MAX_SCAN_SAMPLES as f64 {
        return Err(CollocationError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "at most 5e4 (1e6 scan steps of 0.05)",
        });
    }
    let steps = steps as usize;
    let mut out = Vec::new();
    if model.has_nonpositive_static_root()? {
        out.push(0.0);
    }
    let n = model.order();
    let mut work = Mat::<f64>::zeros(n, n);
    let mut lu = Vec::new();
    let mut det = |g: f64| -> Result<(f64, f64), CollocationError> {
        model.stiffness_into(g, &mut work);
        pipedyn_stability::log_determinant(&work, &mut lu).map_err(|_| CollocationError::NotFinite)
    };
    let (mut a, (mut sign_a, mut log_a)) = (0.0, det(0.0)?);
    for s in 1..=steps {
        if pipedyn_numeric::cancel::requested() {
            return Err(CollocationError::Cancelled);
        }
        let b = (gamma_max * s as f64 / steps as f64).min(gamma_max);
        let (sign_b, log_b) = det(b)?;
        if sign_b == 0.0 {
            out.push(b);
        } else if sign_a != 0.0 && sign_b != sign_a {
            let mut failure = None;
            let f = |g: f64| -> f64 {
                match det(g) {
                    Ok((0.0, _)) => 0.0,
                    Ok((sg, lg)) => sg * sign_a * (lg - log_a).clamp(-700.0, 700.0).exp(),
                    Err(e) => {
                        failure = Some(e);
                        f64::NAN
                    }
                }
            };
            let fb = -(log_b - log_a).clamp(-700.0, 700.0).exp();
            let root = brent(f, a, b, 1.0, fb, 1e-13);
            if let Some(e) = failure {
                return Err(e);
            }
            out.push(root.map_err(|_| CollocationError::NoConvergence)?);
        }
        (a, sign_a, log_a) = (b, sign_b, log_b);
    }
    Ok(out)
}

/// The spurious-root rule: the largest |ω| resolved with `points`
/// collocation points on a pipe without interior points. The pipe is
/// split into segments of at most 24 nodes (docs/model.md §15); a segment
/// of n nodes and length h resolves Ω = (π (n − 6) / (4h))², the beam
/// frequency of (n − 6)/4 half-waves per unit of its length, and the
/// pipe's limit is the smallest over its segments (also for a pipe split
/// at a term's interior points: [`pipedyn_transform::SystemFamily::frequency_limit`]).
///
/// Roots above Ω are dropped; none below it is, whatever it is. Measured
/// without flow (pinned–pinned and clamped–clamped, 16 … 96 points), every
/// root is within 1e-6 relative of the closed form up to 3.4 Ω at least.
pub fn resolution_limit(points: usize) -> f64 {
    crate::segments::spans(points, &[])
        .iter()
        .map(|&(a, b)| {
            crate::segments::segment_limit(crate::segments::nodes_for(points, b - a), b - a)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The roots of `freqs` with |ω| ≤ [`resolution_limit`]`(points)`, in their
/// order: everything above is dropped as unresolved or spurious.
pub fn resolved_frequencies(freqs: &[ComplexFrequency], points: usize) -> Vec<ComplexFrequency> {
    let limit = resolution_limit(points);
    freqs.iter().copied().filter(|w| w.abs() <= limit).collect()
}
