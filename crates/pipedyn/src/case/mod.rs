//! Case files: one TOML document describing a pipe, its fluid, its end
//! conditions and the solver settings.
//!
//! # Schema
//!
//! | key | type | required | meaning |
//! |---|---|---|---|
//! | `pipe.ei` | number | yes | bending stiffness EI, N·m² (> 0) |
//! | `pipe.length` | number | yes | length L, m (> 0) |
//! | `pipe.mass_per_length` | number | yes | pipe mass per length m, kg/m (>= 0) |
//! | `pipe.inner_diameter` | number | yes | inner diameter D, m (> 0) |
//! | `pipe.gravity` | number | yes | g, m/s², finite: > 0 hanging, 0 horizontal, < 0 standing (weight in compression) |
//! | `fluid.rho_gas` | number | yes | ρ_g, kg/m³ (> 0) |
//! | `fluid.rho_liquid` | number | yes | ρ_l, kg/m³ (> 0) |
//! | `fluid.eps_g` | number | one form | gas volume fraction ε_g = Q_g / (Q_g + Q_l) in [0, 1) |
//! | `fluid.quality` | number | one form | quality x = ṁ_g / (ṁ_g + ṁ_l) in [0, 1) |
//! | `fluid.mass_flow_gas` | number | one form (with `mass_flow_liquid`) | ṁ_g, kg/s (>= 0) |
//! | `fluid.mass_flow_liquid` | number | one form (with `mass_flow_gas`) | ṁ_l, kg/s (> 0) |
//! | `fluid.slip` | string | yes | slip model name ([`pipedyn_flow::slip_models`]) |
//! | `fluid.slip_params` | table | no (empty) | passed to the slip model's builder |
//! | `dimensionless.beta` | number | instead of `pipe`, `fluid` | liquid mass ratio β_l in [0, 1] |
//! | `dimensionless.gamma` | number | with `beta` | gravity parameter γ (finite, either sign; < 0 is a standing pipe) |
//! | `dimensionless.beta_g` | number | no (0) | gas mass ratio β_g in [0, 1], β_l + β_g <= 1 |
//! | `dimensionless.gas_velocity_ratio` | number | no (0) | Γ_g/Γ_l (finite, >= 0; 0 when β_g = 0) |
//! | `boundary.top` | table | yes | end at x = 0: `model = "…"` plus the model's parameters |
//! | `boundary.bottom` | table | yes | end at x = L, same form |
//! | `solver.modes` | integer | no (10) | truncation order N_W in [1, [`MAX_MODES`]] |
//! | `solver.gamma_max` | number | no (30) | upper Γ_l bound of critical/event searches, finite, > 0 |
//! | `solver.orders` | integer | no (min(4, modes)) | mode orders reported, in [1, modes] |
//! | `solver.method` | string | no ("gitt") | discretization: `"gitt"` (N_W = `solver.modes` terms) or `"collocation"` (Chebyshev, `solver.points` nodes) |
//! | `solver.points` | integer | no (32) | collocation nodes N + 1, ends included, in [16, 96] |
//! | `solver.modes = "auto"` | string | no | GITT picks the smallest N_W whose error against a collocation reference is below `solver.tolerance` ([`crate::accuracy`]) |
//! | `solver.tolerance` | number | no (1e-4; 1e-6 with `modes = "auto"`) | the error every result should meet: a larger estimated error is warned of ([`crate::estimate`]); the target of `modes = "auto"`; in [1e-12, 1e-1] |
//! | `[[terms]]` | array of tables | no (none) | extra terms of the equation: `model = "…"` plus the term's parameters |
//!
//! # SI or dimensionless
//!
//! A case describes its flow in exactly one of two ways:
//!
//! - `[pipe]` and `[fluid]` in SI units (the paper's form): the groups β_l,
//!   β_g, γ and Γ_g/Γ_l are computed ([`TwoPhaseState::new`]), and results
//!   can be shown in m/s, s and Hz;
//! - `[dimensionless]`, the groups themselves (the literature's form; for
//!   one phase β_l is Païdoussis's β and γ his γ), built with
//!   [`TwoPhaseState::dimensionless`]. One line is a whole flow, e.g.
//!   `dimensionless = { beta = 0.2, gamma = 0 }`. Such a case has no SI
//!   scale: [`Case::pipe`] is `None`, conversions to m/s or Hz are
//!   unavailable (the CLI prints "–" / `null`), and a spring given by
//!   `stiffness` (N·m/rad) is an error; give `r` or `lambda`.
//!
//! The two are mutually exclusive: `[dimensionless]` together with `[pipe]`
//! or `[fluid]` is a [`CaseError::Invalid`] naming `pipe` (or `fluid`),
//! also when one of them comes from a `--set` override.
//!
//! The flow is given in exactly one form: `fluid.eps_g`, or `fluid.quality`,
//! or both mass flow rates; two forms at once are an error naming the keys.
//! The rates define ε_g (through x) *and* an operating point, the mixture
//! velocity j = (ṁ_g/ρ_g + ṁ_l/ρ_l)/A ([`Case::rated_operating_point`]);
//! analyses still range over Γ_l as for the other forms, which scales both
//! rates together at fixed ε_g (docs/model.md §14 §rates).
//!
//! "number" accepts TOML integers and floats; "integer" accepts integers
//! only (`modes = 12.0` is rejected). NaN and infinities are rejected
//! everywhere. The `[solver]` table itself is optional.
//!
//! A boundary table's keys other than `model` go to the model's builder
//! ([`pipedyn_eigen::boundary_model`]), which rejects keys it does not know.
//! For `rotational-spring` give exactly one of `r` (in [0, 1]), `lambda`
//! (= kL/EI, >= 0) or `stiffness` (k in N·m/rad, >= 0).
//!
//! A `[[terms]]` table's keys other than `model` go to the term's builder
//! ([`pipedyn_transform::term_model`]); built-in terms: `elastic-foundation`
//! (`k` in N/m² or `k_star`), `axial-tension` (`tension` in N or `t_star`),
//! `internal-damping` (`alpha_star`, `damp_springs`), `external-damping`
//! (`sigma_star`), `tip-mass` (`mass` in kg or `chi`), `follower-load`
//! (`force` in N or `p`), and at an interior point `x0`: `point-spring`
//! (`stiffness` in N/m or `k_star`), `point-mass` (`mass` in kg or `chi`),
//! `point-support` (w(x0) = 0). Their errors name the key as
//! `terms[i].key` (i from 0). Overrides reach the array by index (see
//! below).
//!
//! Model parameters (a boundary table, `fluid.slip_params`, a `[[terms]]`
//! table, each without `model`) reach the builders as
//! [`pipedyn_params::Params`], pipedyn's own type, never as a TOML table.
//! Each registry entry declares its parameters and the ones that are
//! alternatives of each other ([`pipedyn_params::Alternatives`], e.g. `r`,
//! `lambda`, `stiffness` of `rotational-spring`); the override rules below
//! and [`Case::overrides_conflict`] use those declarations.
//!
//! # Errors
//!
//! Every [`CaseError`] displays as one line naming the offending key by its
//! full dotted path (`pipe.eii`, `boundary.top.r`, `fluid.slip_params.k`)
//! and, for ranges, the valid range. The fixed schema is serde structs
//! (`deny_unknown_fields`) read by a deserializer that tracks the path;
//! a table's unknown keys are reported before anything else in it, and
//! the tables are read in the order the case is built (the root's keys,
//! `[dimensionless]` or `[pipe]` then `[fluid]`, `[boundary]`, `[solver]`,
//! `[[terms]]`). Errors of the boundary and slip builders
//! keep their [`EigenError`] / [`FlowError`] type; the parameter they are
//! about is data in the error (`key` of `InvalidParameters`, `field` of
//! `OutOfRange`, filled from serde's `unknown_field` / `missing_field`
//! calls and the entry being read, never parsed out of a message), and the
//! facade puts the table's [`pipedyn_params::FieldPath`] in front of it; an unknown model name is a [`CaseError::Invalid`]
//! for `boundary.top.model` / `fluid.slip` whose message lists the known
//! models.
//!
//! # Overrides
//!
//! `--set KEY=VALUE` overrides ([`Case::parse_override`],
//! [`Case::from_toml_str_with_overrides`], [`Case::with_override`]) edit the
//! raw TOML table before validation:
//!
//! - KEY is a dotted path of bare segments (no quoting); missing tables on
//!   the way are created (an unknown key then fails validation as usual).
//! - VALUE is parsed as a TOML value (`0.3`, `12`, `"homogeneous"`, `true`,
//!   `nan`); failing that, as a Rust `f64` (`1e400` is then `inf`, and is
//!   rejected as out of range); failing that, it is taken as a string
//!   (`homogeneous`). Surrounding whitespace is ignored.
//! - Setting a model parameter removes its alternatives (as the model's
//!   registry entry declares them) from the same table: `r`, `lambda`,
//!   `stiffness` of `rotational-spring`; `k`, `k_star` of
//!   `elastic-foundation`; `c0` with `v_gj` against `closure` of
//!   `drift-flux` under `fluid.slip_params`.
//! - `[[terms]]` tables are reached by index: `terms.0.k_star=100` or
//!   `terms[0].k_star=100` (errors name it `terms[0].k_star`). An index
//!   equal to the number of terms appends a table
//!   (`terms.0.model=elastic-foundation` on a case without terms); a larger
//!   one is an error naming it.
//! - Setting one form of the flow (`fluid.eps_g`, `fluid.quality`, or a
//!   mass flow rate) removes the other forms from `[fluid]`.
//! - Setting `boundary.top.model` (or `bottom`, or `terms.<i>.model`) to a
//!   *different* model removes every other key of that table: parameters belong to a model.
//!   Setting it to the model it already has changes nothing.
//! - Overrides of `boundary`, `boundary.<end>`, `boundary.<end>.model` and
//!   `terms.<i>.model` are applied first, the others after them in the order given, so
//!   `boundary.top.r=0.3` and `boundary.top.model=rotational-spring` work in
//!   either order.

use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;

use pipedyn_collocation::CollocationModel;
use pipedyn_eigen::{
    BeamModes, BoundaryCondition, BuildContext, EigenError, MAX_MODES, boundary_model, solve,
};
use pipedyn_flow::{FlowError, FlowSpec, Fluid, OperatingPoint, Pipe, TwoPhaseState, slip_model};
use pipedyn_params::{FieldPath, Params};
use pipedyn_transform::{GittOperators, Term, TermContext, TruncatedModel};
use toml::{Table, Value};

mod build;
mod de;
mod error;
mod format;
mod overrides;
mod read;
mod schema;
mod terms;
mod walk;

use build::*;
pub use error::CaseError;
use format::*;
use overrides::*;
pub use read::MAX_CASE_FILE_BYTES;
use read::*;
use schema::*;
use walk::*;

/// The default case: the pipe of Fu et al. (2025), Table 3, with ε_g = 0.5,
/// r1 = r2 = 0.5 and N_W = 10 (the text of `fixtures/fu2025.toml`).
pub const FU2025_CASE: &str = include_str!("../../fixtures/fu2025.toml");

/// Default of `solver.modes` (N_W, the paper's value).
pub const DEFAULT_MODES: usize = 10;
/// Default of `solver.gamma_max`.
pub const DEFAULT_GAMMA_MAX: f64 = 30.0;
/// Default of `solver.orders` (capped at `solver.modes`).
pub const DEFAULT_ORDERS: usize = 4;

const PIPE_KEYS: &[&str] = &[
    "ei",
    "length",
    "mass_per_length",
    "inner_diameter",
    "gravity",
];
const FLUID_KEYS: &[&str] = &[
    "rho_gas",
    "rho_liquid",
    "eps_g",
    "quality",
    "mass_flow_gas",
    "mass_flow_liquid",
    "slip",
    "slip_params",
];
/// The keys of the three forms of the flow, grouped by form.
const FLOW_FORMS: &[&[&str]] = &[
    &["eps_g"],
    &["quality"],
    &["mass_flow_gas", "mass_flow_liquid"],
];
const DIMENSIONLESS_KEYS: &[&str] = &["beta", "gamma", "beta_g", "gas_velocity_ratio"];
const BOUNDARY_KEYS: &[&str] = &["top", "bottom"];
const SOLVER_KEYS: &[&str] = &[
    "modes",
    "gamma_max",
    "orders",
    "method",
    "points",
    "tolerance",
];
/// Default of `solver.tolerance` for a fixed `solver.modes`: an estimated
/// error above it is warned of ([`crate::estimate`]).
pub const DEFAULT_TOLERANCE: f64 = 1e-4;
/// Default of `solver.tolerance` with `solver.modes = "auto"`: the error
/// the chosen discretization must be estimated to meet.
pub const DEFAULT_AUTO_TOLERANCE: f64 = 1e-6;
/// Largest N_W `solver.modes = "auto"` may choose.
pub const MAX_AUTO_MODES: usize = 60;

/// The discretization of the equation of motion (`solver.method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// GITT on the eigenfunctions of the end conditions, N_W terms.
    Gitt,
    /// Chebyshev collocation with `solver.points` nodes.
    Collocation,
}

/// A parsed and validated case.
///
/// Cheap to clone: the boundary conditions are shared. Keeps the raw TOML
/// table it was built from, so [`Case::with_override`] can derive variants.
#[derive(Clone, Debug)]
pub struct Case {
    raw: Table,
    state: TwoPhaseState,
    /// How `[fluid]` gave the flow; `None` for a `[dimensionless]` case.
    flow_spec: Option<FlowSpec>,
    top: Arc<dyn BoundaryCondition>,
    bottom: Arc<dyn BoundaryCondition>,
    modes: usize,
    gamma_max: f64,
    orders: usize,
    method: Method,
    points: usize,
    auto_modes: bool,
    tolerance: f64,
    terms: Vec<Arc<dyn Term>>,
}

impl Case {
    /// Parses and validates a case file's text. Strict: unknown keys are
    /// errors naming the full dotted key.
    pub fn from_toml_str(src: &str) -> Result<Case, CaseError> {
        Self::from_toml_str_with_overrides(src, &[])
    }

    /// Reads and parses a case file. A missing or unreadable file, one that
    /// is not a regular file, or one larger than [`MAX_CASE_FILE_BYTES`] is
    /// [`CaseError::Io`] naming the path; TOML syntax errors name it too.
    pub fn from_file(path: &Path) -> Result<Case, CaseError> {
        Self::from_file_with_overrides(path, &[])
    }

    /// [`Case::from_file`] with `--set` overrides (see
    /// [`Case::from_toml_str_with_overrides`]).
    pub fn from_file_with_overrides(
        path: &Path,
        overrides: &[(String, String)],
    ) -> Result<Case, CaseError> {
        let src = read_case_text(path)?;
        let mut raw = parse_document(&src).map_err(|e| match e {
            CaseError::Parse { message } => CaseError::Parse {
                message: format!("{}: {message}", one_line(&path.display().to_string())),
            },
            other => other,
        })?;
        apply_overrides(&mut raw, overrides)?;
        Self::from_table(raw)
    }

    /// The default case, [`FU2025_CASE`].
    pub fn default_case() -> Case {
        Self::from_toml_str(FU2025_CASE).expect("fixtures/fu2025.toml is a valid case")
    }

    /// Parses `src`, applies `--set KEY=VALUE` overrides to the raw table
    /// (see the [module docs](self) for the rules), then validates.
    pub fn from_toml_str_with_overrides(
        src: &str,
        overrides: &[(String, String)],
    ) -> Result<Case, CaseError> {
        let mut raw = parse_document(src)?;
        apply_overrides(&mut raw, overrides)?;
        Self::from_table(raw)
    }

    /// Validates an already parsed TOML table.
    pub fn from_table(raw: Table) -> Result<Case, CaseError> {
        build(raw)
    }

    /// Splits a `KEY=VALUE` argument at the first `=`; both sides are
    /// trimmed, and the key must be non-empty.
    pub fn parse_override(arg: &str) -> Result<(String, String), CaseError> {
        let Some((key, value)) = arg.split_once('=') else {
            return Err(CaseError::Parse {
                message: format!(
                    "invalid override `{}`: expected KEY=VALUE, e.g. `fluid.eps_g=0.9`",
                    one_line(arg)
                ),
            });
        };
        let key = key.trim();
        split_key(key)?;
        Ok((key.to_string(), value.trim().to_string()))
    }

    /// The same case with one more override (e.g. `fluid.eps_g`, `0.9`),
    /// revalidated. Used by parameter maps.
    pub fn with_override(&self, key: &str, value: &str) -> Result<Case, CaseError> {
        self.with_overrides(&[(key.to_string(), value.to_string())])
    }

    /// The same case with several overrides, applied as by
    /// [`Case::from_toml_str_with_overrides`].
    pub fn with_overrides(&self, overrides: &[(String, String)]) -> Result<Case, CaseError> {
        let mut raw = self.raw.clone();
        apply_overrides(&mut raw, overrides)?;
        if !overrides.is_empty() && overrides.iter().all(|(k, _)| is_solver_key(k)) {
            // Only `[solver]` changed, and nothing else of a case depends on
            // it (build.rs): revalidate that table and keep the flow state,
            // ends and terms, which are what a full rebuild would make again
            // from the unchanged tables. The ladders of the error estimates
            // take this path once per companion (a full rebuild was 13 % of
            // a study's time).
            let solver = build::solver_settings(raw.get("solver"))?;
            return Ok(Case {
                raw,
                state: self.state.clone(),
                flow_spec: self.flow_spec,
                top: Arc::clone(&self.top),
                bottom: Arc::clone(&self.bottom),
                modes: solver.modes,
                gamma_max: solver.gamma_max,
                orders: solver.orders,
                method: solver.method,
                points: solver.points,
                auto_modes: solver.auto_modes,
                tolerance: solver.tolerance,
                terms: self.terms.clone(),
            });
        }
        Self::from_table(raw)
    }

    /// Whether overriding `a` replaces or removes what overriding `b` sets
    /// (or the other way round), on this case: the same key (`terms[0].k`
    /// and `terms.0.k` are one), one inside the other, a `model` and its
    /// parameters, or two forms of one parameter that the model's registry
    /// entry declares as [`Alternatives`](pipedyn_params::Alternatives).
    pub fn overrides_conflict(&self, a: &str, b: &str) -> bool {
        overrides_conflict(&self.raw, a, b)
    }

    /// The pipe, in SI units; `None` for a `[dimensionless]` case.
    pub fn pipe(&self) -> Option<&Pipe> {
        self.state.pipe()
    }

    /// How `[fluid]` gives the flow (ε_g, quality or mass flow rates);
    /// `None` for a `[dimensionless]` case.
    pub fn flow_spec(&self) -> Option<FlowSpec> {
        self.flow_spec
    }

    /// The quality x = ṁ_g / (ṁ_g + ṁ_l) of the case's flow, whichever form
    /// gave it (`None` for a state without a fluid).
    pub fn quality(&self) -> Option<f64> {
        let fluid = self.state.fluid()?;
        Some(pipedyn_flow::quality_from_eps_g(
            fluid.eps_g,
            fluid.rho_gas,
            fluid.rho_liquid,
        ))
    }

    /// The operating point that mass flow rates fix (`None` for the other
    /// forms): the state at j = (ṁ_g/ρ_g + ṁ_l/ρ_l)/A, with its Γ_l.
    ///
    /// # Errors
    ///
    /// The flow state's, e.g. a velocity-dependent model without a state at j.
    pub fn rated_operating_point(&self) -> Result<Option<OperatingPoint>, CaseError> {
        let (Some(fluid), Some(pipe), Some(spec)) =
            (self.state.fluid(), self.state.pipe(), self.flow_spec)
        else {
            return Ok(None);
        };
        match spec.mixture_velocity(fluid.rho_gas, fluid.rho_liquid, pipe.flow_area()) {
            None => Ok(None),
            Some(j) => Ok(Some(
                self.state
                    .operating_point_at_mixture_velocity(j)
                    .map_err(slip_field_error)?,
            )),
        }
    }

    /// The validated flow state (its fluid is `state().fluid()`).
    pub fn state(&self) -> &TwoPhaseState {
        &self.state
    }

    /// Truncation order N_W (case key `solver.modes`).
    pub fn n_w(&self) -> usize {
        self.modes
    }

    /// End condition at x = 0.
    pub fn top(&self) -> &dyn BoundaryCondition {
        self.top.as_ref()
    }

    /// End condition at x = L.
    pub fn bottom(&self) -> &dyn BoundaryCondition {
        self.bottom.as_ref()
    }

    /// Upper Γ_l bound of critical-velocity and event searches
    /// (`solver.gamma_max`).
    pub fn gamma_max(&self) -> f64 {
        self.gamma_max
    }

    /// Number of mode orders reported (`solver.orders`).
    pub fn orders(&self) -> usize {
        self.orders
    }

    /// The extra terms of `[[terms]]`, in order (the paper's terms are
    /// always present and not listed here).
    pub fn terms(&self) -> &[Arc<dyn Term>] {
        &self.terms
    }

    /// The discretization (`solver.method`).
    pub fn method(&self) -> Method {
        self.method
    }

    /// Collocation nodes (`solver.points`).
    pub fn points(&self) -> usize {
        self.points
    }

    /// True for `solver.modes = "auto"`: [`Case::n_w`] is then only
    /// a default, and [`crate::accuracy::auto_truncation`] picks N_W
    /// ([`crate::accuracy::Discretization::of`] does so).
    pub fn auto_modes(&self) -> bool {
        self.auto_modes
    }

    /// The error results should meet (`solver.tolerance`; the target of
    /// `solver.modes = "auto"`): [`DEFAULT_TOLERANCE`] for a fixed N_W,
    /// [`DEFAULT_AUTO_TOLERANCE`] with `"auto"`, unless given.
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// The collocation model of the case (whatever `solver.method` says),
    /// with the case's `[[terms]]` through their strong forms
    /// ([`CollocationModel::with_terms`]); a term without one is refused,
    /// naming it, never dropped.
    pub fn collocation_model(&self) -> Result<CollocationModel, CaseError> {
        Ok(CollocationModel::with_terms(
            self.top(),
            self.bottom(),
            self.points,
            self.state.clone(),
            &self.terms,
        )?)
    }

    /// The raw TOML table after overrides, as given (defaults not filled in).
    pub fn table(&self) -> &Table {
        &self.raw
    }

    /// The effective case after overrides, with the `[solver]` defaults
    /// filled in, as TOML (sections in the order pipe, fluid, boundary,
    /// solver). Parses back to the same case.
    pub fn to_toml_string(&self) -> String {
        let mut out = String::new();
        let empty = Table::new();
        let section = |name: &str| match self.raw.get(name) {
            Some(Value::Table(t)) => t,
            _ => &empty,
        };
        if let Some(Value::Table(groups)) = self.raw.get("dimensionless") {
            write_table(&mut out, "dimensionless", groups, DIMENSIONLESS_KEYS, &[]);
        } else {
            write_table(&mut out, "pipe", section("pipe"), PIPE_KEYS, &[]);
            let fluid = section("fluid");
            write_table(&mut out, "fluid", fluid, FLUID_KEYS, &["slip_params"]);
            if let Some(Value::Table(params)) = fluid.get("slip_params") {
                write_table(&mut out, "fluid.slip_params", params, &[], &[]);
            }
        }
        let boundary = section("boundary");
        for end in BOUNDARY_KEYS {
            if let Some(Value::Table(t)) = boundary.get(*end) {
                write_table(&mut out, &format!("boundary.{end}"), t, &["model"], &[]);
            }
        }
        let mut solver = section("solver").clone();
        solver.insert("modes".into(), Value::Integer(self.modes as i64));
        solver.insert("gamma_max".into(), Value::Float(self.gamma_max));
        solver.insert("orders".into(), Value::Integer(self.orders as i64));
        if self.auto_modes {
            solver.insert("modes".into(), Value::String("auto".into()));
        }
        let method = match self.method {
            Method::Gitt => "gitt",
            Method::Collocation => "collocation",
        };
        solver.insert("method".into(), Value::String(method.into()));
        solver.insert("points".into(), Value::Integer(self.points as i64));
        solver.insert("tolerance".into(), Value::Float(self.tolerance));
        write_table(&mut out, "solver", &solver, SOLVER_KEYS, &[]);
        terms::write_terms(&mut out, &self.raw);
        out
    }

    /// Ok for `solver.method = "gitt"`; for `"collocation"` an error
    /// naming `what` (an analysis that needs GITT's eigenfunctions, e.g.
    /// the time response), so that it never silently runs on GITT.
    pub fn require_gitt(&self, what: &str) -> Result<(), CaseError> {
        match self.method {
            Method::Gitt => Ok(()),
            Method::Collocation => Err(CaseError::Invalid {
                key: "solver.method".into(),
                message: format!(
                    "\"collocation\" is not supported by {what}, which needs GITT's eigenfunctions (use solver.method = \"gitt\")"
                ),
            }),
        }
    }

    /// The eigenfunctions of the end conditions: `solve(top, bottom, modes)`.
    pub fn beam_modes(&self) -> Result<BeamModes, CaseError> {
        Ok(solve(self.top(), self.bottom(), self.modes)?)
    }

    /// The truncated GITT model: operators assembled on [`Case::beam_modes`]
    /// and bound to the flow state, with the paper's terms and then
    /// [`Case::terms`].
    pub fn model(&self) -> Result<TruncatedModel, CaseError> {
        let modes = self.beam_modes()?;
        let operators = GittOperators::assemble(&modes);
        if self.terms.is_empty() {
            return Ok(operators.bind(self.state.clone()));
        }
        operators
            .bind_with_terms(self.state.clone(), &self.terms)
            .map_err(|e| terms::bind_error(e, &self.terms))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_characters() {
        assert_eq!(line_column("a\nbé=", 5), (2, 3));
        assert_eq!(line_column("", 10), (1, 1));
        assert_eq!(line_column("ab", 99), (1, 3));
    }

    #[test]
    fn one_line_escapes_controls() {
        assert_eq!(one_line("a\nb\tc"), "a\\nb\\tc");
    }

    #[test]
    fn key_segments_are_quoted_when_not_bare() {
        assert_eq!(dotted("pipe", "eii"), "pipe.eii");
        assert_eq!(dotted("", "a b"), "\"a b\"");
        assert_eq!(dotted("x", ""), "x.\"\"");
    }

    #[test]
    fn values_fall_back_to_float_then_string() {
        assert_eq!(parse_value("12"), Value::Integer(12));
        assert_eq!(parse_value(" 0.3 "), Value::Float(0.3));
        assert_eq!(
            parse_value("homogeneous"),
            Value::String("homogeneous".into())
        );
        assert_eq!(
            parse_value("\"homogeneous\""),
            Value::String("homogeneous".into())
        );
        assert_eq!(parse_value("1e400"), Value::Float(f64::INFINITY));
        assert_eq!(parse_value(""), Value::String(String::new()));
    }

    /// `with_overrides` on `[solver]` keys alone keeps the flow state,
    /// ends and terms instead of rebuilding them: the case (and any error)
    /// must be exactly what a full rebuild of the same table gives.
    #[test]
    fn solver_only_overrides_equal_a_full_rebuild() {
        let base = Case::default_case();
        let cantilever = Case::from_toml_str(
            "[dimensionless]\nbeta = 0.2\ngamma = 10.0\n\
             [boundary.top]\nmodel = \"clamped\"\n[boundary.bottom]\nmodel = \"free\"\n\
             [[terms]]\nmodel = \"follower-load\"\np = 1.5\n",
        )
        .unwrap();
        let sets: &[&[(&str, &str)]] = &[
            &[("solver.modes", "6")],
            &[
                ("solver.modes", "8"),
                ("solver.orders", "3"),
                ("solver.method", "gitt"),
            ],
            &[("solver.method", "collocation"), ("solver.points", "40")],
            &[("solver.modes", "auto")],
            &[(" solver . tolerance ", "1e-5"), ("solver.gamma_max", "30")],
            &[("solver.modes", "0")],
            &[("solver.modes", "4"), ("solver.orders", "5")],
            &[("solver.nonsense", "1")],
            &[("solver.method", "\"fem\"")],
            &[("solver.modes", "{ a = 1 }")],
        ];
        for case in [&base, &cantilever] {
            for set in sets {
                let overrides: Vec<(String, String)> = set
                    .iter()
                    .map(|(k, v)| (k.to_string(), v.to_string()))
                    .collect();
                let fast = case.with_overrides(&overrides);
                let mut raw = case.raw.clone();
                let full =
                    apply_overrides(&mut raw, &overrides).and_then(|()| Case::from_table(raw));
                assert_eq!(format!("{fast:?}"), format!("{full:?}"), "{set:?}");
            }
        }
        assert!(is_solver_key("solver.modes") && is_solver_key(" solver . points"));
        assert!(
            !is_solver_key("solver")
                && !is_solver_key("fluid.eps_g")
                && !is_solver_key("solvers.x")
        );
    }
}
