//! The auxiliary eigenproblem X'''' = μ⁴X on (0, 1) and its normalized
//! eigenfunctions.

use crate::boundary::BoundaryCondition;
use crate::error::EigenError;
use crate::minors::{cofactors, det4};
use crate::small::{KRYLOV_MU_MAX, KrylovMode, MU_SCAN_START, krylov_derivatives, small_modes};
use pipedyn_numeric::{CompositeRule, brent};
use std::f64::consts::PI;

/// Largest truncation order [`solve`] accepts. The exponential basis stays
/// accurate far beyond it; the bound keeps quadrature and memory modest.
pub const MAX_MODES: usize = 200;

/// Largest |∫₀¹ X̃_i X̃_j dx| (i ≠ j) that [`solve`] accepts. The integrals
/// are evaluated exactly from the end values (see [`solve`]), so
/// self-adjoint ends give rounding-level values (≲ 1e-12).
pub const ORTHONORMALITY_TOL: f64 = 1e-8;

/// Scan step: an eighth of π, far below the ≈ π spacing of beam eigenvalues.
const SCAN_STEP: f64 = PI / 8.0;

/// Normalized eigenfunctions X̃_1..X̃_N of X'''' = μ⁴X on (0, 1).
///
/// A mode with μ ≥ [`MU_SCAN_START`] is
/// X(x) = a0 sin(μx) + a1 cos(μx) + a2 e^(−μx) + a3 e^(−μ(1−x))
/// (docs/model.md §5), whose entries stay O(1) for any μ; its sign makes the
/// larger in magnitude of a0, a1 positive (for SS, X̃_i = +√2 sin(iπx)).
/// A mode only the small-μ scan finds (rigid-body modes at μ = 0, which come
/// first, and low roots of soft springs below [`KRYLOV_MU_MAX`] that the
/// exponential scan misses) is X = Σ a_j F_j(μ⁴, x) in the Krylov basis
/// F_j = Σ_k μ^(4k) x^(4k+j)/(4k+j)! (1, x, x²/2, x³/6 at μ = 0; see
/// [`ModeBasis`]). Rigid-body modes are ordered by polynomial degree and
/// have a positive leading coefficient; other Krylov modes have their
/// largest coefficient positive. Normalization: ∫₀¹ X̃_i² dx = 1.
#[derive(Clone, Debug, PartialEq)]
pub struct BeamModes {
    mu: Vec<f64>,
    shapes: Vec<Shape>,
    top: String,
    bottom: String,
    /// The basis values at the nodes of the rule [`solve`] normalized with.
    table: NodeTable,
}

/// (sin μx, cos μx, e^(−μx), e^(−μ(1−x))) of every exponential mode at the
/// nodes of one rule, tabulated once by [`solve`] (which needs them for the
/// normalization) so that an assembly on the same nodes does not evaluate
/// them again. A cache of values fully determined by μ and the nodes: it
/// takes no part in equality.
#[derive(Clone, Debug, Default)]
struct NodeTable(Option<std::sync::Arc<NodeValues>>);

#[derive(Debug)]
struct NodeValues {
    nodes: Vec<f64>,
    /// Per mode (empty for a Krylov mode), per node.
    values: Vec<Vec<[f64; 4]>>,
}

impl PartialEq for NodeTable {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Which basis a mode's [`BeamModes::coefficients`] refer to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeBasis {
    /// (sin μx, cos μx, e^(−μx), e^(−μ(1−x))): every root the exponential
    /// scan (from [`MU_SCAN_START`]) finds.
    Exponential,
    /// Krylov functions F_0..F_3 of ν = μ⁴ (1, x, x²/2, x³/6 at μ = 0): the
    /// rigid-body modes and roots below [`KRYLOV_MU_MAX`] that only the
    /// small-μ scan finds.
    Krylov,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    Exponential([f64; 4]),
    Krylov(KrylovMode),
}

/// The four basis functions and their scaled derivatives Φ_k = X^(k)/μ^k at x,
/// k = 0..=4, columns (sin, cos, e^(−μx), e^(−μ(1−x))).
fn basis(mu: f64, x: f64) -> [[f64; 4]; 5] {
    basis_of(raw_basis(mu, x))
}

/// (sin μx, cos μx, e^(−μx), e^(−μ(1−x))).
fn raw_basis(mu: f64, x: f64) -> [f64; 4] {
    let (s, c) = (mu * x).sin_cos();
    let e0 = (-mu * x).exp();
    let e1 = (-mu * (1.0 - x)).exp();
    [s, c, e0, e1]
}

/// [`basis`] at x = 0 and x = 1 from one sin_cos(μ) and one e^(−μ): the
/// other values there are sin 0 = 0, cos 0 = 1 and e^(−0) = 1 exactly, and
/// e^(−μ·1) = e^(−μ(1−0)), so the result is bit for bit [`basis`]'s.
fn basis_at_ends(mu: f64) -> ([[f64; 4]; 5], [[f64; 4]; 5]) {
    if !mu.is_finite() {
        return (basis(mu, 0.0), basis(mu, 1.0));
    }
    let (s, c) = (mu * 1.0).sin_cos();
    let e = (-mu * 1.0).exp();
    // sin(μ·0) = ±0 with the sign of μ·0, that of μ.
    let s0 = 0.0_f64.copysign(mu);
    (basis_of([s0, 1.0, 1.0, e]), basis_of([s, c, e, 1.0]))
}

/// The basis rows of [`basis`] from the raw values.
fn basis_of([s, c, e0, e1]: [f64; 4]) -> [[f64; 4]; 5] {
    [
        [s, c, e0, e1],
        [c, -s, -e0, e1],
        [-s, -c, e0, e1],
        [-c, s, -e0, e1],
        [s, c, e0, e1],
    ]
}

/// [X, X', X'', X''', X''''] of the exponential mode `a` from its basis rows.
fn exponential_derivatives(a: &[f64; 4], mu: f64, phi: &[[f64; 4]; 5]) -> [f64; 5] {
    let mut out = [0.0; 5];
    let mut f = 1.0;
    for (k, o) in out.iter_mut().enumerate() {
        *o = f * (0..4).map(|j| a[j] * phi[k][j]).sum::<f64>();
        f *= mu;
    }
    out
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
    let (p0, p1) = basis_at_ends(mu);
    let rt = top.relations(mu);
    let rb = bottom.relations(mu);
    let mut m = [[0.0; 4]; 4];
    for i in 0..2 {
        m[i] = scaled_row(rt[i], &p0, mu, -1.0).ok_or_else(|| degenerate(top))?;
        m[2 + i] = scaled_row(rb[i], &p1, mu, 1.0).ok_or_else(|| degenerate(bottom))?;
    }
    Ok(m)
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
/// 1. Up to [`KRYLOV_MU_MAX`] (Krylov basis): rigid-body modes at μ = 0 from
///    the null space of the relations on 1, x, x², x³, then the roots of a
///    deflated determinant on a geometric grid in μ⁴ down to 0 (soft springs
///    on free or guided ends); see docs/model.md §3 Boundary conditions.
/// 2. From [`MU_SCAN_START`] up: roots are bracketed by sign changes of
///    det B(μ) on a grid of step π/8, then polished with Brent's method to
///    rounding level. Eigenvalues of separated self-adjoint end conditions
///    are simple and spaced ≈ π apart above μ ≈ 2, so no root is missed or
///    counted twice there; below [`KRYLOV_MU_MAX`] the two scans are merged
///    (a root both find keeps the exponential value; one only the
///    exponential scan finds is [`EigenError::SmallRoots`]).
/// 3. Orthonormality check: for i ≠ j with |μ_i⁴ − μ_j⁴| ≥ 1,
///    ∫X̃_iX̃_j = [X_i'''X_j − X_i''X_j' + X_i'X_j'' − X_iX_j''']₀¹/(μ_i⁴ − μ_j⁴)
///    exactly (integrate X_i''''X_j − X_iX_j'''' by parts), which vanishes
///    for self-adjoint ends only; closer pairs use the quadrature rule. Any
///    |∫X̃_iX̃_j| > [`ORTHONORMALITY_TOL`] is [`EigenError::NotOrthonormal`].
pub fn solve(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    n: usize,
) -> Result<BeamModes, EigenError> {
    if n == 0 || n > MAX_MODES {
        return Err(EigenError::OutOfRange {
            field: "solver.modes".into(),
            value: n as f64,
            expected: "an integer in [1, 200]",
        });
    }
    // Rigid-body modes and every root up to KRYLOV_MU_MAX (Krylov basis).
    // The scan needs relations that do not change with μ there; a plugin
    // whose relations do gets the rigid-body modes and the exponential scan
    // alone (the behaviour before the Krylov scan existed).
    let constant = [0.25, 0.5, 1.0, KRYLOV_MU_MAX].iter().all(|&mu| {
        top.relations(mu) == top.relations(0.0) && bottom.relations(mu) == bottom.relations(0.0)
    });
    let small = small_modes(top, bottom, constant)?;
    let det = |mu: f64| characteristic_determinant(top, bottom, mu);
    let mu_max = (n as f64 + 4.0) * PI;
    // The exponential scan on its unchanged grid (so that existing results
    // stay bit-identical); it stops once the roots above KRYLOV_MU_MAX and
    // the Krylov ones together make n.
    let mut roots: Vec<f64> = Vec::with_capacity(n);
    // Two values of one root from the two scans.
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-8 * a.max(1.0);
    // Exponential roots not already among the Krylov ones.
    let low = if constant { KRYLOV_MU_MAX } else { 0.0 };
    let above = |roots: &[f64]| {
        roots
            .iter()
            .filter(|&&r| r > low && !small.iter().any(|m| same(m.nu.powf(0.25), r)))
            .count()
    };
    if small.len() < n {
        let mut a = MU_SCAN_START;
        let mut fa = det(a)?;
        // A NaN from a plugin stops the scan cleanly instead of poisoning Brent.
        let mut failure = None;
        while small.len() + above(&roots) < n && a < mu_max {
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
        if small.len() + above(&roots) < n || failure.is_some() {
            return Err(EigenError::RootsNotFound {
                requested: n,
                found: small.len() + above(&roots),
                mu_max,
            });
        }
    }
    // Merge: a root both scans found keeps the exponential-basis value (so
    // results that never needed the Krylov scan are unchanged); one only the
    // Krylov scan found (e.g. two roots in one π/8 bracket) keeps its Krylov
    // shape; one only the exponential scan found at or below KRYLOV_MU_MAX
    // means the Krylov scan missed it, which is an error.
    for &r in roots.iter().filter(|&&r| constant && r <= KRYLOV_MU_MAX) {
        if !small.iter().any(|m| m.nu > 0.0 && same(m.nu.powf(0.25), r)) {
            return Err(EigenError::SmallRoots {
                top: top.describe(),
                bottom: bottom.describe(),
                reason: format!(
                    "the exponential scan found a root mu = {r} that the small-mu scan \
                     missed (ends outside the solver's assumptions)"
                ),
            });
        }
    }
    let kept_small: Vec<(f64, KrylovMode)> = small
        .into_iter()
        .map(|m| (m.nu.powf(0.25), m))
        .filter(|(mu, m)| m.nu == 0.0 || !roots.iter().any(|&r| same(r, *mu)))
        .collect();
    // All modes sorted by μ; the first n.
    let mut all: Vec<(f64, Option<KrylovMode>)> = kept_small
        .into_iter()
        .map(|(mu, m)| (mu, Some(m)))
        .chain(roots.iter().map(|&r| (r, None)))
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    all.truncate(n);
    let rule = CompositeRule::for_wavenumber(all.last().map_or(0.0, |m| m.0));
    let mut mu_all = Vec::with_capacity(n);
    let mut shapes = Vec::with_capacity(n);
    let mut values = Vec::with_capacity(n);
    for (mu, krylov) in all {
        mu_all.push(mu);
        shapes.push(match krylov {
            Some(mode) => {
                values.push(Vec::new());
                Shape::Krylov(normalized_krylov(mode, &rule))
            }
            None => {
                let (a, raw) = exponential_shape(top, bottom, mu, &rule)?;
                values.push(raw);
                Shape::Exponential(a)
            }
        });
    }
    let set = BeamModes {
        mu: mu_all,
        shapes,
        top: top.describe(),
        bottom: bottom.describe(),
        table: NodeTable(Some(std::sync::Arc::new(NodeValues {
            nodes: rule.nodes.clone(),
            values,
        }))),
    };
    set.check_orthonormal(&rule)?;
    Ok(set)
}

/// A Krylov-basis mode normalized with `rule`. Rigid-body modes come with
/// their sign fixed; others get the sign of their largest coefficient.
fn normalized_krylov(mode: KrylovMode, rule: &CompositeRule) -> KrylovMode {
    let l2 = rule.integrate(|x| krylov_derivatives(&mode, x)[0].powi(2));
    let sign = if mode.nu == 0.0 {
        1.0
    } else {
        let lead = mode
            .a
            .iter()
            .fold(0.0_f64, |m, &c| if c.abs() > m.abs() { c } else { m });
        if lead < 0.0 { -1.0 } else { 1.0 }
    };
    let scale = sign / l2.sqrt();
    KrylovMode {
        nu: mode.nu,
        a: mode.a.map(|c| c * scale),
    }
}

/// The normalized exponential-basis coefficients at a root μ: the cofactor
/// null vector, sign such that the larger of a0, a1 is positive; with the
/// raw basis values at the rule's nodes.
fn exponential_shape(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    mu: f64,
    rule: &CompositeRule,
) -> Result<([f64; 4], Vec<[f64; 4]>), EigenError> {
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
    let raw: Vec<[f64; 4]> = rule.nodes.iter().map(|&x| raw_basis(mu, x)).collect();
    let mut at = raw.iter();
    let l2 = rule.integrate(|_| {
        let phi = basis_of(*at.next().expect("one value per node"));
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
    Ok((best.map(|c| c * scale), raw))
}

impl BeamModes {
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

    /// Basis coefficients (a0, a1, a2, a3) of mode `i` (0-based),
    /// normalized, in the basis given by [`Self::basis`].
    pub fn coefficients(&self, i: usize) -> [f64; 4] {
        match self.shapes[i] {
            Shape::Exponential(a) => a,
            Shape::Krylov(m) => m.a,
        }
    }

    /// The basis of mode `i` (0-based), see [`ModeBasis`].
    pub fn basis(&self, i: usize) -> ModeBasis {
        match self.shapes[i] {
            Shape::Exponential(_) => ModeBasis::Exponential,
            Shape::Krylov(_) => ModeBasis::Krylov,
        }
    }

    /// Number of rigid-body modes (μ = 0); they come first.
    pub fn rigid_body_count(&self) -> usize {
        self.mu.iter().take_while(|&&m| m == 0.0).count()
    }

    /// Descriptions of the top and bottom end conditions.
    pub fn ends(&self) -> (&str, &str) {
        (&self.top, &self.bottom)
    }

    /// X̃_i and its first four derivatives at x ∈ [0, 1] (mode `i` 0-based):
    /// `[X, X', X'', X''', X'''']`.
    pub fn derivatives(&self, i: usize, x: f64) -> [f64; 5] {
        let mu = self.mu[i];
        let a = match &self.shapes[i] {
            Shape::Exponential(a) => a,
            Shape::Krylov(m) => return krylov_derivatives(m, x),
        };
        exponential_derivatives(a, mu, &basis(mu, x))
    }

    /// [`Self::derivatives`] of mode `i` at every node of `nodes`, in order:
    /// `f(k, derivatives(i, nodes[k]))`, bit for bit, without evaluating
    /// the basis again when `nodes` are those of the rule [`solve`]
    /// normalized with.
    pub fn derivatives_at_nodes(
        &self,
        i: usize,
        nodes: &[f64],
        mut f: impl FnMut(usize, [f64; 5]),
    ) {
        let mu = self.mu[i];
        if let (Shape::Exponential(a), Some(t)) = (&self.shapes[i], &self.table.0)
            && t.nodes == nodes
        {
            for (k, raw) in t.values[i].iter().enumerate() {
                f(k, exponential_derivatives(a, mu, &basis_of(*raw)));
            }
            return;
        }
        for (k, &x) in nodes.iter().enumerate() {
            f(k, self.derivatives(i, x));
        }
    }

    /// X̃_i(x) (mode `i` 0-based).
    pub fn value(&self, i: usize, x: f64) -> f64 {
        self.derivatives(i, x)[0]
    }

    /// The orthonormality check of [`solve`] (see there).
    fn check_orthonormal(&self, rule: &CompositeRule) -> Result<(), EigenError> {
        let n = self.len();
        let nu: Vec<f64> = self.mu.iter().map(|m| m.powi(4)).collect();
        let ends: Vec<([f64; 5], [f64; 5])> = (0..n)
            .map(|i| (self.derivatives(i, 0.0), self.derivatives(i, 1.0)))
            .collect();
        // [X_i'''X_j − X_i''X_j' + X_i'X_j'' − X_iX_j''']₀¹.
        let form =
            |u: &[f64; 5], v: &[f64; 5]| u[3] * v[0] - u[2] * v[1] + u[1] * v[2] - u[0] * v[3];
        for i in 0..n {
            for j in i + 1..n {
                let gap = nu[i] - nu[j];
                let inner = if gap.abs() >= 1.0 {
                    (form(&ends[i].1, &ends[j].1) - form(&ends[i].0, &ends[j].0)) / gap
                } else {
                    rule.integrate(|x| self.value(i, x) * self.value(j, x))
                };
                if inner.is_nan() || inner.abs() > ORTHONORMALITY_TOL {
                    return Err(EigenError::NotOrthonormal {
                        i,
                        j,
                        mu_i: self.mu[i],
                        mu_j: self.mu[j],
                        inner,
                        tolerance: ORTHONORMALITY_TOL,
                        top: self.top.clone(),
                        bottom: self.bottom.clone(),
                    });
                }
            }
        }
        Ok(())
    }
}
