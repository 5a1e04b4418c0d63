//! Issue 22: the error estimate (docs/model.md §17) against the true error
//! on 24 configurations of every end, every term and gravity of both signs.
//!
//! Source of the truth: GITT at N_W = 96 (a converged reference: its own
//! ladder estimate is checked to be below a fifth of the error it
//! measures, so the reference's error cannot spoil the factor-3 test).
//! The estimate of the default run (N_W = 10, ladder 6, 8, 10) must be
//! within a factor 3 of |ω(10) − ω(96)| for each of the lowest two
//! orders, at one Γ_l per configuration.

use pipedyn::Case;
use pipedyn::accuracy::Discretization;
use pipedyn::estimate::{order_errors, orders_at};

/// N_W of the reference.
const REFERENCE: usize = 96;
/// Below this fraction of |ω| the true error is at the level of rounding
/// and quadrature, and only the estimate's smallness is checked.
const CONVERGED_RTOL: f64 = 1e-9;

fn dimensionless(beta: f64, gamma: f64, top: &str, bottom: &str, extra: &str) -> String {
    format!(
        "[dimensionless]\nbeta = {beta}\ngamma = {gamma}\n[boundary.top]\n{top}\n[boundary.bottom]\n{bottom}\n{extra}"
    )
}

const CLAMPED: &str = "model = \"clamped\"";
const FREE: &str = "model = \"free\"";
const PINNED: &str = "model = \"simply-supported\"";
const GUIDED: &str = "model = \"guided\"";

fn term(body: &str) -> String {
    format!("[[terms]]\n{body}\n")
}

/// One configuration: name, case text (empty for the built-in paper
/// case), overrides, Γ_l.
type Configuration = (&'static str, String, Vec<(&'static str, &'static str)>, f64);

fn configurations() -> Vec<Configuration> {
    let d = dimensionless;
    vec![
        ("cantilever", d(0.2, 0.0, CLAMPED, FREE, ""), vec![], 3.0),
        (
            "cantilever beta 0.9",
            d(0.9, 0.0, CLAMPED, FREE, ""),
            vec![],
            6.0,
        ),
        (
            "hanging cantilever gamma 20",
            d(0.3, 20.0, CLAMPED, FREE, ""),
            vec![],
            2.0,
        ),
        (
            "standing cantilever gamma -5",
            d(0.3, -5.0, CLAMPED, FREE, ""),
            vec![],
            1.0,
        ),
        (
            "kelvin-voigt cantilever",
            d(
                0.65,
                0.0,
                CLAMPED,
                FREE,
                &term("model = \"internal-damping\"\nalpha_star = 0.005"),
            ),
            vec![],
            5.0,
        ),
        (
            "viscous damping",
            d(
                0.2,
                10.0,
                CLAMPED,
                FREE,
                &term("model = \"external-damping\"\nsigma_star = 0.1"),
            ),
            vec![],
            3.0,
        ),
        (
            "tip mass 0.1",
            d(
                0.2,
                0.0,
                CLAMPED,
                FREE,
                &term("model = \"tip-mass\"\nchi = 0.1"),
            ),
            vec![],
            2.0,
        ),
        (
            "tip mass 0.5 with gravity",
            d(
                0.2,
                10.0,
                CLAMPED,
                FREE,
                &term("model = \"tip-mass\"\nchi = 0.5"),
            ),
            vec![],
            2.0,
        ),
        (
            "free-end tension",
            d(
                0.2,
                0.0,
                CLAMPED,
                FREE,
                &term("model = \"axial-tension\"\nt_star = 5"),
            ),
            vec![],
            2.0,
        ),
        (
            "foundation with gravity",
            d(
                0.2,
                10.0,
                CLAMPED,
                FREE,
                &term("model = \"elastic-foundation\"\nk_star = 50"),
            ),
            vec![],
            3.0,
        ),
        (
            "follower load",
            d(
                0.0,
                0.0,
                CLAMPED,
                FREE,
                &term("model = \"follower-load\"\np = 10"),
            ),
            vec![],
            1.0,
        ),
        (
            "pinned-pinned",
            d(0.5, 0.0, PINNED, PINNED, ""),
            vec![],
            2.0,
        ),
        (
            "clamped-clamped",
            d(0.3, 0.0, CLAMPED, CLAMPED, ""),
            vec![],
            4.0,
        ),
        (
            "clamped-pinned gravity",
            d(0.3, 15.0, CLAMPED, PINNED, ""),
            vec![],
            3.0,
        ),
        (
            "clamped-guided",
            d(0.3, 0.0, CLAMPED, GUIDED, ""),
            vec![],
            2.0,
        ),
        (
            "elastic bottom end",
            d(
                0.3,
                5.0,
                CLAMPED,
                "model = \"elastic\"\nt = 0.5\nr = 0.2",
                "",
            ),
            vec![],
            2.0,
        ),
        (
            "point spring two spans",
            d(
                0.0,
                0.0,
                PINNED,
                PINNED,
                &term("model = \"point-spring\"\nx0 = 0.5\nk_star = 100"),
            ),
            vec![],
            2.0,
        ),
        (
            "point support two spans",
            d(
                0.3,
                0.0,
                PINNED,
                PINNED,
                &term("model = \"point-support\"\nx0 = 0.4"),
            ),
            vec![],
            3.0,
        ),
        (
            "point mass on a cantilever",
            d(
                0.2,
                5.0,
                CLAMPED,
                FREE,
                &term("model = \"point-mass\"\nx0 = 0.3\nchi = 0.5"),
            ),
            vec![],
            2.0,
        ),
        ("paper's pipe", String::new(), vec![], 4.0),
        (
            "paper's pipe, clamped ends",
            String::new(),
            vec![("boundary.top.r", "1"), ("boundary.bottom.r", "1")],
            4.0,
        ),
        (
            "paper's pipe, soft springs",
            String::new(),
            vec![("boundary.top.r", "0.3"), ("boundary.bottom.r", "0.8")],
            2.0,
        ),
        (
            // Springs damped too (`damp_springs`): the beam-only form at
            // spring ends converges as N_W⁻¹ in GITT and collocation
            // refuses it (docs/model.md §17, "What it does not measure").
            "paper's pipe, Kelvin-Voigt with damped springs",
            format!(
                "{}\n{}",
                pipedyn::FU2025_CASE,
                term("model = \"internal-damping\"\nalpha_star = 0.001\ndamp_springs = true")
            ),
            vec![],
            4.0,
        ),
        (
            "standing pipe with point mass",
            d(
                0.2,
                -3.0,
                CLAMPED,
                FREE,
                &term("model = \"point-mass\"\nx0 = 0.6\nchi = 0.3"),
            ),
            vec![],
            1.0,
        ),
    ]
}

fn build(text: &str, overrides: &[(&str, &str)], n_w: usize) -> Case {
    let base = if text.is_empty() {
        Case::default_case()
    } else {
        Case::from_toml_str(text).unwrap()
    };
    let mut all: Vec<(String, String)> = overrides
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    all.push(("solver.modes".into(), n_w.to_string()));
    all.push(("solver.orders".into(), "2".into()));
    base.with_overrides(&all).unwrap()
}

#[test]
fn the_estimate_is_within_a_factor_three_of_the_true_error_on_24_configurations() {
    let configs = configurations();
    assert!(configs.len() >= 20);
    let mut report = Vec::new();
    let mut bad = Vec::new();
    for (name, text, overrides, gamma_l) in &configs {
        let case = build(text, overrides, 10);
        let model = Discretization::of(&case).unwrap();
        let mut primary = orders_at(&model, *gamma_l).unwrap();
        primary.truncate(2);
        let (_, estimates) = order_errors(&case, *gamma_l, &primary, 2).unwrap();
        let reference_case = build(text, overrides, REFERENCE);
        let reference_model = Discretization::of(&reference_case).unwrap();
        let mut reference = orders_at(&reference_model, *gamma_l).unwrap();
        reference.truncate(2);
        let (_, reference_estimates) =
            order_errors(&reference_case, *gamma_l, &reference, 2).unwrap();
        for k in 0..2 {
            let (p, r) = (primary[k], reference[k]);
            assert_eq!(p.slot, r.slot, "{name} order {}", k + 1);
            let truth = (p.omega.re - r.omega.re).hypot(p.omega.im - r.omega.im);
            let estimate = estimates[k]
                .unwrap_or_else(|| panic!("{name} order {}: no estimate", k + 1))
                .error;
            let own = reference_estimates[k].map_or(f64::INFINITY, |e| e.error);
            report.push(format!(
                "{name} ω{}: true {truth:.2e}, estimate {estimate:.2e}, reference's own {own:.1e}",
                k + 1
            ));
            let scale = r.omega.re.hypot(r.omega.im).max(1.0);
            if truth < CONVERGED_RTOL * scale {
                if estimate > 100.0 * CONVERGED_RTOL * scale {
                    bad.push(format!(
                        "{name} ω{}: estimate {estimate:.2e} for a converged value",
                        k + 1
                    ));
                }
                continue;
            }
            assert!(
                own <= 0.2 * truth,
                "{name} ω{}: the reference is not converged enough ({own:.1e} against {truth:.1e})",
                k + 1
            );
            let ratio = estimate / truth;
            if !(1.0 / 3.0..=3.0).contains(&ratio) {
                bad.push(format!("{name} ω{}: ratio {ratio:.2}", k + 1));
            }
        }
    }
    assert!(bad.is_empty(), "{bad:?}\n{}", report.join("\n"));
}

/// Issue 22: with `solver.modes = "auto"` (default tolerance 1e-6) every
/// configuration above is within 1e-6 of the converged reference on its
/// lowest two orders at its Γ_l. Source of the truth: collocation at 48
/// points (docs/model.md §15), GITT at N_W = 96 where collocation refuses
/// the case. Slow (every configuration runs `auto`, about two minutes on
/// two cores): not part of `cargo xtask test`; run it with
/// `cargo test -p pipedyn --test estimate_validation -- --ignored`.
#[test]
#[ignore = "slow: auto on 24 configurations; run with --ignored"]
fn auto_is_within_1e_6_on_every_configuration() {
    use rayon::prelude::*;
    let bad: Vec<String> = configurations()
        .par_iter()
        .filter_map(|(name, text, overrides, gamma_l)| {
            let mut with_auto = overrides.clone();
            with_auto.push(("solver.modes", "auto"));
            let base = build(text, &[], 10);
            let all: Vec<(String, String)> = with_auto
                .iter()
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .collect();
            let case = base.with_overrides(&all).unwrap();
            let pick = pipedyn::accuracy::auto_truncation(&case).unwrap();
            let chosen = Discretization::of(&pick.case).unwrap();
            let colloc = case.with_overrides(&[
                ("solver.method".into(), "collocation".into()),
                ("solver.points".into(), "48".into()),
            ]);
            let reference = match colloc.ok().and_then(|c| Discretization::of(&c).ok()) {
                Some(r) => r,
                None => Discretization::of(&build(text, overrides, REFERENCE)).unwrap(),
            };
            let (a, b) = (
                orders_at(&chosen, *gamma_l).unwrap(),
                orders_at(&reference, *gamma_l).unwrap(),
            );
            let worst = (0..2)
                .map(|k| (a[k].omega.re - b[k].omega.re).hypot(a[k].omega.im - b[k].omega.im))
                .fold(0.0, f64::max);
            println!(
                "{name}: {} (met {}), error {worst:.1e}",
                pick.case_label(),
                pick.met
            );
            (worst >= 1e-6 || !pick.met)
                .then(|| format!("{name}: {worst:.1e} with {}", pick.case_label()))
        })
        .collect();
    assert!(bad.is_empty(), "{bad:?}");
}
