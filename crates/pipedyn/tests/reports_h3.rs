//! The typed map and curve reports (`pipedyn::map::map`,
//! `pipedyn::curve::curve`) on the paper's pipe, against the paper:
//! Fu et al., J. Mar. Sci. Eng. 2025, 13, 1524, Table 1 (first divergence
//! Γ_l,cr at N_W = 10; `fixtures/table1.csv`: SS 5.654 and CC 8.055 at
//! ε_g = 0.5, SS 6.072 / 5.654 / 5.282 at ε_g = 0.01 / 0.5 / 0.9) and
//! Table 5 (V_cr1 = 6.49 at r1 = r2 = 0.5, ε_g = 0.5). The tolerances are
//! those `pipedyn reproduce` checks the tables with: ±0.005 (Table 1),
//! ±0.015 (Table 5).

use pipedyn::curve::{CurveOptions, CurveScan, curve};
use pipedyn::map::{Axis, MapOptions, Search, map};
use pipedyn::stability::{InstabilityKind, StabilityState, StabilityTransition};
use pipedyn::{AnalysisError, Prepared};

/// The paper's case (Table 3: ε_g = 0.5, N_W = 10), with estimates or not.
fn paper(estimate: bool) -> Prepared {
    let mut p = Prepared::paper();
    p.estimate = estimate;
    p
}

#[test]
fn map_corners_are_table_1s_ss_and_cc_and_its_centre_table_5s_v_cr1() {
    let prepared = paper(false);
    let options = MapOptions {
        x: Axis::new("boundary.top.r", vec![0.0, 0.5, 1.0]),
        y: Axis::new("boundary.bottom.r", vec![0.0, 0.5, 1.0]),
        ..MapOptions::default()
    };
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let report = map(
        &prepared,
        &options,
        &pipedyn::run::Monitor::new(&|t| {
            if let pipedyn::run::Tick::Done { done, total } = t {
                assert!(done <= total && total == 9);
                calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
        }),
    )
    .unwrap();
    assert_eq!(calls.into_inner(), 9);
    assert_eq!(report.failed, 0);
    let g = |ix: usize, iy: usize| report.gamma_l_cr[iy][ix].unwrap();
    // Table 1: r = 0 is simply supported, r = 1 clamped (exact limits).
    assert!((g(0, 0) - 5.654).abs() < 0.005, "SS: {}", g(0, 0));
    assert!((g(2, 2) - 8.055).abs() < 0.005, "CC: {}", g(2, 2));
    // Table 5: V_cr1 at r1 = r2 = 0.5.
    assert!((g(1, 1) - 6.49).abs() < 0.015, "{}", g(1, 1));
    // The paper's pipe loses stability by divergence of mode 1, with
    // U_l,cr in m/s, and the cell grid agrees with the cells.
    let centre = report.get(1, 1).unwrap();
    let onset = centre.instability.unwrap();
    assert_eq!(onset.kind, InstabilityKind::Divergence);
    assert_eq!(onset.mode, 1);
    assert!(centre.u_l_cr_m_per_s.unwrap() > 0.0);
    assert_eq!(centre.gamma_l_cr, Some(g(1, 1)));
    let kinds = report.kind.as_ref().unwrap();
    assert!(
        kinds
            .iter()
            .flatten()
            .all(|k| *k == Some(InstabilityKind::Divergence))
    );
    // The serde form is the command line's JSON: `search` and `kind` only
    // for a first-instability map, onset fields in each point.
    let v = serde_json::to_value(&report).unwrap();
    assert_eq!(v["search"], "first_instability");
    assert_eq!(v["points"][4]["kind"], "divergence");
    assert!(v["points"][4].get("gamma_l").is_none());
    assert!(v["estimate"].is_null());
}

#[test]
fn a_first_divergence_map_keeps_the_old_json_and_estimates_its_cells() {
    let options = MapOptions {
        x: Axis::new("boundary.top.r", vec![0.0]),
        y: Axis::new("boundary.bottom.r", vec![0.0]),
        search: Search::FirstDivergence,
        ..MapOptions::default()
    };
    let report = map(&paper(true), &options, &pipedyn::run::Monitor::NONE).unwrap();
    let cell = &report.points[0];
    // Table 1, SS at ε_g = 0.5.
    assert!((cell.gamma_l_cr.unwrap() - 5.654).abs() < 0.005);
    assert!(cell.error_estimate.unwrap().error < 1e-3);
    assert!(cell.instability.is_none() && report.kind.is_none());
    let v = serde_json::to_value(&report).unwrap();
    assert!(v.get("search").is_none() && v.get("kind").is_none());
    assert!(v["points"][0].get("order").is_none());
    assert!(v["estimate"]["ladder"].is_string());
}

#[test]
fn bad_map_options_name_the_option() {
    let prepared = paper(false);
    let bad_x = MapOptions {
        x: Axis::new("boundary.top.r", vec![0.5, 1.5]),
        ..MapOptions::default()
    };
    let e = map(&prepared, &bad_x, &pipedyn::run::Monitor::NONE).unwrap_err();
    assert!(
        e.is_input() && e.message().starts_with("x: boundary.top.r = 1.5"),
        "{e}"
    );
    let bad_g = MapOptions {
        gamma_max: Some(-1.0),
        ..MapOptions::default()
    };
    let e = map(&prepared, &bad_g, &pipedyn::run::Monitor::NONE).unwrap_err();
    assert!(
        e.message().starts_with("gamma_max = -1 is out of range"),
        "{e}"
    );
    let same = MapOptions {
        y: Axis::new("boundary.top.lambda", vec![1.0]),
        ..MapOptions::default()
    };
    assert!(matches!(
        map(&prepared, &same, &pipedyn::run::Monitor::NONE),
        Err(AnalysisError::Input(_))
    ));
}

#[test]
fn curve_over_eps_g_finds_table_1s_simply_supported_onsets() {
    let mut prepared = paper(true);
    prepared.case = prepared
        .case
        .with_overrides(&[
            ("boundary.top.r".into(), "0".into()),
            ("boundary.bottom.r".into(), "0".into()),
        ])
        .unwrap();
    let options = CurveOptions {
        x: Axis::new("fluid.eps_g", vec![0.01, 0.5, 0.9]),
        gamma_max: Some(7.0),
        ..CurveOptions::default()
    };
    let report = curve(&prepared, &options, &pipedyn::run::Monitor::NONE).unwrap();
    let CurveScan::Curve(c) = &report.scan else {
        panic!("not a curve over Γ_l");
    };
    for (point, paper) in c.points.iter().zip([6.072, 5.654, 5.282]) {
        let first = point.result.as_ref().unwrap().changes[0];
        assert_eq!(first.transition, StabilityTransition::Onset);
        assert_eq!(first.kind, InstabilityKind::Divergence);
        assert!(
            (first.gamma_l - paper).abs() < 0.005,
            "ε_g = {}: {} vs {paper}",
            point.value,
            first.gamma_l
        );
    }
    // Every change carries an estimate.
    assert!(
        report
            .scan
            .changes()
            .iter()
            .all(|c| c.error_estimate.is_some())
    );
    assert_eq!(serde_json::to_value(&report).unwrap()["mode"], "gamma-max");
}

#[test]
fn key_scan_at_table_1s_ss_velocity_finds_eps_g_one_half() {
    // At Γ_l = 5.654 (Table 1, SS, ε_g = 0.5) the SS pipe is stable at a
    // smaller ε_g and diverges at a larger one: Γ_l,cr falls with ε_g
    // (6.072, 5.654, 5.282), so the onset along ε_g is at 0.5 (within
    // 0.005 / |dΓ_l,cr/dε_g| ≈ 0.006).
    let mut prepared = paper(false);
    prepared.case = prepared
        .case
        .with_overrides(&[
            ("boundary.top.r".into(), "0".into()),
            ("boundary.bottom.r".into(), "0".into()),
        ])
        .unwrap();
    let options = CurveOptions {
        x: Axis::new("fluid.eps_g", vec![0.3, 0.4, 0.6, 0.7]),
        gamma_l: Some(5.654),
        resolution: Some(1e-6),
        ..CurveOptions::default()
    };
    let report = curve(&prepared, &options, &pipedyn::run::Monitor::NONE).unwrap();
    let CurveScan::Fixed(s) = &report.scan else {
        panic!("not a key scan");
    };
    assert_eq!(s.changes.len(), 1, "{:?}", s.changes);
    let c = s.changes[0];
    assert_eq!(c.from, StabilityState::Stable);
    assert_eq!(c.to, StabilityState::Divergence);
    assert!((c.value - 0.5).abs() < 0.01, "{}", c.value);
    assert_eq!(serde_json::to_value(&report).unwrap()["mode"], "gamma-l");
}

#[test]
fn bad_curve_options_name_the_option() {
    let prepared = paper(false);
    let x = Axis::new("fluid.eps_g", vec![0.5]);
    let with = |o: CurveOptions| curve(&prepared, &o, &pipedyn::run::Monitor::NONE).unwrap_err();
    let e = with(CurveOptions {
        x: x.clone(),
        gamma_l: Some(-1.0),
        ..CurveOptions::default()
    });
    assert!(
        e.message().starts_with("gamma_l = -1 is out of range"),
        "{e}"
    );
    let e = with(CurveOptions {
        x: x.clone(),
        gamma_l: Some(3.0),
        gamma_max: Some(5.0),
        ..CurveOptions::default()
    });
    assert!(e.message().contains("gamma_max and gamma_l"), "{e}");
    let e = with(CurveOptions {
        x: x.clone(),
        resolution: Some(1e-3),
        ..CurveOptions::default()
    });
    assert!(e.message().starts_with("resolution needs gamma_l"), "{e}");
    let e = with(CurveOptions {
        x: Axis::new("fluid.eps_g", vec![1.5]),
        ..CurveOptions::default()
    });
    assert!(
        e.is_input() && e.message().starts_with("x: fluid.eps_g = 1.5"),
        "{e}"
    );
}
