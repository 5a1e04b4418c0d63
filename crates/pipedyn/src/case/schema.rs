//! The fixed schema of a case file as serde structs (the table in the
//! module docs of [`super`]). Unknown keys are errors
//! (`deny_unknown_fields`); read with [`super::de::from_table`], every
//! error names the full dotted key.
//!
//! Types only: ranges are the builders' ([`super::build`]), and so are the
//! rules between keys (one form of the flow, `[dimensionless]` against
//! `[pipe]`/`[fluid]`). The root's tables are optional here so the builder
//! reports a missing one in the order it needs them. Model tables
//! (`boundary.top`, `fluid.slip_params`, `[[terms]]`) are declared by the
//! registries, not here: they stay raw tables and become
//! [`pipedyn_params::Params`] in the builders.

use serde::Deserialize;

use super::*;

/// The whole document: its tables, each read into its own schema struct
/// by [`CaseSchema::section`] when the builder needs it, so errors come in
/// the order of the build (the root's unknown keys first, then
/// `[dimensionless]` against `[pipe]`/`[fluid]`, then `[pipe]`, `[fluid]`,
/// `[boundary]`, `[solver]`, `[[terms]]`).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CaseSchema {
    pub pipe: Option<Value>,
    pub fluid: Option<Value>,
    pub dimensionless: Option<Value>,
    pub boundary: Option<Value>,
    pub solver: Option<Value>,
    /// Read by [`super::terms`] from the raw table (array items are keyed
    /// `terms[i]`).
    #[serde(rename = "terms")]
    pub _terms: Option<Value>,
}

impl CaseSchema {
    /// The table `key` of the root (`None` if absent) as its schema struct.
    pub fn section<T: serde::de::DeserializeOwned>(
        value: Option<&Value>,
        key: &str,
    ) -> Result<Option<T>, CaseError> {
        value
            .map(|v| de::from_value(v, FieldPath::of(key)))
            .transpose()
    }
}

/// `[pipe]`, SI units.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PipeSchema {
    pub ei: f64,
    pub length: f64,
    pub mass_per_length: f64,
    pub inner_diameter: f64,
    pub gravity: f64,
}

/// `[fluid]`, SI units; the flow in one of three forms.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FluidSchema {
    pub rho_gas: f64,
    pub rho_liquid: f64,
    pub eps_g: Option<f64>,
    pub quality: Option<f64>,
    pub mass_flow_gas: Option<f64>,
    pub mass_flow_liquid: Option<f64>,
    pub slip: String,
    pub slip_params: Option<Table>,
}

/// `[dimensionless]`, the groups of the equation of motion.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DimensionlessSchema {
    pub beta: f64,
    pub gamma: f64,
    pub beta_g: Option<f64>,
    pub gas_velocity_ratio: Option<f64>,
}

/// `[boundary]`: two model tables.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BoundarySchema {
    pub top: Table,
    pub bottom: Table,
}

/// `[solver]`. The integers stay raw values: their messages give the
/// valid range, which the builder knows (`modes` also takes `"auto"`, and
/// `orders` is bounded by `modes`).
#[derive(Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SolverSchema {
    pub modes: Option<Value>,
    pub gamma_max: Option<f64>,
    pub orders: Option<Value>,
    pub method: Option<Value>,
    pub points: Option<Value>,
    pub tolerance: Option<f64>,
}
