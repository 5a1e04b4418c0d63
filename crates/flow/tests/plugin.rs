//! A slip model defined outside the library, registered with `inventory`,
//! is found by name with no change to the library; registry errors.

mod common;

use std::sync::Arc;

use common::{Table3, assert_rel};
use pipedyn_flow::{
    FlowError, SlipModel, SlipModelEntry, TwoPhaseState, parse_params, slip_model, slip_models,
};

/// K = k for every ε_g: a stand-in for a plugin crate's model.
#[derive(Debug)]
struct ConstantSlip {
    k: f64,
}

impl SlipModel for ConstantSlip {
    fn name(&self) -> &'static str {
        "constant-slip"
    }

    fn slip_ratio(&self, _eps_g: f64, _rho_gas: f64, _rho_liquid: f64) -> Result<f64, FlowError> {
        Ok(self.k)
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ConstantSlipParams {
    k: f64,
}

fn build_constant_slip(params: &pipedyn_flow::Params) -> Result<Box<dyn SlipModel>, FlowError> {
    let ConstantSlipParams { k } = parse_params("constant-slip", params)?;
    Ok(Box::new(ConstantSlip { k }))
}

pipedyn_flow::inventory::submit! {
    SlipModelEntry {
        params: &[],
        alternatives: &[],
        name: "constant-slip",
        summary: "K = k, a constant (test plugin)",
        build: build_constant_slip,
    }
}

/// The built-in models plus this file's plugin, sorted.
const KNOWN: [&str; 9] = [
    "armand",
    "chisholm",
    "constant-slip",
    "drift-flux",
    "homogeneous",
    "monette-pettigrew",
    "smith",
    "woldesemayat-ghajar",
    "zivi",
];

fn table(text: &str) -> pipedyn_flow::Params {
    toml::from_str(text).unwrap()
}

#[test]
fn plugin_model_is_registered_and_used() {
    let names: Vec<_> = slip_models().map(|entry| entry.name).collect();
    assert_eq!(names, KNOWN);

    let model = slip_model("constant-slip", &table("k = 2.0")).unwrap();
    assert_eq!(model.name(), "constant-slip");
    assert_eq!(model.slip_ratio(0.5, 1.2, 1000.0), Ok(2.0));

    // The state uses it: α = ε / (ε + K (1 − ε)) = 0.5 / 1.5.
    let data = Table3::load();
    let mut fluid = data.fluid(0.5, ConstantSlip { k: 0.0 });
    fluid.slip = Arc::from(model);
    let state = TwoPhaseState::new(data.pipe, fluid).unwrap();
    assert_eq!(state.slip_ratio(), 2.0);
    assert_rel(state.void_fraction(), 1.0 / 3.0, 1e-15);
}

#[test]
fn builtin_models_build_from_empty_tables() {
    for name in ["monette-pettigrew", "homogeneous"] {
        let model = slip_model(name, &pipedyn_flow::Params::new()).unwrap();
        assert_eq!(model.name(), name);
    }
    let mp = slip_model("monette-pettigrew", &pipedyn_flow::Params::new()).unwrap();
    assert_rel(mp.slip_ratio(0.9, 1.2, 1000.0).unwrap(), 3.0, 1e-14);
}

#[test]
fn unknown_model_lists_known_names() {
    let err = slip_model("drift-flux-x", &pipedyn_flow::Params::new()).unwrap_err();
    let FlowError::UnknownModel { name, known } = &err else {
        panic!("unexpected error {err:?}");
    };
    assert_eq!(name, "drift-flux-x");
    assert_eq!(known, &KNOWN);
    assert_eq!(
        err.to_string(),
        format!(
            "unknown slip model `drift-flux-x`; known models: {}",
            KNOWN.join(", ")
        )
    );
}

#[test]
fn unknown_parameter_key_is_named() {
    let err = slip_model("monette-pettigrew", &table("exponent = 0.5")).unwrap_err();
    assert!(
        matches!(&err, FlowError::InvalidParameters { model, key, message }
            if model == "monette-pettigrew" && key.as_deref() == Some("exponent")
                && message.contains("exponent")),
        "{err:?}"
    );
    assert!(err.to_string().contains("`exponent`"), "{err}");

    let err = slip_model("constant-slip", &table("k = 1.0\nkk = 2.0")).unwrap_err();
    assert!(err.to_string().contains("kk"), "{err}");
}

#[test]
fn missing_or_mistyped_plugin_parameter_is_reported() {
    let err = slip_model("constant-slip", &pipedyn_flow::Params::new()).unwrap_err();
    assert!(
        matches!(err, FlowError::InvalidParameters { .. }),
        "{err:?}"
    );
    assert!(err.to_string().contains("`k`"), "{err}");

    let err = slip_model("constant-slip", &table("k = \"two\"")).unwrap_err();
    assert!(
        matches!(err, FlowError::InvalidParameters { .. }),
        "{err:?}"
    );
}

#[test]
fn invalid_plugin_slip_ratio_is_rejected_by_the_state() {
    let data = Table3::load();
    for k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err =
            TwoPhaseState::new(data.pipe.clone(), data.fluid(0.5, ConstantSlip { k })).unwrap_err();
        assert!(err.to_string().starts_with("slip ratio = "), "{err}");
    }
    // So small that no liquid is left.
    let err = TwoPhaseState::new(
        data.pipe.clone(),
        data.fluid(0.5, ConstantSlip { k: 1e-300 }),
    )
    .unwrap_err();
    assert!(err.to_string().starts_with("slip ratio = "), "{err}");
}
