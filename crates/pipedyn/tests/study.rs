//! Parameter studies (`pipedyn::study`) and the Kelvin–Tait–Chetaev
//! shortcut of `stability::first_instability` they rely on:
//!
//! - the parallel study equals the serial per-sample `critical` exactly
//!   (every value bit for bit), whatever the number of threads;
//! - the shortcut equals the full growth scan (`first_instability_by_scan`)
//!   exactly on the paper's case and variants of r1, r2, ε_g and the slip
//!   model, at N_W = 10 and on the estimate's coarser rungs, and a
//!   cantilever (which flutters) and a buckled standing pipe take the full
//!   path;
//! - the summary's quantiles are NumPy's `np.quantile(x, p)` with its
//!   default `method="linear"` (hand-computed values below);
//! - bad samples are input errors naming row and column; a sample that
//!   fails only in combination is "failed", not bad input.
//!
//! Independent source: Γ_l,cr = 6.488936 of Fu et al. 2025, Table 1
//! (r1 = r2 = 0.5, ε_g = 0.5).

use pipedyn::accuracy::Discretization;
use pipedyn::critical::{CriticalOptions, critical};
use pipedyn::stability::{
    InstabilityKind, first_instability, first_instability_by_scan, gyroscopic_family,
};
use pipedyn::study::{
    SampleKind, SampleValue, Samples, StudyAnalysis, StudyOptions, StudyReport, quantile, study,
};
use pipedyn::{Case, Prepared};

const SLIPS: [&str; 4] = ["monette-pettigrew", "homogeneous", "zivi", "smith"];

/// Eight samples over ε_g, r1, r2 and the slip model (the paper's row
/// r1 = r2 = 0.5, ε_g = 0.5 first).
fn samples() -> Samples {
    let rows = (0..8)
        .map(|k| {
            let t = k as f64 / 7.0;
            let (eps, r1, r2) = if k == 0 {
                (0.5, 0.5, 0.5)
            } else {
                (0.1 + 0.8 * t, (0.3 + 0.61 * t) % 1.0, 1.0 - t)
            };
            vec![
                SampleValue::Number(eps),
                SampleValue::Number(r1),
                SampleValue::Number(r2),
                SampleValue::from(SLIPS[k % 4]),
            ]
        })
        .collect();
    let keys = [
        "fluid.eps_g",
        "boundary.top.r",
        "boundary.bottom.r",
        "fluid.slip",
    ];
    Samples::new(keys.iter().map(|k| k.to_string()).collect(), rows).unwrap()
}

fn bits(v: f64) -> u64 {
    // NaN (no value) compares equal to NaN here.
    if v.is_nan() { u64::MAX } else { v.to_bits() }
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| bits(*x) == bits(*y))
}

fn json(r: &StudyReport) -> String {
    serde_json::to_string(r).unwrap()
}

#[test]
fn the_parallel_study_equals_serial_critical_exactly() {
    let base = Prepared::paper();
    let s = samples();
    let report = study(
        &base,
        &s,
        &StudyOptions::default(),
        &pipedyn::run::Monitor::NONE,
    )
    .unwrap();
    assert_eq!(report.kind, vec![SampleKind::Divergence; s.len()]);
    // The paper's Table 1 at r1 = r2 = 0.5, ε_g = 0.5.
    assert!((report.gamma_l_cr[0] - 6.488936).abs() < 5e-7);
    for r in 0..s.len() {
        let variant = s.variant(&base.case, r).unwrap();
        let p = Prepared::new(variant, "row", true).unwrap();
        let c = critical(
            &p,
            &CriticalOptions::default(),
            &pipedyn::run::Monitor::NONE,
        )
        .unwrap();
        let what = format!("row {}: {:?}", r + 1, s.overrides(r));
        assert_eq!(
            bits(report.gamma_l_cr[r]),
            bits(c.gamma_l_cr.unwrap()),
            "{what}"
        );
        assert_eq!(c.kind, Some(InstabilityKind::Divergence), "{what}");
        assert_eq!(report.order[r], c.order.unwrap(), "{what}");
        assert_eq!(report.mode[r], c.mode.unwrap(), "{what}");
        let w = c.omega.unwrap();
        assert_eq!(bits(report.omega_re[r]), bits(w.re), "{what}");
        assert_eq!(bits(report.omega_im[r]), bits(w.im), "{what}");
        let e = c.error_estimate.gamma_l_cr.unwrap().error;
        assert_eq!(bits(report.error_estimate[r]), bits(e), "{what}");
        assert_eq!(
            bits(report.u_l_cr_m_per_s[r]),
            bits(c.u_l_cr_m_per_s.unwrap()),
            "{what}"
        );
        assert_eq!(report.message[r], None);
    }
    // Whatever the number of threads: the same report.
    for threads in [1, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let again = pool.install(|| {
            study(
                &base,
                &s,
                &StudyOptions::default(),
                &pipedyn::run::Monitor::NONE,
            )
            .unwrap()
        });
        assert_eq!(json(&again), json(&report), "{threads} threads");
        assert!(same_bits(&again.gamma_l_cr, &report.gamma_l_cr));
        assert!(same_bits(&again.error_estimate, &report.error_estimate));
    }
}

#[test]
fn the_divergence_analysis_is_critical_s_first_divergence() {
    let base = Prepared::paper();
    let s = samples();
    let options = StudyOptions {
        analysis: StudyAnalysis::Divergence,
        gamma_max: Some(20.0),
        estimate: None,
    };
    let report = study(&base, &s, &options, &pipedyn::run::Monitor::NONE).unwrap();
    assert_eq!(report.gamma_max, 20.0);
    for r in [0, 3, 6] {
        let p = Prepared::new(s.variant(&base.case, r).unwrap(), "row", true).unwrap();
        let c = critical(
            &p,
            &CriticalOptions {
                gamma_max: Some(20.0),
            },
            &pipedyn::run::Monitor::NONE,
        )
        .unwrap();
        assert_eq!(
            bits(report.gamma_l_cr[r]),
            bits(c.gamma_l_divergence.unwrap())
        );
        let e = c.error_estimate.gamma_l_divergence.unwrap().error;
        assert_eq!(bits(report.error_estimate[r]), bits(e));
        assert_eq!((report.order[r], report.mode[r]), (0, 0));
        assert!(report.omega_re[r].is_nan());
    }
}

/// The shortcut and the full scan on one case: identical results.
fn shortcut_is_the_scan(case: &Case, gamma_max: f64) -> Option<pipedyn::stability::Instability> {
    let model = Discretization::of(case).unwrap();
    let fast = first_instability(&model, gamma_max).unwrap();
    let full = first_instability_by_scan(&model, gamma_max).unwrap();
    assert_eq!(fast, full, "{}", case.to_toml_string());
    fast
}

#[test]
fn the_shortcut_equals_the_full_scan_on_the_paper_case_and_variants() {
    let base = Case::default_case();
    let s = samples();
    for r in [0, 1, 2, 3, 5, 7] {
        let variant = s.variant(&base, r).unwrap();
        for modes in ["10", "6"] {
            let c = variant.with_override("solver.modes", modes).unwrap();
            let model = Discretization::of(&c).unwrap();
            assert!(gyroscopic_family(&model, 30.0), "row {}", r + 1);
            let onset = shortcut_is_the_scan(&c, 30.0).unwrap();
            assert_eq!(onset.kind, InstabilityKind::Divergence);
            assert_eq!((onset.order, onset.mode, onset.coupled_with), (1, 1, None));
            // The onset is the first divergence itself.
            let d = model.critical_gamma(30.0).unwrap().unwrap();
            assert!((onset.gamma_l - d).abs() <= 1e-10 * d);
        }
    }
    // Stable up to gamma_max: none, without any scan.
    let c = base.with_override("solver.modes", "8").unwrap();
    assert_eq!(shortcut_is_the_scan(&c, 4.0), None);
}

#[test]
fn non_gyroscopic_cases_take_the_full_path() {
    // A cantilever (free bottom) breaks the symmetry of K: it flutters.
    let cantilever = Case::from_toml_str(
        "[dimensionless]\nbeta = 0.2\ngamma = 0\n\
         [boundary.top]\nmodel = \"clamped\"\n[boundary.bottom]\nmodel = \"free\"\n\
         [solver]\nmodes = 8\n",
    )
    .unwrap();
    let model = Discretization::of(&cantilever).unwrap();
    assert!(!gyroscopic_family(&model, 15.0));
    let onset = shortcut_is_the_scan(&cantilever, 15.0).unwrap();
    assert_eq!(onset.kind, InstabilityKind::Flutter);
    // A standing pipe past Greenhill's load: K(0) is not positive
    // definite, so Kelvin–Tait–Chetaev says nothing; unstable at rest.
    let buckled = Case::from_toml_str(
        "[dimensionless]\nbeta = 0.2\ngamma = -40\n\
         [boundary.top]\nmodel = \"simply-supported\"\n[boundary.bottom]\nmodel = \"simply-supported\"\n\
         [solver]\nmodes = 6\n",
    )
    .unwrap();
    let onset = shortcut_is_the_scan(&buckled, 5.0).unwrap();
    assert_eq!(onset.gamma_l, 0.0);
}

#[test]
fn quantiles_are_numpy_s_linear_quantiles() {
    // np.quantile([3, 1, 4, 1.5, 9, 2.6], [.05, .25, .5, .75, .95]) with
    // method="linear": h = (n − 1) p on the sorted values
    // [1, 1.5, 2.6, 3, 4, 9] gives 1.125, 1.775, 2.8, 3.75, 7.75.
    let sorted = [1.0, 1.5, 2.6, 3.0, 4.0, 9.0];
    for (p, want) in [
        (0.05, 1.125),
        (0.25, 1.775),
        (0.5, 2.8),
        (0.75, 3.75),
        (0.95, 7.75),
    ] {
        assert!((quantile(&sorted, p) - want).abs() < 1e-12, "{p}");
    }
    // A report's summary: the quantiles of its finite Γ_l,cr.
    let s = samples();
    let r = study(
        &Prepared::paper(),
        &s,
        &StudyOptions {
            estimate: Some(false),
            ..Default::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .unwrap();
    let mut g = r.gamma_l_cr.clone();
    g.sort_by(f64::total_cmp);
    let sm = &r.summary;
    assert_eq!(sm.quantile_levels, vec![0.05, 0.25, 0.5, 0.75, 0.95]);
    for (p, q) in sm.quantile_levels.iter().zip(&sm.quantiles) {
        let h = 7.0 * p;
        let (lo, t) = (h.floor() as usize, h - h.floor());
        let want = g[lo] + t * (g[(lo + 1).min(7)] - g[lo]);
        assert!((q - want).abs() <= 1e-12 * want, "{p}: {q} vs {want}");
    }
    assert_eq!((sm.min, sm.max), (g[0], g[7]));
    assert_eq!(sm.counts.divergence, 8);
    assert_eq!(sm.probability.divergence, 1.0);
    assert!(r.error_estimate.iter().all(|e| e.is_nan()));
    assert!(r.estimate.is_none());
}

#[test]
fn bad_samples_are_input_errors_naming_row_and_column() {
    let base = Prepared::paper();
    let run = |csv: &str| {
        Samples::from_csv(csv)
            .map_err(pipedyn::AnalysisError::from)
            .and_then(|s| {
                study(
                    &base,
                    &s,
                    &StudyOptions::default(),
                    &pipedyn::run::Monitor::NONE,
                )
            })
    };
    let err = |csv: &str| {
        let e = run(csv).unwrap_err();
        assert!(e.is_input(), "{e}");
        e.to_string()
    };
    let e = err("fluid.eps_g,boundary.top.r\n0.5,0.5\n1.5,0.3\n");
    assert!(
        e.starts_with("row 2, column `fluid.eps_g`: fluid.eps_g = 1.5 is out of range"),
        "{e}"
    );
    let e = err("boundary.top.r\nabc\n");
    assert!(e.starts_with("row 1, column `boundary.top.r`"), "{e}");
    assert!(
        e.ends_with("boundary.top.r must be a finite number in [0, 1]"),
        "{e}"
    );
    assert!(err("fluid.epsg\n0.5\n").contains("unknown key `fluid.epsg`"));
    assert!(err("").contains("empty"));
    assert!(err("fluid.eps_g\n").contains("no samples"));
    assert!(err("fluid.eps_g,boundary.top.r\n0.5,0.5\n0.3\n").starts_with("row 2: 1 value for 2"));
    assert!(err("fluid.eps_g,boundary.top.r\n0.5,\n").contains("empty"));
    assert!(err("boundary.top.r,boundary.top.lambda\n0.5,3\n").contains("same parameter"));
    assert!(err("fluid.slip\nnone-such\n").contains("unknown slip model"));
    let e = Samples::from_columns(vec![
        ("fluid.eps_g".into(), vec![0.1.into(), 0.2.into()]),
        ("boundary.top.r".into(), vec![0.1.into()]),
    ])
    .unwrap_err();
    assert_eq!(e.column.as_deref(), Some("boundary.top.r"));
    let e = study(
        &base,
        &samples(),
        &StudyOptions {
            gamma_max: Some(-1.0),
            ..Default::default()
        },
        &pipedyn::run::Monitor::NONE,
    )
    .unwrap_err();
    assert!(
        e.to_string().starts_with("gamma_max = -1 is out of range"),
        "{e}"
    );
}

#[test]
fn a_sample_rejected_only_in_combination_fails_alone() {
    // β_l + β_g ≤ 1: 0.6 and 0.6 are each valid, not together.
    let base = Prepared::new(
        Case::from_toml_str(
            "[dimensionless]\nbeta = 0.3\nbeta_g = 0.1\ngamma = 10\ngas_velocity_ratio = 1\n\
             [boundary.top]\nmodel = \"rotational-spring\"\nr = 0.5\n\
             [boundary.bottom]\nmodel = \"rotational-spring\"\nr = 0.5\n[solver]\nmodes = 6\n",
        )
        .unwrap(),
        "test",
        false,
    )
    .unwrap();
    let s =
        Samples::from_csv("dimensionless.beta,dimensionless.beta_g\n0.3,0.1\n0.6,0.6\n0.2,0.2\n")
            .unwrap();
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let progress = |t: pipedyn::run::Tick| {
        if let pipedyn::run::Tick::Done { total, .. } = t {
            assert_eq!(total, 3);
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
    };
    let r = study(
        &base,
        &s,
        &StudyOptions::default(),
        &pipedyn::run::Monitor::new(&progress),
    )
    .unwrap();
    assert_eq!(calls.into_inner(), 3);
    assert_eq!(r.kind[1], SampleKind::Failed);
    assert!(
        r.message[1].as_deref().unwrap().contains("beta"),
        "{:?}",
        r.message[1]
    );
    assert!(r.gamma_l_cr[1].is_nan());
    assert_ne!(r.kind[0], SampleKind::Failed);
    assert_ne!(r.kind[2], SampleKind::Failed);
    assert_eq!(r.summary.counts.failed, 1);
    assert!(
        r.warnings[0].starts_with("1 of 3 samples failed"),
        "{:?}",
        r.warnings
    );
}
