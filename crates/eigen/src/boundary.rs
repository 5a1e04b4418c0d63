//! End conditions of the beam and their plugin registry.

use crate::error::{EigenError, check_range};
use serde::Deserialize;
use std::fmt::Debug;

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
pub trait BoundaryCondition: Send + Sync + Debug {
    /// The registered model name, e.g. `"rotational-spring"`.
    fn name(&self) -> &'static str;

    /// The two relations at wavenumber `mu` (> 0), in the outward coordinate.
    fn relations(&self, mu: f64) -> [[f64; 4]; 2];

    /// A short human-readable description with parameters, for reports.
    fn describe(&self) -> String {
        self.name().to_string()
    }
}

/// Simply supported (pinned) end: X = 0, X'' = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SimplySupported;

impl BoundaryCondition for SimplySupported {
    fn name(&self) -> &'static str {
        "simply-supported"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]
    }
}

/// Clamped end: X = 0, X' = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Clamped;

impl BoundaryCondition for Clamped {
    fn name(&self) -> &'static str {
        "clamped"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
    }
}

/// Pinned end held against rotation by a linear torsion spring.
///
/// In the outward coordinate the spring condition is X_ss + λ X_s = 0 with
/// λ = kL/EI (model.md §3: w''(0) = λ1 w'(0), w''(1) = −λ2 w'(1)). It is
/// stored as the rotational stiffness factor r = λ/(λ + 3) ∈ [0, 1] and
/// applied as (1 − r) X_ss + 3r X_s = 0, so r = 0 is exactly
/// [`SimplySupported`] and r = 1 exactly [`Clamped`], with no infinities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotationalSpring {
    r: f64,
}

impl RotationalSpring {
    /// From the stiffness factor r ∈ [0, 1].
    pub fn from_factor(r: f64) -> Result<Self, EigenError> {
        check_range("r", r, 0.0, 1.0, "a finite number in [0, 1]").map(|r| Self { r })
    }

    /// From the dimensionless stiffness λ = kL/EI ≥ 0 (finite; use
    /// [`Clamped`] or r = 1 for a rigid end).
    pub fn from_lambda(lambda: f64) -> Result<Self, EigenError> {
        let lambda = check_range("lambda", lambda, 0.0, f64::MAX, "a finite number >= 0")?;
        Ok(Self {
            r: lambda / (lambda + 3.0),
        })
    }

    /// From a spring stiffness k in N·m/rad, with the pipe's EI (N·m²) and
    /// length L (m).
    pub fn from_stiffness(k: f64, ei: f64, length: f64) -> Result<Self, EigenError> {
        let k = check_range(
            "stiffness",
            k,
            0.0,
            f64::MAX,
            "a finite number >= 0 (N·m/rad)",
        )?;
        let ei = check_range(
            "pipe.ei",
            ei,
            f64::MIN_POSITIVE,
            f64::MAX,
            "a finite number > 0",
        )?;
        let length = check_range(
            "pipe.length",
            length,
            f64::MIN_POSITIVE,
            f64::MAX,
            "a finite number > 0",
        )?;
        Self::from_lambda(k * length / ei).map_err(|_| EigenError::OutOfRange {
            field: "stiffness".into(),
            value: k,
            expected: "a stiffness whose kL/EI is finite",
        })
    }

    /// The stiffness factor r = λ/(λ + 3).
    pub fn factor(&self) -> f64 {
        self.r
    }

    /// The dimensionless stiffness λ = 3r/(1 − r); infinite for r = 1.
    pub fn lambda(&self) -> f64 {
        if self.r >= 1.0 {
            f64::INFINITY
        } else {
            3.0 * self.r / (1.0 - self.r)
        }
    }
}

impl BoundaryCondition for RotationalSpring {
    fn name(&self) -> &'static str {
        "rotational-spring"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[1.0, 0.0, 0.0, 0.0], [0.0, 3.0 * self.r, 1.0 - self.r, 0.0]]
    }
    fn describe(&self) -> String {
        format!(
            "rotational-spring (r = {}, lambda = {})",
            self.r,
            self.lambda()
        )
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

/// A registered boundary model.
///
/// Register with `inventory::submit!` from any crate:
///
/// ```ignore
/// inventory::submit! {
///     pipedyn_eigen::BoundaryModelEntry {
///         name: "my-end",
///         summary: "what it is",
///         params: &[],
///         build: |params, ctx| { /* parse params */ Ok(Box::new(MyEnd)) },
///     }
/// }
/// ```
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
    /// Builds the model from its parameter table (the case file's
    /// `[boundary.top]` table without the `model` key). Unknown keys must be
    /// rejected.
    pub build: BuildFn,
}

/// Signature of a boundary model's builder.
pub type BuildFn =
    fn(&toml::Table, &BuildContext) -> Result<Box<dyn BoundaryCondition>, EigenError>;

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
    params: &toml::Table,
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

/// Parses a model's parameter table into `T` (which should use
/// `#[serde(deny_unknown_fields)]`), mapping errors to
/// [`EigenError::InvalidParameters`].
pub fn parse_params<T: for<'de> Deserialize<'de>>(
    model: &str,
    params: &toml::Table,
) -> Result<T, EigenError> {
    toml::Value::Table(params.clone())
        .try_into()
        .map_err(|e: toml::de::Error| EigenError::InvalidParameters {
            model: model.to_string(),
            message: e.message().trim().to_string(),
        })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NoParams {}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpringParams {
    r: Option<f64>,
    lambda: Option<f64>,
    stiffness: Option<f64>,
}

fn build_spring(
    params: &toml::Table,
    ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, EigenError> {
    let p: SpringParams = parse_params("rotational-spring", params)?;
    let spring = match (p.r, p.lambda, p.stiffness) {
        (Some(r), None, None) => RotationalSpring::from_factor(r)?,
        (None, Some(l), None) => RotationalSpring::from_lambda(l)?,
        (None, None, Some(k)) => match (ctx.ei, ctx.length) {
            (Some(ei), Some(len)) => RotationalSpring::from_stiffness(k, ei, len)?,
            _ => {
                return Err(EigenError::InvalidParameters {
                    model: "rotational-spring".into(),
                    message: "`stiffness` (N·m/rad) needs the pipe's EI and length".into(),
                });
            }
        },
        _ => {
            return Err(EigenError::InvalidParameters {
                model: "rotational-spring".into(),
                message: "give exactly one of `r` (in [0, 1]), `lambda` (>= 0) or `stiffness` (N·m/rad, >= 0)".into(),
            });
        }
    };
    Ok(Box::new(spring))
}

inventory::submit! {
    BoundaryModelEntry {
        name: "simply-supported",
        summary: "pinned end: X = 0, X'' = 0",
        params: &[],
        build: |params, _| {
            parse_params::<NoParams>("simply-supported", params)?;
            Ok(Box::new(SimplySupported))
        },
    }
}

inventory::submit! {
    BoundaryModelEntry {
        name: "clamped",
        summary: "clamped end: X = 0, X' = 0",
        params: &[],
        build: |params, _| {
            parse_params::<NoParams>("clamped", params)?;
            Ok(Box::new(Clamped))
        },
    }
}

inventory::submit! {
    BoundaryModelEntry {
        name: "rotational-spring",
        summary: "pinned end with a torsion spring: one of r in [0, 1], lambda = kL/EI >= 0, or stiffness k (N·m/rad)",
        params: &[
            ("r", "rotational stiffness factor r = lambda/(lambda + 3), in [0, 1] (0 pinned, 1 clamped)"),
            ("lambda", "dimensionless rotational stiffness lambda = kL/EI, >= 0 (alternative to r)"),
            ("stiffness", "torsion spring stiffness k in N·m/rad, >= 0 (alternative to r; needs pipe.ei, pipe.length)"),
        ],
        build: build_spring,
    }
}
