//! The typed report of `pipedyn::compare_slip` (helper H2) on the paper's
//! case, checked against the paper.

use std::sync::atomic::{AtomicUsize, Ordering};

use pipedyn::Prepared;
use pipedyn::compare_slip::{CompareSlipOptions, compare_slip};
use pipedyn::map::Search;
use pipedyn::run::{Monitor, Tick};
use pipedyn::stability::InstabilityKind;

/// Fu et al. 2025, Table 1 (r1 = r2 = 0.5, ε_g = 0.5, N_W = 10): Γ_l,cr =
/// 6.488936, a divergence of the first mode. At ε_g = 0.5 Monette and
/// Pettigrew's K = √(ε_g/(1 − ε_g)) = 1 is the homogeneous model's K, so
/// both models give the paper's state and its Γ_l,cr, by either search.
#[test]
fn compare_slip_reproduces_table_1_at_eps_g_one_half() {
    let mut prepared = Prepared::paper();
    prepared.estimate = false;
    let calls = AtomicUsize::new(0);
    let last = AtomicUsize::new(0);
    let progress = |t: Tick| {
        if let Tick::Done { done, total } = t {
            calls.fetch_add(1, Ordering::Relaxed);
            last.fetch_max(done, Ordering::Relaxed);
            assert!(done <= total);
        }
    };
    let options = CompareSlipOptions {
        eps_g: Some(vec![0.5]),
        gamma_max: Some(7.0),
        ..Default::default()
    };
    let report = compare_slip(&prepared, &options, &Monitor::new(&progress)).unwrap();
    assert_eq!(report.search, Search::FirstInstability);
    assert_eq!(report.eps_g, [0.5]);
    assert_eq!(report.failed, 0);
    assert!(report.estimate.is_none());
    assert_eq!(last.load(Ordering::Relaxed), report.models.len());
    assert_eq!(calls.load(Ordering::Relaxed), report.models.len());
    for name in ["monette-pettigrew", "homogeneous"] {
        let row = report.models.iter().find(|r| r.model == name).unwrap();
        assert_eq!(row.velocity_dependent, Some(false));
        let cell = &row.cells[0];
        let g = cell.gamma_l_cr.unwrap();
        assert!((g - 6.488936).abs() < 1e-6, "{name}: {g}");
        let onset = cell.onset.unwrap();
        assert_eq!(onset.kind, InstabilityKind::Divergence);
        assert_eq!(onset.mode, 1);
        assert_eq!(onset.gamma_l, g);
    }
    // The JSON is the command line's: per model, one array per field.
    let v = serde_json::to_value(&report).unwrap();
    assert_eq!(v["search"], "first_instability");
    let m = &v["models"].as_array().unwrap()[0];
    for key in ["gamma_l_cr", "errors", "error_estimate", "onset", "kind"] {
        assert_eq!(m[key].as_array().map(Vec::len), Some(1), "{key}: {m}");
    }
    assert!(m["onset"][0].get("gamma_l").is_none());

    let only = compare_slip(
        &prepared,
        &CompareSlipOptions {
            divergence_only: true,
            ..options
        },
        &Monitor::NONE,
    )
    .unwrap();
    assert_eq!(only.search, Search::FirstDivergence);
    let row = only
        .models
        .iter()
        .find(|r| r.model == "homogeneous")
        .unwrap();
    let g = row.cells[0].gamma_l_cr.unwrap();
    assert!((g - 6.488936).abs() < 1e-6, "{g}");
    assert!(row.cells[0].onset.is_none());
    let v = serde_json::to_value(&only).unwrap();
    assert_eq!(v["search"], "first_divergence");
    assert!(v["models"][0].get("onset").is_none());
}
