//! Issue 24, "the two discretizations disagree, with exit 0, in four ways":
//! each case either agrees between GITT and collocation (and with an
//! independent value) to 1e-4, or is refused with exit 3 and one line.

use super::*;

/// `critical --json --no-estimate ARGS`, parsed; panics unless exit 0.
fn critical_json(args: &[&str]) -> serde_json::Value {
    let mut all = vec!["critical", "--quiet", "--json", "--no-estimate"];
    all.extend_from_slice(args);
    let r = run(&all);
    assert_eq!(r.code, 0, "{args:?}: {}", r.stderr);
    serde_json::from_str(&r.stdout).expect("one JSON object")
}

/// The case of the issue: elastic top (t = 0.69, r = 0.89), clamped
/// bottom, k* = 175, σ* = 2.4, one phase (ε_g = 0), the paper's pipe.
const ELASTIC_TOP: &str = r#"
[pipe]
ei = 0.003
length = 0.547
mass_per_length = 0.0657
inner_diameter = 0.00925
gravity = 9.81
[fluid]
rho_gas = 1.2
rho_liquid = 1000.0
eps_g = 0.0
slip = "monette-pettigrew"
[boundary.top]
model = "elastic"
t = 0.69
r = 0.89
[boundary.bottom]
model = "clamped"
[[terms]]
model = "elastic-foundation"
k_star = 175
[[terms]]
model = "external-damping"
sigma_star = 2.4
"#;

#[test]
fn an_onset_in_the_highest_resolved_mode_is_refused_by_both_methods() {
    // Issue 24, unresolved modes. Independent value: the continuum limit
    // of the mode thresholds, Γ_n = σ*/(√β_l X_n(0)²) → σ*/(4 √β_l) =
    // 0.843778 (energy balance of the moving inlet end, docs/model.md §12
    // "Unresolved onsets"; X_n(0)² of the elastic–clamped beam by a 60-digit
    // mpmath computation: 3.3170 at n = 10, 3.8918 at n = 40, → 4). No mode
    // reaches it: the onset is always the highest retained mode (GITT
    // 0.9336 at N_W = 10 … 0.8436 at 120), so no resolution converges.
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("elastic_top.toml");
    fs::write(&case, ELASTIC_TOP).unwrap();
    let case = case.to_str().unwrap();
    for method in [
        ["--set", "solver.modes=10"],
        ["--set", "solver.method=\"collocation\""],
    ] {
        let r = run(&["critical", "--quiet", "--case", case, method[0], method[1]]);
        assert_one_error(&r, 3, "the highest of the", &format!("{method:?}"));
    }
    // Each printed Γ_l,cr would have been above the continuum limit.
    let beta_l = {
        let m_l = 1000.0 * std::f64::consts::PI * 0.00925_f64.powi(2) / 4.0;
        m_l / (m_l + 0.0657)
    };
    let limit = 2.4 / (4.0 * f64::sqrt(beta_l));
    assert!((limit - 0.843778).abs() < 1e-6, "{limit}");
}

#[test]
fn spurious_collocation_flutter_in_its_last_resolved_mode_is_refused() {
    // Issue 24, spurious collocation flutter. Independent argument: the
    // case (pinned ends on springs, g = 1e4) is gyroscopic conservative and
    // K(Γ_l) stays positive definite on [0, 30] (no first divergence), so
    // by Kelvin–Tait–Chetaev / Lyapunov no root can grow: GITT finds none
    // at N_W = 10 and 30. Collocation at 64 points resolves two modes
    // (γ = 54196) and its "flutter" was in the second: refused.
    for nw in ["solver.modes=10", "solver.modes=30"] {
        let v = critical_json(&["--set", "pipe.gravity=1e4", "--set", nw]);
        assert!(v["gamma_l_cr"].is_null(), "{nw}: {v}");
        assert!(v["gamma_l_divergence"].is_null(), "{nw}: {v}");
    }
    let r = run(&[
        "critical",
        "--quiet",
        "--set",
        "pipe.gravity=1e4",
        "--set",
        "solver.method=\"collocation\"",
        "--set",
        "solver.points=64",
    ]);
    assert_one_error(&r, 3, "mode 2, the highest of the 2 modes", "64 points");
    let v = critical_json(&[
        "--set",
        "pipe.gravity=1e4",
        "--set",
        "solver.method=\"collocation\"",
    ]);
    assert!(v["gamma_l_cr"].is_null(), "32 points: {v}");
}

#[test]
fn a_rigid_body_mode_that_stays_at_zero_is_neutral_in_both_methods() {
    // Issue 24, rigid-body end pairs. Guided top, free bottom: the
    // translation w = 1 has K w = 0 and C w = 0 at every Γ_l (a double
    // root ω = 0, neutral, docs/model.md §12 "Neutral rigid-body modes"),
    // so neither Γ_l,cr nor the first divergence is 0. Independent value:
    // a third resolution, collocation at 24 points (10.446531, flutter of
    // mode 3; first divergence 11.287840; the same to 1e-6 at 48 … 96
    // points, and GITT N_W = 30 gives 10.446536).
    let ends = [
        "--set",
        "boundary.top.model=\"guided\"",
        "--set",
        "boundary.bottom.model=\"free\"",
    ];
    let with = |extra: &[&str]| {
        let mut a = ends.to_vec();
        a.extend_from_slice(extra);
        critical_json(&a)
    };
    let gitt = with(&["--set", "solver.modes=20"]);
    let colloc = with(&["--set", "solver.method=\"collocation\""]);
    let fine = with(&[
        "--set",
        "solver.method=\"collocation\"",
        "--set",
        "solver.points=24",
    ]);
    for (name, v) in [("gitt 20", &gitt), ("collocation 32", &colloc)] {
        let cr = v["gamma_l_cr"].as_f64().unwrap();
        let div = v["gamma_l_divergence"].as_f64().unwrap();
        assert!((cr - 10.446531).abs() < 1e-4, "{name}: {v}");
        assert!((div - 11.287840).abs() < 1e-4, "{name}: {v}");
        assert_eq!(v["kind"], "flutter", "{name}");
        assert_eq!(v["mode"], 3, "{name}");
    }
    let f = fine["gamma_l_cr"].as_f64().unwrap();
    assert!((f - 10.446531).abs() < 1e-5, "{fine}");
}

#[test]
fn guided_guided_agrees_on_the_kind() {
    // Issue 24, rigid-body end pairs: both sliding ends; the translation is
    // deflated, and what remains is the flow's work at the moving ends
    // (Γ_l √β_l (ẇ(0)² − ẇ(1)²)), which makes a mode grow at any Γ_l > 0:
    // Γ_l,cr = 0 by both methods, the same kind (was: divergence by one).
    let ends = [
        "--set",
        "boundary.top.model=\"guided\"",
        "--set",
        "boundary.bottom.model=\"guided\"",
    ];
    let mut g = ends.to_vec();
    g.extend(["--set", "solver.modes=20"]);
    let mut c = ends.to_vec();
    c.extend(["--set", "solver.method=\"collocation\""]);
    let (gitt, colloc) = (critical_json(&g), critical_json(&c));
    for v in [&gitt, &colloc] {
        assert_eq!(v["gamma_l_cr"].as_f64(), Some(0.0), "{v}");
        assert_eq!(v["kind"], "flutter", "{v}");
        assert_ne!(v["gamma_l_divergence"].as_f64(), Some(0.0), "{v}");
    }
    // Several modes start to grow together at Γ_l = 0+ (modes 2 … 10 at
    // Γ_l = 0.01, each at a rate ∝ Γ_l); which one the onset names is not
    // unique (GITT N_W = 20: mode 2, collocation: mode 3), so only Γ_l,cr
    // and the kind are compared.
}

#[test]
fn a_fine_event_resolution_is_delivered_at_the_divergence() {
    // Issue 24, `events --resolution 1e-12`. Independent value: critical's
    // first divergence, the zero of λ_min(K) by the concavity path (Brent
    // to 1e-12), another function than the events' det K.
    let v = critical_json(&[]);
    let cr = v["gamma_l_divergence"].as_f64().unwrap();
    let r = run(&[
        "events",
        "--quiet",
        "--json",
        "--no-estimate",
        "--resolution",
        "1e-12",
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let e: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    let first = e["events"][0]["gamma_l"].as_f64().unwrap();
    // Before: 1.0e-10 below it (the slot bisection's bias).
    assert!((first - cr).abs() < 1e-11, "{first} vs {cr}");
}
