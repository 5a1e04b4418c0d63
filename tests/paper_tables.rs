//! Acceptance: the paper's Tables 1, 2 and 5 (Fu et al. 2025).
//!
//! Each table is checked twice: a tolerance comparison with the paper's
//! values (from `fixtures/`, transcribed and checked against the paper's
//! text), and an insta snapshot of the computed values rounded to the
//! paper's digits, which guards against silent drift. Tolerances (issue #3):
//! Table 1 ±0.005, Table 2 0.05 % relative, Table 5 ±0.015 with "-" meaning
//! no such event for Γ_l ≤ 15.

use pipedyn::paper::{Cell, Table1, Table2, Table5, tolerance};
use std::fmt::Write as _;
use std::sync::OnceLock;

fn table1() -> &'static Table1 {
    static T: OnceLock<Table1> = OnceLock::new();
    T.get_or_init(|| Table1::compute().expect("Table 1 computes"))
}

fn table2() -> &'static Table2 {
    static T: OnceLock<Table2> = OnceLock::new();
    T.get_or_init(|| Table2::compute().expect("Table 2 computes"))
}

fn table5() -> &'static Table5 {
    static T: OnceLock<Table5> = OnceLock::new();
    T.get_or_init(|| Table5::compute().expect("Table 5 computes"))
}

fn rounded(c: &Cell, digits: usize) -> String {
    c.computed
        .map_or_else(|| "-".to_string(), |v| format!("{v:.digits$}"))
}

#[test]
fn table1_within_tolerance() {
    let t = table1();
    assert_eq!(t.rows.len(), 7);
    for r in &t.rows {
        for (eps, c) in t.eps_g.iter().zip(&r.cells) {
            let (computed, paper) = (c.computed.unwrap(), c.paper.unwrap());
            assert!(
                (computed - paper).abs() <= tolerance::TABLE1,
                "Table 1 {} eps_g={eps}: computed {computed:.5}, paper {paper}",
                r.boundary.bc
            );
        }
    }
    assert_eq!(t.failures(), 0);
}

#[test]
fn table1_snapshot() {
    let t = table1();
    let mut s = String::from("bc");
    for e in &t.eps_g {
        let _ = write!(s, " eps_g={e}");
    }
    for r in &t.rows {
        let _ = write!(s, "\n{}", r.boundary.bc);
        for c in &r.cells {
            let _ = write!(s, " {}", rounded(c, 3));
        }
    }
    insta::assert_snapshot!("table1_gamma_cr", s);
}

#[test]
fn table2_within_tolerance() {
    let t = table2();
    assert_eq!(t.n_w, vec![6, 8, 10, 12]);
    assert_eq!(t.rows.len(), 84);
    for r in &t.rows {
        for (n, c) in t.n_w.iter().zip(&r.cells) {
            let (computed, paper) = (c.computed.unwrap(), c.paper.unwrap());
            let rel = (computed - paper) / paper;
            assert!(
                rel.abs() <= tolerance::TABLE2,
                "Table 2 order {} {} eps_g={} N_W={n}: computed {computed:.5}, paper {paper}, {:.4} %",
                r.order,
                r.bc,
                r.eps_g,
                100.0 * rel
            );
        }
    }
    assert_eq!(t.failures(), 0);
}

#[test]
fn table2_snapshot() {
    let t = table2();
    let mut s = String::from("order bc eps_g");
    for n in &t.n_w {
        let _ = write!(s, " N_W={n}");
    }
    for r in &t.rows {
        let _ = write!(s, "\n{} {} {}", r.order, r.bc, r.eps_g);
        for c in &r.cells {
            let _ = write!(s, " {}", rounded(c, 3));
        }
    }
    insta::assert_snapshot!("table2_frequencies", s);
}

#[test]
fn table5_within_tolerance() {
    let t = table5();
    assert_eq!(t.rows.len(), 35);
    let mut compared = 0;
    for r in &t.rows {
        for (r1, c) in t.r1.iter().zip(&r.cells) {
            let what = format!("Table 5 r2={} {} r1={r1}", r.r2, r.event);
            match (c.computed, c.paper) {
                (Some(computed), Some(paper)) => {
                    // Where the paper's text contradicts its table, the text is the reference.
                    let reference = c.paper_text.unwrap_or(paper);
                    assert!(
                        (computed - reference).abs() <= tolerance::TABLE5,
                        "{what}: computed {computed:.5}, paper {reference}"
                    );
                    compared += 1;
                }
                (None, None) => {}
                (Some(computed), None) => {
                    panic!("{what}: paper has no event up to 15, computed {computed:.5}")
                }
                (None, Some(paper)) => panic!("{what}: paper {paper}, no event computed"),
            }
        }
    }
    // 175 entries, of which the paper marks 12 with "-".
    assert_eq!(compared, 163);
    assert_eq!(t.failures(), 0);
}

#[test]
fn table5_snapshot() {
    let t = table5();
    let mut s = String::from("r2 event");
    for a in &t.r1 {
        let _ = write!(s, " r1={a}");
    }
    for r in &t.rows {
        let _ = write!(s, "\n{} {} (as {})", r.r2, r.event, r.compared_with);
        for c in &r.cells {
            let _ = write!(s, " {}", rounded(c, 2));
        }
    }
    insta::assert_snapshot!("table5_events", s);
}
