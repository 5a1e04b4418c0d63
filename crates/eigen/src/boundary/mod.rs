//! End conditions of the beam and their plugin registry
//! (docs/model.md §3 Boundary conditions).
//!
//! - `classic`: the paper's ends (simply supported, clamped, torsion spring).
//! - `elastic`: free, guided, and an end on translational and rotational
//!   springs whose limits are exactly the four classical ends.
//! - `linear`: any two constant relations given as numbers.

use crate::error::EigenError;
use pipedyn_params::{Alternatives, Params};
use serde::Deserialize;
use std::fmt::Debug;

pub(crate) mod classic;
pub(crate) mod elastic;
pub(crate) mod linear;

/// One end of the beam: two linear relations among X, X', X'', X''' that
/// hold there.
///
/// Relations are written in the **outward** coordinate s of the end
/// (s = −x at the top, x = 0; s = x − 1 at the bottom, x = 1), so a model is
/// the same object at either end: row `[c0, c1, c2, c3]` means
/// c0 X + c1 dX/ds + c2 d²X/ds² + c3 d³X/ds³ = 0. The solver handles the sign
/// flip of odd derivatives at the top and the scaling by powers of μ.
///
/// Implementations must be cheap to evaluate and continuous in `mu`; the root
/// scan evaluates them a few hundred times per solve.
///
/// **`relations` is also called with `mu = 0`.** At μ = 0 the solutions of
/// X'''' = 0 are the cubics 1, x, x², x³; the solver evaluates the relations
/// on them to find rigid-body beam modes (free–free, pinned–free, …). Its
/// small-μ scan (μ ≤ [`KRYLOV_MU_MAX`](crate::KRYLOV_MU_MAX), analytic in
/// μ⁴) needs relations that do not change with μ; it runs only when
/// `relations` returns the same rows at μ = 0, 0.25, 0.5, 1 and 2 (all
/// built-in models). For other models the solver keeps the rigid-body modes
/// and the exponential scan from
/// [`MU_SCAN_START`](crate::MU_SCAN_START), which can miss two roots closer
/// than π/8.
///
/// The solver finds real eigenvalues μ⁴ ≥ 0 only. A model must describe an
/// end that stores non-negative energy (X_sss X − X_ss X_s ≥ 0 on its
/// relations: springs, not negative springs); `Linear` checks this for its
/// rows. Relations that are not self-adjoint give eigenfunctions that are not
/// orthogonal, which [`solve`](crate::solve) refuses with
/// [`EigenError::NotOrthonormal`] (docs/model.md §3 Boundary conditions).
pub trait BoundaryCondition: Send + Sync + Debug {
    /// The registered model name, e.g. `"rotational-spring"`.
    fn name(&self) -> &'static str;

    /// The two relations at wavenumber `mu` (>= 0), in the outward coordinate.
    fn relations(&self, mu: f64) -> [[f64; 4]; 2];

    /// A short human-readable description with parameters, for reports.
    fn describe(&self) -> String {
        self.name().to_string()
    }
}

/// A number in a model's [`describe`](BoundaryCondition::describe): the
/// shortest form between 1e-4 and 1e7, scientific notation outside (no
/// 300-digit λ for λ = 1e-300), and for an infinite stiffness (factor 1)
/// `∞ (rigid)` with the word saying what the end is, never `inf`
/// (issue 24 class 10).
pub fn describe_number(value: f64, rigid: &str) -> String {
    if value.is_infinite() {
        format!("∞ ({rigid})")
    } else {
        pipedyn_numeric::display_number(value)
    }
}

/// What a model's builder may need besides its own parameters: the pipe's
/// bending stiffness and length, to convert a dimensional spring stiffness.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BuildContext {
    /// Bending stiffness EI in N·m², if known.
    pub ei: Option<f64>,
    /// Pipe length L in m, if known.
    pub length: Option<f64>,
}

/// The pipe's EI (N·m²) and length L (m) that a dimensional spring
/// stiffness is converted with, each checked finite and > 0 (keys
/// `pipe.ei`, `pipe.length`).
pub(crate) fn pipe_scales(ei: f64, length: f64) -> Result<(f64, f64), EigenError> {
    use pipedyn_params::RangeError as _;
    let positive = "a finite number > 0";
    let ei = EigenError::check_range("pipe.ei", ei, f64::MIN_POSITIVE, f64::MAX, positive)?;
    let length =
        EigenError::check_range("pipe.length", length, f64::MIN_POSITIVE, f64::MAX, positive)?;
    Ok((ei, length))
}

/// A registered boundary model.
///
/// Register with `inventory::submit!` from any crate (through the
/// re-export [`inventory`](crate::inventory), so that the plugin and the
/// core share one `inventory` version). This example registers a pinned end
/// on a torsion spring of dimensionless stiffness λ = kL/EI, builds it by
/// name as the registry does for a case file, and checks it against the
/// closed form: at λ = 0 both ends are simply supported, μ_n = nπ
/// (docs/model.md §3, §5).
///
/// ```
/// use pipedyn_eigen::{
///     BoundaryCondition, BoundaryModelEntry, BuildContext, EigenError, Params,
/// };
///
/// /// Pinned end, torsion spring λ ≥ 0: X = 0 and X_ss + λ X_s = 0 in the
/// /// outward coordinate s.
/// #[derive(Debug)]
/// struct TorsionPin {
///     lambda: f64,
/// }
///
/// impl BoundaryCondition for TorsionPin {
///     fn name(&self) -> &'static str {
///         "doc-torsion-pin"
///     }
///     fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
///         [[1.0, 0.0, 0.0, 0.0], [0.0, self.lambda, 1.0, 0.0]]
///     }
/// }
///
/// #[derive(serde::Deserialize)]
/// #[serde(deny_unknown_fields)]
/// struct TorsionPinParams {
///     lambda: f64,
/// }
///
/// fn build(
///     params: &Params,
///     _ctx: &BuildContext,
/// ) -> Result<Box<dyn BoundaryCondition>, EigenError> {
///     let p: TorsionPinParams = pipedyn_eigen::parse_params("doc-torsion-pin", params)?;
///     if !(p.lambda.is_finite() && p.lambda >= 0.0) {
///         return Err(EigenError::InvalidParameters {
///             model: "doc-torsion-pin".into(),
///             key: Some("lambda".into()),
///             message: format!("must be finite and >= 0, got {}", p.lambda),
///         });
///     }
///     Ok(Box::new(TorsionPin { lambda: p.lambda }))
/// }
///
/// pipedyn_eigen::inventory::submit! {
///     BoundaryModelEntry {
///         name: "doc-torsion-pin",
///         summary: "pinned end on a torsion spring lambda = kL/EI",
///         params: &[("lambda", "dimensionless stiffness kL/EI, finite, >= 0")],
///         alternatives: &[],
///         build,
///     }
/// }
///
/// let ctx = BuildContext::default();
/// let end = pipedyn_eigen::boundary_model(
///     "doc-torsion-pin",
///     &Params::new().with("lambda", 0.0),
///     &ctx,
/// )?;
/// let beam_modes = pipedyn_eigen::solve(end.as_ref(), end.as_ref(), 3)?;
/// for (n, mu) in beam_modes.mu().iter().enumerate() {
///     let exact = (n + 1) as f64 * std::f64::consts::PI;
///     assert!((mu - exact).abs() < 1e-9, "mu_{} = {mu}, expected {exact}", n + 1);
/// }
///
/// // Bad input is a typed error naming the key, never a panic.
/// let err = pipedyn_eigen::boundary_model(
///     "doc-torsion-pin",
///     &Params::new().with("lambda", -1.0),
///     &ctx,
/// )
/// .unwrap_err();
/// assert!(matches!(err, EigenError::InvalidParameters { key: Some(ref k), .. } if k == "lambda"));
/// assert!(pipedyn_eigen::boundary_model("doc-torsion-pin", &Params::new().with("r", 0.5), &ctx).is_err());
/// # Ok::<(), EigenError>(())
/// ```
///
/// The builder receives a [`Params`] (not a TOML table: a plugin does not
/// depend on the facade's file format). [`parse_params`] deserializes it
/// into a `#[serde(deny_unknown_fields)]` struct; its errors keep the key
/// they are about, which the facade names by its full path
/// (`boundary.top.r`).
///
/// `inventory` collects entries at link time, and the linker drops a crate
/// that nothing references. A binary that uses a plugin crate must therefore
/// name it somewhere, e.g. `use my_boundary_plugin as _;` in `main.rs`.
pub struct BoundaryModelEntry {
    /// Name used in case files (`model = "…"`).
    pub name: &'static str,
    /// One line for `--help`-style listings.
    pub summary: &'static str,
    /// The parameters the builder accepts, as (key, meaning with unit and
    /// valid range), for listings such as `pipedyn plugins`. Empty for a
    /// model without parameters.
    pub params: &'static [(&'static str, &'static str)],
    /// Parameters given in one of several forms (a spring's `r`, `lambda`
    /// or `stiffness`). The builder checks them; a case override of one
    /// form removes the others (see [`Alternatives`]). Empty if none.
    pub alternatives: &'static [Alternatives],
    /// Builds the model from its parameters (the case file's
    /// `[boundary.top]` table without the `model` key). Unknown keys must be
    /// rejected.
    pub build: BuildFn,
}

/// Signature of a boundary model's builder.
pub type BuildFn = fn(&Params, &BuildContext) -> Result<Box<dyn BoundaryCondition>, EigenError>;

inventory::collect!(BoundaryModelEntry);

/// All registered boundary models, sorted by name.
pub fn boundary_models() -> Vec<&'static BoundaryModelEntry> {
    let mut all: Vec<_> = inventory::iter::<BoundaryModelEntry>.into_iter().collect();
    all.sort_by_key(|e| e.name);
    all
}

/// Builds the boundary model registered as `name` from its parameters.
pub fn boundary_model(
    name: &str,
    params: &Params,
    ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, EigenError> {
    let models = boundary_models();
    match models.iter().find(|e| e.name == name) {
        Some(entry) => (entry.build)(params, ctx),
        None => Err(EigenError::UnknownModel {
            name: name.to_string(),
            known: models.iter().map(|e| e.name.to_string()).collect(),
        }),
    }
}

/// Parses a model's parameters into `T` (which should use
/// `#[serde(deny_unknown_fields)]`), mapping errors to
/// [`EigenError::InvalidParameters`] with the key they are about.
pub fn parse_params<T: for<'de> Deserialize<'de>>(
    model: &str,
    params: &Params,
) -> Result<T, EigenError> {
    params.parse().map_err(|e| EigenError::params(model, e))
}

/// The declared [`Alternatives`] of the boundary model `name` (empty for
/// an unknown name).
pub fn boundary_alternatives(name: &str) -> &'static [Alternatives] {
    boundary_models()
        .into_iter()
        .find(|e| e.name == name)
        .map_or(&[], |e| e.alternatives)
}

/// A parameter table that must be empty.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct NoParams {}

/// Defines and registers an end condition that takes no parameters: a unit
/// struct (with the given doc comment) whose two relations are constant
/// rows, and a registry entry that refuses any key and builds the one value
/// of the type.
macro_rules! fixed_end {
    (
        $(#[$doc:meta])*
        $end:ident, $name:literal, $summary:literal, $rows:expr
    ) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $end;

        impl $crate::boundary::BoundaryCondition for $end {
            fn name(&self) -> &'static str {
                $name
            }
            fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
                $rows
            }
        }

        inventory::submit! {
            $crate::boundary::BoundaryModelEntry {
                name: $name,
                summary: $summary,
                params: &[],
                alternatives: &[],
                build: |params, _| {
                    $crate::boundary::parse_params::<$crate::boundary::NoParams>($name, params)?;
                    Ok(Box::new($end))
                },
            }
        }
    };
}
pub(crate) use fixed_end;
