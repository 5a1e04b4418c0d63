//! The auxiliary eigenproblem X'''' = μ⁴X on (0, 1) and its normalized
//! eigenfunctions.

use crate::boundary::BoundaryCondition;
use crate::error::EigenError;
use crate::numeric::{CompositeRule, brent};
use std::f64::consts::PI;

/// Largest truncation order [`solve`] accepts. The exponential basis stays
/// accurate far beyond it; the bound keeps quadrature and memory modest.
pub const MAX_MODES: usize = 200;

/// Smallest wavenumber the root scan considers. μ = 0 is a trivial root of
/// the characteristic determinant (the basis degenerates), so rigid-body
/// modes are not represented.
pub const MU_SCAN_START: f64 = 0.25;

/// Scan step: an eighth of π, far below the ≈ π spacing of beam eigenvalues.
const SCAN_STEP: f64 = PI / 8.0;

/// Normalized eigenfunctions X̃_1..X̃_N of X'''' = μ⁴X on (0, 1).
///
/// Each mode is X(x) = a0 sin(μx) + a1 cos(μx) + a2 e^(−μx) + a3 e^(−μ(1−x))
/// (model.md §5), whose entries stay O(1) for any μ. Normalization:
/// ∫₀¹ X̃_i² dx = 1. Sign: the larger in magnitude of a0, a1 is positive
/// (for SS, X̃_i = +√2 sin(iπx)).
#[derive(Clone, Debug, PartialEq)]
pub struct ModeSet {
    mu: Vec<f64>,
    coeffs: Vec<[f64; 4]>,
    top: String,
    bottom: String,
}

/// The four basis functions and their scaled derivatives Φ_k = X^(k)/μ^k at x,
/// k = 0..=4, columns (sin, cos, e^(−μx), e^(−μ(1−x))).
fn basis(mu: f64, x: f64) -> [[f64; 4]; 5] {
    let (s, c) = (mu * x).sin_cos();
    let e0 = (-mu * x).exp();
    let e1 = (-mu * (1.0 - x)).exp();
    [
        [s, c, e0, e1],
        [c, -s, -e0, e1],
        [-s, -c, e0, e1],
        [-c, s, -e0, e1],
        [s, c, e0, e1],
    ]
}

/// One relation row scaled to the basis: Σ_k c_k σ^k μ^k Φ_k, normalized to
/// unit max coefficient. σ = −1 at the top (outward s = −x).
fn scaled_row(rel: [f64; 4], phi: &[[f64; 4]; 5], mu: f64, outward_sign: f64) -> Option<[f64; 4]> {
    let mut c = [0.0; 4];
    let mut f = 1.0;
    for k in 0..4 {
        c[k] = rel[k] * f;
        f *= mu * outward_sign;
    }
    let scale = c.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let mut row = [0.0; 4];
    for (k, ck) in c.iter().enumerate() {
        for (j, r) in row.iter_mut().enumerate() {
            *r += ck / scale * phi[k][j];
        }
    }
    Some(row)
}

/// The characteristic matrix B(μ): rows 0–1 from the top, 2–3 from the bottom.
fn characteristic(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    mu: f64,
) -> Result<[[f64; 4]; 4], EigenError> {
    let degenerate = |bc: &dyn BoundaryCondition| EigenError::DegenerateRelations {
        model: bc.name().to_string(),
        mu,
    };
    let p0 = basis(mu, 0.0);
    let p1 = basis(mu, 1.0);
    let rt = top.relations(mu);
    let rb = bottom.relations(mu);
    let mut m = [[0.0; 4]; 4];
    for i in 0..2 {
        m[i] = scaled_row(rt[i], &p0, mu, -1.0).ok_or_else(|| degenerate(top))?;
        m[2 + i] = scaled_row(rb[i], &p1, mu, 1.0).ok_or_else(|| degenerate(bottom))?;
    }
    Ok(m)
}

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Cofactor vector of row `k`: v_j = (−1)^j det(B without row k, column j).
/// B·v vanishes in every row but k, where it equals ±det B.
fn cofactors(m: &[[f64; 4]; 4], k: usize) -> [f64; 4] {
    let rows: Vec<usize> = (0..4).filter(|&r| r != k).collect();
    let mut v = [0.0; 4];
    for (j, vj) in v.iter_mut().enumerate() {
        let cols: Vec<usize> = (0..4).filter(|&c| c != j).collect();
        let mut minor = [[0.0; 3]; 3];
        for (a, &r) in rows.iter().enumerate() {
            for (b, &c) in cols.iter().enumerate() {
                minor[a][b] = m[r][c];
            }
        }
        let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
        *vj = sign * det3(minor);
    }
    v
}

fn det4(m: &[[f64; 4]; 4]) -> f64 {
    let v = cofactors(m, 0);
    (0..4).map(|j| m[0][j] * v[j]).sum()
}

/// The characteristic determinant det B(μ) with O(1)-scaled rows. Its roots
/// are the eigenvalues μ_i.
pub fn characteristic_determinant(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    mu: f64,
) -> Result<f64, EigenError> {
    characteristic(top, bottom, mu).map(|m| det4(&m))
}

/// Solves for the first `n` eigenvalues and normalized eigenfunctions with
/// `top` at x = 0 and `bottom` at x = 1.
///
/// Roots are bracketed by sign changes of det B(μ) on a grid of step π/8 from
/// [`MU_SCAN_START`], then polished with Brent's method to rounding level.
/// Eigenvalues of separated self-adjoint end conditions are simple and
/// spaced ≈ π apart, so no root is missed or counted twice.
pub fn solve(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    n: usize,
) -> Result<ModeSet, EigenError> {
    if n == 0 || n > MAX_MODES {
        return Err(EigenError::OutOfRange {
            field: "solver.modes".into(),
            value: n as f64,
            expected: "an integer in [1, 200]",
        });
    }
    let det = |mu: f64| characteristic_determinant(top, bottom, mu);
    let mu_max = (n as f64 + 4.0) * PI;
    let mut roots = Vec::with_capacity(n);
    let mut a = MU_SCAN_START;
    let mut fa = det(a)?;
    // A NaN from a plugin stops the scan cleanly instead of poisoning Brent.
    let mut failure = None;
    while roots.len() < n && a < mu_max {
        let b = a + SCAN_STEP;
        let fb = det(b)?;
        if fa == 0.0 {
            roots.push(a);
        } else if fa.signum() != fb.signum() && fb != 0.0 {
            let f = |mu: f64| det(mu).unwrap_or(f64::NAN);
            match brent(f, a, b, fa, fb, 0.0) {
                Ok(r) => roots.push(r),
                Err(_) => {
                    failure = Some(());
                    break;
                }
            }
        }
        a = b;
        fa = fb;
    }
    if roots.len() < n || failure.is_some() {
        return Err(EigenError::RootsNotFound {
            requested: n,
            found: roots.len(),
            mu_max,
        });
    }
    let rule = CompositeRule::for_wavenumber(roots[n - 1]);
    let mut coeffs = Vec::with_capacity(n);
    for &mu in &roots {
        let m = characteristic(top, bottom, mu)?;
        let mut best = [0.0; 4];
        let mut best_norm = -1.0;
        for k in 0..4 {
            let v = cofactors(&m, k);
            let norm = v.iter().map(|x| x * x).sum::<f64>();
            if norm > best_norm {
                best = v;
                best_norm = norm;
            }
        }
        let l2 = rule.integrate(|x| {
            let phi = basis(mu, x);
            let v: f64 = (0..4).map(|j| best[j] * phi[0][j]).sum();
            v * v
        });
        let mut scale = 1.0 / l2.sqrt();
        let lead = if best[0].abs() >= best[1].abs() {
            best[0]
        } else {
            best[1]
        };
        if lead < 0.0 {
            scale = -scale;
        }
        coeffs.push(best.map(|c| c * scale));
    }
    Ok(ModeSet {
        mu: roots,
        coeffs,
        top: top.describe(),
        bottom: bottom.describe(),
    })
}

impl ModeSet {
    /// Number of modes N.
    pub fn len(&self) -> usize {
        self.mu.len()
    }

    /// True if there are no modes (never, for a set built by [`solve`]).
    pub fn is_empty(&self) -> bool {
        self.mu.is_empty()
    }

    /// Eigenvalues μ_1 < μ_2 < … (dimensionless wavenumbers).
    pub fn mu(&self) -> &[f64] {
        &self.mu
    }

    /// Basis coefficients (a0, a1, a2, a3) of mode `i` (0-based), normalized.
    pub fn coefficients(&self, i: usize) -> [f64; 4] {
        self.coeffs[i]
    }

    /// Descriptions of the top and bottom end conditions.
    pub fn ends(&self) -> (&str, &str) {
        (&self.top, &self.bottom)
    }

    /// X̃_i and its first four derivatives at x ∈ [0, 1] (mode `i` 0-based):
    /// `[X, X', X'', X''', X'''']`.
    pub fn derivatives(&self, i: usize, x: f64) -> [f64; 5] {
        let mu = self.mu[i];
        let a = &self.coeffs[i];
        let phi = basis(mu, x);
        let mut out = [0.0; 5];
        let mut f = 1.0;
        for (k, o) in out.iter_mut().enumerate() {
            *o = f * (0..4).map(|j| a[j] * phi[k][j]).sum::<f64>();
            f *= mu;
        }
        out
    }

    /// X̃_i(x) (mode `i` 0-based).
    pub fn value(&self, i: usize, x: f64) -> f64 {
        self.derivatives(i, x)[0]
    }
}
