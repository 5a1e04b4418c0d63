//! # pipedyn: linear dynamics and stability of a vertical pipe conveying gas–liquid two-phase flow
//!
//! The facade of the workspace (after Fu et al., *J. Mar. Sci. Eng.* 2025,
//! 13, 1524): it re-exports the component crates and adds the case-file
//! layer that turns one TOML document into a validated problem.
//!
//! ## Principal types
//!
//! - [`Case`]: a parsed and validated case file (pipe, fluid, end
//!   conditions, solver settings), with `--set KEY=VALUE` overrides
//!   ([`Case::from_toml_str_with_overrides`], [`Case::with_override`]) and
//!   the builders [`Case::beam_modes`] and [`Case::model`].
//! - [`CaseError`]: every failure as one line naming the dotted key
//!   (`pipe.eii`, `boundary.top.r`, …) and, for ranges, the valid range.
//! - [`FU2025_CASE`]: the default case, Table 3 of the paper
//!   (`fixtures/fu2025.toml`); [`Case::default_case`] parses it.
//! - The component crates: [`eigen`] (end conditions, eigenfunctions),
//!   [`flow`] (two-phase flow state, slip models), [`transform`] (GITT
//!   matrices), [`stability`] (quadratic eigenproblem, stability events),
//!   [`collocation`] (Chebyshev collocation, the independent reference).
//! - [`curve`]: stability curves, every change of stability over one case
//!   key ([`curve::stability_curve`]) or, at a fixed Γ_l, the key values
//!   where it changes ([`curve::key_changes`]).
//! - [`accuracy`]: the discretization a case selects (`solver.method`),
//!   GITT's error against the collocation reference, `solver.modes = "auto"`.
//! - Every analysis as a typed function over a [`Prepared`] case, returning
//!   a report that derives `Serialize` (its JSON is `pipedyn <command>
//!   --json`) or an [`AnalysisError`] (`Input` or `Compute`):
//!   [`critical::critical`], [`frequencies::frequencies`], [`modes::modes`],
//!   [`events::events`], [`sweep::sweep`], [`map::map`], [`curve::curve`],
//!   [`response::response`], [`shapes::shapes`],
//!   [`convergence::convergence`], [`compare_slip::compare_slip`],
//!   [`study::study`], [`registry::plugins`] and
//!   [`paper::reproduce_report`]. Options are plain structs with `Default`;
//!   each option is range-checked by name ([`options`]).
//!
//! Long analyses take a [`run::Monitor`] (progress and cancellation);
//! [`run::on_pool`] runs one on threads of its own with sized stacks.
//!
//! The case-file schema and the override rules are documented in [`case`].
//!
//! ## Example
//!
//! ```
//! use pipedyn::Case;
//!
//! // Table 3 of the paper: ε_g = 0.5, r1 = r2 = 0.5, N_W = 10.
//! let case = Case::default_case();
//! assert_eq!(case.n_w(), 10);
//!
//! // The truncated GITT model, and its matrices at Γ_l = 4.
//! let model = case.model()?;
//! let system = model.system(4.0);
//! assert_eq!(system.order(), 10);
//!
//! // A variant, as `--set fluid.eps_g=0.9` would make it.
//! let wetter = case.with_override("fluid.eps_g", "0.9")?;
//! assert_eq!(wetter.state().eps_g(), Some(0.9));
//!
//! // Errors name the key.
//! let err = case.with_override("boundary.top.r", "1.5").unwrap_err();
//! assert!(err.to_string().starts_with("boundary.top.r = 1.5 is out of range"));
//! # Ok::<(), pipedyn::CaseError>(())
//! ```
//!
//! ## Plugins
//!
//! Boundary models, slip models and terms are looked up by name in
//! registries that other crates extend: [`plugin`] re-exports everything a
//! plugin crate needs (`use pipedyn::plugin::*;`) and the macros
//! `register_boundary!`, `register_slip!` and `register_term!`.
//! inventory drops unreferenced crates at link time: a binary or Python
//! module that uses a plugin crate must reference it, e.g.
//! `use my_plugin as _;` (docs/plugins.md).

pub mod accuracy;
pub mod case;
pub mod compare_slip;
pub mod convergence;
pub mod critical;
pub mod curve;
pub mod error;
pub mod estimate;
pub mod events;
pub mod frequencies;
pub mod input_file;
pub mod map;
pub mod memory;
pub mod modes;
pub mod options;
pub mod paper;
pub mod plugin;
pub mod prepared;
pub mod registry;
pub mod report;
pub mod response;
pub mod run;
pub mod shapes;
pub mod study;
pub mod sweep;
pub mod units;

pub use case::{Case, CaseError, FU2025_CASE};
pub use error::AnalysisError;
pub use prepared::Prepared;

pub use pipedyn_collocation as collocation;
pub use pipedyn_eigen as eigen;
pub use pipedyn_flow as flow;
pub use pipedyn_numeric as numeric;
pub use pipedyn_params as params;
pub use pipedyn_stability as stability;
pub use pipedyn_transform as transform;
