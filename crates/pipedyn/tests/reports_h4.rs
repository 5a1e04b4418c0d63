//! The typed time response (`pipedyn::response::response`) and mode shapes
//! (`pipedyn::shapes::shapes`) against independent sources: an adaptive
//! Runge–Kutta integration (ode_solvers' DOP853) of the paper's truncated
//! system, Table 1 of the paper (Γ_l,cr = 6.488936 at r1 = r2 = 0.5,
//! ε_g = 0.5), and the closed forms of a pinned–pinned beam without flow.

use std::f64::consts::PI;

use ode_solvers::{DVector, Dop853, System};
use pipedyn::response::{InitialShape, ResponseOptions, VelocityEcho, response};
use pipedyn::shapes::{ShapesOptions, shapes};
use pipedyn::stability::Slot;
use pipedyn::{Case, Prepared};

/// w̄'' + C w̄' + K w̄ = 0 as y' = f(y), y = (w̄, w̄').
struct Truncated {
    n: usize,
    k: Vec<f64>,
    c: Vec<f64>,
}

impl System<f64, DVector<f64>> for Truncated {
    fn system(&self, _t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let n = self.n;
        for i in 0..n {
            dy[i] = y[n + i];
            let mut acc = 0.0;
            for j in 0..n {
                acc += self.k[i * n + j] * y[j] + self.c[i * n + j] * y[n + j];
            }
            dy[n + i] = -acc;
        }
    }
}

/// w(1/2, τ_end) of `case` at Γ_l from w = 0, ∂w/∂τ = sin(πx), integrated.
fn integrated(case: &Case, gamma_l: f64, tau_end: f64) -> f64 {
    let modes = case.beam_modes().unwrap();
    let model = case.model().unwrap();
    let n = model.order();
    let sys = model.system(gamma_l);
    let k = (0..n * n).map(|p| sys.stiffness[(p / n, p % n)]).collect();
    let c = (0..n * n).map(|p| sys.damping[(p / n, p % n)]).collect();
    let v = model.operators().project(&modes, |x| (PI * x).sin());
    let mut y0 = DVector::zeros(2 * n);
    for i in 0..n {
        y0[n + i] = v[i];
    }
    let mut stepper = Dop853::from_param(
        Truncated { n, k, c },
        0.0,
        tau_end,
        tau_end,
        y0,
        1e-13,
        1e-15,
        0.9,
        0.0,
        0.333,
        6.0,
        tau_end,
        0.0,
        10_000_000,
        1000,
        ode_solvers::OutputType::Sparse,
    );
    stepper.integrate().expect("the integrator converges");
    let y = stepper.y_out().last().unwrap();
    (0..n).map(|i| modes.value(i, 0.5) * y[i]).sum()
}

fn paper(modes: &str, estimate: bool) -> Prepared {
    let case = Case::default_case()
        .with_override("solver.modes", modes)
        .unwrap();
    Prepared::new(case, "paper case", estimate).unwrap()
}

/// Source: DOP853 (rtol 1e-13) on the same truncated system, the paper's
/// pipe at its Figure 3 velocity Γ_l = 4 (N_W = 6 to keep it fast).
#[test]
fn the_paper_response_matches_an_integrator() {
    let p = paper("6", false);
    let options = ResponseOptions {
        tau: vec![0.0, 2.5, 5.0],
        ..Default::default()
    };
    let r = response(&p, &options, &pipedyn::run::Monitor::NONE).unwrap();
    assert_eq!((r.gamma_l, r.at), (4.0, 0.5));
    assert_eq!(r.v0, VelocityEcho::Amplitude(1.0));
    assert!(r.initial.is_none() && r.energy.is_none() && r.field.is_none());
    assert!(r.w[0].abs() < 1e-12);
    for (k, tau) in [(1, 2.5), (2, 5.0)] {
        let reference = integrated(&p.case, 4.0, tau);
        assert!(
            (r.w[k] - reference).abs() < 1e-9,
            "w(1/2, {tau}): report {}, integrator {reference}",
            r.w[k]
        );
    }
    // SI values: t = τ · time scale, w·L = w · L.
    let ts = r.time_scale_s.unwrap();
    let l = r.case.length_m.unwrap();
    assert!((r.t_s[2].unwrap() - 5.0 * ts).abs() < 1e-12 * ts);
    assert_eq!(r.w_m[2], Some(r.w[2] * l));
    // The JSON keys of today's command line.
    let v = serde_json::to_value(&r).unwrap();
    for key in [
        "case",
        "gamma_l",
        "u_l_m_per_s",
        "at",
        "v0",
        "tau",
        "t_s",
        "w",
        "w_m",
        "residual",
        "cancellation",
        "error_estimate",
        "estimate",
    ] {
        assert!(v.get(key).is_some(), "{key}");
    }
    assert!(v.get("initial").is_none() && v.get("energy").is_none());
}

/// Source: Table 1 of the paper, Γ_l,cr = 6.488936 (r1 = r2 = 0.5,
/// ε_g = 0.5): at a divergence onset the lowest order's ω reaches 0, and
/// near it ω² is linear in Γ_l, so |ω_1| ≈ 0.0035 there (against 15.87
/// at Γ_l = 4) puts the onset within ~1e-6 of the table.
#[test]
fn the_lowest_paper_shape_stops_at_the_table_1_onset() {
    let p = Prepared::paper();
    let options = ShapesOptions {
        gamma_l: Some(6.488936),
        orders: Some(2),
        points: Some(11),
    };
    let r = shapes(&p, &options, &pipedyn::run::Monitor::NONE).unwrap();
    let first = &r.shapes[0];
    assert!(first.omega.re.abs() < 0.01, "ω_1 = {:?}", first.omega);
    assert_eq!(first.slot, Slot::Stable);
    assert_eq!(r.x.len(), 11);
    // Normalized: real 1 at the maximum, |w| <= 1 on the grid.
    for (re, im) in first.re.iter().zip(&first.im) {
        assert!(re.hypot(*im) <= 1.0 + 1e-12);
    }
    // Estimated, with the ladder named.
    assert!(r.estimate.is_some());
    assert!(first.error_estimate.omega.is_some());
    let v = serde_json::to_value(&r).unwrap();
    assert_eq!(v["shapes"][0]["slot"], "S");
    assert!(v["shapes"][0]["omega"]["re"].is_number());
}

/// A pinned–pinned beam without flow or gravity.
fn pinned() -> Prepared {
    let case = Case::from_toml_str(
        "dimensionless = { beta = 0.2, gamma = 0 }\n\n\
         [boundary.top]\nmodel = \"rotational-spring\"\nr = 0\n\n\
         [boundary.bottom]\nmodel = \"rotational-spring\"\nr = 0\n\n\
         [solver]\nmodes = 8\n",
    )
    .unwrap();
    Prepared::new(case, "pinned", false).unwrap()
}

/// Source: the closed form of the pinned–pinned beam at Γ_l = 0 from
/// ∂w/∂τ = sin(πx): w = sin(πx) sin(π²τ)/π², and E = ¼ (= ½ ∫ sin²(πx) dx)
/// at every τ; no units, so t and w·L are absent.
#[test]
fn the_pinned_response_is_the_closed_form() {
    let p = pinned();
    let options = ResponseOptions {
        gamma_l: Some(0.0),
        tau: vec![0.0, 0.3, 1.0],
        energy: true,
        field: true,
        frames: true,
        points: Some(5),
        ..Default::default()
    };
    let r = response(&p, &options, &pipedyn::run::Monitor::NONE).unwrap();
    for (tau, w) in r.tau.iter().zip(&r.w) {
        let exact = (PI * PI * tau).sin() / (PI * PI);
        assert!((w - exact).abs() < 1e-10, "w(1/2, {tau}) = {w} vs {exact}");
    }
    assert!(r.t_s.iter().all(Option::is_none) && r.w_m.iter().all(Option::is_none));
    for e in r.energy.as_ref().unwrap() {
        assert!((e.total - 0.25).abs() < 1e-12, "E = {}", e.total);
    }
    let field = r.field.as_ref().unwrap();
    assert_eq!(field.x, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    assert_eq!(field.profiles.len(), 3);
    assert!((field.profiles[1].w[2] - r.w[1]).abs() < 1e-15);
    assert_eq!(r.frames.as_ref().unwrap().profiles, field.profiles);
    // Another initial condition reports itself.
    let options = ResponseOptions {
        gamma_l: Some(0.0),
        tau: vec![0.0],
        w0: InitialShape::parse("w0", "mode:1").unwrap(),
        v0: InitialShape::Zero,
        ..Default::default()
    };
    let r = response(&p, &options, &pipedyn::run::Monitor::NONE).unwrap();
    let initial = r.initial.as_ref().unwrap();
    assert_eq!(
        (initial.w0.as_str(), initial.v0.as_str()),
        ("mode:1", "zero")
    );
    assert_eq!(r.v0, VelocityEcho::Text("zero".into()));
    // X̃_1 = √2 sin(πx): w(1/2, 0) = √2.
    assert!((r.w[0] - 2f64.sqrt()).abs() < 1e-12);
}

/// Source: the pinned–pinned beam at Γ_l = 0 has ω_k = (kπ)² and the
/// shapes sin(kπx) (real, largest at x = 1/2 for k = 1).
#[test]
fn the_pinned_shapes_are_sines() {
    let r = shapes(
        &pinned(),
        &ShapesOptions {
            gamma_l: Some(0.0),
            orders: Some(2),
            points: Some(21),
        },
        &pipedyn::run::Monitor::NONE,
    )
    .unwrap();
    for (k, s) in r.shapes.iter().enumerate() {
        let kp = (k + 1) as f64 * PI;
        assert!(
            (s.omega.re - kp * kp).abs() < 1e-8 * kp * kp,
            "ω = {:?}",
            s.omega
        );
        assert!(!s.is_complex());
        for (x, re) in r.x.iter().zip(&s.re) {
            assert!((re.abs() - (kp * x).sin().abs()).abs() < 1e-9, "{x}: {re}");
        }
    }
    assert!((r.shapes[0].x_max - 0.5).abs() < 1e-6);
    assert!(r.shapes[0].hz.is_none() && r.u_l_m_per_s.is_none());
}
