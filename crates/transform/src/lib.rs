//! # pipedyn-transform: GITT matrix assembly
//!
//! Projects the dimensionless equation of motion of a pipe conveying
//! two-phase flow (Fu et al. 2025; docs/model.md §2, §6) onto the normalized
//! eigenfunctions X̃_1..X̃_N of its end conditions and returns the truncated
//! system
//!
//! ```text
//!     M w̄'' + C w̄' + K w̄ = 0,
//! ```
//!
//! as a sum of [`Term`]s. The paper's terms ([`paper_terms`]) are always
//! present and give
//!
//! ```text
//!     M = I,
//!     C = 2 (Σ Γ_k √β_k) G,
//!     K = diag(μ_j⁴) + γ (B + G) + (Σ Γ_k²) A,
//!     A_ij = ∫ X̃_i X̃_j'',  B_ij = ∫ (x − 1) X̃_i X̃_j'',  G_ij = ∫ X̃_i X̃_j'.
//! ```
//!
//! Extra terms (elastic foundation, axial tension, damping, tip mass, a
//! follower load, a point spring, a point mass, or a plugin's) add their
//! own blocks (docs/model.md §13). A point support adds none: it
//! constrains the coordinates, and every system is projected on the
//! amplitudes it allows ([`TruncatedModel::coordinates`]).
//!
//! ## Principal types
//!
//! - [`GittOperators`]: A, B, G and μ⁴ for a [`BeamModes`], assembled once by
//!   Gauss–Legendre quadrature; independent of the flow.
//! - [`Term`], [`Block`], [`TermEntry`] (the `inventory` registry,
//!   [`term_models`], [`term_model`]): the extension point.
//! - [`TruncatedModel`]: operators and terms bound to a [`TwoPhaseState`];
//!   every Γ_l-independent block is summed once, so a sweep over Γ_l only
//!   adds the flow-dependent blocks.
//! - [`TruncatedSystem`]: the mass, damping and stiffness matrices at one
//!   Γ_l, with its [`Structure`] record.
//!
//! ## Conventions and limitations
//!
//! Everything is dimensionless (docs/model.md §2). Matrix index i is the
//! test function, j the trial function. The assembly assumes nothing about
//! symmetry: A and B + G are symmetric and G skew-symmetric only because the
//! modes vanish at both ends, which is measured when the model is bound
//! ([`Symmetry::detect`]) and checked by the tests. Quadrature uses one
//! 20-node panel per half-wave of the highest mode kept.

mod builtin_terms;
mod error;
mod follower_load;
mod model;
mod paper_terms;
mod point_terms;
mod strong;
mod structure;
mod term;

pub use builtin_terms::{
    AxialTension, ElasticFoundation, ExternalDamping, InternalDamping, TipMass,
};
pub use error::TransformError;
pub use follower_load::FollowerLoad;
pub use model::{SystemFamily, TruncatedModel, TruncatedSystem};
pub use paper_terms::{Bending, Centrifugal, Coriolis, GravityTension, Inertia, paper_terms};
pub use pipedyn_params::{Alternatives, ParamError, Params, Value as ParamValue};
pub use point_terms::{PointMass, PointSpring, PointSupport};
pub use strong::{
    End, EndPart, EndRelation, PointConstraint, PointPart, Profile, StrongForm, StrongPart,
};
pub use structure::{STRUCTURE_TOL, Structure, Symmetry};
pub use term::{
    Block, Coefficient, Target, Term, TermBuildFn, TermContext, TermEntry, parse_params,
    term_alternatives, term_model, term_models,
};

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use pipedyn_eigen::BeamModes;
use pipedyn_flow::TwoPhaseState;
use pipedyn_numeric::{CompositeRule, faer_call};

/// The flow-independent GITT operators of a mode set.
#[derive(Clone, Debug)]
pub struct GittOperators {
    mu4: Vec<f64>,
    a: Mat<f64>,
    b: Mat<f64>,
    g: Mat<f64>,
    rule: CompositeRule,
    modes: BeamModes,
}

impl GittOperators {
    /// Assembles A, B and G with the default rule for the highest mode.
    pub fn assemble(modes: &BeamModes) -> Self {
        let mu_max = modes.mu().last().copied().unwrap_or(1.0);
        Self::assemble_with_rule(modes, CompositeRule::for_wavenumber(mu_max))
    }

    /// Assembles with a caller-chosen quadrature rule on [0, 1].
    pub fn assemble_with_rule(modes: &BeamModes, rule: CompositeRule) -> Self {
        let n = modes.len();
        let q = rule.len();
        // Rows: modes; columns: quadrature nodes.
        let mut xw = Mat::<f64>::zeros(n, q); // w_q X_i(x_q)
        let mut xw_arm = Mat::<f64>::zeros(n, q); // w_q (x_q − 1) X_i(x_q)
        let mut d1 = Mat::<f64>::zeros(q, n); // X_j'(x_q)
        let mut d2 = Mat::<f64>::zeros(q, n); // X_j''(x_q)
        for i in 0..n {
            modes.derivatives_at_nodes(i, &rule.nodes, |k, d| {
                let (x, w) = (rule.nodes[k], rule.weights[k]);
                xw[(i, k)] = w * d[0];
                xw_arm[(i, k)] = w * (x - 1.0) * d[0];
                d1[(k, i)] = d[1];
                d2[(k, i)] = d[2];
            });
        }
        let mut a = Mat::<f64>::zeros(n, n);
        let mut b = Mat::<f64>::zeros(n, n);
        let mut g = Mat::<f64>::zeros(n, n);
        faer_call(|| {
            matmul(&mut a, Accum::Replace, &xw, &d2, 1.0, Par::Seq);
            matmul(&mut b, Accum::Replace, &xw_arm, &d2, 1.0, Par::Seq);
            matmul(&mut g, Accum::Replace, &xw, &d1, 1.0, Par::Seq);
        });
        Self {
            mu4: modes.mu().iter().map(|m| m.powi(4)).collect(),
            a,
            b,
            g,
            rule,
            modes: modes.clone(),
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
    pub fn project(&self, modes: &BeamModes, mut f: impl FnMut(f64) -> f64) -> Vec<f64> {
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

    /// The eigenfunctions these operators were assembled from.
    pub fn beam_modes(&self) -> &BeamModes {
        &self.modes
    }

    /// X̃_i(x) for every mode i.
    pub fn values_at(&self, x: f64) -> Vec<f64> {
        (0..self.modes.len())
            .map(|i| self.modes.value(i, x))
            .collect()
    }

    /// D_ij = ∫ X̃_i' X̃_j' dx, the energy form of a uniform tension (equal to
    /// −A when the modes vanish at both ends). Computed on demand by the
    /// operators' rule and symmetrized, so it is exactly symmetric.
    pub fn slope_product(&self) -> Mat<f64> {
        self.derivative_product(1, &self.rule)
    }

    /// E_ij = ∫ X̃_i'' X̃_j'' dx, the bending energy of the beam alone (the
    /// Kelvin–Voigt damping of the beam, docs/model.md §13). Integrating by
    /// parts, ∫ X̃_i X̃_j'''' = E_ij + [X̃_i X̃_j''' − X̃_i' X̃_j'']₀¹, and the
    /// boundary terms are the end springs' energy: they vanish at pinned,
    /// clamped, free and guided ends, where E = diag(μ⁴). Computed on
    /// demand by the operators' rule and symmetrized, so it is exactly
    /// symmetric.
    pub fn curvature_product(&self) -> Mat<f64> {
        self.derivative_product(2, &self.rule)
    }

    /// ∫₀^{x0} X̃_i' X̃_j' dx for 0 ≤ x0 ≤ 1 (clamped to it):
    /// [`Self::slope_product`] over the part of the pipe between the support
    /// end x = 0 and x0 (the tension of a point mass's weight). The
    /// integrand stops at x0, which would spoil the operators' own rule, so
    /// the integral is taken by a composite Gauss–Legendre rule on [0, x0]
    /// with as many 20-node panels as the operators' rule has on [0, 1]
    /// (exact to rounding, like it). Symmetrized.
    pub fn slope_product_to(&self, x0: f64) -> Mat<f64> {
        let x0 = x0.clamp(0.0, 1.0);
        let panels = (self.rule.len() / 20).max(4);
        let unit = CompositeRule::new(panels, 20);
        let rule = CompositeRule {
            nodes: unit.nodes.iter().map(|x| x * x0).collect(),
            weights: unit.weights.iter().map(|w| w * x0).collect(),
        };
        self.derivative_product(1, &rule)
    }

    /// ∫ X̃_i⁽ᵐ⁾ X̃_j⁽ᵐ⁾ dx by `rule`, symmetrized.
    fn derivative_product(&self, m: usize, rule: &CompositeRule) -> Mat<f64> {
        let n = self.order();
        let q = rule.len();
        let mut wd = Mat::<f64>::zeros(n, q);
        let mut d = Mat::<f64>::zeros(q, n);
        for i in 0..n {
            self.modes.derivatives_at_nodes(i, &rule.nodes, |k, all| {
                let v = all[m];
                wd[(i, k)] = rule.weights[k] * v;
                d[(k, i)] = v;
            });
        }
        let mut raw = Mat::<f64>::zeros(n, n);
        faer_call(|| matmul(&mut raw, Accum::Replace, &wd, &d, 1.0, Par::Seq));
        Mat::from_fn(n, n, |i, j| 0.5 * (raw[(i, j)] + raw[(j, i)]))
    }

    /// Binds the operators to a flow state with the paper's terms only
    /// ([`paper_terms`]).
    pub fn bind(&self, state: TwoPhaseState) -> TruncatedModel {
        TruncatedModel::paper(self.clone(), state)
    }

    /// Binds the operators to a flow state with the paper's terms followed
    /// by `extra` terms (in that order).
    ///
    /// # Errors
    ///
    /// A term's own error, or [`TransformError::InvalidBlock`] when a block
    /// has the wrong size, a non-finite factor, or a declared symmetry that
    /// does not hold to [`STRUCTURE_TOL`].
    pub fn bind_with_terms(
        &self,
        state: TwoPhaseState,
        extra: &[std::sync::Arc<dyn Term>],
    ) -> Result<TruncatedModel, TransformError> {
        TruncatedModel::with_terms(self.clone(), state, extra)
    }
}
