//! Building a [`Case`] from its validated table: the flow state, the end
//! conditions, the solver settings, and the keyed errors of the builders.

use super::*;

// ---------------------------------------------------------------- building

pub(super) fn build(raw: Table) -> Result<Case, CaseError> {
    let schema: CaseSchema = de::from_table(&raw)?;

    let (state, flow_spec) = match &schema.dimensionless {
        Some(groups) => (dimensionless_state(&schema, groups)?, None),
        None => {
            let (state, spec) = dimensional_state(&schema)?;
            (state, Some(spec))
        }
    };

    let boundary: BoundarySchema = CaseSchema::section(schema.boundary.as_ref(), "boundary")?
        .ok_or_else(|| CaseError::MissingKey {
            key: "boundary".into(),
        })?;
    let ctx = BuildContext {
        ei: state.pipe().map(|p| p.ei),
        length: state.pipe().map(|p| p.length),
    };
    let top = build_end(&boundary.top, "top", &ctx)?;
    let bottom = build_end(&boundary.bottom, "bottom", &ctx)?;

    let solver = solver_settings(schema.solver.as_ref())?;
    let terms = terms::build_terms(&raw, &TermContext::from_state(&state))?;

    Ok(Case {
        raw,
        state,
        flow_spec,
        top: Arc::from(top),
        bottom: Arc::from(bottom),
        modes: solver.modes,
        gamma_max: solver.gamma_max,
        orders: solver.orders,
        terms,
        method: solver.method,
        points: solver.points,
        auto_modes: solver.auto_modes,
        tolerance: solver.tolerance,
    })
}

/// The settings `[solver]` gives, validated: everything of a [`Case`] that
/// depends on that table alone (the flow, the ends and the terms do not).
pub(super) struct SolverSettings {
    pub modes: usize,
    pub gamma_max: f64,
    pub orders: usize,
    pub method: Method,
    pub points: usize,
    pub auto_modes: bool,
    pub tolerance: f64,
}

/// Validates the `[solver]` table (`None`: absent, every default).
pub(super) fn solver_settings(table: Option<&Value>) -> Result<SolverSettings, CaseError> {
    let solver: SolverSchema = CaseSchema::section(table, "solver")?.unwrap_or_default();
    let auto_modes = match &solver.modes {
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
            solver.modes.as_ref(),
            "solver",
            "modes",
            1,
            MAX_MODES as i64,
            &format!("an integer in [1, {MAX_MODES}] or \"auto\""),
        )?
        .unwrap_or(DEFAULT_MODES)
    };
    let method = match &solver.method {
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
        solver.points.as_ref(),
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
    let tolerance = match solver.tolerance {
        None if auto_modes => DEFAULT_AUTO_TOLERANCE,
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
    let gamma_max = match solver.gamma_max {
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
        solver.orders.as_ref(),
        "solver",
        "orders",
        1,
        modes as i64,
        &format!("an integer in [1, {modes}] (at most solver.modes)"),
    )?
    .unwrap_or(DEFAULT_ORDERS.min(modes));
    Ok(SolverSettings {
        modes,
        gamma_max,
        orders,
        method,
        points,
        auto_modes,
        tolerance,
    })
}

/// The `[pipe]` and `[fluid]` tables, in SI units.
pub(super) fn dimensional_state(
    schema: &CaseSchema,
) -> Result<(TwoPhaseState, FlowSpec), CaseError> {
    let missing = |key: &str| CaseError::MissingKey { key: key.into() };
    let p: PipeSchema =
        CaseSchema::section(schema.pipe.as_ref(), "pipe")?.ok_or_else(|| missing("pipe"))?;
    let pipe = Pipe {
        ei: p.ei,
        length: p.length,
        mass_per_length: p.mass_per_length,
        inner_diameter: p.inner_diameter,
        gravity: p.gravity,
    };
    pipe.validate()?;

    let f: FluidSchema =
        CaseSchema::section(schema.fluid.as_ref(), "fluid")?.ok_or_else(|| missing("fluid"))?;
    let flow_spec = flow_spec(&f)?;
    let eps_g = flow_spec.eps_g(f.rho_gas, f.rho_liquid)?;
    let slip_params = match &f.slip_params {
        Some(t) => model_params(t, &FieldPath::of("fluid").key("slip_params"))?,
        None => Params::new(),
    };
    let slip = slip_model(&f.slip, &slip_params).map_err(slip_error)?;
    let fluid = Fluid {
        rho_gas: f.rho_gas,
        rho_liquid: f.rho_liquid,
        eps_g,
        slip: Arc::from(slip),
    };
    let state = TwoPhaseState::new(pipe, fluid).map_err(slip_field_error)?;
    Ok((state, flow_spec))
}

/// The `[dimensionless]` table: the groups of the equation of motion given
/// directly. Excludes `[pipe]` and `[fluid]` (see the module docs).
pub(super) fn dimensionless_state(
    schema: &CaseSchema,
    groups: &Value,
) -> Result<TwoPhaseState, CaseError> {
    const PREFIX: &str = "dimensionless";
    let given = [
        ("pipe", schema.pipe.is_some()),
        ("fluid", schema.fluid.is_some()),
    ];
    if let Some((other, _)) = given.into_iter().find(|(_, present)| *present) {
        return Err(CaseError::Invalid {
            key: other.into(),
            message: "not allowed together with [dimensionless]: a case gives either [pipe] and \
                      [fluid] in SI units or the dimensionless groups, not both"
                .into(),
        });
    }
    let groups: DimensionlessSchema = de::from_value(groups, FieldPath::of(PREFIX))?;
    let beta_g = groups.beta_g.unwrap_or(0.0);
    let ratio = groups.gas_velocity_ratio.unwrap_or(0.0);
    TwoPhaseState::dimensionless(groups.beta, beta_g, groups.gamma, ratio).map_err(|e| match e {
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
pub(super) fn flow_spec(fluid: &FluidSchema) -> Result<FlowSpec, CaseError> {
    let value = |key: &str| match key {
        "eps_g" => fluid.eps_g,
        "quality" => fluid.quality,
        "mass_flow_gas" => fluid.mass_flow_gas,
        "mass_flow_liquid" => fluid.mass_flow_liquid,
        _ => None,
    };
    let given: Vec<&[&str]> = FLOW_FORMS
        .iter()
        .copied()
        .filter(|form| form.iter().any(|k| value(k).is_some()))
        .collect();
    let keys = |form: &[&str]| {
        form.iter()
            .filter(|k| value(k).is_some())
            .map(|k| format!("fluid.{k}"))
            .collect::<Vec<_>>()
            .join(" and ")
    };
    let required = |key: &str| {
        value(key).ok_or_else(|| CaseError::MissingKey {
            key: format!("fluid.{key}"),
        })
    };
    match given.as_slice() {
        // Today's form is the one to name (the schema lists the others).
        [] => Err(CaseError::MissingKey {
            key: "fluid.eps_g".into(),
        }),
        [form] => match *form {
            ["eps_g"] => Ok(FlowSpec::EpsG(required("eps_g")?)),
            ["quality"] => Ok(FlowSpec::Quality(required("quality")?)),
            _ => Ok(FlowSpec::MassFlows {
                gas: required("mass_flow_gas")?,
                liquid: required("mass_flow_liquid")?,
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

pub(super) fn build_end(
    table: &Table,
    end: &str,
    ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, CaseError> {
    let path = FieldPath::of("boundary").key(end);
    let prefix = path.to_string();
    let model = required_string(table, &prefix, "model")?;
    let params = model_params(table, &path)?;
    boundary_model(model, &params, ctx).map_err(|e| boundary_error(e, &path))
}

/// A model's parameters: its table without `model`, as the registries'
/// own [`Params`] type (no TOML type crosses into the plugin API).
pub(super) fn model_params(table: &Table, path: &FieldPath) -> Result<Params, CaseError> {
    let mut params = table.clone();
    params.remove("model");
    <Params as serde::Deserialize>::deserialize(Value::Table(params)).map_err(|e| {
        CaseError::Invalid {
            key: path.to_string(),
            message: one_line(e.message()),
        }
    })
}

/// A boundary builder's error under its full path: the builder's errors
/// carry the parameter's key as data ([`EigenError::InvalidParameters`]'s
/// `key`, [`EigenError::OutOfRange`]'s `field`); `path` goes in front.
fn boundary_error(err: EigenError, path: &FieldPath) -> CaseError {
    let prefix = path.to_string();
    match err {
        EigenError::UnknownModel { .. } => CaseError::Invalid {
            key: path.clone().key("model").to_string(),
            message: one_line(&err.to_string()),
        },
        EigenError::InvalidParameters {
            model,
            key,
            message,
        } => CaseError::Eigen(
            EigenError::InvalidParameters {
                model: one_line(&model),
                key: key.map(|k| one_line(&k)),
                message: one_line(&message),
            }
            .with_prefix(&prefix),
        ),
        other => CaseError::Eigen(other.with_prefix(&prefix)),
    }
}

/// A slip builder's error under its full path (`fluid.slip_params.<key>`).
fn slip_error(err: FlowError) -> CaseError {
    let path = FieldPath::of("fluid").key("slip_params");
    match err {
        FlowError::UnknownModel { .. } => CaseError::Invalid {
            key: "fluid.slip".into(),
            message: one_line(&err.to_string()),
        },
        FlowError::InvalidParameters {
            model,
            key,
            message,
        } => CaseError::Flow(FlowError::InvalidParameters {
            model: one_line(&model),
            key: Some(match key {
                Some(k) => path.key(&k).to_string(),
                None => path.to_string(),
            }),
            message: one_line(&message),
        }),
        // A builder's range errors are about its own parameters.
        FlowError::OutOfRange {
            field,
            value,
            expected,
        } => CaseError::Flow(FlowError::OutOfRange {
            field: path.key(&field).to_string(),
            value,
            expected,
        }),
        other => slip_field_error(other),
    }
}

/// Range errors of a slip model's own parameters name a bare field; make it
/// a case key. Fields that already are case keys (`fluid.eps_g`) or derived
/// quantities (`slip ratio`) pass through.
pub(super) fn slip_field_error(err: FlowError) -> CaseError {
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
