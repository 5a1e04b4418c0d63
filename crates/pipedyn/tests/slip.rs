//! Slip models through the case file and the stability pipeline: the flow
//! given as rates, drift-flux against homogeneous, and velocity-dependent
//! slip against an independent fixed point.

use std::sync::Arc;

use pipedyn::flow::{FlowConditions, FlowError, FlowSpec, Fluid, SlipModel, TwoPhaseState};
use pipedyn::stability::critical_gamma;
use pipedyn::transform::GittOperators;
use pipedyn::{Case, CaseError, FU2025_CASE};

fn with(overrides: &[(&str, &str)]) -> Result<Case, CaseError> {
    let o: Vec<(String, String)> = overrides
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    Case::from_toml_str_with_overrides(FU2025_CASE, &o)
}

fn critical(case: &Case) -> f64 {
    let model = case.model().unwrap();
    critical_gamma(&model, case.gamma_max()).unwrap().unwrap()
}

/// The paper's case with `[fluid]` replaced by `fluid` (TOML lines).
fn with_fluid(fluid: &str) -> Result<Case, CaseError> {
    // The table headers at the start of a line (comments mention them too).
    let start = FU2025_CASE.find("\n[fluid]").unwrap() + 1;
    let end = FU2025_CASE.find("\n[boundary.top]").unwrap() + 1;
    let text = format!(
        "{}[fluid]\nrho_gas = 1.2\nrho_liquid = 1000.0\n{fluid}\n\n{}",
        &FU2025_CASE[..start],
        &FU2025_CASE[end..]
    );
    Case::from_toml_str(&text)
}

#[test]
fn quality_and_mass_flows_give_the_same_state_as_eps_g() {
    let base = with(&[("fluid.eps_g", "0.5")]).unwrap();
    let x = base.quality().unwrap();
    let by_quality = with_fluid(&format!("quality = {x:?}\nslip = \"monette-pettigrew\"")).unwrap();
    assert!((by_quality.state().eps_g().unwrap() - 0.5).abs() < 1e-15);
    assert_eq!(by_quality.flow_spec(), Some(FlowSpec::Quality(x)));
    // ṁ_g/ṁ_l = (ρ_g/ρ_l) ε_g/(1 − ε_g) = 1.2e-3 at ε_g = 0.5.
    let rates =
        with_fluid("mass_flow_gas = 1.2e-4\nmass_flow_liquid = 0.1\nslip = \"monette-pettigrew\"")
            .unwrap();
    assert!((rates.state().eps_g().unwrap() - 0.5).abs() < 1e-14);
    // The rates fix the operating point: U_l gives back ṁ_l.
    let point = rates.rated_operating_point().unwrap().unwrap();
    let area = rates.pipe().expect("an SI case").flow_area();
    let m_l = 1000.0 * area * (1.0 - point.void_fraction) * point.liquid_velocity;
    assert!((m_l - 0.1).abs() < 1e-14, "{m_l}");
    assert!(
        (point.gamma_l
            - rates
                .state()
                .gamma_l_from_velocity(point.liquid_velocity)
                .unwrap())
        .abs()
            < 1e-13
    );
    assert!(base.rated_operating_point().unwrap().is_none());
    // An override of one form replaces the others.
    let swept = rates.with_override("fluid.eps_g", "0.9").unwrap();
    assert_eq!(swept.flow_spec(), Some(FlowSpec::EpsG(0.9)));
}

#[test]
fn bad_flow_forms_name_their_keys() {
    let two = with_fluid("eps_g = 0.5\nquality = 0.1\nslip = \"homogeneous\"").unwrap_err();
    let text = two.to_string();
    assert!(
        text.contains("fluid.eps_g") && text.contains("fluid.quality"),
        "{text}"
    );
    let three = with_fluid("quality = 0.1\nmass_flow_gas = 0.1\nslip = \"homogeneous\"")
        .unwrap_err()
        .to_string();
    assert!(
        three.contains("fluid.quality and fluid.mass_flow_gas"),
        "{three}"
    );
    let cases = [
        ("quality = 1.5", "fluid.quality = 1.5 is out of range"),
        ("quality = -0.2", "fluid.quality = -0.2 is out of range"),
        (
            "mass_flow_gas = -1\nmass_flow_liquid = 1",
            "fluid.mass_flow_gas = -1 is out of range",
        ),
        (
            "mass_flow_gas = 1\nmass_flow_liquid = -3",
            "fluid.mass_flow_liquid = -3 is out of range",
        ),
        ("mass_flow_gas = 1", "missing key `fluid.mass_flow_liquid`"),
    ];
    for (fluid, want) in cases {
        let err = with_fluid(&format!("{fluid}\nslip = \"homogeneous\""))
            .unwrap_err()
            .to_string();
        assert!(err.starts_with(want), "{fluid}: {err}");
        assert!(!err.contains('\n'));
    }
    let none = with_fluid("slip = \"homogeneous\"")
        .unwrap_err()
        .to_string();
    assert!(none.starts_with("missing key `fluid.eps_g"), "{none}");
}

#[test]
fn drift_flux_c0_one_vgj_zero_is_homogeneous_bit_for_bit() {
    for eps_g in ["0.1", "0.5", "0.9"] {
        let homogeneous = with(&[("fluid.eps_g", eps_g), ("fluid.slip", "homogeneous")]).unwrap();
        let drift = with(&[
            ("fluid.eps_g", eps_g),
            ("fluid.slip", "drift-flux"),
            ("fluid.slip_params.c0", "1.0"),
            ("fluid.slip_params.v_gj", "0.0"),
        ])
        .unwrap();
        assert_eq!(
            critical(&drift).to_bits(),
            critical(&homogeneous).to_bits(),
            "eps_g = {eps_g}"
        );
    }
}

/// K fixed at a given value: the velocity-dependent state frozen at one point.
#[derive(Debug)]
struct Frozen(f64);

impl SlipModel for Frozen {
    fn name(&self) -> &'static str {
        "test-frozen"
    }
    fn slip_ratio(&self, _: f64, _: f64, _: f64) -> Result<f64, FlowError> {
        Ok(self.0)
    }
}

/// The Woldesemayat–Ghajar (2007) void fraction, written out here.
fn wg_alpha(eps_g: f64, j: f64, rho_g: f64, rho_l: f64, d: f64) -> f64 {
    let theta = -std::f64::consts::FRAC_PI_2;
    let (u_sg, u_sl) = (eps_g * j, (1.0 - eps_g) * j);
    let drift = 2.9
        * (9.81 * d * 0.0728 * (1.0 + theta.cos()) * (rho_l - rho_g) / (rho_l * rho_l)).powf(0.25)
        * (1.22 + 1.22 * theta.sin()).max(0.0);
    u_sg / (u_sg * (1.0 + (u_sl / u_sg).powf((rho_g / rho_l).powf(0.1))) + drift)
}

/// Γ_l,cr of a velocity-dependent model, checked against the constant model
/// frozen at the α that an independent fixed point gives at that Γ_l: K(Γ_l,cr)
/// is singular in both, so their first roots coincide.
fn check_against_fixed_point(case: &Case, alpha_of_j: impl Fn(f64) -> f64) -> f64 {
    assert!(!case.state().is_constant());
    let gamma_cr = critical(case);
    let pipe = case.pipe().expect("an SI case").clone();
    let (eps_g, rho_g, rho_l): (f64, f64, f64) = (0.5, 1.2, 1000.0);
    let area = std::f64::consts::PI * pipe.inner_diameter.powi(2) / 4.0;
    let c = pipe.length * (rho_l * area / pipe.ei).sqrt();
    // α = α(j), j = Γ_l sqrt(1 − α) / (c (1 − ε_g)).
    let mut alpha = eps_g;
    for _ in 0..1000 {
        let j = gamma_cr * (1.0 - alpha).sqrt() / (c * (1.0 - eps_g));
        alpha = alpha_of_j(j);
    }
    let k = eps_g * (1.0 - alpha) / ((1.0 - eps_g) * alpha);
    let fluid = Fluid {
        rho_gas: rho_g,
        rho_liquid: rho_l,
        eps_g,
        slip: Arc::new(Frozen(k)),
    };
    let frozen = TwoPhaseState::new(pipe, fluid).unwrap();
    let modes = case.beam_modes().unwrap();
    let model = GittOperators::assemble(&modes).bind(frozen);
    let gamma_frozen = critical_gamma(&model, case.gamma_max()).unwrap().unwrap();
    assert!(
        (gamma_cr - gamma_frozen).abs() < 1e-9,
        "{gamma_cr} vs frozen {gamma_frozen}"
    );
    gamma_cr
}

#[test]
fn woldesemayat_ghajar_critical_velocity_matches_a_fixed_point() {
    let case = with(&[("fluid.slip", "woldesemayat-ghajar")]).unwrap();
    let gamma_cr = check_against_fixed_point(&case, |j| wg_alpha(0.5, j, 1.2, 1000.0, 0.00925));
    assert!(gamma_cr > 0.0);
}

/// A velocity-dependent test model whose K truly varies: K = 1 + 0.4 j (m/s).
#[derive(Debug)]
struct LinearInJ;

impl SlipModel for LinearInJ {
    fn name(&self) -> &'static str {
        "test-linear-in-j"
    }
    fn slip_ratio(&self, _: f64, _: f64, _: f64) -> Result<f64, FlowError> {
        Err(FlowError::NeedsFlow {
            model: self.name().into(),
        })
    }
    fn is_constant(&self) -> bool {
        false
    }
    fn slip_ratio_in_flow(
        &self,
        _: f64,
        _: f64,
        _: f64,
        f: &FlowConditions,
    ) -> Result<f64, FlowError> {
        Ok(1.0 + 0.4 * f.mixture_velocity)
    }
}

pipedyn::flow::inventory::submit! {
    pipedyn::flow::SlipModelEntry {
        params: &[],
        alternatives: &[],
        name: "test-linear-in-j",
        summary: "K = 1 + 0.4 j (test)",
        build: |_| Ok(Box::new(LinearInJ)),
    }
}

#[test]
fn truly_velocity_dependent_critical_velocity_matches_a_fixed_point() {
    let case = with(&[("fluid.slip", "test-linear-in-j")]).unwrap();
    let gamma_cr = check_against_fixed_point(&case, |j| {
        let k = 1.0 + 0.4 * j;
        0.5 / (0.5 + k * 0.5)
    });
    // It differs from the j = 0 value K = 1 (homogeneous at ε_g = 0.5).
    let homogeneous = critical(&with(&[("fluid.slip", "homogeneous")]).unwrap());
    assert!(
        (gamma_cr - homogeneous).abs() > 1e-3,
        "{gamma_cr} {homogeneous}"
    );
}
