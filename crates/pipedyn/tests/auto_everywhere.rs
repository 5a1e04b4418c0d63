//! Issue 22: `solver.modes = "auto"` with its default tolerance (1e-6)
//! delivers it on the cases where the default N_W = 10 is far off: tip
//! masses, free-end tension, β = 0.9, Kelvin–Voigt damping, two spans and
//! the paper's pipe.
//!
//! Source of the truth: collocation at 48 points (docs/model.md §15:
//! spectral, every term in its strong form; 32 and 48 points agree to
//! 1e-11 on these roots, crates/collocation/tests/flow.rs), an independent
//! discretization of the same equation. Checked: Γ_l,cr of the first instability, ω at a flutter
//! onset and the lowest orders at Γ_l = 0 and at half the onset, each
//! within 1e-6.

use pipedyn::Case;
use pipedyn::accuracy::{Discretization, auto_probe_gamma, auto_truncation};
use pipedyn::estimate::orders_at;
use pipedyn::stability::first_instability;

fn cantilever(beta: f64, gamma: f64, terms: &str) -> String {
    format!(
        "[dimensionless]\nbeta = {beta}\ngamma = {gamma}\n[boundary.top]\nmodel = \"clamped\"\n\
         [boundary.bottom]\nmodel = \"free\"\n[solver]\nmodes = \"auto\"\ngamma_max = 15\n{terms}"
    )
}

fn configurations() -> Vec<(&'static str, String)> {
    vec![
        (
            "tip mass 0.1",
            cantilever(0.2, 0.0, "[[terms]]\nmodel = \"tip-mass\"\nchi = 0.1\n"),
        ),
        (
            "tip mass 0.5, gravity",
            cantilever(0.2, 10.0, "[[terms]]\nmodel = \"tip-mass\"\nchi = 0.5\n"),
        ),
        (
            "free-end tension",
            cantilever(0.2, 0.0, "[[terms]]\nmodel = \"axial-tension\"\nt_star = 5\n"),
        ),
        ("beta 0.9", cantilever(0.9, 0.0, "")),
        (
            "Kelvin-Voigt",
            cantilever(0.2, 0.0, "[[terms]]\nmodel = \"internal-damping\"\nalpha_star = 0.005\n"),
        ),
        (
            "two spans, point support",
            "[dimensionless]\nbeta = 0.3\ngamma = 0\n[boundary.top]\nmodel = \"simply-supported\"\n\
             [boundary.bottom]\nmodel = \"simply-supported\"\n[solver]\nmodes = \"auto\"\ngamma_max = 12\n\
             [[terms]]\nmodel = \"point-support\"\nx0 = 0.5\n"
                .to_string(),
        ),
    ]
}

fn truth(case: &Case) -> Discretization {
    Discretization::of(
        &case
            .with_overrides(&[
                ("solver.method".into(), "collocation".into()),
                ("solver.points".into(), "48".into()),
            ])
            .unwrap(),
    )
    .unwrap()
}

fn check(name: &str, case: &Case) {
    let pick = auto_truncation(case).unwrap();
    assert!(pick.met, "{name}: auto reached only {:.1e}", pick.estimate);
    let chosen = Discretization::of(&pick.case).unwrap();
    let reference = truth(case);
    let gmax = case.gamma_max();
    let (a, b) = (
        first_instability(&chosen, gmax).unwrap(),
        first_instability(&reference, gmax).unwrap(),
    );
    match (&a, &b) {
        (Some(a), Some(b)) => {
            assert_eq!((a.kind, a.mode), (b.kind, b.mode), "{name}");
            assert!(
                (a.gamma_l - b.gamma_l).abs() < 1e-6,
                "{name} ({}): Γ_l,cr {} against {}",
                chosen.describe(),
                a.gamma_l,
                b.gamma_l
            );
            if a.kind == pipedyn::stability::InstabilityKind::Flutter {
                let d = (a.omega.re - b.omega.re).hypot(a.omega.im - b.omega.im);
                assert!(d < 1e-6, "{name}: ω at onset off by {d:.1e}");
            }
        }
        (None, None) => {}
        _ => panic!("{name}: {a:?} against {b:?}"),
    }
    let k = case.orders();
    for g in [0.0, auto_probe_gamma(case).unwrap()] {
        let (oa, ob) = (
            orders_at(&chosen, g).unwrap(),
            orders_at(&reference, g).unwrap(),
        );
        for i in 0..k {
            let d = (oa[i].omega.re - ob[i].omega.re).hypot(oa[i].omega.im - ob[i].omega.im);
            assert!(
                d < 1e-6,
                "{name} ({}): order {} at Γ_l = {g} off by {d:.1e}",
                chosen.describe(),
                i + 1
            );
        }
    }
}

#[test]
fn auto_meets_its_default_tolerance_where_n_w_10_does_not() {
    use rayon::prelude::*;
    configurations().par_iter().for_each(|(name, text)| {
        let case = Case::from_toml_str(text).unwrap();
        assert_eq!(case.tolerance(), 1e-6, "the default tolerance of auto");
        check(name, &case);
    });
}

#[test]
fn auto_meets_it_on_the_papers_pipe() {
    let case = Case::default_case()
        .with_override("solver.modes", "auto")
        .unwrap();
    check("paper's pipe", &case);
}
