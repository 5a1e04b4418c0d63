//! The first divergence velocity Γ_l,cr: where a root reaches ω = 0
//! (det K = 0; for symmetric K, where K stops being positive definite).

use crate::error::StabilityError;
use crate::structure::{STRUCTURE_RTOL, is_symmetric};
use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{Mat, Par};
use pipedyn_numeric::{brent, faer_call};
use pipedyn_transform::SystemFamily;

/// Smallest eigenvalue of the symmetric part of K(Γ_l).
pub fn min_stiffness_eigenvalue(
    model: &dyn SystemFamily,
    gamma_l: f64,
    work: &mut Mat<f64>,
) -> Result<f64, StabilityError> {
    model.stiffness_into(gamma_l, work);
    SymmetricEigen::new(work.nrows()).min_eigenvalue(work)
}

/// Reusable workspace of the smallest eigenvalue of a symmetric part:
/// faer's self-adjoint eigensolver (`self_adjoint_eigenvalues`, the same
/// call on the same matrix, so the same values) without its allocations.
struct SymmetricEigen {
    sym: Mat<f64>,
    values: Diag<f64>,
    buffer: MemBuffer,
}

impl SymmetricEigen {
    fn new(n: usize) -> Self {
        // faer's global parallelism: sequential (the crate is built
        // without its rayon feature), as `self_adjoint_eigenvalues` uses.
        let req = evd::self_adjoint_evd_scratch::<f64>(
            n,
            ComputeEigenvectors::No,
            Par::Seq,
            Default::default(),
        );
        Self {
            sym: Mat::zeros(n, n),
            values: Diag::zeros(n),
            buffer: MemBuffer::new(req),
        }
    }

    /// The smallest eigenvalue of (K + Kᵀ)/2.
    fn min_eigenvalue(&mut self, k: &Mat<f64>) -> Result<f64, StabilityError> {
        let n = k.nrows();
        if self.sym.nrows() != n {
            *self = Self::new(n);
        }
        for j in 0..n {
            for i in 0..n {
                self.sym[(i, j)] = 0.5 * (k[(i, j)] + k[(j, i)]);
            }
        }
        if !self.sym.is_all_finite() {
            return Err(StabilityError::NotFinite);
        }
        let (sym, values, buffer) = (&self.sym, &mut self.values, &mut self.buffer);
        let done = faer_call(|| {
            evd::self_adjoint_evd(
                sym.as_ref(),
                values.as_mut(),
                None,
                Par::Seq,
                MemStack::new(buffer),
                Default::default(),
            )
        });
        done.map_err(|_| StabilityError::NoConvergence)?;
        Ok(values.column_vector()[0])
    }
}

/// Number of intervals used to bracket the first sign change on the
/// symmetric path. One would do (see [`critical_gamma`]); a few guard
/// against rounding near a tangency.
pub(crate) const BRACKETS: usize = 4;

/// Grid step in Γ_l of the scans that bracket a sign change where no
/// concavity argument applies: det K(Γ_l) for a non-symmetric K here, the
/// growth rate in [`crate::first_instability`]. A pair of sign changes
/// (a root that crosses and crosses back, or two roots crossing together)
/// inside one step is not seen.
pub const SCAN_STEP: f64 = 0.05;

/// Most samples one scan takes: [0, `gamma_max`] must hold at most this
/// many steps of [`SCAN_STEP`].
pub const MAX_SCAN_SAMPLES: usize = 1_000_000;

/// Γ_l,cr, the first divergence: the smallest Γ_l in [0, `gamma_max`] at
/// which a root reaches ω = 0, i.e. det K(Γ_l) = 0 (docs/model.md
/// §Stability, Table 1), or `None` if none does. `Some(0.0)` if K(0) is
/// already singular or has a real eigenvalue ≤ 0 (symmetric path: is not
/// positive definite), e.g. a standing pipe buckled by its own weight
/// (γ < 0 past Greenhill's load) before any flow. Located to 1e-12
/// absolute by Brent's method.
///
/// Symmetric path (K = Kᵀ within [`crate::STRUCTURE_RTOL`] at every bracket
/// point, and K affine in Γ_l², checked at the interior bracket points): K
/// = K₀ + s A with s = ΣΓ_k², and the smallest eigenvalue of a symmetric
/// affine family is concave in s. A concave function positive at s = 0
/// crosses zero at most once for s > 0, so a sign change on [0, Γ_max]
/// brackets the only root: no grid scan is needed, and none can miss a
/// root. Here Γ_l,cr is where K stops being positive definite.
///
/// General path (any other K): K(0) is checked for a real eigenvalue ≤ 0
/// (an even number of them leaves det K(0) > 0), then det K is scanned
/// every [`SCAN_STEP`] for its first sign change (an odd number of real
/// eigenvalues of K through zero), then Brent's method. Two real
/// eigenvalues crossing zero inside one step (no sign change) are missed.
pub fn critical_gamma(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<Option<f64>, StabilityError> {
    // A root that stays at ω = 0 for every Γ_l (a neutral rigid-body mode)
    // makes det K ≡ 0; the divergence is where the rest of K is singular.
    let deflated = crate::RigidDeflated::of(model, gamma_max);
    let model: &dyn SystemFamily = match &deflated {
        Some(d) => d,
        None => model,
    };
    critical_gamma_on_path(model, gamma_max).map(|(g, _)| g)
}

/// Which way [`critical_gamma`] found its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum DivergencePath {
    /// The concavity shortcut: K symmetric and affine in Γ_l² at every
    /// bracket point, so the result says where K stops being positive
    /// definite (`Some(0.0)`: K(0) is not).
    Symmetric,
    /// The det K scan.
    Determinant,
}

/// [`critical_gamma`] and the path that found it.
pub(crate) fn critical_gamma_on_path(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<(Option<f64>, DivergencePath), StabilityError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0 && gamma_max <= crate::MAX_GAMMA_L) {
        return Err(StabilityError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "a finite number in (0, 1e6]",
        });
    }
    let n = model.order();
    let mut work = Mat::zeros(n, n);
    if let Some(result) = symmetric_critical_gamma(model, gamma_max, &mut work)? {
        return Ok((result, DivergencePath::Symmetric));
    }
    determinant_critical_gamma(model, gamma_max, &mut work)
        .map(|g| (g, DivergencePath::Determinant))
}

/// The concavity path, or `None` if K is not symmetric and affine in Γ_l²
/// at the bracket points.
fn symmetric_critical_gamma(
    model: &dyn SystemFamily,
    gamma_max: f64,
    work: &mut Mat<f64>,
) -> Result<Option<Option<f64>>, StabilityError> {
    let points: Vec<f64> = (0..=BRACKETS)
        .map(|k| gamma_max * k as f64 / BRACKETS as f64)
        .collect();
    let ks: Vec<Mat<f64>> = points
        .iter()
        .map(|&g| {
            model.stiffness_into(g, work);
            work.clone()
        })
        .collect();
    if !ks.iter().all(|k| k.is_all_finite()) {
        return Err(StabilityError::NotFinite);
    }
    if !ks.iter().all(is_symmetric) {
        return Ok(None);
    }
    // Affine in Γ_l²: K(g) − K(0) = (g / Γ_max)² (K(Γ_max) − K(0)).
    let (k0, k1) = (&ks[0], &ks[BRACKETS]);
    let tol = STRUCTURE_RTOL * k0.norm_max().max(k1.norm_max());
    for (g, k) in points.iter().zip(&ks).skip(1).take(BRACKETS - 1) {
        let t = (g / gamma_max).powi(2);
        let n = k.nrows();
        for j in 0..n {
            for i in 0..n {
                let affine = k0[(i, j)] + t * (k1[(i, j)] - k0[(i, j)]);
                if (k[(i, j)] - affine).abs() > tol {
                    return Ok(None);
                }
            }
        }
    }
    let mut eig = SymmetricEigen::new(model.order());
    let mut f = |g: f64| {
        model.stiffness_into(g, work);
        eig.min_eigenvalue(work)
    };
    let mut a = 0.0;
    let mut fa = f(a)?;
    if fa <= 0.0 {
        return Ok(Some(Some(0.0)));
    }
    for &b in points.iter().skip(1) {
        let fb = f(b)?;
        if fb <= 0.0 {
            return root_in(&mut f, a, b, fa, fb).map(|r| Some(Some(r)));
        }
        a = b;
        fa = fb;
    }
    Ok(Some(None))
}

/// The general path: first sign change of det K on the [`SCAN_STEP`] grid.
fn determinant_critical_gamma(
    model: &dyn SystemFamily,
    gamma_max: f64,
    work: &mut Mat<f64>,
) -> Result<Option<f64>, StabilityError> {
    let steps = scan_steps(gamma_max)?;
    let mut lu = Vec::new();
    let mut det = |g: f64, work: &mut Mat<f64>| -> Result<(f64, f64), StabilityError> {
        model.stiffness_into(g, work);
        log_determinant(work, &mut lu)
    };
    let (sign0, log0) = det(0.0, work)?;
    if sign0 <= 0.0 || has_real_nonpositive_eigenvalue(work)? {
        return Ok(Some(0.0));
    }
    let (mut a, mut log_a) = (0.0, log0);
    for s in 1..=steps {
        crate::analyzer::check_cancelled()?;
        let b = (gamma_max * s as f64 / steps as f64).min(gamma_max);
        let (sign_b, log_b) = det(b, work)?;
        if sign_b <= 0.0 {
            // det K / |det K(a)|: the same zeros, of order 1 in the bracket.
            let mut f = |g: f64| -> Result<f64, StabilityError> {
                let (sg, lg) = det(g, work)?;
                Ok(if sg == 0.0 {
                    0.0
                } else {
                    sg * (lg - log_a).clamp(-700.0, 700.0).exp()
                })
            };
            let fb = if sign_b == 0.0 {
                0.0
            } else {
                -(log_b - log_a).clamp(-700.0, 700.0).exp()
            };
            return root_in(&mut f, a, b, 1.0, fb).map(Some);
        }
        a = b;
        log_a = log_b;
    }
    Ok(None)
}

/// Relative size of Im λ below which an eigenvalue λ of K counts as real
/// (the real Schur form returns a simple real eigenvalue exactly real; this
/// only absorbs a close pair split into a complex one).
const REAL_RTOL: f64 = 1e-9;

/// Whether the (finite, square) `k` has a real eigenvalue ≤ 0: a root ω = ±√λ
/// on the imaginary axis, one growing. `SmallEigen` up to
/// [`crate::SMALL_EIG_MAX`], faer above that or if its QR fails.
fn has_real_nonpositive_eigenvalue(k: &Mat<f64>) -> Result<bool, StabilityError> {
    let n = k.nrows();
    let (mut wr, mut wi) = (vec![0.0; n], vec![0.0; n]);
    let small = n <= crate::SMALL_EIG_MAX
        && crate::SmallEigen::default().eigenvalues(n, |i, j| k[(i, j)], &mut wr, &mut wi);
    if !small {
        let eig = faer_call(|| k.eigenvalues()).map_err(|_| StabilityError::NoConvergence)?;
        for (i, z) in eig.iter().enumerate() {
            (wr[i], wi[i]) = (z.re, z.im);
        }
    }
    let scale = wr
        .iter()
        .zip(&wi)
        .fold(0.0_f64, |m, (re, im)| m.max(re.hypot(*im)));
    Ok(wr
        .iter()
        .zip(&wi)
        .any(|(re, im)| *re <= 0.0 && im.abs() <= REAL_RTOL * scale))
}

/// Number of [`SCAN_STEP`] steps on [0, `gamma_max`] (at least 1).
pub(crate) fn scan_steps(gamma_max: f64) -> Result<usize, StabilityError> {
    let steps = (gamma_max / SCAN_STEP).ceil().max(1.0);
    if steps > MAX_SCAN_SAMPLES as f64 {
        return Err(StabilityError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "at most 5e4 for a system without the symmetric-stiffness shortcut (1e6 scan steps of 0.05)",
        });
    }
    Ok(steps as usize)
}

/// Brent's method on a fallible `f` (errors inside are returned).
pub(crate) fn root_in(
    f: &mut dyn FnMut(f64) -> Result<f64, StabilityError>,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
) -> Result<f64, StabilityError> {
    let mut failure = None;
    let root = brent(
        |g| match f(g) {
            Ok(v) => v,
            Err(e) => {
                failure.get_or_insert(e);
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
    root.map_err(|_| StabilityError::NoConvergence)
}

/// (sign of det K, ln |det K|) by LU with partial pivoting; sign 0 for an
/// exactly singular K. `lu` is a reusable row-major workspace.
pub fn log_determinant(k: &Mat<f64>, lu: &mut Vec<f64>) -> Result<(f64, f64), StabilityError> {
    let n = k.nrows();
    if !k.is_all_finite() {
        return Err(StabilityError::NotFinite);
    }
    lu.clear();
    lu.extend((0..n * n).map(|idx| k[(idx / n, idx % n)]));
    let (mut sign, mut log) = (1.0_f64, 0.0_f64);
    for c in 0..n {
        let p = (c..n)
            .max_by(|&x, &y| lu[x * n + c].abs().total_cmp(&lu[y * n + c].abs()))
            .unwrap_or(c);
        let pivot = lu[p * n + c];
        if pivot == 0.0 {
            return Ok((0.0, f64::NEG_INFINITY));
        }
        if p != c {
            for j in 0..n {
                lu.swap(p * n + j, c * n + j);
            }
            sign = -sign;
        }
        sign *= pivot.signum();
        log += pivot.abs().ln();
        for r in c + 1..n {
            let factor = lu[r * n + c] / pivot;
            if factor != 0.0 {
                for j in c + 1..n {
                    lu[r * n + j] -= factor * lu[c * n + j];
                }
            }
        }
    }
    Ok((sign, log))
}

/// The zero of det K(Γ_l) nearest `at` within 1e-3 · max(1, Γ_l), if det K
/// changes sign there (windows 1e-9 … 1e-3 · max(1, Γ_l), Brent to
/// 1e-12): where a divergent root passes through ω = 0. A search on the
/// classified roots stops where the growth exceeds the classification
/// tolerance, which for a gyroscopic system (growth ∝ √(Γ_l − Γ*)) lies up
/// to (tol / slope)² from the crossing (docs/model.md §12).
pub(crate) fn det_zero_near(
    model: &dyn SystemFamily,
    at: f64,
) -> Result<Option<f64>, StabilityError> {
    let n = model.order();
    let mut k = Mat::zeros(n, n);
    let mut lu = Vec::new();
    let mut det = |g: f64| -> Result<(f64, f64), StabilityError> {
        model.stiffness_into(g, &mut k);
        log_determinant(&k, &mut lu)
    };
    let scale = at.max(1.0);
    for d in [1e-9, 1e-7, 1e-5, 1e-3] {
        let (a, b) = ((at - d * scale).max(0.0), at + d * scale);
        let ((sa, la), (sb, lb)) = (det(a)?, det(b)?);
        if sa == 0.0 {
            return Ok(Some(a));
        }
        if sb == 0.0 {
            return Ok(Some(b));
        }
        if sa != sb {
            // det K / |det K(a)|: of order 1 in the bracket.
            let mut f = |g: f64| -> Result<f64, StabilityError> {
                let (sg, lg) = det(g)?;
                Ok(sg * (lg - la).clamp(-700.0, 700.0).exp())
            };
            let fb = sb * (lb - la).clamp(-700.0, 700.0).exp();
            return root_in(&mut f, a, b, sa, fb).map(Some);
        }
    }
    Ok(None)
}
