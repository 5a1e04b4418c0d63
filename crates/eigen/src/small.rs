//! Beam modes with μ ≤ [`KRYLOV_MU_MAX`]: rigid-body modes at μ = 0 and
//! low elastic roots (soft springs), in a basis that is analytic in ν = μ⁴
//! (docs/model.md §3 Boundary conditions).
//!
//! The exponential basis of [`crate::modes`] degenerates as μ → 0 (its four
//! functions all tend to 1 or x). Here the Krylov functions
//!
//! ```text
//!     F_j(ν, x) = Σ_k ν^k x^(4k+j) / (4k+j)!,   j = 0..3,
//! ```
//!
//! are used instead: F = (1, x, x²/2, x³/6) at ν = 0, F_j' = F_(j−1) and
//! F_0' = ν F_3, so F_j'''' = ν F_j exactly. All series terms are positive
//! for ν ≥ 0: no cancellation.
//!
//! With B(ν) the 4 × 4 matrix of the end relations on F (rows normalized to
//! unit max coefficient), B(0) = P holds the relations on the cubics. Its
//! null space N (dimension z, from an SVD with relative tolerance
//! [`RIGID_TOL`]) gives the rigid-body modes. The other roots near 0 are the
//! zeros of the deflated determinant
//!
//! ```text
//!     E(ν) = det [ B(ν) W | Q(ν) N ],   Q(ν) = (B(ν) − P)/ν (exact series),
//! ```
//!
//! (W the rest of the right singular vectors; det B(ν)[W N] = ν^z E(ν)), which
//! has no trivial zero at ν = 0. E is scanned on ν = 0 and a geometric grid of
//! ratio 2 from 2⁻⁶⁴ MU_SCAN_START⁴ to KRYLOV_MU_MAX⁴, and roots are polished
//! with Brent's method. The range overlaps the exponential scan (from
//! [`MU_SCAN_START`], step π/8), which can miss two roots closer than π/8
//! just above its start; `solve` cross-checks the two. Springs on free or guided ends give at most two such roots
//! (one per rigid-body mode they restrain), which to leading order are the
//! eigenvalues of a 2 × 2 stiffness matrix K_11 = κ_0 + κ_1,
//! K_22 = 3(κ_0 + κ_1) + 12(λ_0 + λ_1): they are at least a factor 3 apart,
//! so the grid of ratio 2 separates them.

use crate::boundary::BoundaryCondition;
use crate::error::EigenError;
use crate::minors::{cofactors, det4};
use pipedyn_numeric::brent;

/// Where the exponential-basis root scan starts. μ = 0 is a trivial root of
/// its determinant (the basis degenerates), so roots below this, including
/// rigid-body modes at μ = 0, are found in the Krylov basis instead, whose
/// scan runs up to [`KRYLOV_MU_MAX`] (see [`ModeBasis`](crate::ModeBasis) and docs/model.md §3
/// Boundary conditions).
pub const MU_SCAN_START: f64 = 0.25;

/// Upper end of the Krylov-basis scan. The basis is well conditioned there
/// (its functions grow like cosh μ ≤ 3.8), and every root that two
/// soft springs can bring close together lies below it.
pub const KRYLOV_MU_MAX: f64 = 2.0;

/// A singular value of the relations on the cubics below `RIGID_TOL` times
/// the largest is a rigid-body mode (μ = 0). Only a spring that soft
/// (κ or λ ≲ 1e-12, rounding level of the rows) has its μ⁴ ≲ 1e-11
/// reported as 0; stiffer ones are found as roots.
pub const RIGID_TOL: f64 = 1e-12;

/// Number of halvings of ν below MU_SCAN_START⁴ covered by the grid.
const GRID_OCTAVES: i32 = 64;

/// A mode in the Krylov basis: X = Σ a_j F_j(ν, x).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct KrylovMode {
    pub nu: f64,
    pub a: [f64; 4],
}

/// F_j(ν, x) (`tail = false`) or F̂_j = (F_j − x^j/j!)/ν (`tail = true`),
/// j = 0..3, by their series.
fn series(nu: f64, x: f64, tail: bool) -> [f64; 4] {
    let mut out = [0.0; 4];
    if x == 0.0 {
        // F_j(ν, 0) = δ_j0, F̂_j(ν, 0) = 0.
        if !tail {
            out[0] = 1.0;
        }
        return out;
    }
    let x4 = x.powi(4);
    for (j, o) in out.iter_mut().enumerate() {
        // term_k = ν^k x^(4k+j)/(4k+j)!; the tail skips k = 0 and divides by ν.
        let mut term = x.powi(j as i32) / (1..=j).product::<usize>() as f64;
        let mut k = 0;
        if tail {
            term *= x4 / ((j + 1) * (j + 2) * (j + 3) * (j + 4)) as f64;
            k = 1;
        }
        let mut sum = term;
        for _ in 0..60 {
            let d = (4 * k + j) as f64;
            term *= nu * x4 / ((d + 1.0) * (d + 2.0) * (d + 3.0) * (d + 4.0));
            sum += term;
            k += 1;
            if term.abs() <= 1e-18 * sum.abs() {
                break;
            }
        }
        *o = sum;
    }
    out
}

/// The four normalized relation rows: top (σ = −1) then bottom (σ = +1).
fn normalized_rows(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
) -> Result<[([f64; 4], f64, f64); 4], EigenError> {
    let mut out = [([0.0; 4], 0.0, 0.0); 4];
    for (e, (bc, x, sigma)) in [(top, 0.0, -1.0), (bottom, 1.0, 1.0)]
        .into_iter()
        .enumerate()
    {
        let rel = bc.relations(0.0);
        for (i, row) in rel.iter().enumerate() {
            let scale = row.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            if !(scale.is_finite() && scale > 0.0) || row.iter().any(|v| v.is_nan()) {
                return Err(EigenError::DegenerateRelations {
                    model: bc.name().to_string(),
                    mu: 0.0,
                });
            }
            let mut r = [0.0; 4];
            let mut s = 1.0;
            for k in 0..4 {
                r[k] = row[k] / scale * s;
                s *= sigma;
            }
            out[2 * e + i] = (r, x, sigma);
        }
    }
    Ok(out)
}

/// B(ν) and Q(ν) = (B(ν) − B(0))/ν on the Krylov basis, from one series
/// evaluation per end: F_j = x^j/j! + ν F̂_j, and the m-th derivative of F_j
/// is F_(j−m) for m ≤ j, ν F_(j−m+4) once the chain wraps (its Q part drops
/// the x^j/j! term, or the factor ν).
fn matrices(rows: &[([f64; 4], f64, f64); 4], nu: f64) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
    let mut b = [[0.0; 4]; 4];
    let mut q = [[0.0; 4]; 4];
    let fact = [1.0, 1.0, 2.0, 6.0];
    for (i, (r, x, _)) in rows.iter().enumerate() {
        let fhat = series(nu, *x, true);
        let f: [f64; 4] = std::array::from_fn(|j| x.powi(j as i32) / fact[j] + nu * fhat[j]);
        for j in 0..4 {
            let (mut bij, mut qij) = (0.0, 0.0);
            for m in 0..4 {
                if m <= j {
                    bij += r[m] * f[j - m];
                    qij += r[m] * fhat[j - m];
                } else {
                    bij += r[m] * nu * f[j + 4 - m];
                    qij += r[m] * f[j + 4 - m];
                }
            }
            b[i][j] = bij;
            q[i][j] = qij;
        }
    }
    (b, q)
}

/// One-sided Jacobi SVD of a 4 × 4 matrix: right singular vectors (columns
/// of the returned V) and singular values, sorted by decreasing value.
fn svd4(a: &[[f64; 4]; 4]) -> ([[f64; 4]; 4], [f64; 4]) {
    let mut u = *a;
    let mut v = [[0.0; 4]; 4];
    for (k, row) in v.iter_mut().enumerate() {
        row[k] = 1.0;
    }
    for _ in 0..60 {
        let mut rotated = false;
        for p in 0..4 {
            for q in p + 1..4 {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for row in &u {
                    alpha += row[p] * row[p];
                    beta += row[q] * row[q];
                    gamma += row[p] * row[q];
                }
                if gamma.abs() <= 1e-300 || gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let t = if zeta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for m in [&mut u, &mut v] {
                    for row in m.iter_mut() {
                        let (x, y) = (row[p], row[q]);
                        row[p] = c * x - s * y;
                        row[q] = s * x + c * y;
                    }
                }
            }
        }
        if !rotated {
            break;
        }
    }
    let sig: [f64; 4] = std::array::from_fn(|j| u.iter().map(|r| r[j] * r[j]).sum::<f64>().sqrt());
    let mut order = [0, 1, 2, 3];
    order.sort_by(|&i, &j| sig[j].total_cmp(&sig[i]));
    let vs = std::array::from_fn(|i| std::array::from_fn(|j| v[i][order[j]]));
    (vs, order.map(|j| sig[j]))
}

/// Column `j` of a 4 × 4 matrix.
fn col(m: &[[f64; 4]; 4], j: usize) -> [f64; 4] {
    std::array::from_fn(|i| m[i][j])
}

fn mat_vec(m: &[[f64; 4]; 4], v: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| (0..4).map(|j| m[i][j] * v[j]).sum())
}

/// ∫₀¹ F_i F_j dx at ν = 0: 1/((i + j + 1) i! j!).
fn poly_inner(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let fact = [1.0, 1.0, 2.0, 6.0];
    let mut s = 0.0;
    for i in 0..4 {
        for j in 0..4 {
            s += a[i] * b[j] / ((i + j + 1) as f64 * fact[i] * fact[j]);
        }
    }
    s
}

/// Rigid-body modes from the null vectors: ordered by increasing polynomial
/// degree (an echelon form from the x³ coefficient down), orthonormalized in
/// L²(0, 1) in that order, leading coefficient positive. So free–free gives
/// 1 and √12 (x − ½).
fn rigid_modes(null: &[[f64; 4]]) -> Vec<KrylovMode> {
    let mut vs: Vec<[f64; 4]> = null.to_vec();
    let mut degree = vec![0usize; vs.len()];
    let mut free_rows: Vec<usize> = (0..vs.len()).collect();
    for k in (0..4).rev() {
        let Some(&p) = free_rows
            .iter()
            .max_by(|&&a, &&b| vs[a][k].abs().total_cmp(&vs[b][k].abs()))
        else {
            break;
        };
        let norm = vs[p].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if vs[p][k].abs() <= 1e-10 * norm {
            continue;
        }
        degree[p] = k;
        free_rows.retain(|&r| r != p);
        let pivot = vs[p];
        for &r in &free_rows {
            let f = vs[r][k] / pivot[k];
            for m in 0..4 {
                vs[r][m] -= f * pivot[m];
            }
            vs[r][k] = 0.0;
        }
    }
    let mut order: Vec<usize> = (0..vs.len()).collect();
    order.sort_by_key(|&i| degree[i]);
    let mut out: Vec<[f64; 4]> = Vec::new();
    for &i in &order {
        let mut v = vs[i];
        for u in &out {
            let p = poly_inner(u, &v);
            for m in 0..4 {
                v[m] -= p * u[m];
            }
        }
        let n = poly_inner(&v, &v).sqrt();
        let lead = v[degree[i]];
        let s = if lead < 0.0 { -1.0 / n } else { 1.0 / n };
        out.push(v.map(|c| c * s));
    }
    out.into_iter().map(|a| KrylovMode { nu: 0.0, a }).collect()
}

/// Rigid-body modes (ν = 0, first) and every root with 0 < μ ≤ [`KRYLOV_MU_MAX`],
/// ascending, with unnormalized Krylov coefficients for the latter.
///
/// With `scan = false` only the rigid-body modes are returned (for models
/// whose relations change with μ, which the Krylov scan cannot follow).
pub(crate) fn small_modes(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    scan: bool,
) -> Result<Vec<KrylovMode>, EigenError> {
    let rows = normalized_rows(top, bottom)?;
    let (p, q0) = matrices(&rows, 0.0);
    let (v, sig) = svd4(&p);
    let z = sig.iter().filter(|&&s| s <= RIGID_TOL * sig[0]).count();
    if z > 2 || !(sig[0].is_finite() && sig[0] > 0.0) {
        return Err(EigenError::DegenerateRelations {
            model: format!("{} / {}", top.name(), bottom.name()),
            mu: 0.0,
        });
    }
    let null: Vec<[f64; 4]> = (4 - z..4).map(|j| col(&v, j)).collect();
    let mut out = rigid_modes(&null);
    if !scan {
        return Ok(out);
    }

    // Deflated matrix M(ν): column j is B(ν) v_j = P v_j + ν Q v_j divided
    // by σ_j + ν (O(1) at every ν, accurate when σ_j is small: a soft
    // spring), or Q v_j for a rigid-body direction (P v_j = 0), where
    // det B(ν) V = ν^z Π(σ_j + ν) E(ν).
    let deflated = |nu: f64| -> [[f64; 4]; 4] {
        let q = if nu == 0.0 { q0 } else { matrices(&rows, nu).1 };
        let mut m = [[0.0; 4]; 4];
        for j in 0..4 {
            let vj = col(&v, j);
            let qv = mat_vec(&q, &vj);
            let c: [f64; 4] = if j < 4 - z {
                let pv = mat_vec(&p, &vj);
                std::array::from_fn(|i| (pv[i] + nu * qv[i]) / (sig[j] + nu))
            } else {
                qv
            };
            for i in 0..4 {
                m[i][j] = c[i];
            }
        }
        m
    };
    let e = |nu: f64| det4(&deflated(nu));
    let m0 = deflated(0.0);
    let e0 = det4(&m0);
    let hadamard: f64 = (0..4)
        .map(|j| col(&m0, j).iter().map(|x| x * x).sum::<f64>().sqrt())
        .product();
    if e0.is_nan() || e0.abs() <= 1e-12 * hadamard {
        return Err(EigenError::SmallRoots {
            top: top.describe(),
            bottom: bottom.describe(),
            reason: format!(
                "mu = 0 is a root of higher multiplicity than the {z} rigid-body mode(s) \
                 the end relations admit (ends that are not self-adjoint)"
            ),
        });
    }
    let lowest = MU_SCAN_START.powi(4) * 2f64.powi(-GRID_OCTAVES);
    let highest = KRYLOV_MU_MAX.powi(4);
    let mut grid = vec![0.0];
    let mut nu = lowest;
    while nu < highest {
        grid.push(nu);
        nu *= 2.0;
    }
    grid.push(highest);
    let mut a = grid[0];
    let mut fa = e0;
    for &b in &grid[1..] {
        let fb = e(b);
        if fb.is_nan() {
            return Err(EigenError::DegenerateRelations {
                model: format!("{} / {}", top.name(), bottom.name()),
                mu: b.powf(0.25),
            });
        }
        let root = if fb == 0.0 {
            Some(b)
        } else if fa.signum() != fb.signum() {
            brent(&e, a, b, fa, fb, 0.0).ok()
        } else {
            None
        };
        if let Some(nu) = root {
            out.push(KrylovMode {
                nu,
                a: deflated_null_vector(&deflated(nu), &v, &sig, z, nu),
            });
        }
        a = b;
        fa = fb;
    }
    Ok(out)
}

/// Krylov coefficients of the null vector of B(ν) from one of the deflated
/// matrix M(ν): M y = 0 ⇒ a = Σ_j y_j v_j / (σ_j + ν), or y_j v_j / ν for a
/// rigid-body direction.
fn deflated_null_vector(
    m: &[[f64; 4]; 4],
    v: &[[f64; 4]; 4],
    sig: &[f64; 4],
    z: usize,
    nu: f64,
) -> [f64; 4] {
    let mut best = [0.0; 4];
    let mut best_norm = -1.0;
    for k in 0..4 {
        let y = cofactors(m, k);
        let norm = y.iter().map(|x| x * x).sum::<f64>();
        if norm > best_norm {
            best = y;
            best_norm = norm;
        }
    }
    let mut a = [0.0; 4];
    for (j, yj) in best.iter().enumerate() {
        let w = if j < 4 - z {
            yj / (sig[j] + nu)
        } else {
            yj / nu
        };
        for i in 0..4 {
            a[i] += w * v[i][j];
        }
    }
    a
}

/// X^(m)(x), m = 0..=4, of a Krylov-basis mode.
pub(crate) fn krylov_derivatives(mode: &KrylovMode, x: f64) -> [f64; 5] {
    let f = series(mode.nu, x, false);
    std::array::from_fn(|m| {
        (0..4)
            .map(|j| {
                // F_j^(m) = F_(j−m), or ν F_(j+4−m) once the chain wraps.
                let d = if m <= j {
                    f[j - m]
                } else {
                    mode.nu * f[j + 4 - m]
                };
                mode.a[j] * d
            })
            .sum()
    })
}
