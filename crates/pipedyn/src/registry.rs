//! Every registered plugin ([`plugins`]): the boundary models
//! (`pipedyn_eigen::boundary_models`, the `model` key of `[boundary.top]`
//! and `[boundary.bottom]`), the slip models (`pipedyn_flow::slip_models`,
//! `fluid.slip`) and the terms of the equation of motion
//! (`pipedyn_transform::term_models`, the `model` key of a `[[terms]]`
//! table), each with its parameters and description, sorted by name.
//!
//! The lists come from the `inventory` registries, so a binary that links
//! extra plugin crates lists their models too; nothing here knows a model
//! by name.

use serde::Serialize;

/// Every registered boundary model, slip model and term.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PluginsReport {
    /// The boundary models (end conditions), sorted by name.
    pub boundary: Vec<PluginEntry>,
    /// The slip models, sorted by name.
    pub slip: Vec<PluginEntry>,
    /// The terms that can be added to the paper's equation of motion,
    /// sorted by name.
    pub terms: Vec<PluginEntry>,
}

/// One registry entry, whatever its registry.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PluginEntry {
    /// The registered name (`model = "…"`, `fluid.slip = "…"`).
    pub name: &'static str,
    /// Its parameters: the other keys of its boundary or `[[terms]]`
    /// table, or of `fluid.slip_params` (empty for a model without
    /// parameters).
    pub params: Vec<PluginParam>,
    /// The model's one-line summary.
    pub description: &'static str,
}

/// One parameter of a [`PluginEntry`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct PluginParam {
    /// The key.
    pub name: &'static str,
    /// Its meaning, with unit and valid range.
    pub description: &'static str,
}

/// The entries of one registry: each registry has its own entry type with
/// the same three fields.
macro_rules! entries {
    ($registry:expr) => {
        $registry
            .into_iter()
            .map(|e| PluginEntry {
                name: e.name,
                params: e
                    .params
                    .iter()
                    .map(|&(name, description)| PluginParam { name, description })
                    .collect(),
                description: e.summary,
            })
            .collect::<Vec<PluginEntry>>()
    };
}

/// Every model registered in this binary (built-in and linked plugins).
pub fn plugins() -> PluginsReport {
    PluginsReport {
        boundary: entries!(pipedyn_eigen::boundary_models()),
        slip: entries!(pipedyn_flow::slip_models()),
        terms: entries!(pipedyn_transform::term_models()),
    }
}
