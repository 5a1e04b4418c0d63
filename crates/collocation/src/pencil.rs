//! Assembly of the collocated pencil λ² M + λ C(Γ_l) + K(Γ_l) and the
//! exact elimination of the relations without a time derivative
//! (docs/model.md §15).

use crate::error::CollocationError;
use crate::rows::{Row, Side};
use crate::segments::Segment;
use faer::Mat;
use pipedyn_flow::FlowLoading;
use pipedyn_numeric::faer_call;
use pipedyn_transform::{Coefficient, StrongPart, Target};

/// A sum Σ_c coefficient_c(Γ_l) × X_c: one matrix per flow dependence
/// (the named coefficients merged, each `Custom` one kept apart).
#[derive(Clone, Debug, Default)]
pub(crate) struct Operator {
    /// The (coefficient, matrix) pairs.
    pub parts: Vec<(Coefficient, Mat<f64>)>,
}

/// Whether two coefficients are the same named flow dependence.
fn same(a: &Coefficient, b: &Coefficient) -> bool {
    matches!(
        (a, b),
        (Coefficient::Constant, Coefficient::Constant)
            | (Coefficient::VelocitySqSum, Coefficient::VelocitySqSum)
            | (Coefficient::CoriolisSum, Coefficient::CoriolisSum)
            | (Coefficient::Gravity, Coefficient::Gravity)
    )
}

impl Operator {
    /// The matrix of `coefficient` (created zero, `rows` × `cols`, if new).
    fn slot(&mut self, coefficient: Coefficient, rows: usize, cols: usize) -> &mut Mat<f64> {
        let i = match self.parts.iter().position(|(c, _)| same(c, &coefficient)) {
            Some(i) => i,
            None => {
                self.parts.push((coefficient, Mat::zeros(rows, cols)));
                self.parts.len() - 1
            }
        };
        &mut self.parts[i].1
    }

    /// The operator at `load`.
    pub fn at(&self, load: &FlowLoading, rows: usize, cols: usize) -> Mat<f64> {
        let mut out = Mat::zeros(rows, cols);
        for (c, m) in &self.parts {
            let v = c.value(load);
            if v != 0.0 {
                out += faer::Scale(v) * m;
            }
        }
        out
    }

    /// Each part with its matrix mapped.
    fn map(&self, f: impl Fn(&Mat<f64>) -> Mat<f64>) -> Self {
        Self {
            parts: self.parts.iter().map(|(c, m)| (*c, f(m))).collect(),
        }
    }
}

/// The reduced pencil λ² M + λ C + K on the coordinates y of the null
/// space of the static rows (u = Z y): square, of order
/// Σ n_s + (number of rows with a mass part).
#[derive(Clone, Debug)]
pub(crate) struct Pencil {
    /// M (constant: flow-dependent mass parts are refused).
    pub mass: Mat<f64>,
    /// C(Γ_l).
    pub damping: Operator,
    /// K(Γ_l).
    pub stiffness: Operator,
}

/// One interior part of a term, with the term's name.
pub(crate) type NamedPart = (&'static str, StrongPart);

/// Largest accepted condition number of the static rows' block (from the
/// diagonal of its triangular factor, rows scaled to unit max norm).
const MAX_STATIC_CONDITION: f64 = 1e12;

/// Assembles the pencil on `segments` with the paper's terms, the extra
/// interior `parts` and the end/junction `rows`, and eliminates the rows
/// without a time derivative exactly (orthonormal null-space basis Z).
pub(crate) fn assemble(
    segments: &[Segment],
    parts: &[NamedPart],
    rows: &[Row],
) -> Result<Pencil, CollocationError> {
    let nu: usize = segments.iter().map(Segment::width).sum();
    let equations: usize = segments.iter().map(|s| s.basis.len()).sum();
    let mut mass = Mat::<f64>::zeros(nu, nu);
    let mut damping = Operator::default();
    let mut stiffness = Operator::default();
    let mut row = 0;
    for seg in segments {
        let b = &seg.basis;
        let (n, off, width) = (b.len(), seg.offset, seg.width());
        for k in 0..n {
            let x = b.nodes[k];
            let w = |m: usize, j: usize| b.at_nodes[m][(k, j)];
            for j in 0..width {
                let col = off + j;
                // w'''' + ΣΓ² w'' + 2 ΣΓ√β ẇ' + ẅ + γ[(x − 1) w'' + w'].
                stiffness.slot(Coefficient::Constant, nu, nu)[(row, col)] += w(4, j);
                stiffness.slot(Coefficient::VelocitySqSum, nu, nu)[(row, col)] += w(2, j);
                stiffness.slot(Coefficient::Gravity, nu, nu)[(row, col)] +=
                    (x - 1.0) * w(2, j) + w(1, j);
                damping.slot(Coefficient::CoriolisSum, nu, nu)[(row, col)] += 2.0 * w(1, j);
                mass[(row, col)] += w(0, j);
            }
            for (term, part) in parts {
                let a = part.factor * part.profile.at(x);
                if a == 0.0 {
                    continue;
                }
                if !a.is_finite() {
                    return Err(CollocationError::UnsupportedTerm {
                        term: term.to_string(),
                        reason: format!(
                            "its profile is not finite at x = {}",
                            pipedyn_numeric::display_number(x)
                        ),
                    });
                }
                let target = match part.target {
                    Target::Mass => &mut mass,
                    Target::Damping => damping.slot(part.coefficient, nu, nu),
                    Target::Stiffness => stiffness.slot(part.coefficient, nu, nu),
                };
                for j in 0..width {
                    target[(row, off + j)] += a * w(part.derivative, j);
                }
            }
            row += 1;
        }
    }
    debug_assert_eq!(row, equations);
    // The end and junction rows, after the equations.
    let mut statics: Vec<usize> = Vec::new();
    for r in rows {
        for e in &r.entries {
            let seg = &segments[e.segment];
            let at = match e.side {
                Side::Left => &seg.basis.at_left[e.derivative],
                Side::Right => &seg.basis.at_right[e.derivative],
            };
            let target = match e.target {
                Target::Mass => &mut mass,
                Target::Damping => damping.slot(e.coefficient, nu, nu),
                Target::Stiffness => stiffness.slot(e.coefficient, nu, nu),
            };
            for (j, v) in at.iter().enumerate() {
                target[(row, seg.offset + j)] += e.value * v;
            }
        }
        if !r.has_mass() {
            statics.push(row);
        }
        row += 1;
    }
    debug_assert_eq!(row, nu);
    let is_static = |i: usize| statics.binary_search(&i).is_ok();
    let dynamic: Vec<usize> = (0..nu).filter(|&i| !is_static(i)).collect();
    // The static rows (constant, λ-free: checked by the caller), scaled.
    let k_const = stiffness.at(&zero_loading(), nu, nu);
    let mut b = Mat::<f64>::zeros(statics.len(), nu);
    for (r, &i) in statics.iter().enumerate() {
        let s = (0..nu).fold(0.0_f64, |m, j| m.max(k_const[(i, j)].abs()));
        if !(s.is_finite() && s > 0.0) {
            return Err(CollocationError::SingularBoundary {
                condition: f64::INFINITY,
            });
        }
        for j in 0..nu {
            b[(r, j)] = k_const[(i, j)] / s;
        }
    }
    let z = null_space(&b)?;
    let reduce = |m: &Mat<f64>| {
        let rows_d = Mat::from_fn(dynamic.len(), nu, |r, j| m[(dynamic[r], j)]);
        faer_call(|| &rows_d * &z)
    };
    let pencil = Pencil {
        mass: reduce(&mass),
        damping: damping.map(reduce),
        stiffness: stiffness.map(reduce),
    };
    let finite = pencil.mass.is_all_finite()
        && pencil.damping.parts.iter().all(|(_, m)| m.is_all_finite())
        && pencil
            .stiffness
            .parts
            .iter()
            .all(|(_, m)| m.is_all_finite());
    if !finite {
        return Err(CollocationError::NotFinite);
    }
    Ok(pencil)
}

/// A loading with every named coefficient zero (only `Constant` parts
/// count): the static rows are constant, so this is their value.
fn zero_loading() -> FlowLoading {
    FlowLoading {
        velocity_sq_sum: 0.0,
        coriolis_sum: 0.0,
        gravity: 0.0,
    }
}

/// An orthonormal basis Z (columns) of the null space of the r × n matrix
/// `b` of full row rank: Householder QR of bᵀ, Z = Q[:, r..]. Fails with
/// [`CollocationError::SingularBoundary`] if the triangular factor's
/// diagonal spans more than [`MAX_STATIC_CONDITION`].
fn null_space(b: &Mat<f64>) -> Result<Mat<f64>, CollocationError> {
    let (r, n) = (b.nrows(), b.ncols());
    let mut a = b.transpose().to_owned(); // n × r
    let mut reflectors: Vec<Vec<f64>> = Vec::with_capacity(r);
    let (mut dmin, mut dmax) = (f64::INFINITY, 0.0_f64);
    for k in 0..r {
        let norm = (k..n).map(|i| a[(i, k)].powi(2)).sum::<f64>().sqrt();
        let alpha = if a[(k, k)] >= 0.0 { -norm } else { norm };
        let mut v: Vec<f64> = (k..n).map(|i| a[(i, k)]).collect();
        v[0] -= alpha;
        let vn = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if vn > 0.0 {
            v.iter_mut().for_each(|x| *x /= vn);
            for j in k..r {
                let d: f64 = (k..n).map(|i| v[i - k] * a[(i, j)]).sum();
                for i in k..n {
                    a[(i, j)] -= 2.0 * v[i - k] * d;
                }
            }
        }
        dmin = dmin.min(alpha.abs());
        dmax = dmax.max(alpha.abs());
        reflectors.push(v);
    }
    let condition = if r == 0 { 1.0 } else { dmax / dmin };
    if !(condition.is_finite() && condition <= MAX_STATIC_CONDITION) {
        return Err(CollocationError::SingularBoundary { condition });
    }
    let mut z = Mat::from_fn(n, n - r, |i, j| f64::from(u8::from(i == j + r)));
    for (k, v) in reflectors.iter().enumerate().rev() {
        for j in 0..n - r {
            let d: f64 = (k..n).map(|i| v[i - k] * z[(i, j)]).sum();
            if d != 0.0 {
                for i in k..n {
                    z[(i, j)] -= 2.0 * v[i - k] * d;
                }
            }
        }
    }
    Ok(z)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Z spans the null space and is orthonormal (a random-ish 3 × 7).
    #[test]
    fn null_space_is_orthonormal_and_annihilated() {
        let b = Mat::from_fn(3, 7, |i, j| {
            ((i * 7 + j) as f64 * 0.7).sin() + (i == j) as u8 as f64
        });
        let z = null_space(&b).unwrap();
        let bz = &b * &z;
        assert!(bz.norm_max() < 1e-14, "{}", bz.norm_max());
        let ztz = z.transpose() * &z;
        let id = Mat::<f64>::identity(4, 4);
        assert!((ztz - id).norm_max() < 1e-14);
    }
}
