//! The collocation system M q'' + C q' + K q = 0 with the boundary values
//! eliminated (docs/model.md §15).

use crate::chebyshev::{differentiation, nodes};
use crate::error::CollocationError;
use faer::Mat;
use faer::linalg::solvers::Solve;
use pipedyn_eigen::BoundaryCondition;
use pipedyn_flow::{FlowLoading, TwoPhaseState};
use pipedyn_numeric::faer_call;
use pipedyn_transform::{Coefficient, End, SystemFamily, Target, Term, TruncatedSystem};
use std::sync::Arc;

/// Fewest collocation points accepted (N + 1 nodes, ends included).
pub const MIN_POINTS: usize = 16;
/// Most collocation points accepted: past ~100 the fourth-derivative
/// matrix (norm ∝ N⁸) leaves too few digits for the lowest roots.
pub const MAX_POINTS: usize = 96;
/// Default number of collocation points: Γ_l,cr of the paper's cases is
/// converged to rounding (≈ 1e-10) from 24 points on, and 32 resolve the
/// lowest five orders to 1e-7 (docs/benchmarks-by-hand.md).
pub const DEFAULT_POINTS: usize = 32;

/// Wavenumbers at which an end's relations are compared; any difference
/// means the model is not a fixed relation among X..X''' (μ is GITT's
/// auxiliary parameter, foreign to the equation of motion).
const MU_PROBES: [f64; 2] = [1.0, 7.3];
/// Relative difference above which two probes count as different.
const MU_RTOL: f64 = 1e-12;
/// Largest accepted condition number of the (row-scaled) 4 × 4 block that
/// determines the four eliminated values.
const MAX_BOUNDARY_CONDITION: f64 = 1e12;

/// Chebyshev collocation of the dimensionless equation of motion
/// (docs/model.md §2) bound to a flow state: a [`SystemFamily`] whose
/// coordinates are discrete modal amplitudes q = S⁻¹ w_i of the deflections
/// w_i at the interior nodes x_2 … x_{N−2} (S: eigenvectors of K₀, see
/// below).
///
/// With N + 1 Chebyshev–Gauss–Lobatto nodes, the four boundary relations
/// replace the equation at x_0, x_1 (top) and x_{N−1}, x_N (bottom) and are
/// solved for those four values, w_b = T w_i. On the remaining N − 3 nodes
/// the equation reads
///
/// ```text
///     w_i'' + C w_i' + K w_i = 0,   M = I,
///     C = 2 (Σ Γ_k √β_k) D̂₁,
///     K = D̂₄ + (Σ Γ_k²) D̂₂ + γ (diag(x − 1) D̂₂ + D̂₁),   D̂ₘ = Dₘ[i, i] + Dₘ[i, b] T,
/// ```
///
/// an ordinary system with identity mass (no infinite roots). The model
/// stores it in the coordinates q = S⁻¹ w_i, S the eigenvectors of
/// K₀ = K(Γ_l = 0) (an exact similarity: the same roots, better
/// conditioned). It is not symmetric, so the stability solver takes its
/// general path. Units:
/// dimensionless throughout (x = x*/L, τ of docs/model.md §2).
#[derive(Clone, Debug)]
pub struct CollocationModel {
    points: usize,
    x: Vec<f64>,
    d1: Mat<f64>,
    d2: Mat<f64>,
    base_stiffness: Mat<f64>,
    /// Γ_l-independent damping of the extra terms (S⁻¹ΣS), if any.
    extra_damping: Option<Mat<f64>>,
    state: TwoPhaseState,
}

impl CollocationModel {
    /// Discretizes with `points` Chebyshev nodes (ends included,
    /// between [`MIN_POINTS`] and [`MAX_POINTS`]) between the `top` (x = 0) and
    /// `bottom` (x = 1) end conditions, bound to `state`.
    ///
    /// Fails if `points` is out of range (field `solver.points`), if an end's
    /// relations depend on μ, or if the boundary rows are degenerate.
    pub fn new(
        top: &dyn BoundaryCondition,
        bottom: &dyn BoundaryCondition,
        points: usize,
        state: TwoPhaseState,
    ) -> Result<Self, CollocationError> {
        Self::with_terms(top, bottom, points, state, &[])
    }

    /// [`Self::new`] with extra terms of the equation (docs/model.md §13)
    /// beside the paper's, each through its strong form
    /// ([`Term::strong_form`]): a(x) ∂ᵐw/∂xᵐ on the interior nodes, with the
    /// same boundary elimination.
    ///
    /// Fails with [`CollocationError::UnsupportedTerm`], naming the term, if
    /// a term has no strong form, has a part with a Γ_l-dependent
    /// coefficient or on the mass (collocation keeps M = I, and its Γ_l,cr
    /// test needs K = K₀ + (ΣΓ_k²) D̂₂), a derivative above 4, or needs
    /// w = 0 at an end whose relations do not fix it.
    pub fn with_terms(
        top: &dyn BoundaryCondition,
        bottom: &dyn BoundaryCondition,
        points: usize,
        state: TwoPhaseState,
        terms: &[Arc<dyn Term>],
    ) -> Result<Self, CollocationError> {
        if !(MIN_POINTS..=MAX_POINTS).contains(&points) {
            return Err(CollocationError::OutOfRange {
                field: "solver.points".into(),
                value: points as f64,
                expected: "an integer in [16, 96]",
            });
        }
        let top_rows = fixed_relations(top, "top")?;
        let bottom_rows = fixed_relations(bottom, "bottom")?;
        let n = points - 1;
        let np = points;
        let x = nodes(n);
        let d = differentiation(n);
        // Row of the m-th derivative at node k in the outward coordinate s:
        // s = −x at the top (odd derivatives flip sign), s = x − 1 at the bottom.
        let derivative_row = |m: usize, k: usize, sign: f64| -> Vec<f64> {
            (0..np)
                .map(|j| match m {
                    0 => f64::from(u8::from(j == k)),
                    _ => sign.powi(m as i32) * d[m - 1][(k, j)],
                })
                .collect()
        };
        let mut rows: Vec<Vec<f64>> = Vec::with_capacity(4);
        for (rel, k, sign) in [
            (&top_rows[0], 0, -1.0),
            (&top_rows[1], 0, -1.0),
            (&bottom_rows[0], n, 1.0),
            (&bottom_rows[1], n, 1.0),
        ] {
            let mut row = vec![0.0; np];
            for (m, &cm) in rel.iter().enumerate() {
                if cm != 0.0 {
                    for (r, v) in row.iter_mut().zip(derivative_row(m, k, sign)) {
                        *r += cm * v;
                    }
                }
            }
            // Scale each row to unit max norm: derivative rows grow like N^2m.
            let s = row.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
            if s > 0.0 {
                row.iter_mut().for_each(|v| *v /= s);
            }
            rows.push(row);
        }
        let boundary = [0, 1, n - 1, n];
        let interior: Vec<usize> = (2..n - 1).collect();
        let ni = interior.len();
        let rb = Mat::from_fn(4, 4, |r, c| rows[r][boundary[c]]);
        let ri = Mat::from_fn(4, ni, |r, c| rows[r][interior[c]]);
        let condition = condition_estimate(&rb);
        if !(condition.is_finite() && condition <= MAX_BOUNDARY_CONDITION) {
            return Err(CollocationError::SingularBoundary { condition });
        }
        let t = faer_call(|| rb.partial_piv_lu().solve(&ri));
        let t = Mat::from_fn(4, ni, |r, c| -t[(r, c)]);
        // D̂ = D[i, i] + D[i, b] T.
        let reduce = |dm: &Mat<f64>| {
            Mat::from_fn(ni, ni, |r, c| {
                let ir = interior[r];
                let mut v = dm[(ir, interior[c])];
                for (k, &b) in boundary.iter().enumerate() {
                    v += dm[(ir, b)] * t[(k, c)];
                }
                v
            })
        };
        let d1 = reduce(&d[0]);
        let d2 = reduce(&d[1]);
        let d4 = reduce(&d[3]);
        let xi: Vec<f64> = interior.iter().map(|&k| x[k]).collect();
        let gamma = state.gamma();
        let mut base_stiffness = Mat::from_fn(ni, ni, |r, c| {
            d4[(r, c)] + gamma * ((xi[r] - 1.0) * d2[(r, c)] + d1[(r, c)])
        });
        let mut extra_damping: Option<Mat<f64>> = None;
        for term in terms {
            let refuse = |reason: &str| CollocationError::UnsupportedTerm {
                term: term.name().to_string(),
                reason: reason.to_string(),
            };
            let form = term
                .strong_form()
                .ok_or_else(|| refuse("it has no strong (pointwise) form"))?;
            if !term.constraints().is_empty() || !form.points.is_empty() {
                return Err(refuse(
                    "a point term (this formulation has no interior points)",
                ));
            }
            for end in &form.ends {
                let rows = match end.end {
                    End::Top => &top_rows,
                    End::Bottom => &bottom_rows,
                };
                if !fixes_value(rows) {
                    return Err(refuse(
                        "a part of an end relation at an end that lets w move (this formulation keeps the end's own relations)",
                    ));
                }
            }
            for part in form.interior {
                if !matches!(part.coefficient, Coefficient::Constant) {
                    return Err(refuse("a part with a flow-dependent coefficient"));
                }
                if part.derivative > 4 {
                    return Err(refuse("a derivative of order above 4"));
                }
                let dm = match part.derivative {
                    0 => Mat::<f64>::identity(ni, ni),
                    m => reduce(&d[m - 1]),
                };
                let op = Mat::from_fn(ni, ni, |r, c| {
                    part.factor * part.profile.at(xi[r]) * dm[(r, c)]
                });
                match part.target {
                    Target::Stiffness => base_stiffness += &op,
                    Target::Damping => match extra_damping.as_mut() {
                        Some(c) => *c += &op,
                        None => extra_damping = Some(op),
                    },
                    Target::Mass => {
                        return Err(refuse("a mass part (collocation keeps M = I)"));
                    }
                }
            }
        }
        if extra_damping.as_ref().is_some_and(|c| !c.is_all_finite()) {
            return Err(CollocationError::NotFinite);
        }
        if !(base_stiffness.is_all_finite() && d2.is_all_finite()) {
            return Err(CollocationError::NotFinite);
        }
        // Discrete modal coordinates q = S⁻¹ w_i (see `modal_basis`): the
        // same roots, better conditioned.
        let (basis, inverse) = modal_basis(&base_stiffness);
        let similar = |m: &Mat<f64>| faer_call(|| &inverse * &(m * &basis));
        Ok(Self {
            points,
            x: xi,
            d1: similar(&d1),
            d2: similar(&d2),
            base_stiffness: similar(&base_stiffness),
            extra_damping: extra_damping.as_ref().map(similar),
            state,
        })
    }

    /// Number of collocation points N + 1 (ends included).
    pub fn points(&self) -> usize {
        self.points
    }

    /// Order of the system: N − 3 interior nodes.
    pub fn order(&self) -> usize {
        self.x.len()
    }

    /// The interior nodes x_2 … x_{N−2} (the coordinates' positions).
    pub fn interior_nodes(&self) -> &[f64] {
        &self.x
    }

    /// The flow state.
    pub fn state(&self) -> &TwoPhaseState {
        &self.state
    }

    /// The equation's coefficients at Γ_l.
    pub fn loading(&self, gamma_l: f64) -> FlowLoading {
        self.state.loading(gamma_l)
    }

    /// K₀ = S⁻¹(D̂₄ + γ(diag(x − 1)D̂₂ + D̂₁))S, the Γ_l-independent stiffness.
    pub fn base_stiffness(&self) -> &Mat<f64> {
        &self.base_stiffness
    }

    /// S⁻¹D̂₂S, the reduced second-derivative (centrifugal) operator.
    pub fn centrifugal(&self) -> &Mat<f64> {
        &self.d2
    }

    /// S⁻¹D̂₁S, the reduced first-derivative (Coriolis) operator.
    pub fn coriolis(&self) -> &Mat<f64> {
        &self.d1
    }

    /// The system at Γ_l (allocates).
    pub fn system(&self, gamma_l: f64) -> TruncatedSystem {
        let mut out = TruncatedSystem::zeros(self.order());
        SystemFamily::system_into(self, gamma_l, &mut out);
        out
    }
}

impl SystemFamily for CollocationModel {
    fn order(&self) -> usize {
        self.x.len()
    }

    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        let n = self.order();
        if out.order() != n {
            *out = TruncatedSystem::zeros(n);
        }
        let c = 2.0 * self.loading(gamma_l).coriolis_sum;
        self.stiffness_into(gamma_l, &mut out.stiffness);
        for j in 0..n {
            for i in 0..n {
                out.damping[(i, j)] = c * self.d1[(i, j)];
                out.mass[(i, j)] = f64::from(u8::from(i == j));
            }
        }
        if let Some(extra) = &self.extra_damping {
            out.damping += extra;
        }
    }

    fn frequency_limit(&self) -> f64 {
        crate::critical::resolution_limit(self.points)
    }

    /// 1e-9 of the spectral scale: the differentiation matrices make the
    /// companion far worse conditioned than GITT's; real roots of the
    /// conservative cases were measured off the axis by up to 2e-11 s at
    /// 48–64 points (docs/model.md §15), and 1e-9 keeps a margin of 50.
    fn rounding_rtol(&self) -> f64 {
        1e-9
    }

    fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        let n = self.order();
        if out.nrows() != n || out.ncols() != n {
            *out = Mat::zeros(n, n);
        }
        let s = self.loading(gamma_l).velocity_sq_sum;
        for j in 0..n {
            for i in 0..n {
                out[(i, j)] = self.base_stiffness[(i, j)] + s * self.d2[(i, j)];
            }
        }
    }
}

/// Largest accepted 1-norm condition number of the modal basis.
const MAX_BASIS_CONDITION: f64 = 1e8;

/// A real basis S of eigenvectors of K₀ (real ones as they are, a complex
/// pair as its real and imaginary parts), columns of unit 2-norm, with S⁻¹.
///
/// Why: the nodal collocation matrices are far from normal, so the lowest
/// roots of the companion matrix carry condition numbers of order 10³ and
/// lose about three digits to rounding (ω₁ of a pinned beam off by 6e-9 at
/// 32 points). In the coordinates q = S⁻¹ w the Γ_l-independent stiffness
/// is (block) diagonal, the system is exactly similar (same roots), and the
/// low roots are as well conditioned as GITT's. If S is ill-conditioned
/// (condition number above 1e8, e.g. a defective K₀), the nodal
/// coordinates are kept (S = I).
fn modal_basis(k0: &Mat<f64>) -> (Mat<f64>, Mat<f64>) {
    let n = k0.nrows();
    let identity = || (Mat::<f64>::identity(n, n), Mat::<f64>::identity(n, n));
    let evd = faer_call(|| k0.eigen());
    let Ok(evd) = evd else {
        return identity();
    };
    let (u, lambda) = (evd.U(), evd.S());
    let mut basis = Mat::<f64>::zeros(n, n);
    let mut col = 0;
    let mut k = 0;
    while k < n && col < n {
        let l = lambda[k];
        let v = u.col(k);
        // The real Schur form returns real eigenvalues exactly real.
        if l.im == 0.0 || col + 1 == n {
            for i in 0..n {
                basis[(i, col)] = v[i].re;
            }
            col += 1;
            k += 1;
        } else {
            // A complex pair: faer returns both members; use the first's
            // real and imaginary parts and skip its conjugate.
            for i in 0..n {
                basis[(i, col)] = v[i].re;
                basis[(i, col + 1)] = v[i].im;
            }
            col += 2;
            k += 2;
        }
    }
    for j in 0..n {
        let norm = (0..n).map(|i| basis[(i, j)].powi(2)).sum::<f64>().sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return identity();
        }
        for i in 0..n {
            basis[(i, j)] /= norm;
        }
    }
    if col != n {
        return identity();
    }
    // One inverse serves both the condition number and the similarity
    // (a separate Gauss–Jordan estimate took an eighth of the build). A
    // singular S gives a non-finite inverse, hence a NaN or infinite
    // condition number, and the nodal coordinates.
    let id = Mat::<f64>::identity(n, n);
    let inverse = faer_call(|| basis.partial_piv_lu().solve(&id));
    let condition = norm1(&basis) * norm1(&inverse);
    if !inverse.is_all_finite() || condition.is_nan() || condition > MAX_BASIS_CONDITION {
        return identity();
    }
    (basis, inverse)
}

/// True if an end's two relations force X = 0 there: (1, 0, 0, 0) lies in
/// their span, i.e. a combination of the rows has no derivative part and
/// a non-zero X part (relative tolerance 1e-12).
fn fixes_value(rows: &[[f64; 4]; 2]) -> bool {
    let [a, b] = rows;
    let scale = a.iter().chain(b).fold(0.0_f64, |m, v| m.max(v.abs()));
    let tol = 1e-12 * scale * scale;
    // The combination (b_k, −a_k) kills derivative k; it must kill all three.
    let k = (1..4)
        .max_by(|&i, &j| {
            a[i].abs()
                .max(b[i].abs())
                .total_cmp(&a[j].abs().max(b[j].abs()))
        })
        .unwrap_or(1);
    let (s, t) = if a[k] == 0.0 && b[k] == 0.0 {
        // No derivative part at all: either row is a multiple of X.
        return a[0] != 0.0 || b[0] != 0.0;
    } else {
        (b[k], -a[k])
    };
    (1..4).all(|m| (s * a[m] + t * b[m]).abs() <= tol) && (s * a[0] + t * b[0]).abs() > tol
}

/// The relations of an end, checked to be independent of μ.
fn fixed_relations(
    end: &dyn BoundaryCondition,
    which: &'static str,
) -> Result<[[f64; 4]; 2], CollocationError> {
    let a = end.relations(MU_PROBES[0]);
    let b = end.relations(MU_PROBES[1]);
    let scale = a
        .iter()
        .chain(&b)
        .flatten()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let differs = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .any(|(p, q)| !(p.is_finite() && q.is_finite()) || (p - q).abs() > MU_RTOL * scale);
    if differs || scale == 0.0 {
        return Err(CollocationError::WavenumberDependent {
            end: which,
            model: end.name().to_string(),
        });
    }
    Ok(a)
}

/// 1-norm condition number of a small matrix, from its explicit inverse
/// (Gauss–Jordan with partial pivoting); infinite if singular.
fn condition_estimate(a: &Mat<f64>) -> f64 {
    let n = a.nrows();
    let mut m = a.clone();
    let mut inv = Mat::<f64>::identity(n, n);
    for col in 0..n {
        let p = (col..n)
            .max_by(|&i, &j| m[(i, col)].abs().total_cmp(&m[(j, col)].abs()))
            .unwrap_or(col);
        let piv = m[(p, col)];
        if piv == 0.0 || !piv.is_finite() {
            return f64::INFINITY;
        }
        for j in 0..n {
            let (t1, t2) = (m[(col, j)], m[(p, j)]);
            m[(col, j)] = t2;
            m[(p, j)] = t1;
            let (t1, t2) = (inv[(col, j)], inv[(p, j)]);
            inv[(col, j)] = t2;
            inv[(p, j)] = t1;
        }
        for j in 0..n {
            m[(col, j)] /= piv;
            inv[(col, j)] /= piv;
        }
        for i in 0..n {
            if i != col {
                let f = m[(i, col)];
                if f != 0.0 {
                    for j in 0..n {
                        m[(i, j)] -= f * m[(col, j)];
                        inv[(i, j)] -= f * inv[(col, j)];
                    }
                }
            }
        }
    }
    norm1(a) * norm1(&inv)
}

/// The 1-norm (largest column sum of |entries|) of a square matrix; NaN
/// if an entry is NaN.
fn norm1(x: &Mat<f64>) -> f64 {
    let n = x.ncols();
    (0..n)
        .map(|j| (0..x.nrows()).map(|i| x[(i, j)].abs()).sum::<f64>())
        .fold(0.0_f64, |m, v| {
            if v.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.max(v)
            }
        })
}
