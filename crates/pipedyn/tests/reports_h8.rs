//! The typed reproduction `pipedyn::paper::reproduce_report` (helper H8),
//! checked against the paper and against the repository's reference value.

use std::sync::atomic::{AtomicUsize, Ordering};

use pipedyn::paper::{EventLabel, FIGURE_COUNT, ReproduceOptions, TableId, reproduce_report};
use pipedyn::run::{Monitor, Tick};

/// Γ_l,cr at r1 = r2 = 0.5, ε_g = 0.5, N_W = 10: 6.488936, the first
/// divergence of the paper's pipe (Fu et al. 2025; the paper's Table 5
/// prints it as V_cr1 = 6.49 and `tests/curve.rs` checks the same value).
const GAMMA_L_CR: f64 = 6.488936;

/// Table 5 (ε_g = 0.5) holds the first divergence at r1 = r2 = 0.5; the map
/// figure's cell at r1 = r2 = 0.5 is the same search. Both give 6.488936,
/// and the report's serde form is the `reproduce --json` object.
#[test]
fn reproduce_report_gives_the_first_divergence_at_r_one_half() {
    let calls = AtomicUsize::new(0);
    let progress = |t: Tick| {
        calls.fetch_add(1, Ordering::Relaxed);
        match t {
            Tick::Start { what, total, .. } => {
                if what == "figures" {
                    assert_eq!(total, FIGURE_COUNT);
                }
            }
            Tick::Done { done, total } => assert!(done <= total),
        }
    };
    let options = ReproduceOptions {
        tables: vec![TableId::Five, TableId::Five],
        figures: true,
    };
    let report = reproduce_report(&options, &Monitor::new(&progress)).expect("reproduction");
    // Tables: one start + one table; figures: one start + FIGURE_COUNT.
    assert_eq!(calls.load(Ordering::Relaxed), 2 + 1 + FIGURE_COUNT);
    assert_eq!(report.requested, vec![TableId::Five]);
    assert!(report.tables.table1.is_none() && report.tables.table2.is_none());

    let t5 = report.tables.table5.as_ref().expect("table 5");
    let col = t5.r1.iter().position(|&r| r == 0.5).expect("r1 = 0.5");
    let row = t5
        .rows
        .iter()
        .find(|r| r.r2 == 0.5 && r.event == EventLabel::Vcr1)
        .expect("V_cr1 at r2 = 0.5");
    let cell = &row.cells[col];
    let g = cell.computed.expect("a first divergence");
    // Table 5's events are located to 2e-5 in Γ_l (the map's search to
    // Brent's precision).
    assert!((g - GAMMA_L_CR).abs() < 2e-5, "table 5: {g}");
    assert_eq!(cell.paper, Some(6.49));
    assert!(cell.within);

    let figures = report.figures.as_ref().expect("figures");
    let map = &figures.map.map;
    let ix = map
        .x
        .values
        .iter()
        .position(|&r| r == 0.5)
        .expect("x = 0.5");
    let iy = map
        .y
        .values
        .iter()
        .position(|&r| r == 0.5)
        .expect("y = 0.5");
    let g = map.get(ix, iy).and_then(|c| c.gamma_l_cr).expect("a cell");
    assert!((g - GAMMA_L_CR).abs() < 1e-6, "map: {g}");
    assert_eq!(figures.frequency.len(), 9);
    assert_eq!(figures.frequency[2].spec.id, "fig07");
    assert_eq!(figures.frequency[2].sweep.gamma.len(), 1501);

    assert_eq!(report.failures, 0);
    assert!(report.within_tolerance);
    let v = serde_json::to_value(&report).expect("json");
    assert!(v["table1"].is_null() && v["table2"].is_null());
    assert_eq!(v["within_tolerance"], serde_json::json!(true));
    assert_eq!(v["failures"], serde_json::json!(0));
    assert_eq!(v["tolerance"]["table1_abs"], serde_json::json!(0.005));
    assert!(v["table5"]["rows"].is_array());
    assert!(v.get("files").is_none() && v.get("figures").is_none());
}
