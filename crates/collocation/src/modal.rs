//! The presentation of the pencil λ² M + λ C + K as a system with identity
//! mass in discrete modal coordinates, without forming M⁻¹
//! (docs/model.md §15).
//!
//! With K₀ = K(Γ_l = 0) and a shift s, the compact problem
//! A = (K₀ + sM)⁻¹ M has eigenvalues ν and eigenvectors S; then
//! K₀ S = M S Λ with Λ = ν⁻¹ − s (a complex pair as a real 2 × 2 block),
//! and for any X
//!
//! ```text
//!     S⁻¹ M⁻¹ X S = (Λ + s) · S⁻¹ (K₀ + sM)⁻¹ X S,
//! ```
//!
//! because M⁻¹ = (M⁻¹K₀ + s)(K₀ + sM)⁻¹ and S⁻¹(M⁻¹K₀ + s) = (Λ + s)S⁻¹.
//! The large ν (the low, resolved roots) are computed to the accuracy of a
//! bounded problem, and the error of each row scales with its own Λ. The
//! modes are ordered by decreasing |Λ|.

use crate::pencil::{Operator, Pencil};
use faer::Mat;
use faer::linalg::solvers::Solve;
use pipedyn_flow::FlowLoading;
use pipedyn_numeric::faer_call;
use pipedyn_transform::Coefficient;

/// Shifts tried in turn: the first with a well-conditioned K₀ + sM wins
/// (s = 1 keeps a rigid-body mode, Λ = 0, invertible).
const SHIFTS: [f64; 3] = [1.0, 0.371, 2.93];

/// Largest accepted 1-norm condition number of K₀ + sM.
const MAX_SHIFTED_CONDITION: f64 = 1e12;

/// Largest accepted 1-norm condition number of the modal basis S.
pub(crate) const MAX_BASIS_CONDITION: f64 = 1e8;

/// The system in modal coordinates q = S⁻¹ y: M = I,
/// C(Γ_l) = Σ_c c(Γ_l) C̃_c, K(Γ_l) = Λ + Σ_c (c(Γ_l) − c(0)) K̃_c.
#[derive(Clone, Debug)]
pub(crate) struct Modal {
    /// Λ, block diagonal (1 × 1 blocks and 2 × 2 blocks of complex pairs).
    pub base: Mat<f64>,
    /// C̃_c = S⁻¹ M⁻¹ C_c S.
    pub damping: Operator,
    /// K̃_c = S⁻¹ M⁻¹ K_c S with c(0), flow-dependent parts only.
    pub stiffness: Vec<(Coefficient, Mat<f64>, f64)>,
    /// The 1-norm condition number of S.
    pub condition: f64,
}

/// The modal presentation of `pencil`, or `None` if no shift gives a
/// well-conditioned K₀ + sM, the eigensolver fails or S is
/// ill-conditioned (condition above [`MAX_BASIS_CONDITION`]).
pub(crate) fn modal(pencil: &Pencil, at_zero: &FlowLoading) -> Option<Modal> {
    let n = pencil.mass.nrows();
    let k0 = pencil.stiffness.at(at_zero, n, n);
    let (shift, lu) = SHIFTS.iter().find_map(|&s| {
        let shifted = &k0 + faer::Scale(s) * &pencil.mass;
        let lu = faer_call(|| shifted.partial_piv_lu());
        let id = Mat::<f64>::identity(n, n);
        let inv = faer_call(|| lu.solve(&id));
        let cond = norm1(&shifted) * norm1(&inv);
        (cond.is_finite() && cond <= MAX_SHIFTED_CONDITION).then_some((s, lu))
    })?;
    let a = faer_call(|| lu.solve(&pencil.mass));
    let evd = faer_call(|| a.eigen()).ok()?;
    let (u, nu) = (evd.U(), evd.S());
    // S: real eigenvectors, complex pairs as (Re, Im); `blocks` records
    // (column, ν) with ν = a + ib (b = 0 for a real one).
    let mut basis = Mat::<f64>::zeros(n, n);
    let mut blocks: Vec<(usize, f64, f64)> = Vec::with_capacity(n);
    let mut k = 0;
    while k < n {
        let z = nu[k];
        if z.im == 0.0 {
            let norm = (0..n).map(|i| u[(i, k)].re.powi(2)).sum::<f64>().sqrt();
            for i in 0..n {
                basis[(i, k)] = u[(i, k)].re / norm;
            }
            blocks.push((k, z.re, 0.0));
            k += 1;
        } else {
            // faer returns a conjugate pair as two consecutive eigenvalues.
            if k + 1 >= n || nu[k + 1].re != z.re || nu[k + 1].im != -z.im {
                return None;
            }
            let norm =
                (0..n).map(|i| u[(i, k)].norm_sqr()).sum::<f64>().sqrt() / std::f64::consts::SQRT_2;
            for i in 0..n {
                basis[(i, k)] = u[(i, k)].re / norm;
                basis[(i, k + 1)] = u[(i, k)].im / norm;
            }
            blocks.push((k, z.re, z.im));
            k += 2;
        }
    }
    if !basis.is_all_finite() {
        return None;
    }
    let basis_lu = faer_call(|| basis.partial_piv_lu());
    let id = Mat::<f64>::identity(n, n);
    let inverse = faer_call(|| basis_lu.solve(&id));
    let condition = norm1(&basis) * norm1(&inverse);
    if !(inverse.is_all_finite() && condition <= MAX_BASIS_CONDITION) {
        return None;
    }
    // The modes renumbered by decreasing |Λ| (a pair by its modulus).
    let lambda_of = |a: f64, b: f64| {
        let d = a * a + b * b;
        (a / d - shift).hypot(b / d)
    };
    // Largest |Λ| first: the companion is then graded downward, the order
    // in which its QR keeps the small roots accurate (measured: clamped–
    // free, γ = 10, Γ_l = 3, 48 points, 2e-8 relative in ascending order,
    // 1e-11 descending).
    blocks.sort_by(|x, y| lambda_of(y.1, y.2).total_cmp(&lambda_of(x.1, x.2)));
    let mut order_cols: Vec<usize> = Vec::with_capacity(n);
    let mut ordered: Vec<(usize, f64, f64)> = Vec::with_capacity(n);
    for &(c, a, b) in &blocks {
        ordered.push((order_cols.len(), a, b));
        order_cols.push(c);
        if b != 0.0 {
            order_cols.push(c + 1);
        }
    }
    let nk = order_cols.len();
    let s_ordered = Mat::from_fn(n, nk, |i, j| basis[(i, order_cols[j])]);
    let inv_ordered = Mat::from_fn(nk, n, |i, j| inverse[(order_cols[i], j)]);
    // Λ = ν⁻¹ − s, and (Λ + s) = ν⁻¹ applied to rows.
    let mut base = Mat::<f64>::zeros(nk, nk);
    for &(c, a, b) in &ordered {
        if b == 0.0 {
            base[(c, c)] = 1.0 / a - shift;
        } else {
            // [[a, b], [−b, a]]⁻¹ = [[a, −b], [b, a]] / (a² + b²).
            let d = a * a + b * b;
            base[(c, c)] = a / d - shift;
            base[(c, c + 1)] = -b / d;
            base[(c + 1, c)] = b / d;
            base[(c + 1, c + 1)] = a / d - shift;
        }
    }
    let scale_rows = |y: &mut Mat<f64>| {
        for &(c, a, b) in &ordered {
            if b == 0.0 {
                for j in 0..nk {
                    y[(c, j)] /= a;
                }
            } else {
                let d = a * a + b * b;
                for j in 0..nk {
                    let (p, q) = (y[(c, j)], y[(c + 1, j)]);
                    y[(c, j)] = (a * p - b * q) / d;
                    y[(c + 1, j)] = (b * p + a * q) / d;
                }
            }
        }
    };
    let similar = |x: &Mat<f64>| -> Mat<f64> {
        let xs = faer_call(|| x * &s_ordered);
        let y = faer_call(|| lu.solve(&xs));
        let mut y = faer_call(|| &inv_ordered * &y);
        scale_rows(&mut y);
        y
    };
    let damping = Operator {
        parts: pencil
            .damping
            .parts
            .iter()
            .map(|(c, m)| (*c, similar(m)))
            .collect(),
    };
    let stiffness = pencil
        .stiffness
        .parts
        .iter()
        .filter(|(c, _)| !matches!(c, Coefficient::Constant))
        .map(|(c, m)| (*c, similar(m), c.value(at_zero)))
        .collect();
    let modal = Modal {
        base,
        damping,
        stiffness,
        condition,
    };
    let finite = modal.base.is_all_finite()
        && modal.damping.parts.iter().all(|(_, m)| m.is_all_finite())
        && modal.stiffness.iter().all(|(_, m, _)| m.is_all_finite());
    finite.then_some(modal)
}

/// The 1-norm (largest column sum of |entries|); NaN if an entry is NaN.
pub(crate) fn norm1(x: &Mat<f64>) -> f64 {
    (0..x.ncols())
        .map(|j| (0..x.nrows()).map(|i| x[(i, j)].abs()).sum::<f64>())
        .fold(0.0_f64, |m, v| {
            if v.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.max(v)
            }
        })
}
