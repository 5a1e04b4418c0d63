//! The typed reports of `convergence` and `plugins` (helper H5), each
//! checked against an independent source.

use std::f64::consts::PI;

use pipedyn::convergence::{ConvergenceOptions, convergence};
use pipedyn::registry::plugins;
use pipedyn::{AnalysisError, Case, Prepared};

/// Pinned–pinned (r = 0 at both ends), γ = 0: the bare beam's ω₁ = π² at
/// Γ_l = 0 and the divergence at Γ_l = π (closed forms of the sine modes).
const PINNED: &str = r#"dimensionless = { beta = 0.2, gamma = 0 }

[boundary.top]
model = "rotational-spring"
r = 0

[boundary.bottom]
model = "rotational-spring"
r = 0

[solver]
modes = 8
"#;

fn pinned(estimate: bool) -> Prepared {
    Prepared::new(Case::from_toml_str(PINNED).unwrap(), "pinned", estimate).unwrap()
}

/// Source: Fu et al. 2025, Table 1 — Γ_l,cr = 6.488936 at r1 = r2 = 0.5,
/// ε_g = 0.5 with N_W = 10, the paper's own case (Table 3).
#[test]
fn paper_case_rows_meet_table_1() {
    let prepared = Prepared::paper();
    let options = ConvergenceOptions {
        n_w: Some(vec![6, 10]),
        ..Default::default()
    };
    let r = convergence(&prepared, &options, &pipedyn::run::Monitor::NONE).unwrap();
    assert_eq!(r.gamma_l, 4.0);
    assert_eq!(r.orders, 4);
    assert_eq!(r.reference_modes, Some(10));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let ten = &r.rows[1];
    assert_eq!(ten.n_w, 10);
    assert!(ten.failure.is_none());
    let cr = ten.gamma_l_cr.unwrap();
    assert!((cr - 6.488936).abs() < 5e-7, "Γ_l,cr = {cr}");
    // The collocation reference agrees with the paper to its six digits.
    let reference = r.reference.main.gamma_l_cr.unwrap();
    assert!((reference - 6.488936).abs() < 5e-6, "{reference}");
    // The row's error is its distance from that reference.
    assert_eq!(ten.gamma_l_cr_error, Some((cr - reference).abs()));
    // SI values and the relative change against the largest N_W (itself).
    assert_eq!(ten.orders.len(), 4);
    assert!(ten.orders.iter().all(|o| o.re_hz.is_some()));
    assert!(ten.relative_change.iter().all(|c| *c == Some(0.0)));
    assert_eq!(ten.order_errors.len(), 4);
    let est = ten.error_estimate.unwrap();
    assert!(est.gamma_l_cr.is_some() && est.omega.is_some());
}

/// Source: the closed forms of the pinned–pinned beam (γ = 0): ω₁ = π² at
/// Γ_l = 0, Γ_l,cr = π, at every N_W and by collocation.
#[test]
fn pinned_beam_meets_its_closed_forms() {
    let prepared = pinned(false);
    let options = ConvergenceOptions {
        gamma_l: Some(0.0),
        n_w: Some(vec![4, 6]),
        orders: Some(2),
    };
    let r = convergence(&prepared, &options, &pipedyn::run::Monitor::NONE).unwrap();
    assert!(r.u_l_m_per_s.is_none());
    let cr = r.reference.main.gamma_l_cr.unwrap();
    assert!((cr - PI).abs() < 1e-8, "{cr}");
    for row in &r.rows {
        assert!((row.re[0] - PI * PI).abs() < 1e-8, "{:?}", row.re);
        assert!((row.gamma_l_cr.unwrap() - PI).abs() < 1e-8);
        assert!(row.re_hz.iter().all(Option::is_none));
        // Estimates off: the row's estimates are there, with no values.
        let est = row.error_estimate.unwrap();
        assert!(est.omega.is_none() && est.gamma_l_cr.is_none());
    }
}

#[test]
fn options_are_checked_by_their_field_names() {
    let prepared = pinned(false);
    let bad = |o: ConvergenceOptions| match convergence(&prepared, &o, &pipedyn::run::Monitor::NONE)
    {
        Err(AnalysisError::Input(m)) => m,
        other => panic!("{other:?}"),
    };
    assert!(
        bad(ConvergenceOptions {
            gamma_l: Some(-1.0),
            ..Default::default()
        })
        .starts_with("gamma_l = -1 is out of range")
    );
    assert!(
        bad(ConvergenceOptions {
            n_w: Some(vec![]),
            ..Default::default()
        })
        .starts_with("n_w = [] is out of range")
    );
    assert!(
        bad(ConvergenceOptions {
            n_w: Some(vec![6, 0]),
            ..Default::default()
        })
        .starts_with("n_w[1] = 0 is out of range")
    );
    assert_eq!(
        bad(ConvergenceOptions {
            n_w: Some(vec![4, 6]),
            orders: Some(5),
            ..Default::default()
        }),
        "orders = 5 is out of range: must be <= the smallest N_W in n_w (4)"
    );
}

/// Source: the registries themselves — every built-in boundary model,
/// slip model and term is listed once, sorted, with the parameters its
/// entry declares (`point-support` takes only `x0`, `clamped` none).
#[test]
fn plugins_list_every_registry() {
    let r = plugins();
    let names =
        |v: &[pipedyn::registry::PluginEntry]| -> Vec<&str> { v.iter().map(|e| e.name).collect() };
    for list in [&r.boundary, &r.slip, &r.terms] {
        let n = names(list);
        let mut sorted = n.clone();
        sorted.sort_unstable();
        assert_eq!(n, sorted);
    }
    assert_eq!(r.boundary.len(), pipedyn::eigen::boundary_models().len());
    assert_eq!(r.slip.len(), pipedyn::flow::slip_models().count());
    assert_eq!(r.terms.len(), pipedyn::transform::term_models().len());
    let find = |v: &[pipedyn::registry::PluginEntry], name: &str| {
        v.iter()
            .find(|e| e.name == name)
            .cloned()
            .unwrap_or_else(|| panic!("{name} missing"))
    };
    assert!(find(&r.boundary, "clamped").params.is_empty());
    let support = find(&r.terms, "point-support");
    assert_eq!(
        support.params.iter().map(|p| p.name).collect::<Vec<_>>(),
        ["x0"]
    );
    assert!(!find(&r.slip, "homogeneous").description.is_empty());
}
