//! The typed reports of `frequencies`, `modes`, `events` and `sweep`
//! against independent values: the beam's closed forms, the pinned–pinned
//! pipe's divergence and the paper's Table 1.

use std::f64::consts::PI;
use std::sync::Mutex;

use pipedyn::events::{EventsOptions, events};
use pipedyn::frequencies::{FrequenciesOptions, frequencies};
use pipedyn::modes::{ModesOptions, modes};
use pipedyn::paper::EventLabel;
use pipedyn::sweep::{SweepOptions, Tick, sweep};
use pipedyn::{Case, Prepared};

/// A pinned–pinned pipe conveying fluid, without gravity (γ = 0): its
/// free vibration at Γ_l = 0 is the bare beam's, ω_i = (iπ)², and it
/// diverges at Γ_l = π, then 2π (Païdoussis, *Fluid–Structure
/// Interactions* vol. 1, 2nd ed., §3.3: u_cr = π for pinned ends).
const PINNED: &str = r#"
[dimensionless]
beta = 0.2
gamma = 0

[boundary.top]
model = "simply-supported"

[boundary.bottom]
model = "simply-supported"

[solver]
modes = 12
"#;

fn pinned() -> Prepared {
    let case = Case::from_toml_str(PINNED).expect("a valid case");
    Prepared::new(case, "pinned–pinned test case", true).expect("prepared")
}

/// The paper's pipe with both ends r = `r` (0: pinned, 1: clamped).
fn paper_with_ends(r: &str) -> Prepared {
    let case = Case::default_case()
        .with_overrides(&[
            ("boundary.top.r".to_string(), r.to_string()),
            ("boundary.bottom.r".to_string(), r.to_string()),
        ])
        .expect("a valid case");
    Prepared::new(case, "test", true).expect("prepared")
}

#[test]
fn frequencies_of_the_pinned_beam_at_rest_are_i_pi_squared() {
    let r =
        frequencies(&pinned(), &FrequenciesOptions { gamma_l: Some(0.0) }).expect("frequencies");
    assert_eq!(r.pattern, "SSSS");
    assert_eq!(r.reported, 4);
    for (i, o) in r.orders.iter().take(6).enumerate() {
        let exact = ((i + 1) as f64 * PI).powi(2);
        assert_eq!(o.omega.order, i + 1);
        assert!((o.omega.re - exact).abs() < 1e-9 * exact, "{o:?}");
        assert!(o.omega.im.abs() < 1e-9, "{o:?}");
        assert!(o.error_estimate.is_some(), "{o:?}");
    }
    // No units in a dimensionless case.
    assert_eq!(r.u_l_m_per_s, None);
    assert!(r.omega.iter().all(|w| w.re_hz.is_none()));
    assert!(
        r.estimate.is_some() && r.warnings.is_empty(),
        "{:?}",
        r.warnings
    );
    let e = frequencies(
        &pinned(),
        &FrequenciesOptions {
            gamma_l: Some(-1.0),
        },
    )
    .expect_err("Γ_l < 0");
    assert!(e.is_input() && e.message().starts_with("gamma_l = -1 is out of range"));
}

#[test]
fn modes_of_pinned_and_clamped_ends_are_the_closed_forms() {
    // Pinned: μ_i = iπ. Clamped: cos μ cosh μ = 1, μ_1 = 4.730040744862704
    // (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1).
    let r = modes(&paper_with_ends("0"), &ModesOptions::default()).expect("modes");
    for (i, (m, over_pi)) in r.mu.iter().zip(&r.mu_over_pi).enumerate() {
        assert!(
            (over_pi - (i + 1) as f64).abs() < 1e-10,
            "μ_{} = {m}",
            i + 1
        );
        assert!((r.beam_omega[i] - m * m).abs() < 1e-12 * m * m);
        assert!(r.beam_hz[i].is_some(), "the paper's pipe has units");
    }
    assert!(r.estimate.is_some());
    let c = modes(&paper_with_ends("1"), &ModesOptions::default()).expect("modes");
    assert!(
        (c.mu[0] - 4.730_040_744_862_704).abs() < 1e-9,
        "{}",
        c.mu[0]
    );
    assert!(c.error_estimate[0].is_some_and(|e| e < 1e-8));
    let mut quiet = paper_with_ends("1");
    quiet.estimate = false;
    let q = modes(&quiet, &ModesOptions::default()).expect("modes");
    assert!(q.estimate.is_none() && q.error_estimate.iter().all(Option::is_none));
}

#[test]
fn events_of_the_paper_case_start_at_table_1s_critical_velocity() {
    // Table 1 of Fu et al. 2025, r1 = r2 = 0.5, ε_g = 0.5: Γ_l,cr = 6.488936,
    // to the paper's tolerance of ±0.005.
    let ticks = Mutex::new(Vec::new());
    let on_tick = |t: Tick| ticks.lock().unwrap().push(t);
    let r = events(
        &Prepared::paper(),
        &EventsOptions {
            gamma_max: Some(9.0),
            ..EventsOptions::default()
        },
        &pipedyn::run::Monitor::new(&on_tick),
    )
    .expect("events");
    assert!(r.paper_rules);
    let first = &r.events[0];
    assert_eq!(first.label, Some(EventLabel::Vcr1));
    assert_eq!(first.event.change.to.to_string(), "DSSS");
    assert!(
        (first.event.change.gamma_l - 6.488936).abs() < 0.005,
        "{first:?}"
    );
    assert!(first.u_l_m_per_s.is_some() && first.error_estimate.is_some());
    assert!(r.instabilities.iter().any(|g| g.event.order == 1));
    // The cost estimate is announced once, with the coarse samples, then
    // how far the search has got (issue 24 class 2), in samples, rising.
    let ticks = ticks.lock().unwrap();
    match ticks.as_slice() {
        [
            Tick::Start {
                total, per_unit, ..
            },
            rest @ ..,
        ] => {
            assert_eq!(*total, 181);
            assert!(per_unit.is_some());
            assert!(!rest.is_empty());
            let mut last = 0;
            for t in rest {
                let Tick::Done { done, total: 181 } = *t else {
                    panic!("{t:?}")
                };
                assert!(done > last && done <= 181, "{t:?}");
                last = done;
            }
        }
        t => panic!("{t:?}"),
    }
    drop(ticks);
    let e = events(
        &Prepared::paper(),
        &EventsOptions {
            orders: Some(11),
            ..EventsOptions::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .expect_err("more orders than N_W");
    assert_eq!(
        e.message(),
        "orders = 11 is out of range: must be an integer in [1, 10] (solver.modes)"
    );
    let e = events(
        &Prepared::paper(),
        &EventsOptions {
            gamma_max: Some(1e6),
            step: Some(0.5),
            ..EventsOptions::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .expect_err("too many samples");
    assert!(e.is_input() && e.message().starts_with("gamma_max / step = 1000000 / 0.5"));
}

#[test]
fn events_of_the_pinned_pipe_are_pi_and_two_pi() {
    let r = events(
        &pinned(),
        &EventsOptions {
            gamma_max: Some(7.0),
            ..EventsOptions::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .expect("events");
    let g: Vec<f64> = r.events.iter().map(|e| e.event.change.gamma_l).collect();
    assert!((g[0] - PI).abs() < 1e-4, "{g:?}");
    assert!((g[1] - 2.0 * PI).abs() < 1e-4, "{g:?}");
    assert_eq!(r.events[0].label, Some(EventLabel::Vcr1));
}

#[test]
fn sweep_reports_points_arrays_and_events() {
    let ticks = Mutex::new(Vec::new());
    let on_tick = |t: Tick| ticks.lock().unwrap().push(t);
    let r = sweep(
        &pinned(),
        &SweepOptions {
            gamma_l: vec![0.0, 1.0, 2.0, 4.0],
            orders: Some(3),
            events: true,
        },
        &pipedyn::run::Monitor::new(&on_tick),
    )
    .expect("sweep");
    assert_eq!((r.orders, r.failed), (3, 0));
    let p0 = &r.points[0];
    assert_eq!(p0.pattern.as_deref(), Some("SSS"));
    for (i, o) in p0.orders.iter().enumerate() {
        let exact = ((i + 1) as f64 * PI).powi(2);
        assert!((o.omega.re - exact).abs() < 1e-9 * exact, "{o:?}");
        assert_eq!(o.branch, Some(i + 1));
    }
    // Divergence at Γ_l = π lies in the range: the first event.
    assert!((r.events[0].event.change.gamma_l - PI).abs() < 1e-4);
    assert_eq!(r.points[3].pattern.as_deref(), Some("DSS"));
    // The flat form: ω and errors by point then order.
    let a = r.arrays();
    assert_eq!((a.orders, a.omega.len(), a.errors.len()), (3, 12, 12));
    for (i, p) in r.points.iter().enumerate() {
        for (j, o) in p.orders.iter().enumerate() {
            assert_eq!(a.omega[i * 3 + j].re.to_bits(), o.omega.re.to_bits());
            assert_eq!(a.omega[i * 3 + j].im.to_bits(), o.omega.im.to_bits());
            let e = o.error_estimate.map_or(f64::NAN, |e| e.error);
            assert_eq!(a.errors[i * 3 + j].to_bits(), e.to_bits());
        }
    }
    assert!(a.failed.is_empty());
    match ticks.lock().unwrap().as_slice() {
        [
            Tick::Start { total: 4, .. },
            ..,
            Tick::Done { done: 4, total: 4 },
        ] => {}
        t => panic!("{t:?}"),
    }
    let e = sweep(
        &pinned(),
        &SweepOptions {
            gamma_l: Vec::new(),
            ..SweepOptions::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .expect_err("no points");
    assert!(e.message().starts_with("gamma_l has 0 values"), "{e}");
    let e = sweep(
        &pinned(),
        &SweepOptions {
            gamma_l: vec![0.0, -1.0],
            ..SweepOptions::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .expect_err("Γ_l < 0");
    assert!(e.message().starts_with("gamma_l[1] = -1"), "{e}");
}

#[test]
fn sweep_of_the_paper_case_finds_table_1s_critical_velocity() {
    let mut quick = Prepared::paper();
    quick.estimate = false;
    let r = sweep(
        &quick,
        &SweepOptions {
            gamma_l: vec![5.0, 6.0, 7.0],
            orders: None,
            events: true,
        },
        &pipedyn::run::Monitor::NONE,
    )
    .expect("sweep");
    assert_eq!(r.orders, 4);
    assert!(r.estimate.is_none() && r.arrays().errors.is_empty());
    let v = &r.events[0];
    assert_eq!(v.label, Some(EventLabel::Vcr1));
    assert!((v.event.change.gamma_l - 6.488936).abs() < 0.005, "{v:?}");
    assert_eq!(r.points[0].pattern.as_deref(), Some("SSSS"));
    assert_eq!(r.points[2].pattern.as_deref(), Some("DSSS"));
    // The default grid is the figures' 0:15:0.05.
    let d = SweepOptions::default();
    assert_eq!(
        (d.gamma_l.len(), d.gamma_l[300], d.events),
        (301, 15.0, true)
    );
}
