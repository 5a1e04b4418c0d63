//! One cell of [`compare_slip`](super::compare_slip): the case under one
//! slip model at one ε_g ([`variant`]), and its first instability
//! ([`first_onset`]) or first divergence alone ([`divergence`]).
//!
//! Failures are one-line messages (`String`): a cell that fails is
//! reported with its message and does not stop the other cells.

use pipedyn_stability::{
    critical_gamma, first_instability, is_symmetric, min_stiffness_eigenvalue,
};
use pipedyn_transform::{GittOperators, TruncatedModel};
use toml::Value;

use crate::accuracy::Discretization;
use crate::case::Case;
use crate::map::Onset;

/// Samples below a velocity-dependent Γ_l,cr at which λ_min(K) must be
/// positive ([`check_single_crossing`]).
pub(super) const CHECK_SAMPLES: usize = 64;

/// The case with slip model `name` and ε_g = `eps_g`: the case's own
/// `slip_params` for its own model, the model's defaults otherwise; the
/// flow is given by ε_g (a quality or mass flow rates are removed).
pub(super) fn variant(case: &Case, name: &str, eps_g: f64) -> Result<Case, String> {
    let mut raw = case.table().clone();
    let Some(Value::Table(fluid)) = raw.get_mut("fluid") else {
        return Err("the case has no [fluid] table".into());
    };
    let own = fluid.get("slip").and_then(Value::as_str) == Some(name);
    if !own {
        fluid.remove("slip_params");
        fluid.insert("slip".into(), Value::String(name.into()));
    }
    for key in ["quality", "mass_flow_gas", "mass_flow_liquid"] {
        fluid.remove(key);
    }
    fluid.insert("eps_g".into(), Value::Float(eps_g));
    Case::from_table(raw).map_err(|e| e.to_string())
}

/// True if the message of a failed [`variant`] says that the model needs
/// parameters it has no default for: the model is skipped, not failed.
pub(super) fn needs_parameters(message: &str) -> bool {
    message.contains("fluid.slip_params") || message.contains("invalid parameters")
}

/// The first instability at one point, by the case's own discretization
/// (its solver.method, solver.modes and [[terms]]), as
/// [`crate::critical::critical`] finds it.
pub(super) fn first_onset(variant: &Case, gamma_max: f64) -> Result<Option<Onset>, String> {
    let model = Discretization::of(variant).map_err(|e| e.to_string())?;
    let first = first_instability(&model, gamma_max).map_err(|e| e.to_string())?;
    Ok(first.map(Onset::Instability))
}

/// The first divergence at one point (`divergence_only`), on the case's
/// GITT operators bound to the variant's flow state. The operators carry
/// no `[[terms]]` and this ignores `solver.method`: a known limitation,
/// kept as the command line has always had it.
pub(super) fn divergence(
    variant: &Case,
    operators: &GittOperators,
    gamma_max: f64,
) -> Result<Option<Onset>, String> {
    let state = variant.state().clone();
    let constant = state.is_constant();
    let model = operators.bind(state);
    let cr = critical_gamma(&model, gamma_max).map_err(|e| e.to_string())?;
    if !constant {
        check_single_crossing(&model, cr.unwrap_or(gamma_max))?;
    }
    Ok(cr.map(Onset::Divergence))
}

/// critical_gamma's single-crossing argument needs K symmetric and affine
/// in ΣΓ²; with γ varying along Γ_l it does not hold, so look for a missed
/// earlier crossing: λ_min(K) at [`CHECK_SAMPLES`] points below `end`.
/// Where K is not symmetric (a free end, docs/model.md §10.3) λ_min of its
/// symmetric part says nothing about det K = 0, and critical_gamma took
/// its det K scan (every 0.05 in Γ_l, no concavity argument): no check.
fn check_single_crossing(model: &TruncatedModel, end: f64) -> Result<(), String> {
    // Any N × N matrix will do as the work buffer.
    let mut work = model.system(0.0).stiffness;
    for k in 0..CHECK_SAMPLES {
        let g = end * k as f64 / CHECK_SAMPLES as f64;
        model.stiffness_into(g, &mut work);
        if !is_symmetric(&work) {
            return Ok(());
        }
        let lambda = min_stiffness_eigenvalue(model, g, &mut work).map_err(|e| e.to_string())?;
        if lambda <= 0.0 {
            return Err(format!(
                "K is not positive definite at Γ_l = {g} below the root found; \
                 the divergence is not single-crossing"
            ));
        }
    }
    Ok(())
}
