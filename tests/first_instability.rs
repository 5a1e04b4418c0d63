//! first_instability on the paper's gyroscopic systems agrees with the
//! first divergence Γ_l,cr of Table 1 (Fu et al. 2025; docs/model.md
//! §Stability), and the paper's event patterns keep their F f slots.

use pipedyn::Case;
use pipedyn::eigen::RotationalSpring;
use pipedyn::paper::paper_model;
use pipedyn::stability::{
    EventOptions, InstabilityKind, StabilityAnalyzer, Structure, Transition, critical_gamma,
    first_instability, instability_events,
};

// Paper default case (r1 = r2 = 0.5, ε_g = 0.5, N_W = 10): Table 5 lists
// V_cr1 = 6.49 (computed 6.488936); the first instability is that
// divergence, of order 1.
#[test]
fn default_case_first_instability_is_divergence_fu2025() {
    let model = Case::default_case().model().unwrap();
    let cr = critical_gamma(&model, 15.0).unwrap().unwrap();
    let fi = first_instability(&model, 15.0).unwrap().unwrap();
    assert_eq!(format!("{:.6}", fi.gamma_l), "6.488936", "{fi:?}");
    assert!((fi.gamma_l - cr).abs() < 1e-9, "{fi:?} vs {cr}");
    assert_eq!(fi.kind, InstabilityKind::Divergence);
    assert_eq!(fi.order, 1);
    assert!(fi.omega.abs() < 1e-3, "{fi:?}");
    let json = serde_json::to_value(fi).unwrap();
    assert_eq!(json["kind"], "divergence");
    assert_eq!(json["order"], 1);
}

// Table 5 (Fu et al. 2025), r1 = r2 = 0.5: the paper's systems are
// gyroscopic at every Γ_l, and their events keep the paper's slots; the
// generic events begin with the divergence onset of order 1 at V_cr1 and
// name the flutter pair of orders 1–2 as two onsets.
#[test]
fn paper_events_are_hamiltonian_and_generic_events_follow() {
    let top = RotationalSpring::from_factor(0.5).unwrap();
    let model = paper_model(&top, &top, 10, 0.5).unwrap();
    let mut an = StabilityAnalyzer::new(&model);
    for g in [0.0, 3.0, 7.0, 15.0] {
        assert_eq!(an.structure(g).unwrap(), Structure::Gyroscopic);
    }
    let changes = an.events(15.0, &EventOptions::default()).unwrap();
    assert!(changes.iter().any(|c| c.to.to_string().contains("Ff")));
    let events = instability_events(&changes);
    let first = &events[0];
    assert_eq!(first.label, "divergence onset, order 1");
    assert_eq!(first.transition, Transition::Onset);
    assert!((first.gamma_l - 6.4889).abs() < 1e-4);
    assert!(
        events
            .iter()
            .any(|e| e.label == "flutter onset, order 2"
                || e.label == "divergence to flutter, order 1"),
        "{events:#?}"
    );
    let json = serde_json::to_value(&events).unwrap();
    assert_eq!(json[0]["transition"], "onset");
    assert_eq!(json[0]["kind"], "divergence");
}
