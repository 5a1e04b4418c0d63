//! The event search misses no pattern change and locates each to 1e-4.
//!
//! Reference: the same search with a coarse step 10× finer (0.005) and a
//! resolution of 1e-8, on all 25 boundary pairs of Table 5 and on the paper's
//! figure cases up to Γ_l = 15. The default search must find the same
//! sequence of changes, each within 1e-4 of the reference. Patterns that
//! last less than the default resolution (2e-5 in Γ_l; one occurs, a DDSS
//! between DSSS and FfSS) are below what the default resolves; they are
//! merged in the reference before comparing.

use pipedyn::eigen::RotationalSpring;
use pipedyn::paper::{FIGURES, paper_model};
use pipedyn::stability::{EventOptions, PatternChange, StabilityAnalyzer};

fn events(r1: f64, r2: f64, eps_g: f64, options: &EventOptions) -> Vec<PatternChange> {
    let top = RotationalSpring::from_factor(r1).unwrap();
    let bottom = RotationalSpring::from_factor(r2).unwrap();
    let model = paper_model(&top, &bottom, 10, eps_g).unwrap();
    StabilityAnalyzer::new(&model)
        .events(15.0, options)
        .unwrap()
}

/// Collapses A→B, B→C closer than `width` into A→C (at the first change).
fn merge_narrow(changes: &[PatternChange], width: f64) -> Vec<PatternChange> {
    let mut out: Vec<PatternChange> = Vec::new();
    for c in changes {
        match out.last_mut() {
            Some(prev) if c.gamma_l - prev.gamma_l < width => {
                prev.to = c.to.clone();
                if prev.to == prev.from {
                    out.pop();
                }
            }
            _ => out.push(c.clone()),
        }
    }
    out
}

fn compare(label: &str, found: &[PatternChange], reference: &[PatternChange]) -> f64 {
    let seq = |v: &[PatternChange]| -> Vec<String> {
        v.iter().map(|c| format!("{}->{}", c.from, c.to)).collect()
    };
    assert_eq!(
        seq(found),
        seq(reference),
        "{label}: different sequences of changes"
    );
    let mut worst = 0.0_f64;
    for (a, b) in found.iter().zip(reference) {
        worst = worst.max((a.gamma_l - b.gamma_l).abs());
        assert!(
            (a.gamma_l - b.gamma_l).abs() < 1e-4,
            "{label}: {}->{} at {} vs reference {}",
            a.from,
            a.to,
            a.gamma_l,
            b.gamma_l
        );
    }
    worst
}

#[test]
fn default_search_matches_a_fine_search() {
    let default = EventOptions::default();
    let fine = EventOptions {
        coarse_step: 0.005,
        resolution: 1e-8,
        ..default
    };
    let mut cases: Vec<(f64, f64, f64)> = Vec::new();
    for r2 in [0.01, 0.3, 0.5, 0.7, 0.99] {
        for r1 in [0.01, 0.3, 0.5, 0.7, 0.99] {
            cases.push((r1, r2, 0.5));
        }
    }
    cases.extend(FIGURES.iter().map(|f| (f.r1, f.r2, f.eps_g)));
    let mut closest = f64::INFINITY;
    let mut worst = 0.0_f64;
    for (r1, r2, eps) in cases {
        let label = format!("r1={r1} r2={r2} eps_g={eps}");
        let reference = merge_narrow(&events(r1, r2, eps, &fine), default.resolution);
        for w in reference.windows(2) {
            closest = closest.min(w[1].gamma_l - w[0].gamma_l);
        }
        worst = worst.max(compare(&label, &events(r1, r2, eps, &default), &reference));
    }
    // The cases include changes closer together than 0.01 (Table 5 has some).
    assert!(closest < 0.01, "closest pair of changes {closest}");
    assert!(worst < 1e-4);
}
