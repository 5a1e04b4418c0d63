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
//! | `pipe.gravity` | number | yes | g, m/s² (>= 0; 0 is a horizontal pipe) |
//! | `fluid.rho_gas` | number | yes | ρ_g, kg/m³ (> 0) |
//! | `fluid.rho_liquid` | number | yes | ρ_l, kg/m³ (> 0) |
//! | `fluid.eps_g` | number | one form | gas volume fraction ε_g = Q_g / (Q_g + Q_l) in [0, 1) |
//! | `fluid.quality` | number | one form | quality x = ṁ_g / (ṁ_g + ṁ_l) in [0, 1) |
//! | `fluid.mass_flow_gas` | number | one form (with `mass_flow_liquid`) | ṁ_g, kg/s (>= 0) |
//! | `fluid.mass_flow_liquid` | number | one form (with `mass_flow_gas`) | ṁ_l, kg/s (> 0) |
//! | `fluid.slip` | string | yes | slip model name ([`pipedyn_flow::slip_models`]) |
//! | `fluid.slip_params` | table | no (empty) | passed to the slip model's builder |
//! | `dimensionless.beta` | number | instead of `pipe`, `fluid` | liquid mass ratio β_l in [0, 1] |
//! | `dimensionless.gamma` | number | with `beta` | gravity parameter γ (finite, >= 0) |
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
//! | `solver.tolerance` | number | no (1e-8) | target of `modes = "auto"`, in [1e-12, 1e-1] |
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
//! `internal-damping` (`alpha_star`), `external-damping` (`sigma_star`),
//! `tip-mass` (`mass` in kg or `chi`). Their errors name the key as
//! `terms[i].key` (i from 0). Overrides cannot reach into the array.
//!
//! # Errors
//!
//! Every [`CaseError`] displays as one line naming the offending key by its
//! full dotted path (`pipe.eii`, `boundary.top.r`, `fluid.slip_params.k`)
//! and, for ranges, the valid range. Unknown keys of the fixed schema are
//! reported before anything else. Errors of the boundary and slip builders
//! keep their [`EigenError`] / [`FlowError`] type, with the dotted key put in
//! front of their message; an unknown model name is a [`CaseError::Invalid`]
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
//! - Setting one of `r`, `lambda`, `stiffness` under `boundary.top` or
//!   `boundary.bottom` removes the other two from that table (they are
//!   alternatives).
//! - Setting one form of the flow (`fluid.eps_g`, `fluid.quality`, or a
//!   mass flow rate) removes the other forms from `[fluid]`.
//! - Setting `boundary.top.model` (or `bottom`) to a *different* model
//!   removes every other key of that table: parameters belong to a model.
//!   Setting it to the model it already has changes nothing.
//! - Overrides of `boundary`, `boundary.<end>` and `boundary.<end>.model`
//!   are applied first, the others after them in the order given, so
//!   `boundary.top.r=0.3` and `boundary.top.model=rotational-spring` work in
//!   either order.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use pipedyn_collocation::{CollocationError, CollocationModel};
use pipedyn_eigen::{
    BoundaryCondition, BuildContext, EigenError, MAX_MODES, ModeSet, boundary_model, solve,
};
use pipedyn_flow::{FlowError, FlowSpec, Fluid, OperatingPoint, Pipe, TwoPhaseState, slip_model};
use pipedyn_transform::{GittOperators, Term, TermContext, TruncatedModel};

mod terms;
use toml::{Table, Value};

/// The default case: the pipe of Fu et al. (2025), Table 3, with ε_g = 0.5,
/// r1 = r2 = 0.5 and N_W = 10 (the text of `fixtures/fu2025.toml`).
pub const FU2025_CASE: &str = include_str!("../../../fixtures/fu2025.toml");

/// Default of `solver.modes` (N_W, the paper's value).
pub const DEFAULT_MODES: usize = 10;
/// Default of `solver.gamma_max`.
pub const DEFAULT_GAMMA_MAX: f64 = 30.0;
/// Default of `solver.orders` (capped at `solver.modes`).
pub const DEFAULT_ORDERS: usize = 4;

const ROOT_KEYS: &[&str] = &[
    "pipe",
    "fluid",
    "dimensionless",
    "boundary",
    "solver",
    terms::TERMS_KEY,
];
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
/// Default of `solver.tolerance` (the target of `solver.modes = "auto"`).
pub const DEFAULT_TOLERANCE: f64 = 1e-8;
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
const SPRING_KEYS: &[&str] = &["r", "lambda", "stiffness"];

/// Everything that can go wrong while reading, overriding or building a case.
///
/// Every message is one line and names the offending key by its full dotted
/// path.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// The case file is missing or unreadable.
    #[error("cannot read case file `{}`: {}", one_line(&path.display().to_string()), one_line(message))]
    Io {
        /// The path as given.
        path: PathBuf,
        /// The operating system's reason.
        message: String,
    },
    /// TOML syntax error (`TOML parse error at line L, column C: …`), or a
    /// malformed `KEY=VALUE` override.
    #[error("{message}")]
    Parse {
        /// One line, with the position when known.
        message: String,
    },
    /// A key the schema does not know, e.g. `pipe.eii`.
    #[error("unknown key `{key}`")]
    UnknownKey {
        /// Full dotted key.
        key: String,
    },
    /// A required key is absent.
    #[error("missing key `{key}`")]
    MissingKey {
        /// Full dotted key.
        key: String,
    },
    /// A value of the wrong type, an unknown model name, or an override path
    /// through a value that is not a table.
    #[error("{key}: {message}")]
    Invalid {
        /// Full dotted key.
        key: String,
        /// What is wrong with it.
        message: String,
    },
    /// A value of the right type outside its range, e.g.
    /// `solver.modes = 0 is out of range: must be an integer in [1, 200]`.
    #[error("{key} = {value} is out of range: must be {expected}")]
    OutOfRange {
        /// Full dotted key.
        key: String,
        /// The rejected value, as written.
        value: String,
        /// The valid range.
        expected: String,
    },
    /// Invalid flow inputs (keys like `pipe.ei`, `fluid.eps_g`,
    /// `fluid.slip_params.…`).
    #[error(transparent)]
    Flow(#[from] FlowError),
    /// Invalid boundary parameters (keys like `boundary.top.r`) or a failed
    /// eigen solve.
    #[error(transparent)]
    Eigen(#[from] EigenError),
    /// The collocation discretization refused the case (`solver.method =
    /// "collocation"`), e.g. an end condition that depends on μ.
    #[error("solver.method = \"collocation\": {0}")]
    Collocation(#[from] CollocationError),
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

/// Largest case file read, in bytes (16 MiB; the paper's case is 1 KiB).
pub const MAX_CASE_FILE_BYTES: u64 = 16 << 20;

/// Reads a case file's text: a regular file of at most
/// [`MAX_CASE_FILE_BYTES`] (not a directory, device or pipe, which could
/// block or never end), read with that cap even if the file grows meanwhile.
fn read_case_text(path: &Path) -> Result<String, CaseError> {
    use std::io::Read as _;
    let io = |message: String| CaseError::Io {
        path: path.to_path_buf(),
        message,
    };
    let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
    if !meta.is_file() {
        return Err(io(
            "not a regular file (a directory, device or pipe cannot be a case file)".into(),
        ));
    }
    let too_big = || {
        io(format!(
            "larger than the limit of {MAX_CASE_FILE_BYTES} bytes (16 MiB)"
        ))
    };
    if meta.len() > MAX_CASE_FILE_BYTES {
        return Err(too_big());
    }
    let file = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(MAX_CASE_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io(e.to_string()))?;
    if bytes.len() as u64 > MAX_CASE_FILE_BYTES {
        return Err(too_big());
    }
    String::from_utf8(bytes).map_err(|_| io("not UTF-8 text".into()))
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
        Self::from_table(raw)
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

    /// Truncation order N_W (`solver.modes`).
    pub fn modes_count(&self) -> usize {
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

    /// True for `solver.modes = "auto"`: [`Case::modes_count`] is then only
    /// a default, and [`crate::accuracy::auto_truncation`] picks N_W
    /// ([`crate::accuracy::Discretization::of`] does so).
    pub fn auto_modes(&self) -> bool {
        self.auto_modes
    }

    /// Target error of `solver.modes = "auto"` (`solver.tolerance`).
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
    pub fn mode_set(&self) -> Result<ModeSet, CaseError> {
        Ok(solve(self.top(), self.bottom(), self.modes)?)
    }

    /// The truncated GITT model: operators assembled on [`Case::mode_set`]
    /// and bound to the flow state, with the paper's terms and then
    /// [`Case::terms`].
    pub fn model(&self) -> Result<TruncatedModel, CaseError> {
        let modes = self.mode_set()?;
        let operators = GittOperators::assemble(&modes);
        if self.terms.is_empty() {
            return Ok(operators.bind(self.state.clone()));
        }
        operators
            .bind_with_terms(self.state.clone(), &self.terms)
            .map_err(|e| terms::bind_error(e, &self.terms))
    }
}

// ---------------------------------------------------------------- building

fn build(raw: Table) -> Result<Case, CaseError> {
    check_unknown_keys(&raw)?;

    let (state, flow_spec) = match optional_table(&raw, "", "dimensionless")? {
        Some(groups) => (dimensionless_state(&raw, groups)?, None),
        None => {
            let (state, spec) = dimensional_state(&raw)?;
            (state, Some(spec))
        }
    };

    let boundary_t = required_table(&raw, "", "boundary")?;
    let ctx = BuildContext {
        ei: state.pipe().map(|p| p.ei),
        length: state.pipe().map(|p| p.length),
    };
    let top = build_end(boundary_t, "top", &ctx)?;
    let bottom = build_end(boundary_t, "bottom", &ctx)?;

    let empty = Table::new();
    let solver_t = optional_table(&raw, "", "solver")?.unwrap_or(&empty);
    let auto_modes = match solver_t.get("modes") {
        Some(Value::String(s)) if s == "auto" => true,
        Some(Value::String(s)) => {
            return Err(CaseError::Invalid {
                key: "solver.modes".into(),
                message: format!(
                    "must be an integer in [1, {MAX_MODES}] or \"auto\", found the string {:?}",
                    one_line(s)
                ),
            });
        }
        _ => false,
    };
    let modes = if auto_modes {
        DEFAULT_MODES
    } else {
        optional_integer(
            solver_t,
            "solver",
            "modes",
            1,
            MAX_MODES as i64,
            &format!("an integer in [1, {MAX_MODES}] or \"auto\""),
        )?
        .unwrap_or(DEFAULT_MODES)
    };
    let method = match solver_t.get("method") {
        None => Method::Gitt,
        Some(Value::String(s)) if s == "gitt" => Method::Gitt,
        Some(Value::String(s)) if s == "collocation" => Method::Collocation,
        Some(other) => {
            return Err(CaseError::Invalid {
                key: "solver.method".into(),
                message: format!(
                    "must be \"gitt\" or \"collocation\", found {}",
                    one_line(&other.to_string())
                ),
            });
        }
    };
    let points = optional_integer(
        solver_t,
        "solver",
        "points",
        pipedyn_collocation::MIN_POINTS as i64,
        pipedyn_collocation::MAX_POINTS as i64,
        &format!(
            "an integer in [{}, {}]",
            pipedyn_collocation::MIN_POINTS,
            pipedyn_collocation::MAX_POINTS
        ),
    )?
    .unwrap_or(pipedyn_collocation::DEFAULT_POINTS);
    let tolerance = match optional_number(solver_t, "solver", "tolerance")? {
        None => DEFAULT_TOLERANCE,
        Some(t) if (1e-12..=1e-1).contains(&t) => t,
        Some(t) => {
            return Err(CaseError::OutOfRange {
                key: "solver.tolerance".into(),
                value: format!("{t:?}"),
                expected: "a number in [1e-12, 1e-1]".into(),
            });
        }
    };
    let gamma_max = match optional_number(solver_t, "solver", "gamma_max")? {
        None => DEFAULT_GAMMA_MAX,
        Some(g) if g.is_finite() && g > 0.0 => g,
        Some(g) => {
            return Err(CaseError::OutOfRange {
                key: "solver.gamma_max".into(),
                value: format!("{g:?}"),
                expected: "a finite number > 0".into(),
            });
        }
    };
    let orders = optional_integer(
        solver_t,
        "solver",
        "orders",
        1,
        modes as i64,
        &format!("an integer in [1, {modes}] (at most solver.modes)"),
    )?
    .unwrap_or(DEFAULT_ORDERS.min(modes));
    let terms = terms::build_terms(&raw, &TermContext::from_state(&state))?;

    Ok(Case {
        raw,
        state,
        flow_spec,
        top: Arc::from(top),
        bottom: Arc::from(bottom),
        modes,
        gamma_max,
        orders,
        terms,
        method,
        points,
        auto_modes,
        tolerance,
    })
}

/// The `[pipe]` and `[fluid]` tables, in SI units.
fn dimensional_state(raw: &Table) -> Result<(TwoPhaseState, FlowSpec), CaseError> {
    let pipe_t = required_table(raw, "", "pipe")?;
    let pipe = Pipe {
        ei: required_number(pipe_t, "pipe", "ei")?,
        length: required_number(pipe_t, "pipe", "length")?,
        mass_per_length: required_number(pipe_t, "pipe", "mass_per_length")?,
        inner_diameter: required_number(pipe_t, "pipe", "inner_diameter")?,
        gravity: required_number(pipe_t, "pipe", "gravity")?,
    };
    pipe.validate()?;

    let fluid_t = required_table(raw, "", "fluid")?;
    let rho_gas = required_number(fluid_t, "fluid", "rho_gas")?;
    let rho_liquid = required_number(fluid_t, "fluid", "rho_liquid")?;
    let flow_spec = flow_spec(fluid_t)?;
    let eps_g = flow_spec.eps_g(rho_gas, rho_liquid)?;
    let slip_name = required_string(fluid_t, "fluid", "slip")?;
    let slip_params = optional_table(fluid_t, "fluid", "slip_params")?
        .cloned()
        .unwrap_or_default();
    let slip = slip_model(slip_name, &slip_params).map_err(|e| slip_error(e, &slip_params))?;
    let fluid = Fluid {
        rho_gas,
        rho_liquid,
        eps_g,
        slip: Arc::from(slip),
    };
    let state = TwoPhaseState::new(pipe, fluid).map_err(slip_field_error)?;
    Ok((state, flow_spec))
}

/// The `[dimensionless]` table: the groups of the equation of motion given
/// directly. Excludes `[pipe]` and `[fluid]` (see the module docs).
fn dimensionless_state(raw: &Table, groups: &Table) -> Result<TwoPhaseState, CaseError> {
    const PREFIX: &str = "dimensionless";
    if let Some(other) = ["pipe", "fluid"].into_iter().find(|k| raw.contains_key(*k)) {
        return Err(CaseError::Invalid {
            key: other.into(),
            message: "not allowed together with [dimensionless]: a case gives either [pipe] and \
                      [fluid] in SI units or the dimensionless groups, not both"
                .into(),
        });
    }
    let beta_l = required_number(groups, PREFIX, "beta")?;
    let gamma = required_number(groups, PREFIX, "gamma")?;
    let beta_g = optional_number(groups, PREFIX, "beta_g")?.unwrap_or(0.0);
    let ratio = optional_number(groups, PREFIX, "gas_velocity_ratio")?.unwrap_or(0.0);
    TwoPhaseState::dimensionless(beta_l, beta_g, gamma, ratio).map_err(|e| match e {
        // The constructor names its arguments; name the case keys instead.
        FlowError::OutOfRange {
            field,
            value,
            expected,
        } => CaseError::Flow(FlowError::OutOfRange {
            field: match field.as_str() {
                "beta_l" => "dimensionless.beta".into(),
                "beta_l + beta_g" => "dimensionless.beta + dimensionless.beta_g".into(),
                other => dotted(PREFIX, other),
            },
            value,
            expected,
        }),
        other => CaseError::Flow(other),
    })
}

/// The one form of the flow that `[fluid]` gives.
fn flow_spec(fluid: &Table) -> Result<FlowSpec, CaseError> {
    let given: Vec<&[&str]> = FLOW_FORMS
        .iter()
        .copied()
        .filter(|form| form.iter().any(|k| fluid.contains_key(*k)))
        .collect();
    let keys = |form: &[&str]| {
        form.iter()
            .filter(|k| fluid.contains_key(**k))
            .map(|k| format!("fluid.{k}"))
            .collect::<Vec<_>>()
            .join(" and ")
    };
    match given.as_slice() {
        // Today's form is the one to name (the schema lists the others).
        [] => Err(CaseError::MissingKey {
            key: "fluid.eps_g".into(),
        }),
        [form] => match *form {
            ["eps_g"] => Ok(FlowSpec::EpsG(required_number(fluid, "fluid", "eps_g")?)),
            ["quality"] => Ok(FlowSpec::Quality(required_number(
                fluid, "fluid", "quality",
            )?)),
            _ => Ok(FlowSpec::MassFlows {
                gas: required_number(fluid, "fluid", "mass_flow_gas")?,
                liquid: required_number(fluid, "fluid", "mass_flow_liquid")?,
            }),
        },
        [first, second, ..] => Err(CaseError::Invalid {
            key: "fluid".into(),
            message: format!(
                "give the flow in exactly one form (fluid.eps_g, fluid.quality, or \
                 fluid.mass_flow_gas with fluid.mass_flow_liquid); found {} and {}",
                keys(first),
                keys(second)
            ),
        }),
    }
}

fn build_end(
    boundary: &Table,
    end: &str,
    ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, CaseError> {
    let prefix = format!("boundary.{end}");
    let table = required_table(boundary, "boundary", end)?;
    let model = required_string(table, &prefix, "model")?;
    let mut params = table.clone();
    params.remove("model");
    boundary_model(model, &params, ctx).map_err(|e| boundary_error(e, &prefix, &params))
}

/// Puts the dotted case key in front of a boundary builder's error.
fn boundary_error(err: EigenError, prefix: &str, params: &Table) -> CaseError {
    match err {
        EigenError::UnknownModel { .. } => CaseError::Invalid {
            key: format!("{prefix}.model"),
            message: one_line(&err.to_string()),
        },
        EigenError::InvalidParameters { model, message } => {
            let key = match culprit(&message, params) {
                Some(k) => dotted(prefix, &k),
                None => prefix.to_string(),
            };
            CaseError::Eigen(
                EigenError::InvalidParameters {
                    model: one_line(&model),
                    message: one_line(&message),
                }
                .with_prefix(&key),
            )
        }
        other => CaseError::Eigen(other.with_prefix(prefix)),
    }
}

/// Puts the dotted case key in front of a slip builder's error.
fn slip_error(err: FlowError, params: &Table) -> CaseError {
    const PREFIX: &str = "fluid.slip_params";
    match err {
        FlowError::UnknownModel { .. } => CaseError::Invalid {
            key: "fluid.slip".into(),
            message: one_line(&err.to_string()),
        },
        FlowError::InvalidParameters { model, message } => {
            let key = match culprit(&message, params) {
                Some(k) => dotted(PREFIX, &k),
                None => PREFIX.to_string(),
            };
            CaseError::Flow(FlowError::InvalidParameters {
                model: one_line(&model),
                message: format!("{key}: {}", one_line(&message)),
            })
        }
        other => slip_field_error(other),
    }
}

/// Range errors of a slip model's own parameters name a bare field; make it
/// a case key. Fields that already are case keys (`fluid.eps_g`) or derived
/// quantities (`slip ratio`) pass through.
fn slip_field_error(err: FlowError) -> CaseError {
    match err {
        FlowError::OutOfRange {
            field,
            value,
            expected,
        } if !field.contains('.') && !field.contains(' ') => {
            CaseError::Flow(FlowError::OutOfRange {
                field: format!("fluid.slip_params.{}", key_segment(&field)),
                value,
                expected,
            })
        }
        FlowError::OutOfRange {
            field,
            value,
            expected,
        } if field == "slip ratio" => CaseError::Flow(FlowError::OutOfRange {
            field: "fluid.slip: slip ratio".into(),
            value,
            expected,
        }),
        other => CaseError::Flow(other),
    }
}

/// The parameter a serde error message is about, if it can be told:
/// `unknown field `x``, `missing field `x``, or an `invalid type/value`
/// whose unexpected value matches exactly one parameter.
fn culprit(message: &str, params: &Table) -> Option<String> {
    for lead in ["unknown field `", "missing field `", "duplicate field `"] {
        if let Some(rest) = message.strip_prefix(lead) {
            return rest.split_once('`').map(|(name, _)| name.to_string());
        }
    }
    for lead in ["invalid type: ", "invalid value: "] {
        if let Some(rest) = message.strip_prefix(lead) {
            let mut hits = params.iter().filter(|(_, v)| {
                unexpected(v).is_some_and(|u| {
                    rest.strip_prefix(u.as_str())
                        .is_some_and(|tail| tail.starts_with(','))
                })
            });
            if let (Some((key, _)), None) = (hits.next(), hits.next()) {
                return Some(key.clone());
            }
        }
    }
    None
}

/// How serde describes a value in `invalid type` errors.
fn unexpected(value: &Value) -> Option<String> {
    use serde::de::Unexpected;
    let u = match value {
        Value::String(s) => Unexpected::Str(s),
        Value::Integer(i) => Unexpected::Signed(*i),
        Value::Float(f) => Unexpected::Float(*f),
        Value::Boolean(b) => Unexpected::Bool(*b),
        Value::Array(_) => Unexpected::Seq,
        Value::Table(_) => Unexpected::Map,
        Value::Datetime(_) => return None,
    };
    Some(u.to_string())
}

// ------------------------------------------------------------ schema walk

fn check_unknown_keys(raw: &Table) -> Result<(), CaseError> {
    unknown_in(raw, "", ROOT_KEYS)?;
    for (name, keys) in [
        ("pipe", PIPE_KEYS),
        ("fluid", FLUID_KEYS),
        ("dimensionless", DIMENSIONLESS_KEYS),
        ("boundary", BOUNDARY_KEYS),
        ("solver", SOLVER_KEYS),
    ] {
        if let Some(Value::Table(t)) = raw.get(name) {
            unknown_in(t, name, keys)?;
        }
    }
    Ok(())
}

fn unknown_in(table: &Table, prefix: &str, known: &[&str]) -> Result<(), CaseError> {
    match table.keys().find(|k| !known.contains(&k.as_str())) {
        Some(k) => Err(CaseError::UnknownKey {
            key: dotted(prefix, k),
        }),
        None => Ok(()),
    }
}

fn required<'a>(table: &'a Table, prefix: &str, key: &str) -> Result<&'a Value, CaseError> {
    table.get(key).ok_or_else(|| CaseError::MissingKey {
        key: dotted(prefix, key),
    })
}

fn required_table<'a>(table: &'a Table, prefix: &str, key: &str) -> Result<&'a Table, CaseError> {
    match required(table, prefix, key)? {
        Value::Table(t) => Ok(t),
        other => Err(type_error(prefix, key, "a table", other)),
    }
}

fn optional_table<'a>(
    table: &'a Table,
    prefix: &str,
    key: &str,
) -> Result<Option<&'a Table>, CaseError> {
    match table.get(key) {
        None => Ok(None),
        Some(Value::Table(t)) => Ok(Some(t)),
        Some(other) => Err(type_error(prefix, key, "a table", other)),
    }
}

fn required_string<'a>(table: &'a Table, prefix: &str, key: &str) -> Result<&'a str, CaseError> {
    match required(table, prefix, key)? {
        Value::String(s) => Ok(s),
        other => Err(type_error(prefix, key, "a string", other)),
    }
}

fn number(prefix: &str, key: &str, value: &Value) -> Result<f64, CaseError> {
    match value {
        Value::Float(f) => Ok(*f),
        Value::Integer(i) => Ok(*i as f64),
        other => Err(type_error(prefix, key, "a number", other)),
    }
}

/// A number; range checks are the consumer's (flow validates pipe and fluid).
fn required_number(table: &Table, prefix: &str, key: &str) -> Result<f64, CaseError> {
    number(prefix, key, required(table, prefix, key)?)
}

fn optional_number(table: &Table, prefix: &str, key: &str) -> Result<Option<f64>, CaseError> {
    table.get(key).map(|v| number(prefix, key, v)).transpose()
}

fn optional_integer(
    table: &Table,
    prefix: &str,
    key: &str,
    lo: i64,
    hi: i64,
    expected: &str,
) -> Result<Option<usize>, CaseError> {
    match table.get(key) {
        None => Ok(None),
        Some(Value::Integer(i)) if (lo..=hi).contains(i) => usize::try_from(*i)
            .map(Some)
            .map_err(|_| out_of_range(prefix, key, i.to_string(), expected)),
        Some(Value::Integer(i)) => Err(out_of_range(prefix, key, i.to_string(), expected)),
        Some(Value::Float(f)) => Err(CaseError::Invalid {
            key: dotted(prefix, key),
            message: format!(
                "must be {expected}, found the float {f:?} (write integers without a decimal point)"
            ),
        }),
        Some(other) => Err(type_error(prefix, key, "an integer", other)),
    }
}

fn out_of_range(prefix: &str, key: &str, value: String, expected: &str) -> CaseError {
    CaseError::OutOfRange {
        key: dotted(prefix, key),
        value,
        expected: expected.to_string(),
    }
}

fn type_error(prefix: &str, key: &str, expected: &str, found: &Value) -> CaseError {
    let shown = match found {
        Value::Table(_) => String::new(),
        Value::Array(a) => format!(" of length {}", a.len()),
        scalar => {
            let text = one_line(&scalar.to_string());
            if text.chars().count() > 40 {
                let cut: String = text.chars().take(40).collect();
                format!(" {cut}…")
            } else {
                format!(" {text}")
            }
        }
    };
    CaseError::Invalid {
        key: dotted(prefix, key),
        message: format!("must be {expected}, found {}{shown}", article(found)),
    }
}

fn article(value: &Value) -> String {
    let t = value.type_str();
    if t.starts_with(['a', 'e', 'i', 'o', 'u']) {
        format!("an {t}")
    } else {
        format!("a {t}")
    }
}

// ---------------------------------------------------------------- overrides

/// Overrides that choose a boundary model (or replace a boundary table) go
/// first, so that parameter overrides survive a model change.
fn is_model_override(key: &str) -> bool {
    let segs: Vec<&str> = key.split('.').map(str::trim).collect();
    match segs.as_slice() {
        ["boundary"] | ["boundary", _] => true,
        ["boundary", _, last] => *last == "model",
        _ => false,
    }
}

fn apply_overrides(raw: &mut Table, overrides: &[(String, String)]) -> Result<(), CaseError> {
    let mut ordered: Vec<&(String, String)> = overrides.iter().collect();
    ordered.sort_by_key(|(k, _)| !is_model_override(k));
    for (key, value) in ordered {
        set_key(raw, key, parse_value(value))?;
    }
    Ok(())
}

/// An override's VALUE: a TOML value, else a Rust `f64`, else a string.
fn parse_value(text: &str) -> Value {
    let text = text.trim();
    if let Ok(v) = text.parse::<Value>() {
        return v;
    }
    if let Ok(f) = text.parse::<f64>() {
        return Value::Float(f);
    }
    Value::String(text.to_string())
}

fn split_key(key: &str) -> Result<Vec<&str>, CaseError> {
    let segs: Vec<&str> = key.split('.').map(str::trim).collect();
    if segs.iter().any(|s| s.is_empty()) {
        return Err(CaseError::Parse {
            message: format!(
                "invalid override key `{}`: expected a dotted path of non-empty segments, e.g. `boundary.top.r`",
                one_line(key)
            ),
        });
    }
    Ok(segs)
}

fn set_key(raw: &mut Table, key: &str, value: Value) -> Result<(), CaseError> {
    let segs = split_key(key)?;
    let Some((last, parents)) = segs.split_last() else {
        return Err(CaseError::Parse {
            message: format!("invalid override key `{}`", one_line(key)),
        });
    };
    let mut table = raw;
    for (i, seg) in parents.iter().enumerate() {
        let entry = table
            .entry(seg.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
        match entry {
            Value::Table(t) => table = t,
            other => {
                return Err(CaseError::Invalid {
                    key: join(&segs[..=i]),
                    message: format!(
                        "is {}, not a table; cannot set `{}`",
                        article(other),
                        join(&segs)
                    ),
                });
            }
        }
    }
    if let ["fluid"] = parents
        && let Some(form) = FLOW_FORMS.iter().find(|form| form.contains(last))
    {
        table.retain(|k, _| {
            let k: &str = k;
            form.contains(&k) || !FLOW_FORMS.iter().any(|f| f.contains(&k))
        });
    }
    if let ["boundary", "top" | "bottom"] = parents {
        if SPRING_KEYS.contains(last) {
            table.retain(|k, _| k == *last || !SPRING_KEYS.contains(&k));
        } else if *last == "model" && table.get("model") != Some(&value) {
            table.retain(|k, _| k == "model");
        }
    }
    table.insert(last.to_string(), value);
    Ok(())
}

// ------------------------------------------------------------ formatting

/// Writes `[header]` and the table's values except `skip`: the keys of
/// `first` in that order, then the others sorted. Nested values are written
/// inline.
fn write_table(out: &mut String, header: &str, table: &Table, first: &[&str], skip: &[&str]) {
    if !out.is_empty() {
        out.push('\n');
    }
    let _ = writeln!(out, "[{header}]");
    let rest = table
        .keys()
        .filter(|k| !first.contains(&k.as_str()))
        .map(String::as_str);
    for key in first.iter().copied().chain(rest) {
        if skip.contains(&key) {
            continue;
        }
        if let Some(value) = table.get(key) {
            let _ = writeln!(out, "{} = {value}", key_segment(key));
        }
    }
}

/// `prefix.key`, with a non-bare key quoted.
fn dotted(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key_segment(key)
    } else {
        format!("{prefix}.{}", key_segment(key))
    }
}

fn join(segs: &[&str]) -> String {
    segs.iter()
        .map(|s| key_segment(s))
        .collect::<Vec<_>>()
        .join(".")
}

/// A key segment as written in TOML: bare if possible, else quoted.
fn key_segment(key: &str) -> String {
    if !key.is_empty()
        && key
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
    {
        key.to_string()
    } else {
        let mut quoted = String::with_capacity(key.len() + 2);
        quoted.push('"');
        for c in key.chars() {
            match c {
                '"' => quoted.push_str("\\\""),
                '\\' => quoted.push_str("\\\\"),
                c if c.is_control() => {
                    let _ = write!(quoted, "\\u{:04X}", u32::from(c));
                }
                c => quoted.push(c),
            }
        }
        quoted.push('"');
        quoted
    }
}

/// Escapes control characters so a message stays on one line.
fn one_line(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

fn parse_document(src: &str) -> Result<Table, CaseError> {
    src.parse().map_err(|e| parse_error(src, &e))
}

fn parse_error(src: &str, err: &toml::de::Error) -> CaseError {
    let message = one_line(err.message().trim());
    let message = match err.span() {
        Some(span) => {
            let (line, column) = line_column(src, span.start);
            format!("TOML parse error at line {line}, column {column}: {message}")
        }
        None => format!("TOML parse error: {message}"),
    };
    CaseError::Parse { message }
}

/// 1-based line and column (in characters) of a byte offset.
fn line_column(src: &str, offset: usize) -> (usize, usize) {
    let bytes = src.as_bytes();
    let before = &bytes[..offset.min(bytes.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    let column = before[start..]
        .iter()
        .filter(|&&b| (b & 0xC0) != 0x80)
        .count()
        + 1;
    (line, column)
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

    #[test]
    fn culprit_finds_the_parameter() {
        let params: Table = "r = \"abc\"\nlambda = 2".parse().unwrap();
        assert_eq!(
            culprit("invalid type: string \"abc\", expected f64", &params).as_deref(),
            Some("r")
        );
        assert_eq!(
            culprit("unknown field `rr`, expected one of `r`", &params).as_deref(),
            Some("rr")
        );
        assert_eq!(culprit("give exactly one of `r`", &params), None);
    }
}
