//! The bound model: terms summed into M, C(Γ_l) and K(Γ_l).

use crate::GittOperators;
use crate::error::TransformError;
use crate::paper_terms::{paper_blocks, paper_terms};
use crate::structure::{STRUCTURE_TOL, Structure, Symmetry};
use crate::term::{Block, Coefficient, Target, Term};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use pipedyn_flow::{FlowLoading, TwoPhaseState};
use pipedyn_numeric::faer_call;
use std::sync::Arc;

/// Mass, damping and stiffness of the truncated system at one Γ_l:
/// M w̄'' + C w̄' + K w̄ = 0 (dimensionless time τ).
#[derive(Clone, Debug)]
pub struct TruncatedSystem {
    /// M; the identity for orthonormal modes unless a term adds mass.
    pub mass: Mat<f64>,
    /// C; for the paper's terms 2 (Σ Γ_k √β_k) G.
    pub damping: Mat<f64>,
    /// K; for the paper's terms diag(μ⁴) + γ (B + G) + (Σ Γ_k²) A.
    pub stiffness: Mat<f64>,
    /// What the producer guarantees about M, C and K
    /// ([`Structure::UNKNOWN`] for a system filled by hand).
    pub structure: Structure,
}

impl TruncatedSystem {
    /// An all-zero system of order `n` (identity mass, structure
    /// [`Structure::UNKNOWN`]), for reuse with
    /// [`TruncatedModel::system_into`].
    pub fn zeros(n: usize) -> Self {
        Self {
            mass: Mat::identity(n, n),
            damping: Mat::zeros(n, n),
            stiffness: Mat::zeros(n, n),
            structure: Structure::UNKNOWN,
        }
    }

    /// Truncation order N_W.
    pub fn order(&self) -> usize {
        self.stiffness.nrows()
    }
}

/// A one-parameter family of linear systems
/// M q'' + C(Γ_l) q' + K(Γ_l) q = 0 in dimensionless time τ, indexed by the
/// liquid velocity Γ_l.
///
/// This is what the stability analysis consumes. [`TruncatedModel`] (GITT)
/// implements it; a second discretization of the same equation (e.g.
/// spectral collocation with the boundary rows eliminated) can implement it
/// too, and every analysis (frequencies, critical velocity, events, sweeps)
/// then runs on it unchanged. Implementations must not assume, and the
/// analysis does not assume, any symmetry: structure is checked numerically
/// where a fast path needs it.
pub trait SystemFamily: Send + Sync + std::fmt::Debug {
    /// Order N of the systems (number of generalized coordinates).
    fn order(&self) -> usize;

    /// Writes M, C and K at Γ_l into `out` (resized if its order differs).
    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem);

    /// Writes K(Γ_l) alone into `out` (resized to N × N if needed). The
    /// default forms the whole system; implementations override it when K
    /// is cheaper alone.
    fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        let mut sys = TruncatedSystem::zeros(self.order());
        self.system_into(gamma_l, &mut sys);
        *out = sys.stiffness;
    }

    /// The largest |ω| this discretization resolves: roots above it are
    /// unresolved or spurious and analyses drop them. Infinite (the
    /// default) keeps every root; spectral collocation states a finite
    /// limit (docs/model.md, collocation).
    fn frequency_limit(&self) -> f64 {
        f64::INFINITY
    }

    /// The rounding error of this discretization's computed roots, relative
    /// to the spectral scale max(1, max |ω|): below it, the sign of Im ω is
    /// not resolved (docs/model.md §12). The default, 1e-11, is for
    /// well-conditioned companions such as GITT's (simple roots move by
    /// about 1e3 · 10 ε · s at most); a discretization with worse
    /// conditioning states its own.
    fn rounding_rtol(&self) -> f64 {
        1e-11
    }
}

impl SystemFamily for TruncatedModel {
    fn order(&self) -> usize {
        TruncatedModel::order(self)
    }
    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        TruncatedModel::system_into(self, gamma_l, out)
    }
    fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        TruncatedModel::stiffness_into(self, gamma_l, out)
    }
}

/// The blocks of one target matrix, split for fast evaluation.
///
/// `fixed` holds the blocks whose coefficient is constant or γ, in term
/// order; their sum at γ = `frozen_gravity` is `frozen`. `varying` holds
/// the velocity-dependent blocks, in term order. The matrix at Γ_l is
/// (Σ fixed) + Σ varying, summed left to right, the first term assigned
/// rather than added (so a lone block c·X is exactly c·X, signed zeros
/// included).
#[derive(Clone, Debug, Default)]
struct Assembly {
    fixed: Vec<Block>,
    varying: Vec<Block>,
    frozen: Option<Mat<f64>>,
    frozen_gravity: f64,
    has_gravity: bool,
}

/// `out = c·m` (`replace`) or `out += c·m`.
fn accumulate(out: &mut Mat<f64>, c: f64, m: &Mat<f64>, replace: bool) {
    let n = m.nrows();
    for j in 0..n {
        for i in 0..n {
            out[(i, j)] = if replace {
                c * m[(i, j)]
            } else {
                out[(i, j)] + c * m[(i, j)]
            };
        }
    }
}

impl Assembly {
    fn new(blocks: Vec<Block>, n: usize, gravity: f64) -> Self {
        let (fixed, varying): (Vec<Block>, Vec<Block>) = blocks.into_iter().partition(|b| {
            b.coefficient.is_constant() || matches!(b.coefficient, Coefficient::Gravity)
        });
        let has_gravity = fixed
            .iter()
            .any(|b| matches!(b.coefficient, Coefficient::Gravity));
        let mut a = Self {
            fixed,
            varying,
            frozen: None,
            frozen_gravity: gravity,
            has_gravity,
        };
        if !a.fixed.is_empty() {
            let mut f = Mat::zeros(n, n);
            a.sum_fixed(gravity, &mut f);
            a.frozen = Some(f);
        }
        a
    }

    /// Writes the sum of the fixed blocks at gravity γ into `out`.
    fn sum_fixed(&self, gravity: f64, out: &mut Mat<f64>) {
        let load = FlowLoading {
            velocity_sq_sum: 0.0,
            coriolis_sum: 0.0,
            gravity,
        };
        for (k, b) in self.fixed.iter().enumerate() {
            accumulate(
                out,
                b.factor * b.coefficient.value(&load),
                &b.matrix,
                k == 0,
            );
        }
    }

    /// Whether the matrix never changes with Γ_l for a constant γ.
    fn is_fixed(&self) -> bool {
        self.varying.is_empty()
    }

    /// The matrix at the loading `load`, into `out` (N × N).
    fn evaluate(&self, load: &FlowLoading, out: &mut Mat<f64>) {
        let n = out.nrows();
        let frozen = self
            .frozen
            .as_ref()
            .filter(|_| !self.has_gravity || load.gravity == self.frozen_gravity);
        let mut varying = self.varying.iter();
        match (frozen, self.fixed.is_empty()) {
            (Some(f), _) => match varying.next() {
                // The common case (the paper's K): one fused pass.
                Some(b) => {
                    let c = b.factor * b.coefficient.value(load);
                    let m = &b.matrix;
                    for j in 0..n {
                        for i in 0..n {
                            out[(i, j)] = f[(i, j)] + c * m[(i, j)];
                        }
                    }
                }
                None => out.as_mut().copy_from(f),
            },
            (None, false) => self.sum_fixed(load.gravity, out),
            (None, true) => match varying.next() {
                Some(b) => accumulate(out, b.factor * b.coefficient.value(load), &b.matrix, true),
                None => out.as_mut().fill(0.0),
            },
        }
        for b in varying {
            accumulate(out, b.factor * b.coefficient.value(load), &b.matrix, false);
        }
    }
}

/// GITT operators and terms bound to a two-phase flow state.
///
/// Without point supports the coordinates of its systems are the modal
/// amplitudes w̄ (w = Σ_j X̃_j(x) w̄_j), N = N_W of them. A term's rigid
/// point supports w(x0_k) = 0 ([`Term::constraints`]) are kept exactly: with
/// the rows R_kj = X̃_j(x0_k) (c × N), the amplitudes are w̄ = Z q with Z
/// an orthonormal basis of null(R) (N × (N − c), Zᵀ Z = I,
/// [`Self::coordinates`]), and every system is the projection
/// Zᵀ M Z q'' + Zᵀ C Z q' + Zᵀ K Z q = 0 of order N − c
/// ([`Self::order`]), whose eigenvectors and initial conditions are q's.
#[derive(Clone, Debug)]
pub struct TruncatedModel {
    operators: GittOperators,
    state: TwoPhaseState,
    terms: Vec<Arc<dyn Term>>,
    mass: Assembly,
    damping: Assembly,
    stiffness: Assembly,
    structure: Structure,
    coordinates: Option<Mat<f64>>,
}

/// Smallest singular value of the constraint rows R, relative to the
/// largest, for which the supports count as independent.
const CONSTRAINT_RANK_TOL: f64 = 1e-8;

/// The orthonormal basis Z of null(R) for the point supports of `terms`
/// (`None` without any).
fn constraint_basis(
    operators: &GittOperators,
    terms: &[Arc<dyn Term>],
) -> Result<Option<Mat<f64>>, TransformError> {
    let n = operators.order();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for term in terms {
        for c in term.constraints() {
            let fail = |message: String| TransformError::InvalidParameters {
                model: term.name().into(),
                key: Some("x0".into()),
                message,
            };
            if !(c.x0.is_finite() && c.x0 > 0.0 && c.x0 < 1.0) {
                return Err(fail(format!(
                    "a point support at x0 = {} is not an interior point (0 < x0 < 1)",
                    c.x0
                )));
            }
            if rows.len() + 1 >= n {
                return Err(fail(format!(
                    "{} point supports leave no coordinate free with N_W = {n} modes; \
                     raise solver.modes above the number of supports",
                    rows.len() + 1
                )));
            }
            rows.push(operators.values_at(c.x0));
            let r = Mat::from_fn(rows.len(), n, |k, j| rows[k][j]);
            let s = faer_call(|| r.singular_values())
                .map_err(|e| fail(format!("the constraint rows' SVD failed ({e:?})")))?;
            let (max, min) = (s[0], s[s.len() - 1]);
            if !(max > 0.0 && min > CONSTRAINT_RANK_TOL * max) {
                return Err(fail(format!(
                    "the point support at x0 = {} is not independent of the others on the \
                     N_W = {n} modes (the rows X̃_j(x0) are rank-deficient: a repeated x0, or \
                     a point where every mode vanishes)",
                    c.x0
                )));
            }
        }
    }
    if rows.is_empty() {
        return Ok(None);
    }
    let c = rows.len();
    let r = Mat::from_fn(c, n, |k, j| rows[k][j]);
    let svd = faer_call(|| r.svd()).map_err(|e| TransformError::InvalidBlock {
        term: "point-support".into(),
        message: format!("the constraint rows' SVD failed ({e:?})"),
    })?;
    let v = svd.V();
    Ok(Some(Mat::from_fn(n, n - c, |i, j| v[(i, c + j)])))
}

/// Zᵀ B Z, with the block's declared symmetry restored exactly (an exact
/// identity stays exactly the identity: Zᵀ Z = I).
fn project_block(z: &Mat<f64>, b: &Block) -> Block {
    let (n, m) = (z.nrows(), z.ncols());
    let identity = (0..n).all(|j| (0..n).all(|i| b.matrix[(i, j)] == f64::from(i == j)));
    let matrix = if identity {
        Mat::identity(m, m)
    } else {
        let mut bz = Mat::<f64>::zeros(n, m);
        let mut p = Mat::<f64>::zeros(m, m);
        faer_call(|| {
            matmul(&mut bz, Accum::Replace, &b.matrix, z, 1.0, Par::Seq);
            matmul(&mut p, Accum::Replace, z.transpose(), &bz, 1.0, Par::Seq);
        });
        match b.symmetry {
            Symmetry::Symmetric => Mat::from_fn(m, m, |i, j| 0.5 * (p[(i, j)] + p[(j, i)])),
            Symmetry::Skew => Mat::from_fn(m, m, |i, j| 0.5 * (p[(i, j)] - p[(j, i)])),
            Symmetry::General => p,
        }
    };
    Block {
        matrix,
        ..b.clone()
    }
}

/// Checks one block of `term` against the basis and its declaration.
fn check_block(term: &dyn Term, b: &Block, n: usize) -> Result<(), TransformError> {
    let fail = |message: String| TransformError::InvalidBlock {
        term: term.name().into(),
        message,
    };
    if b.matrix.nrows() != n || b.matrix.ncols() != n {
        return Err(fail(format!(
            "a {:?} block is {} × {}, expected {n} × {n}",
            b.target,
            b.matrix.nrows(),
            b.matrix.ncols()
        )));
    }
    if !(b.factor.is_finite() && b.matrix.is_all_finite()) {
        return Err(fail(format!("a {:?} block is not finite", b.target)));
    }
    if !b.symmetry.holds(&b.matrix, STRUCTURE_TOL) {
        return Err(fail(format!(
            "a {:?} block is declared {:?} but is not, to {STRUCTURE_TOL:e} of its largest entry",
            b.target, b.symmetry
        )));
    }
    Ok(())
}

impl TruncatedModel {
    /// The paper's model (infallible: its blocks are measured, not declared).
    pub(crate) fn paper(operators: GittOperators, state: TwoPhaseState) -> Self {
        let blocks = paper_blocks(&operators);
        Self::from_blocks(operators, state, paper_terms(), blocks, None)
    }

    /// The paper's terms, then `extra`, with every extra block checked.
    pub(crate) fn with_terms(
        operators: GittOperators,
        state: TwoPhaseState,
        extra: &[Arc<dyn Term>],
    ) -> Result<Self, TransformError> {
        let n = operators.order();
        let mut blocks = paper_blocks(&operators);
        let mut terms = paper_terms();
        for term in extra {
            for b in term.blocks(&operators)? {
                check_block(term.as_ref(), &b, n)?;
                // A zero block adds nothing but could hide structure (a zero
                // matrix declared symmetric in C); leave it out.
                if b.factor != 0.0 && b.matrix.norm_max() != 0.0 {
                    blocks.push(b);
                }
            }
            terms.push(Arc::clone(term));
        }
        let coordinates = constraint_basis(&operators, extra)?;
        if let Some(z) = &coordinates {
            blocks = blocks.iter().map(|b| project_block(z, b)).collect();
        }
        let mut model = Self::from_blocks(operators, state, terms, blocks, coordinates.as_ref());
        model.coordinates = coordinates;
        Ok(model)
    }

    fn from_blocks(
        operators: GittOperators,
        state: TwoPhaseState,
        terms: Vec<Arc<dyn Term>>,
        blocks: Vec<Block>,
        coordinates: Option<&Mat<f64>>,
    ) -> Self {
        let n = coordinates.map_or(operators.order(), |z| z.ncols());
        let gravity = state.gamma();
        let of = |t: Target| -> Vec<Block> {
            blocks.iter().filter(|b| b.target == t).cloned().collect()
        };
        let all = |t: Target, s: Symmetry| {
            blocks
                .iter()
                .filter(|b| b.target == t)
                .all(|b| b.symmetry == s)
        };
        let mass = Assembly::new(of(Target::Mass), n, gravity);
        let identity_mass = mass.is_fixed()
            && !mass.has_gravity
            && mass.frozen.as_ref().is_some_and(|m| {
                (0..n).all(|j| (0..n).all(|i| m[(i, j)] == if i == j { 1.0 } else { 0.0 }))
            });
        let structure = Structure {
            identity_mass,
            symmetric_stiffness: all(Target::Stiffness, Symmetry::Symmetric),
            skew_damping: all(Target::Damping, Symmetry::Skew),
        };
        Self {
            damping: Assembly::new(of(Target::Damping), n, gravity),
            stiffness: Assembly::new(of(Target::Stiffness), n, gravity),
            mass,
            operators,
            state,
            terms,
            structure,
            coordinates: None,
        }
    }

    /// The operators.
    pub fn operators(&self) -> &GittOperators {
        &self.operators
    }

    /// The flow state.
    pub fn state(&self) -> &TwoPhaseState {
        &self.state
    }

    /// The terms of the equation, in assembly order (the paper's first).
    pub fn terms(&self) -> &[Arc<dyn Term>] {
        &self.terms
    }

    /// What every system of this model guarantees (from the terms' verified
    /// declarations; see [`Structure`]).
    pub fn structure(&self) -> Structure {
        self.structure
    }

    /// Order of the systems: N_W, less one for each point support (the
    /// number of coordinates q; see [`Self::coordinates`]).
    pub fn order(&self) -> usize {
        self.coordinates
            .as_ref()
            .map_or(self.operators.order(), |z| z.ncols())
    }

    /// The basis of the coordinates when point supports constrain them:
    /// Z (N_W × (N_W − c), orthonormal columns spanning the amplitudes w̄
    /// with Σ_j X̃_j(x0_k) w̄_j = 0 for every support k), so that w̄ = Z q
    /// and w(x) = Σ_j X̃_j(x) (Z q)_j. `None` without a support: then
    /// q = w̄ (Z = I).
    pub fn coordinates(&self) -> Option<&Mat<f64>> {
        self.coordinates.as_ref()
    }

    /// The modal amplitudes w̄ = Z q of coordinates `q` (length
    /// [`Self::order`]; complex, as a QEP eigenvector is), N_W of them; `q`
    /// itself without a support.
    pub fn amplitudes(&self, q: &[faer::c64]) -> Vec<faer::c64> {
        match &self.coordinates {
            None => q.to_vec(),
            Some(z) => (0..z.nrows())
                .map(|i| {
                    (0..z.ncols()).fold(faer::c64::new(0.0, 0.0), |acc, j| acc + q[j] * z[(i, j)])
                })
                .collect(),
        }
    }

    /// The coordinates q = Zᵀ w̄ of real amplitudes `w` (length N_W): the
    /// orthogonal projection of w̄ on the supported amplitudes (since the
    /// X̃_j are orthonormal, the L² projection of w on the shapes with
    /// w(x0_k) = 0); `w` itself without a support.
    pub fn coordinates_of(&self, w: &[f64]) -> Vec<f64> {
        match &self.coordinates {
            None => w.to_vec(),
            Some(z) => (0..z.ncols())
                .map(|j| (0..z.nrows()).map(|i| z[(i, j)] * w[i]).sum())
                .collect(),
        }
    }

    /// The equation's coefficients at Γ_l.
    pub fn loading(&self, gamma_l: f64) -> FlowLoading {
        self.state.loading(gamma_l)
    }

    /// The system at Γ_l (allocates; see [`Self::system_into`] for sweeps).
    pub fn system(&self, gamma_l: f64) -> TruncatedSystem {
        let mut out = TruncatedSystem::zeros(self.order());
        self.system_into(gamma_l, &mut out);
        out
    }

    /// Writes the system at Γ_l into `out` (resized if needed) without
    /// allocating when the size matches.
    pub fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        let n = self.order();
        if out.order() != n || out.mass.nrows() != n || out.damping.nrows() != n {
            *out = TruncatedSystem::zeros(n);
        }
        let load = self.loading(gamma_l);
        self.mass.evaluate(&load, &mut out.mass);
        self.stiffness.evaluate(&load, &mut out.stiffness);
        self.damping.evaluate(&load, &mut out.damping);
        out.structure = self.structure;
    }

    /// Writes K(Γ_l) into `out` (resized to N × N if needed).
    pub fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        let n = self.order();
        if out.nrows() != n || out.ncols() != n {
            *out = Mat::zeros(n, n);
        }
        self.stiffness.evaluate(&self.loading(gamma_l), out);
    }
}
