//! Everything a plugin crate needs, in one import: `use pipedyn::plugin::*;`.
//!
//! pipedyn has three plugin registries, each looked up by name from case
//! files, `--set` overrides, `pipedyn plugins` and `pipedyn.plugins()`:
//!
//! | kind | trait | registered with | selected in a case by |
//! |---|---|---|---|
//! | end condition | [`BoundaryCondition`] | [`register_boundary!`] ([`BoundaryModelEntry`]) | `[boundary.top] model = "…"` |
//! | slip model | [`SlipModel`] | [`register_slip!`] ([`SlipModelEntry`]) | `[fluid] slip = "…"`, `slip_params = {…}` |
//! | term of the equation | [`Term`] | [`register_term!`] ([`TermEntry`]) | `[[terms]] model = "…"` |
//!
//! This module re-exports the traits, what implementing them takes (the
//! parameter table [`Params`], the error types, [`GittOperators`] and
//! [`Block`] for terms, the strong-form parts for collocation), the three
//! `parse_*_params` helpers, the registries' listings (`boundary_models`,
//! `slip_models`, `term_models`, for a plugin's own tests), and the crates a plugin would otherwise have to
//! depend on at matching versions: [`inventory`] (the registries' own copy),
//! [`faer`] (a [`Block`]'s matrix is a [`Mat`]) and [`serde`] (parameter
//! structs). A plugin crate's `Cargo.toml` then needs `pipedyn` alone.
//!
//! A parameter struct derived through the re-exported serde names it with
//! `#[serde(crate = "pipedyn::plugin::serde")]`; [`Params`]' typed getters
//! (`check_known`, `require_number`, `number`) are the alternative without
//! serde.
//!
//! The linker drops a crate nothing names, and its registrations with it:
//! a binary or Python module using a plugin crate says
//! `use my_plugins as _;` (docs/plugins.md has the templates for the
//! command line and for `import pipedyn`).
//!
//! ```
//! use pipedyn::plugin::*;
//!
//! /// X = 0 and X' = 0 in the outward coordinate: a clamped end, by another name.
//! #[derive(Debug)]
//! struct Welded;
//!
//! impl BoundaryCondition for Welded {
//!     fn name(&self) -> &'static str {
//!         "welded"
//!     }
//!     fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
//!         [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
//!     }
//! }
//!
//! fn build(params: &Params, _ctx: &BuildContext) -> Result<Box<dyn BoundaryCondition>, EigenError> {
//!     params.check_known(&[]).map_err(|e| EigenError::params("welded", e))?;
//!     Ok(Box::new(Welded))
//! }
//!
//! register_boundary! {
//!     name: "welded",
//!     summary: "a clamped end under another name",
//!     params: &[],
//!     build: build,
//! }
//!
//! // Usable by name, as a case file's `[boundary.bottom] model = "welded"`.
//! let case = pipedyn::Case::default_case()
//!     .with_override("boundary.bottom.model", "welded")?
//!     .with_override("boundary.top.model", "clamped")?;
//! let mu = case.beam_modes()?.mu()[0];
//! assert!((mu - 4.730041).abs() < 1e-6); // clamped–clamped, cos μ cosh μ = 1
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

/// The `inventory` crate the registries collect with (`submit!`), so that a
/// plugin registers with the same version without depending on it.
pub use pipedyn_eigen::inventory;

/// The dense linear algebra of [`Block`] matrices.
pub use faer;
/// A dense matrix, e.g. `Mat::identity(n, n)` for a [`Block`].
pub use faer::Mat;

/// serde, for parameter structs: `#[derive(Deserialize)]` with
/// `#[serde(crate = "pipedyn::plugin::serde", deny_unknown_fields)]`.
pub use serde;
/// serde's `Deserialize` (trait and derive), for parameter structs.
pub use serde::Deserialize;

pub use pipedyn_numeric::CompositeRule;
pub use pipedyn_params::{Alternatives, ParamError, Params, RangeError, Value as ParamValue};

pub use pipedyn_eigen::{
    BeamModes, BoundaryCondition, BoundaryModelEntry, BuildContext, BuildFn as BoundaryBuildFn,
    EigenError, boundary_models, parse_params as parse_boundary_params,
};

pub use pipedyn_flow::{
    FlowConditions, FlowError, FlowLoading, SlipModel, SlipModelEntry,
    parse_params as parse_slip_params, slip_models,
};

pub use pipedyn_transform::{
    Block, Coefficient, End, EndPart, EndRelation, GittOperators, PointConstraint, PointPart,
    Profile, StrongForm, StrongPart, Symmetry, Target, Term, TermBuildFn, TermContext, TermEntry,
    TransformError, parse_params as parse_term_params, term_models,
};

pub use crate::{register_boundary, register_slip, register_term};

/// Registers a boundary model (a [`BoundaryModelEntry`]) by name.
///
/// The fields are those of [`BoundaryModelEntry`], in this order;
/// `alternatives` may be left out (none). Expands to
/// `pipedyn::plugin::inventory::submit!`, at item level (module scope).
///
/// ```
/// use pipedyn::plugin::*;
///
/// # #[derive(Debug)]
/// # struct Compliance(f64);
/// # impl BoundaryCondition for Compliance {
/// #     fn name(&self) -> &'static str { "rotational-compliance" }
/// #     fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
/// #         let s = 1.0 + self.0;
/// #         [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0 / s, self.0 / s, 0.0]]
/// #     }
/// # }
/// fn build_compliance(params: &Params, _ctx: &BuildContext) -> Result<Box<dyn BoundaryCondition>, EigenError> {
///     let at = |e| EigenError::params("rotational-compliance", e);
///     params.check_known(&["c"]).map_err(at)?;
///     let c = EigenError::check_range("c", params.require_number("c").map_err(at)?, 0.0, f64::MAX, ">= 0")?;
///     Ok(Box::new(Compliance(c)))
/// }
///
/// register_boundary! {
///     name: "rotational-compliance",
///     summary: "pinned end with a torsion spring given by its compliance",
///     params: &[("c", "compliance c = EI/(kL), >= 0")],
///     build: build_compliance,
/// }
///
/// assert!(boundary_models().iter().any(|e| e.name == "rotational-compliance"));
/// ```
#[macro_export]
macro_rules! register_boundary {
    (
        name: $name:expr,
        summary: $summary:expr,
        params: $params:expr,
        build: $build:expr $(,)?
    ) => {
        $crate::register_boundary! {
            name: $name,
            summary: $summary,
            params: $params,
            alternatives: &[],
            build: $build,
        }
    };
    (
        name: $name:expr,
        summary: $summary:expr,
        params: $params:expr,
        alternatives: $alternatives:expr,
        build: $build:expr $(,)?
    ) => {
        $crate::plugin::inventory::submit! {
            $crate::plugin::BoundaryModelEntry {
                name: $name,
                summary: $summary,
                params: $params,
                alternatives: $alternatives,
                build: $build,
            }
        }
    };
}

/// Registers a slip model (a [`SlipModelEntry`]) by name.
///
/// The fields are those of [`SlipModelEntry`], in this order;
/// `alternatives` may be left out (none). Expands to
/// `pipedyn::plugin::inventory::submit!`, at item level (module scope).
///
/// ```
/// use pipedyn::plugin::*;
///
/// #[derive(Debug)]
/// struct ConstantSlip(f64);
///
/// impl SlipModel for ConstantSlip {
///     fn name(&self) -> &'static str {
///         "constant-slip"
///     }
///     fn slip_ratio(&self, _eps_g: f64, _rho_gas: f64, _rho_liquid: f64) -> Result<f64, FlowError> {
///         Ok(self.0)
///     }
/// }
///
/// #[derive(Deserialize)]
/// #[serde(crate = "pipedyn::plugin::serde", deny_unknown_fields)]
/// struct Parameters {
///     k: f64,
/// }
///
/// fn build_constant_slip(params: &Params) -> Result<Box<dyn SlipModel>, FlowError> {
///     let Parameters { k } = parse_slip_params("constant-slip", params)?;
///     Ok(Box::new(ConstantSlip(k)))
/// }
///
/// register_slip! {
///     name: "constant-slip",
///     summary: "constant slip ratio K = k",
///     params: &[("k", "slip ratio, > 0")],
///     build: build_constant_slip,
/// }
///
/// // `fluid.slip = "constant-slip"`, `fluid.slip_params = { k = 2 }`:
/// let set = |k: &str, v: &str| (k.to_string(), v.to_string());
/// let case = pipedyn::Case::default_case()
///     .with_overrides(&[set("fluid.slip", "constant-slip"), set("fluid.slip_params.k", "2")])?;
/// assert_eq!(case.state().slip_ratio(), 2.0);
/// # Ok::<(), pipedyn::CaseError>(())
/// ```
#[macro_export]
macro_rules! register_slip {
    (
        name: $name:expr,
        summary: $summary:expr,
        params: $params:expr,
        build: $build:expr $(,)?
    ) => {
        $crate::register_slip! {
            name: $name,
            summary: $summary,
            params: $params,
            alternatives: &[],
            build: $build,
        }
    };
    (
        name: $name:expr,
        summary: $summary:expr,
        params: $params:expr,
        alternatives: $alternatives:expr,
        build: $build:expr $(,)?
    ) => {
        $crate::plugin::inventory::submit! {
            $crate::plugin::SlipModelEntry {
                name: $name,
                summary: $summary,
                params: $params,
                alternatives: $alternatives,
                build: $build,
            }
        }
    };
}

/// Registers a term of the equation of motion (a [`TermEntry`]) by name.
///
/// The fields are those of [`TermEntry`], in this order; `alternatives`
/// may be left out (none). Expands to `pipedyn::plugin::inventory::submit!`,
/// at item level (module scope).
///
/// ```
/// use pipedyn::plugin::*;
///
/// /// A Winkler foundation k* w: K += k* I on the orthonormal beam modes.
/// #[derive(Debug)]
/// struct Winkler(f64);
///
/// impl Term for Winkler {
///     fn name(&self) -> &'static str {
///         "my-winkler"
///     }
///     fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
///         let n = basis.order();
///         Ok(vec![Block {
///             target: Target::Stiffness,
///             coefficient: Coefficient::Constant,
///             factor: self.0,
///             matrix: Mat::identity(n, n),
///             symmetry: Symmetry::Symmetric,
///         }])
///     }
/// }
///
/// fn build(params: &Params, _ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
///     let at = |e| TransformError::params("my-winkler", e);
///     params.check_known(&["k_star"]).map_err(at)?;
///     let k = params.number("k_star").map_err(at)?.unwrap_or(0.0);
///     Ok(Box::new(Winkler(TransformError::check_range("k_star", k, 0.0, f64::MAX, ">= 0")?)))
/// }
///
/// register_term! {
///     name: "my-winkler",
///     summary: "Winkler foundation k* w",
///     params: &[("k_star", "spring modulus k* = kL^4/EI, >= 0")],
///     build: build,
/// }
///
/// assert!(term_models().iter().any(|e| e.name == "my-winkler"));
/// ```
#[macro_export]
macro_rules! register_term {
    (
        name: $name:expr,
        summary: $summary:expr,
        params: $params:expr,
        build: $build:expr $(,)?
    ) => {
        $crate::register_term! {
            name: $name,
            summary: $summary,
            params: $params,
            alternatives: &[],
            build: $build,
        }
    };
    (
        name: $name:expr,
        summary: $summary:expr,
        params: $params:expr,
        alternatives: $alternatives:expr,
        build: $build:expr $(,)?
    ) => {
        $crate::plugin::inventory::submit! {
            $crate::plugin::TermEntry {
                name: $name,
                summary: $summary,
                params: $params,
                alternatives: $alternatives,
                build: $build,
            }
        }
    };
}
