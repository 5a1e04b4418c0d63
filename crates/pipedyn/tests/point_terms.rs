//! Point terms (`point-spring`, `point-mass`, `point-support`) and the
//! Kelvin–Voigt damping of the beam alone (`internal-damping`), through case
//! files (docs/model.md §13). Each test names its source.
//!
//! A point term makes w''' jump at x0; the smooth eigenfunctions converge
//! to it slowly. Measured here (errors against the closed forms, two spans
//! of a pinned–pinned pipe, x0 = 1/2):
//!
//! | N_W | Γ_cr, point spring k* = 100 | 2nd divergence, point support | ω₁, point mass χ = 1 |
//! |---|---|---|---|
//! | 10 | 5.8e-4 | 5.1e-4 | 2.1e-4 |
//! | 20 | 7.3e-5 | 6.2e-5 | 2.6e-5 |
//! | 40 | 9.1e-6 | 7.7e-6 | 3.3e-6 |
//! | 80 | 1.1e-6 | 9.6e-7 | 4.1e-7 |
//!
//! a ratio of 8 per doubling: the error falls like N_W⁻³, from above
//! (Rayleigh–Ritz). The tolerances asserted are what that allows at the
//! stated N_W.

use faer::Side;
use pipedyn::Case;
use pipedyn::numeric::brent;
use pipedyn::stability::{ComplexFrequency, QepSolver, critical_gamma, orders};
use pipedyn::transform::TruncatedModel;
use std::f64::consts::PI;

/// A pinned–pinned pipe, one phase (β = 0), γ = 0, N_W modes, with extra
/// `[[terms]]` TOML.
fn pinned(n_w: usize, terms: &str) -> Case {
    Case::from_toml_str(&format!(
        "dimensionless = {{ beta = 0.0, gamma = 0.0 }}\n\n\
         [boundary.top]\nmodel = \"simply-supported\"\n\n\
         [boundary.bottom]\nmodel = \"simply-supported\"\n\n\
         [solver]\nmodes = {n_w}\n{terms}"
    ))
    .unwrap()
}

fn spring(k_star: f64) -> String {
    format!("\n[[terms]]\nmodel = \"point-spring\"\nx0 = 0.5\nk_star = {k_star}\n")
}

const SUPPORT: &str = "\n[[terms]]\nmodel = \"point-support\"\nx0 = 0.5\n";

/// Source: the closed form, derived here. Static buckling of
/// w'''' + Γ² w'' + k* δ(x − ½) w = 0, pinned at both ends. The
/// antisymmetric mode does not move the spring: Γ = 2π. The symmetric one
/// is w = c₂ x + c₃ sin Γx on [0, ½] (w = w'' = 0 at 0), with w'(½) = 0 and
/// the jump w'''(½⁺) − w'''(½⁻) = −2 w'''(½⁻) = −k* w(½):
/// 2Γ³ cos(Γ/2) + k* (sin(Γ/2) − (Γ/2) cos(Γ/2)) = 0. At Γ = 2π it gives
/// k* = 16π², above which the first divergence stays at 2π.
fn spring_divergence(k_star: f64) -> f64 {
    let f = |g: f64| {
        let h = 0.5 * g;
        2.0 * g.powi(3) * h.cos() + k_star * (h.sin() - h * h.cos())
    };
    let (a, b) = (PI + 1e-9, 2.0 * PI);
    brent(f, a, b, f(a), f(b), 1e-14).unwrap()
}

/// Source: each span of the two-span beam, pinned at the support, buckles
/// like a pinned–pinned column of length ½ (antisymmetric, Γ = 2π) or, by
/// symmetry (w'(½) = 0), a pinned–clamped one: tan(Γ/2) = Γ/2, Γ/2 =
/// 4.493409457909064 (Timoshenko & Gere, *Theory of Elastic Stability*,
/// §2.4), Γ = 8.98682.
fn pinned_clamped_half_span() -> f64 {
    let f = |x: f64| x.tan() - x;
    let (a, b) = (PI + 0.1, 1.5 * PI - 1e-6);
    2.0 * brent(f, a, b, f(a), f(b), 1e-15).unwrap()
}

/// The k-th smallest eigenvalue of the symmetric K(Γ).
fn stiffness_eigenvalue(model: &TruncatedModel, gamma_l: f64, k: usize) -> f64 {
    let mut kk = faer::Mat::zeros(model.order(), model.order());
    model.stiffness_into(gamma_l, &mut kk);
    let mut ev = pipedyn::numeric::faer_call(|| kk.self_adjoint_eigenvalues(Side::Lower)).unwrap();
    ev.sort_by(f64::total_cmp);
    ev[k]
}

#[test]
fn two_span_point_spring_divergence_converges_to_the_closed_form() {
    let exact = spring_divergence(100.0);
    // The figure (issue 22) is this closed form's root.
    assert!((exact - 5.412582).abs() < 1e-6, "{exact}");
    let mut errors = Vec::new();
    for n_w in [10, 20, 40, 80] {
        let m = pinned(n_w, &spring(100.0)).model().unwrap();
        assert!(m.structure().gyroscopic(), "a point spring is conservative");
        let g = critical_gamma(&m, 10.0).unwrap().unwrap();
        errors.push(g - exact);
    }
    // From above, like N_W⁻³ (measured 5.8e-4, 7.3e-5, 9.1e-6, 1.1e-6).
    assert!(errors.iter().all(|&e| e > 0.0), "{errors:?}");
    for w in errors.windows(2) {
        assert!(w[0] / w[1] > 6.0, "{errors:?}");
    }
    assert!(errors[2] < 2e-5, "N_W = 40: {errors:?}");
    // At and above k* = 16π² the antisymmetric mode, which does not move
    // the spring, diverges first, at 2π (sines of even order represent it
    // exactly).
    for k in [16.0 * PI * PI, 200.0, 1e4] {
        let m = pinned(40, &spring(k)).model().unwrap();
        let g = critical_gamma(&m, 10.0).unwrap().unwrap();
        assert!((g - 2.0 * PI).abs() < 1e-6, "k* = {k}: {g}");
    }
    assert!((spring_divergence(16.0 * PI * PI) - 2.0 * PI).abs() < 1e-9);
}

#[test]
fn two_span_point_support_diverges_at_two_pi_then_as_a_pinned_clamped_span() {
    let second = pinned_clamped_half_span();
    assert!((second - 8.98682).abs() < 1e-5, "{second}");
    let mut errors = Vec::new();
    for n_w in [10, 20, 40, 80] {
        let m = pinned(n_w, SUPPORT).model().unwrap();
        // One coordinate fewer, still gyroscopic and conservative.
        assert_eq!(m.order(), n_w - 1);
        assert!(m.structure().gyroscopic());
        let z = m.coordinates().expect("a constrained basis");
        assert_eq!((z.nrows(), z.ncols()), (n_w, n_w - 1));
        let first = critical_gamma(&m, 10.0).unwrap().unwrap();
        assert!((first - 2.0 * PI).abs() < 1e-9, "N_W = {n_w}: {first}");
        // The second divergence: λ₂(K) crosses zero.
        let f = |g: f64| stiffness_eigenvalue(&m, g, 1);
        let (a, b) = (7.0, 10.0);
        let g2 = brent(f, a, b, f(a), f(b), 1e-12).unwrap();
        errors.push(g2 - second);
    }
    // Measured 5.1e-4, 6.2e-5, 7.7e-6, 9.6e-7: N_W⁻³ from above.
    assert!(errors.iter().all(|&e| e > 0.0), "{errors:?}");
    for w in errors.windows(2) {
        assert!(w[0] / w[1] > 6.0, "{errors:?}");
    }
    assert!(errors[2] < 2e-5, "N_W = 40: {errors:?}");
    // A very stiff spring tends to the support.
    let stiff = pinned(40, &spring(1e7)).model().unwrap();
    let f = |g: f64| stiffness_eigenvalue(&stiff, g, 1);
    let g2 = brent(f, 7.0, 10.0, f(7.0), f(10.0), 1e-12).unwrap();
    assert!((g2 - second).abs() < 2e-4, "{g2}");
}

/// The lowest frequency of the first order at Γ_l.
fn first_frequency(m: &TruncatedModel, gamma_l: f64) -> ComplexFrequency {
    let w = QepSolver::new(m.order())
        .frequencies(&m.system(gamma_l))
        .unwrap();
    orders(&w)[0].omega
}

/// Source: the classical frequency equation of a pinned–pinned beam with
/// a mass at mid-span, derived here (e.g. Blevins, *Formulas for Natural
/// Frequency and Mode Shape*, Table 8-8): on [0, ½] the symmetric mode is
/// w = a sin βx + b sinh βx with w'(½) = 0 and the jump
/// −2 w'''(½⁻) = χ β⁴ w(½), so 4 + χβ (tanh(β/2) − tan(β/2)) = 0 and
/// ω = β² (χ = m/((Σ M_k + m) L)).
#[test]
fn point_mass_at_mid_span_has_the_classical_frequency() {
    let chi: f64 = 1.0;
    let f = |b: f64| 4.0 + chi * b * ((0.5 * b).tanh() - (0.5 * b).tan());
    let (a, b) = (0.5, PI - 1e-9);
    let beta = brent(f, a, b, f(a), f(b), 1e-15).unwrap();
    let exact = beta * beta;
    assert!((exact - 5.6795979).abs() < 1e-6, "{exact}");
    let mass = "\n[[terms]]\nmodel = \"point-mass\"\nx0 = 0.5\nchi = 1.0\n";
    let mut errors = Vec::new();
    for n_w in [10, 20, 40, 80] {
        let m = pinned(n_w, mass).model().unwrap();
        assert!(!m.structure().identity_mass);
        let w = first_frequency(&m, 0.0);
        assert!(w.im.abs() < 1e-10, "{w:?}");
        errors.push(w.re - exact);
    }
    // Measured 2.1e-4, 2.6e-5, 3.3e-6, 4.1e-7: N_W⁻³ from above.
    assert!(errors.iter().all(|&e| e > 0.0), "{errors:?}");
    for w in errors.windows(2) {
        assert!(w[0] / w[1] > 6.0, "{errors:?}");
    }
    assert!(errors[2] < 1e-5, "N_W = 40: {errors:?}");
}

/// A cantilever (clamped top, free bottom), β = 0.2, gravity γ, with
/// `terms`.
fn cantilever(gamma: f64, terms: &str) -> Case {
    Case::from_toml_str(&format!(
        "dimensionless = {{ beta = 0.2, gamma = {gamma} }}\n\n\
         [boundary.top]\nmodel = \"clamped\"\n\n[boundary.bottom]\nmodel = \"free\"\n\n\
         [solver]\nmodes = 16\n{terms}"
    ))
    .unwrap()
}

/// Source: limits. A point mass at x0 → 1 is the tip mass (its inertia
/// X̃(x0) X̃(x0)ᵀ → e eᵀ, the tension of its weight over [0, x0] → [0, 1]),
/// for a hanging (γ > 0) and a standing (γ < 0) pipe with flow; at x0 → 0
/// (the clamped support) it has no effect at all.
#[test]
fn point_mass_tends_to_the_tip_mass_and_to_nothing_at_the_support() {
    for gamma in [10.0, -3.0] {
        let tip = cantilever(gamma, "\n[[terms]]\nmodel = \"tip-mass\"\nchi = 0.5\n")
            .model()
            .unwrap();
        let near_tip = cantilever(
            gamma,
            "\n[[terms]]\nmodel = \"point-mass\"\nx0 = 0.999999999\nchi = 0.5\n",
        )
        .model()
        .unwrap();
        let bare = cantilever(gamma, "").model().unwrap();
        let near_top = cantilever(
            gamma,
            "\n[[terms]]\nmodel = \"point-mass\"\nx0 = 1e-9\nchi = 0.5\n",
        )
        .model()
        .unwrap();
        for gamma_l in [0.0, 3.0] {
            let all = |m: &TruncatedModel| {
                QepSolver::new(m.order())
                    .frequencies(&m.system(gamma_l))
                    .unwrap()
            };
            for (a, b) in [(all(&tip), all(&near_tip)), (all(&bare), all(&near_top))] {
                for (p, q) in a.iter().zip(&b).take(8) {
                    let scale = p.re.hypot(p.im).max(1.0);
                    assert!(
                        (p.re - q.re).abs() < 1e-6 * scale && (p.im - q.im).abs() < 1e-6 * scale,
                        "γ = {gamma}, Γ_l = {gamma_l}: {p:?} against {q:?}"
                    );
                }
            }
        }
    }
}

/// The default case (the paper's spring-restrained hanging pipe,
/// crates/pipedyn/fixtures/fu2025.toml) with Kelvin–Voigt damping α*.
fn default_with_damping(alpha_star: f64, damp_springs: Option<bool>) -> TruncatedModel {
    let springs = damp_springs.map_or(String::new(), |b| format!("damp_springs = {b}\n"));
    Case::from_toml_str(&format!(
        "{}\n[[terms]]\nmodel = \"internal-damping\"\nalpha_star = {alpha_star}\n{springs}",
        pipedyn::FU2025_CASE
    ))
    .unwrap()
    .model()
    .unwrap()
}

/// Source: issue 22's independent check of the default case at Γ_l = 4:
/// Im ω₁ = 0.1047 with the end springs damped (α* diag(μ⁴)) and 0.0676
/// with the beam alone damped (Païdoussis's C = α* ∫ X̃_i'' X̃_j''), both
/// for α* = 0.001 (computed here: 0.104744 and 0.067605; α* = 0.005 and
/// 0.01 give 0.524 and 1.047 with the springs damped, so the α* is
/// 0.001). The default case itself has no damping.
#[test]
fn kelvin_voigt_damps_the_beam_only_by_default_on_the_default_case() {
    let springs = first_frequency(&default_with_damping(1e-3, Some(true)), 4.0);
    let beam = first_frequency(&default_with_damping(1e-3, Some(false)), 4.0);
    let default = first_frequency(&default_with_damping(1e-3, None), 4.0);
    assert!((springs.im - 0.1047).abs() < 1e-4, "{springs:?}");
    assert!((beam.im - 0.0676).abs() < 1e-4, "{beam:?}");
    assert_eq!(default, beam, "beam-only is the default");
    // The real parts barely move (15.8676 and 15.8678).
    assert!((springs.re - beam.re).abs() < 1e-3);
    // The default case has no internal damping: gyroscopic, Im ω₁ = 0.
    let plain = Case::default_case().model().unwrap();
    assert!(plain.terms().iter().all(|t| t.name() != "internal-damping"));
    assert!(plain.structure().gyroscopic());
}

/// Source: ∫ X̃_i X̃_j'''' = ∫ X̃_i'' X̃_j'' + [X̃_i X̃_j''' − X̃_i' X̃_j'']₀¹
/// (integration by parts), and the boundary terms vanish at clamped,
/// pinned, free and guided ends: there the beam-only damping and the
/// damping of the whole (spring-less) structure are one (docs/model.md §13).
/// Checked on every root of a cantilever and a pinned–pinned pipe with
/// flow, to 1e-10 relative.
#[test]
fn both_kelvin_voigt_forms_coincide_without_end_springs() {
    let ends = [
        ("clamped", "free", 3.0),
        ("simply-supported", "simply-supported", 2.0),
        ("clamped", "guided", 2.0),
    ];
    for (top, bottom, gamma_l) in ends {
        let case = |springs: bool| {
            Case::from_toml_str(&format!(
                "dimensionless = {{ beta = 0.3, gamma = 5.0 }}\n\n\
                 [boundary.top]\nmodel = \"{top}\"\n\n[boundary.bottom]\nmodel = \"{bottom}\"\n\n\
                 [solver]\nmodes = 16\n\n\
                 [[terms]]\nmodel = \"internal-damping\"\nalpha_star = 0.002\ndamp_springs = {springs}\n"
            ))
            .unwrap()
            .model()
            .unwrap()
        };
        let (a, b) = (case(false), case(true));
        let wa = QepSolver::new(16).frequencies(&a.system(gamma_l)).unwrap();
        let wb = QepSolver::new(16).frequencies(&b.system(gamma_l)).unwrap();
        assert_eq!(wa.len(), wb.len());
        for (p, q) in wa.iter().zip(&wb) {
            let scale = p.re.hypot(p.im).max(1.0);
            assert!(
                (p.re - q.re).abs() <= 1e-10 * scale && (p.im - q.im).abs() <= 1e-10 * scale,
                "{top}–{bottom}: {p:?} against {q:?}"
            );
        }
    }
}

/// Bad input: the case path names the key `terms[i].<key>` and its range
/// (crates/pipedyn/src/case/terms.rs keys a term builder's errors).
#[test]
fn bad_point_term_input_is_a_keyed_error() {
    let err = |terms: &str| {
        Case::from_toml_str(&format!(
            "dimensionless = {{ beta = 0.0, gamma = 0.0 }}\n\n\
             [boundary.top]\nmodel = \"simply-supported\"\n\n\
             [boundary.bottom]\nmodel = \"simply-supported\"\n\n\
             [solver]\nmodes = 6\n{terms}"
        ))
        .and_then(|c| c.model().map(|_| ()))
        .unwrap_err()
        .to_string()
    };
    for x0 in ["0.0", "1.0", "nan", "-0.5", "inf"] {
        for model in ["point-spring", "point-mass", "point-support"] {
            let extra = match model {
                "point-spring" => "k_star = 1.0\n",
                "point-mass" => "chi = 1.0\n",
                _ => "",
            };
            let e = err(&format!(
                "[[terms]]\nmodel = \"{model}\"\nx0 = {x0}\n{extra}"
            ));
            assert!(
                e.starts_with("terms[0].x0 = ") && e.contains("in (0, 1)"),
                "{model} x0 = {x0}: {e}"
            );
        }
    }
    let e = err("[[terms]]\nmodel = \"point-spring\"\nk_star = 1.0\n");
    assert!(e.contains("terms[0].x0"), "{e}");
    let e = err("[[terms]]\nmodel = \"point-spring\"\nx0 = 0.5\n");
    assert!(
        e.starts_with("terms[0]") && e.contains("exactly one of `stiffness` or `k_star`"),
        "{e}"
    );
    let e = err("[[terms]]\nmodel = \"point-spring\"\nx0 = 0.5\nk_star = 1.0\nstiffness = 2.0\n");
    assert!(e.contains("exactly one of"), "{e}");
    let e = err("[[terms]]\nmodel = \"point-spring\"\nx0 = 0.5\nk_star = -1.0\n");
    assert!(
        e.starts_with("terms[0].k_star = -1.0 is out of range"),
        "{e}"
    );
    // A dimensionless case has no EI or L for the SI key.
    let e = err("[[terms]]\nmodel = \"point-spring\"\nx0 = 0.5\nstiffness = 2.0\n");
    assert!(e.contains("needs the pipe"), "{e}");
    let e = err("[[terms]]\nmodel = \"point-mass\"\nx0 = 0.5\nchi = 1.0\nmass = 2.0\n");
    assert!(e.contains("exactly one of `mass` or `chi`"), "{e}");
    let e = err("[[terms]]\nmodel = \"point-support\"\nx0 = 0.5\nk_star = 1.0\n");
    assert!(e.starts_with("terms[0].k_star"), "{e}");
    // Two supports at one point, and more supports than modes allow.
    let e = err(&format!("{SUPPORT}{SUPPORT}"));
    assert!(
        e.starts_with("terms[0].x0") && e.contains("not independent"),
        "{e}"
    );
    let many: String = (1..=6)
        .map(|k| {
            format!(
                "[[terms]]\nmodel = \"point-support\"\nx0 = {}\n",
                k as f64 / 7.0
            )
        })
        .collect();
    let e = err(&many);
    assert!(e.contains("raise solver.modes"), "{e}");
}

/// The SI keys: k* = k L³/EI and χ = m/((Σ M_k + m) L) on the default
/// case's pipe (crates/pipedyn/fixtures/fu2025.toml).
#[test]
fn si_keys_convert_with_the_pipe_data() {
    let with = |t: &str| {
        Case::from_toml_str(&format!("{}\n{t}", pipedyn::FU2025_CASE))
            .unwrap()
            .model()
            .unwrap()
    };
    let (ei, l) = (0.003_f64, 0.547_f64);
    let k = 10.0;
    let a = with(&format!(
        "[[terms]]\nmodel = \"point-spring\"\nx0 = 0.3\nstiffness = {k}\n"
    ));
    let b = with(&format!(
        "[[terms]]\nmodel = \"point-spring\"\nx0 = 0.3\nk_star = {}\n",
        k * l.powi(3) / ei
    ));
    assert_eq!(first_frequency(&a, 2.0), first_frequency(&b, 2.0));
    let case = Case::default_case();
    let state = case.state();
    let total =
        state.liquid_mass_per_length().unwrap() + state.gas_mass_per_length().unwrap() + 0.0657;
    let a = with("[[terms]]\nmodel = \"point-mass\"\nx0 = 0.3\nmass = 0.01\n");
    let b = with(&format!(
        "[[terms]]\nmodel = \"point-mass\"\nx0 = 0.3\nchi = {}\n",
        0.01 / (total * l)
    ));
    let (p, q) = (first_frequency(&a, 2.0), first_frequency(&b, 2.0));
    assert!(
        (p.re - q.re).abs() < 1e-12 * p.re && (p.im - q.im).abs() < 1e-12,
        "{p:?} {q:?}"
    );
}

/// Issue 22's two-span criteria through the registered `point-spring` and
/// `point-support` terms and the case layer (`solver.method =
/// "collocation"`), to 1e-6. Source: the closed forms of the two-span
/// pinned beam under compression (Γ_l² plays P L²/EI), as in
/// crates/collocation/tests/ends_and_points.rs: 5.412581836 for k* = 100,
/// 2π for k* ≥ 16π², the second divergence 8.985376829 at k* = 1e5, and
/// with a rigid support 2π and 2 × 4.493409457909064 (twice clamped–pinned).
#[test]
fn two_spans_through_the_case_layer_meet_the_closed_forms_to_1e_6() {
    let divergences = |term: &str| {
        let case = Case::from_toml_str(&format!(
            "[dimensionless]\nbeta = 0\ngamma = 0\n[boundary.top]\nmodel = \"simply-supported\"\n\
             [boundary.bottom]\nmodel = \"simply-supported\"\n[solver]\nmethod = \"collocation\"\n\
             [[terms]]\n{term}\n"
        ))
        .unwrap();
        pipedyn::collocation::divergences(&case.collocation_model().unwrap(), 10.0).unwrap()
    };
    let two_pi = 2.0 * std::f64::consts::PI;
    let close = |got: f64, want: f64, what: &str| {
        assert!((got - want).abs() < 1e-6, "{what}: {got} against {want}");
    };
    let spring = |k: f64| divergences(&format!("model = \"point-spring\"\nx0 = 0.5\nk_star = {k}"));
    close(spring(100.0)[0], 5.412581836, "k* = 100");
    close(
        spring(16.0 * std::f64::consts::PI.powi(2) * 1.01)[0],
        two_pi,
        "k* = 16π²·1.01",
    );
    let stiff = spring(1e5);
    close(stiff[0], two_pi, "k* = 1e5, first");
    close(stiff[1], 8.985376829, "k* = 1e5, second");
    let rigid = divergences("model = \"point-support\"\nx0 = 0.5");
    close(rigid[0], two_pi, "support, first");
    close(rigid[1], 2.0 * 4.493_409_457_909_064, "support, second");
}
