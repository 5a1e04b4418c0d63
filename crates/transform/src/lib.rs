//! # pipedyn-transform: GITT matrix assembly
//!
//! Projects the dimensionless equation of motion of a pipe conveying
//! two-phase flow (Fu et al. 2025; model.md §2, §6) onto the normalized
//! eigenfunctions X̃_1..X̃_N of its end conditions and returns the truncated
//! system
//!
//! ```text
//!     M w̄'' + C w̄' + K w̄ = 0,   M = I,
//!     C = 2 (Σ Γ_k √β_k) G,
//!     K = diag(μ_j⁴) + (Σ Γ_k²) A + γ (B + G),
//!     A_ij = ∫ X̃_i X̃_j'',  B_ij = ∫ (x − 1) X̃_i X̃_j'',  G_ij = ∫ X̃_i X̃_j'.
//! ```
//!
//! ## Principal types
//!
//! - [`GittOperators`]: A, B, G and μ⁴ for a [`ModeSet`], assembled once by
//!   Gauss–Legendre quadrature; independent of the flow.
//! - [`TruncatedModel`]: operators bound to a [`TwoPhaseState`]; the
//!   Γ_l-independent stiffness diag(μ⁴) + γ(B + G) is formed once, so a sweep
//!   over Γ_l only adds a scaled A and scales G.
//! - [`TruncatedSystem`]: the mass, damping and stiffness matrices at one Γ_l.
//!
//! ## Conventions and limitations
//!
//! Everything is dimensionless (model.md §2). Matrix index i is the test
//! function, j the trial function. The assembly assumes nothing about
//! symmetry: A and B + G are symmetric and G skew-symmetric only because the
//! modes vanish at both ends, which the tests check. Quadrature uses one
//! 20-node panel per half-wave of the highest mode kept.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use pipedyn_eigen::ModeSet;
use pipedyn_eigen::numeric::CompositeRule;
use pipedyn_flow::{FlowLoading, TwoPhaseState};

/// The flow-independent GITT operators of a mode set.
#[derive(Clone, Debug)]
pub struct GittOperators {
    mu4: Vec<f64>,
    a: Mat<f64>,
    b: Mat<f64>,
    g: Mat<f64>,
    rule: CompositeRule,
}

impl GittOperators {
    /// Assembles A, B and G with the default rule for the highest mode.
    pub fn assemble(modes: &ModeSet) -> Self {
        let mu_max = modes.mu().last().copied().unwrap_or(1.0);
        Self::assemble_with_rule(modes, CompositeRule::for_wavenumber(mu_max))
    }

    /// Assembles with a caller-chosen quadrature rule on [0, 1].
    pub fn assemble_with_rule(modes: &ModeSet, rule: CompositeRule) -> Self {
        let n = modes.len();
        let q = rule.len();
        // Rows: modes; columns: quadrature nodes.
        let mut xw = Mat::<f64>::zeros(n, q); // w_q X_i(x_q)
        let mut xw_arm = Mat::<f64>::zeros(n, q); // w_q (x_q − 1) X_i(x_q)
        let mut d1 = Mat::<f64>::zeros(q, n); // X_j'(x_q)
        let mut d2 = Mat::<f64>::zeros(q, n); // X_j''(x_q)
        for i in 0..n {
            for (k, (&x, &w)) in rule.nodes.iter().zip(&rule.weights).enumerate() {
                let d = modes.derivatives(i, x);
                xw[(i, k)] = w * d[0];
                xw_arm[(i, k)] = w * (x - 1.0) * d[0];
                d1[(k, i)] = d[1];
                d2[(k, i)] = d[2];
            }
        }
        let mut a = Mat::<f64>::zeros(n, n);
        let mut b = Mat::<f64>::zeros(n, n);
        let mut g = Mat::<f64>::zeros(n, n);
        matmul(&mut a, Accum::Replace, &xw, &d2, 1.0, Par::Seq);
        matmul(&mut b, Accum::Replace, &xw_arm, &d2, 1.0, Par::Seq);
        matmul(&mut g, Accum::Replace, &xw, &d1, 1.0, Par::Seq);
        pipedyn_eigen::numeric::clear_upper_vector_state();
        Self {
            mu4: modes.mu().iter().map(|m| m.powi(4)).collect(),
            a,
            b,
            g,
            rule,
        }
    }

    /// Truncation order N_W.
    pub fn order(&self) -> usize {
        self.mu4.len()
    }

    /// μ_j⁴, the modal stiffnesses of the beam alone.
    pub fn mu4(&self) -> &[f64] {
        &self.mu4
    }

    /// A_ij = ∫ X̃_i X̃_j'' dx (centrifugal operator).
    pub fn a(&self) -> &Mat<f64> {
        &self.a
    }

    /// B_ij = ∫ (x − 1) X̃_i X̃_j'' dx (gravity-tension operator, part 1).
    pub fn b(&self) -> &Mat<f64> {
        &self.b
    }

    /// G_ij = ∫ X̃_i X̃_j' dx (Coriolis operator; also part 2 of gravity).
    pub fn g(&self) -> &Mat<f64> {
        &self.g
    }

    /// The quadrature rule used.
    pub fn rule(&self) -> &CompositeRule {
        &self.rule
    }

    /// Projection of a shape f(x) on the modes: ∫ X̃_i f dx, evaluated with
    /// `modes` (the set these operators were assembled from).
    pub fn project(&self, modes: &ModeSet, mut f: impl FnMut(f64) -> f64) -> Vec<f64> {
        let fx: Vec<f64> = self.rule.nodes.iter().map(|&x| f(x)).collect();
        (0..modes.len())
            .map(|i| {
                self.rule
                    .nodes
                    .iter()
                    .zip(&self.rule.weights)
                    .zip(&fx)
                    .map(|((&x, &w), &v)| w * modes.value(i, x) * v)
                    .sum()
            })
            .collect()
    }

    /// Binds the operators to a flow state.
    pub fn bind(&self, state: TwoPhaseState) -> TruncatedModel {
        let n = self.order();
        let gamma = state.gamma();
        let base_stiffness = Mat::from_fn(n, n, |i, j| {
            let diag = if i == j { self.mu4[i] } else { 0.0 };
            diag + gamma * (self.b[(i, j)] + self.g[(i, j)])
        });
        TruncatedModel {
            operators: self.clone(),
            state,
            base_stiffness,
        }
    }
}

/// Mass, damping and stiffness of the truncated system at one Γ_l:
/// M w̄'' + C w̄' + K w̄ = 0 (dimensionless time τ).
#[derive(Clone, Debug)]
pub struct TruncatedSystem {
    /// M; the identity for orthonormal modes.
    pub mass: Mat<f64>,
    /// C = 2 (Σ Γ_k √β_k) G.
    pub damping: Mat<f64>,
    /// K = diag(μ⁴) + (Σ Γ_k²) A + γ (B + G).
    pub stiffness: Mat<f64>,
}

impl TruncatedSystem {
    /// An all-zero system of order `n` (identity mass), for reuse with
    /// [`TruncatedModel::system_into`].
    pub fn zeros(n: usize) -> Self {
        Self {
            mass: Mat::identity(n, n),
            damping: Mat::zeros(n, n),
            stiffness: Mat::zeros(n, n),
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
    /// limit (docs/model-collocation.md).
    fn frequency_limit(&self) -> f64 {
        f64::INFINITY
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

/// GITT operators bound to a two-phase flow state.
#[derive(Clone, Debug)]
pub struct TruncatedModel {
    operators: GittOperators,
    state: TwoPhaseState,
    base_stiffness: Mat<f64>,
}

impl TruncatedModel {
    /// The operators.
    pub fn operators(&self) -> &GittOperators {
        &self.operators
    }

    /// The flow state.
    pub fn state(&self) -> &TwoPhaseState {
        &self.state
    }

    /// Truncation order N_W.
    pub fn order(&self) -> usize {
        self.operators.order()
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
        if out.order() != n {
            *out = TruncatedSystem::zeros(n);
        }
        let load = self.loading(gamma_l);
        let c = 2.0 * load.coriolis_sum;
        self.stiffness_into(gamma_l, &mut out.stiffness);
        let g = &self.operators.g;
        for j in 0..n {
            for i in 0..n {
                out.damping[(i, j)] = c * g[(i, j)];
            }
        }
    }

    /// Writes K(Γ_l) into `out` (must be N × N).
    pub fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        let n = self.order();
        if out.nrows() != n || out.ncols() != n {
            *out = Mat::zeros(n, n);
        }
        let s = self.loading(gamma_l).velocity_sq_sum;
        let a = &self.operators.a;
        let k0 = &self.base_stiffness;
        for j in 0..n {
            for i in 0..n {
                out[(i, j)] = k0[(i, j)] + s * a[(i, j)];
            }
        }
    }
}
