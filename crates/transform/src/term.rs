//! The extension point: a term of the equation of motion and its Galerkin
//! blocks, with a plugin registry (docs/model.md §13 gives every built-in
//! term's equation and blocks).

use crate::GittOperators;
use crate::error::TransformError;
use crate::strong::{PointConstraint, StrongForm};
use crate::structure::Symmetry;
use faer::Mat;
use pipedyn_flow::{FlowLoading, TwoPhaseState};
use pipedyn_params::{Alternatives, Params};
use serde::Deserialize;
use std::fmt::Debug;

/// Which matrix of M w̄'' + C w̄' + K w̄ = 0 a block goes into.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// The mass matrix M.
    Mass,
    /// The damping (velocity) matrix C.
    Damping,
    /// The stiffness matrix K.
    Stiffness,
}

/// How a block's coefficient depends on the flow at Γ_l (the coefficients
/// of [`FlowLoading`]). The block contributes `factor × value × matrix`.
#[derive(Clone, Copy, Debug)]
pub enum Coefficient {
    /// 1: the block does not depend on the flow.
    Constant,
    /// Σ Γ_k², the centrifugal coefficient.
    VelocitySqSum,
    /// Σ Γ_k √β_k, the Coriolis coefficient.
    CoriolisSum,
    /// The gravity parameter γ at Γ_l.
    Gravity,
    /// Any other function of the loading (evaluated at every Γ_l).
    Custom(fn(&FlowLoading) -> f64),
}

impl Coefficient {
    /// The coefficient's value for `load`.
    pub fn value(&self, load: &FlowLoading) -> f64 {
        match self {
            Coefficient::Constant => 1.0,
            Coefficient::VelocitySqSum => load.velocity_sq_sum,
            Coefficient::CoriolisSum => load.coriolis_sum,
            Coefficient::Gravity => load.gravity,
            Coefficient::Custom(f) => f(load),
        }
    }

    /// Whether the value can change with Γ_l (γ may: some slip models make
    /// it velocity-dependent, so gravity blocks count as varying unless the
    /// loading says otherwise).
    pub(crate) fn is_constant(&self) -> bool {
        matches!(self, Coefficient::Constant)
    }
}

/// One Galerkin block of a term: `factor × coefficient(Γ_l) × matrix` added
/// to the `target` matrix. Matrix index i is the test function X̃_i, j the
/// trial function X̃_j.
#[derive(Clone, Debug)]
pub struct Block {
    /// The matrix it is added to.
    pub target: Target,
    /// The flow dependence of its coefficient.
    pub coefficient: Coefficient,
    /// A constant multiplier (the term's parameter, e.g. k*).
    pub factor: f64,
    /// The N × N block.
    pub matrix: Mat<f64>,
    /// The declared symmetry of `matrix`; checked numerically when bound
    /// ([`Symmetry::holds`] at [`crate::STRUCTURE_TOL`]), and a false
    /// declaration is an error.
    pub symmetry: Symmetry,
}

/// A term of the dimensionless equation of motion (docs/model.md §13),
/// e.g. a Winkler foundation k* w.
///
/// A term turns into Galerkin blocks on the eigenfunction basis of a
/// [`GittOperators`]; the model sums the blocks of all its terms. Terms are
/// built from case-file parameters through a [`TermEntry`] registered with
/// `inventory::submit!`.
pub trait Term: Send + Sync + Debug {
    /// The registered name, e.g. `"elastic-foundation"`.
    fn name(&self) -> &'static str;

    /// A short description with the parameters' values, for reports.
    fn describe(&self) -> String {
        self.name().to_string()
    }

    /// The term's blocks on `basis` (all N × N with N = `basis.order()`).
    ///
    /// # Errors
    ///
    /// [`TransformError::InvalidBlock`] when the term cannot act on this
    /// basis (e.g. a tip mass at an end that does not move).
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError>;

    /// The term's strong form ([`StrongForm`]: interior parts
    /// a(x) ∂ᵐw/∂xᵐ, contributions to the end relations, concentrated
    /// parts), for discretizations of the equation itself (Chebyshev
    /// collocation, docs/model.md §15). `None`, the default, means the term
    /// gives none: such a discretization must then refuse the case, naming
    /// the term, never drop it.
    fn strong_form(&self) -> Option<StrongForm> {
        None
    }

    /// Rigid point supports w(x0) = 0 the term imposes (empty, the default,
    /// for all but a point support). Every discretization honours them:
    /// GITT as a constraint on the coordinates, collocation by splitting the
    /// domain at x0.
    fn constraints(&self) -> Vec<PointConstraint> {
        Vec::new()
    }
}

/// The SI data a term's builder may need to convert dimensional parameters:
/// EI, L and the total mass per length Σ M_k + m. Each is `None` when the
/// model was given in dimensionless form only.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TermContext {
    /// Bending stiffness EI, N·m².
    pub ei: Option<f64>,
    /// Length L, m.
    pub length: Option<f64>,
    /// Total mass per length Σ M_k + m (fluid plus pipe), kg/m.
    pub total_mass_per_length: Option<f64>,
}

impl TermContext {
    /// The context of a flow state: all three for a state built from a pipe
    /// and a fluid, none for a dimensionless state.
    pub fn from_state(state: &TwoPhaseState) -> Self {
        let Some(pipe) = state.pipe() else {
            return Self::default();
        };
        let fluid = state.liquid_mass_per_length().unwrap_or(0.0)
            + state.gas_mass_per_length().unwrap_or(0.0);
        Self {
            ei: Some(pipe.ei),
            length: Some(pipe.length),
            total_mass_per_length: Some(fluid + pipe.mass_per_length),
        }
    }
}

/// A registered term.
///
/// Register with `inventory::submit!` from any crate. This example
/// registers a Winkler foundation k* w (k* = kL⁴/EI ≥ 0, dimensionless)
/// whose stiffness block is the Gram matrix ∫ X̃_i X̃_j dx computed by the
/// operators' quadrature, builds it by name as the registry does for a
/// `[[terms]]` table, and checks the block against the closed form: the
/// beam modes are orthonormal, so the block is k* I (docs/model.md §5,
/// §13).
///
/// ```
/// use pipedyn_eigen::{SimplySupported, solve};
/// use pipedyn_transform::{
///     Block, Coefficient, GittOperators, Params, Symmetry, Target, Term, TermContext, TermEntry,
///     TransformError,
/// };
///
/// #[derive(Debug)]
/// struct SpringBed {
///     k_star: f64,
/// }
///
/// impl Term for SpringBed {
///     fn name(&self) -> &'static str {
///         "doc-spring-bed"
///     }
///     fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
///         let modes = basis.beam_modes();
///         let n = basis.order();
///         // Column j: ∫ X̃_i X̃_j dx for every i.
///         let gram = faer::Mat::from_fn(n, n, |i, j| {
///             basis.project(modes, |x| modes.value(j, x))[i]
///         });
///         Ok(vec![Block {
///             target: Target::Stiffness,
///             coefficient: Coefficient::Constant,
///             factor: self.k_star,
///             matrix: gram,
///             symmetry: Symmetry::Symmetric,
///         }])
///     }
/// }
///
/// #[derive(serde::Deserialize)]
/// #[serde(deny_unknown_fields)]
/// struct SpringBedParams {
///     k_star: f64,
/// }
///
/// fn build(params: &Params, _ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
///     let p: SpringBedParams = pipedyn_transform::parse_params("doc-spring-bed", params)?;
///     if !(p.k_star.is_finite() && p.k_star >= 0.0) {
///         return Err(TransformError::InvalidParameters {
///             model: "doc-spring-bed".into(),
///             key: Some("k_star".into()),
///             message: format!("must be finite and >= 0, got {}", p.k_star),
///         });
///     }
///     Ok(Box::new(SpringBed { k_star: p.k_star }))
/// }
///
/// inventory::submit! {
///     TermEntry {
///         name: "doc-spring-bed",
///         summary: "Winkler foundation k_star w",
///         params: &[("k_star", "dimensionless modulus kL^4/EI, finite, >= 0")],
///         alternatives: &[],
///         build,
///     }
/// }
///
/// let ctx = TermContext::default();
/// let term = pipedyn_transform::term_model(
///     "doc-spring-bed",
///     &Params::new().with("k_star", 2.5),
///     &ctx,
/// )?;
/// let basis = GittOperators::assemble(&solve(&SimplySupported, &SimplySupported, 4).unwrap());
/// let blocks = term.blocks(&basis)?;
/// assert_eq!(blocks.len(), 1);
/// assert_eq!(blocks[0].factor, 2.5);
/// for i in 0..4 {
///     for j in 0..4 {
///         let delta = if i == j { 1.0 } else { 0.0 };
///         assert!((blocks[0].matrix[(i, j)] - delta).abs() < 1e-10);
///     }
/// }
///
/// // Bad input is a typed error naming the key, never a panic.
/// let err = pipedyn_transform::term_model(
///     "doc-spring-bed",
///     &Params::new().with("k_star", -1.0),
///     &ctx,
/// )
/// .unwrap_err();
/// assert!(matches!(err, TransformError::InvalidParameters { key: Some(ref k), .. } if k == "k_star"));
/// # Ok::<(), TransformError>(())
/// ```
///
/// As for boundary models, a binary must reference the plugin crate
/// (`use my_plugin as _;`) or the linker drops its entries.
pub struct TermEntry {
    /// Name used in case files (`[[terms]] model = "…"`).
    pub name: &'static str,
    /// One line for listings.
    pub summary: &'static str,
    /// The accepted parameters, as (key, meaning with unit and valid range).
    pub params: &'static [(&'static str, &'static str)],
    /// Parameters given in one of several forms (`k` or `k_star`). The
    /// builder checks them; a case override of one form removes the
    /// others. Empty if none.
    pub alternatives: &'static [Alternatives],
    /// Builds the term from its parameters (the `[[terms]]` table without
    /// `model`). Unknown keys must be rejected ([`parse_params`] with a
    /// `#[serde(deny_unknown_fields)]` struct does that).
    pub build: TermBuildFn,
}

/// Signature of a term's builder.
pub type TermBuildFn = fn(&Params, &TermContext) -> Result<Box<dyn Term>, TransformError>;

inventory::collect!(TermEntry);

/// All registered terms, sorted by name.
pub fn term_models() -> Vec<&'static TermEntry> {
    let mut all: Vec<_> = inventory::iter::<TermEntry>.into_iter().collect();
    all.sort_by_key(|e| e.name);
    all
}

/// Builds the term registered as `name` from its parameters.
///
/// # Errors
///
/// [`TransformError::UnknownModel`] listing the known names, or the
/// builder's error.
pub fn term_model(
    name: &str,
    params: &Params,
    ctx: &TermContext,
) -> Result<Box<dyn Term>, TransformError> {
    let models = term_models();
    match models.iter().find(|e| e.name == name) {
        Some(entry) => (entry.build)(params, ctx),
        None => Err(TransformError::UnknownModel {
            name: name.to_string(),
            known: models.iter().map(|e| e.name.to_string()).collect(),
        }),
    }
}

/// Parses a term's parameters into `T` (use
/// `#[serde(deny_unknown_fields)]`), mapping errors to
/// [`TransformError::InvalidParameters`] with the key they are about.
pub fn parse_params<T: for<'de> Deserialize<'de>>(
    model: &str,
    params: &Params,
) -> Result<T, TransformError> {
    params.parse().map_err(|e| TransformError::params(model, e))
}

/// The declared [`Alternatives`] of the term `name` (empty for an unknown
/// name).
pub fn term_alternatives(name: &str) -> &'static [Alternatives] {
    term_models()
        .into_iter()
        .find(|e| e.name == name)
        .map_or(&[], |e| e.alternatives)
}
