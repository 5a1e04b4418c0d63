//! The flow state of the paper's Table 3 pipe, single-phase and homogeneous
//! limits, and the unit conversions.

mod common;

use common::{Table3, assert_rel};
use pipedyn_flow::{FlowError, Homogeneous, MonettePettigrew, TwoPhaseState};

fn state(eps_g: f64) -> TwoPhaseState {
    let table = Table3::load();
    TwoPhaseState::new(table.pipe.clone(), table.fluid(eps_g, MonettePettigrew)).unwrap()
}

// Reference values from issue #2 and docs/model.md §4 (Table 3 parameters with
// D = 0.00925 m, g = 9.81 m/s², Monette–Pettigrew slip).
#[test]
fn table3_eps_half_matches_reference_groups() {
    let s = state(0.5);
    assert_rel(s.slip_ratio(), 1.0, 1e-5);
    assert_rel(s.void_fraction(), 0.5, 1e-5);
    assert_rel(s.beta_l(), 0.338233, 1e-5);
    assert_rel(s.beta_g(), 4.0588e-4, 1e-5);
    assert_rel(s.gamma(), 53.1663, 1e-5);
    assert_eq!(s.eps_g(), Some(0.5));
}

#[test]
fn table3_eps_ninety_percent_matches_reference_groups() {
    let s = state(0.9);
    assert_rel(s.slip_ratio(), 3.0, 1e-5);
    assert_rel(s.void_fraction(), 0.75, 1e-5);
    assert_rel(s.gamma(), 44.1858, 1e-5);
}

#[test]
fn masses_and_gas_velocity_follow_their_definitions() {
    let table = Table3::load();
    let s = state(0.9);
    let area = table.pipe.flow_area();
    let alpha = s.void_fraction();
    let m_l = s.liquid_mass_per_length().unwrap();
    let m_g = s.gas_mass_per_length().unwrap();
    assert_rel(m_l, table.rho_liquid * area * (1.0 - alpha), 1e-14);
    assert_rel(m_g, table.rho_gas * area * alpha, 1e-14);
    let total = m_l + m_g + table.pipe.mass_per_length;
    assert_rel(s.beta_l(), m_l / total, 1e-14);
    assert_rel(s.beta_g(), m_g / total, 1e-14);
    // Γ_g = K Γ_l sqrt(ρ_g α / (ρ_l (1 − α))), docs/model.md §4.
    let expected = 3.0 * 4.0 * (table.rho_gas * alpha / (table.rho_liquid * (1.0 - alpha))).sqrt();
    assert_rel(s.gamma_g(4.0), expected, 1e-12);

    let loading = s.loading(4.0);
    let gamma_g = s.gamma_g(4.0);
    assert_rel(loading.velocity_sq_sum, 16.0 + gamma_g * gamma_g, 1e-14);
    assert_rel(
        loading.coriolis_sum,
        4.0 * s.beta_l().sqrt() + gamma_g * s.beta_g().sqrt(),
        1e-14,
    );
    assert_eq!(loading.gravity, s.gamma());
}

#[test]
fn single_phase_liquid_has_no_gas() {
    let s = state(0.0);
    assert_eq!(s.slip_ratio(), 1.0);
    assert_eq!(s.void_fraction(), 0.0);
    assert_eq!(s.beta_g(), 0.0);
    assert_eq!(s.gas_mass_per_length(), Some(0.0));
    assert_eq!(s.gamma_g(4.0), 0.0);
    assert_eq!(s.loading(4.0).velocity_sq_sum, 16.0);
    assert_rel(s.loading(4.0).coriolis_sum, 4.0 * s.beta_l().sqrt(), 1e-15);
}

#[test]
fn homogeneous_model_has_no_slip() {
    let table = Table3::load();
    for eps_g in [0.0, 0.1, 0.5, 0.9, 0.999] {
        let s = TwoPhaseState::new(table.pipe.clone(), table.fluid(eps_g, Homogeneous)).unwrap();
        assert_eq!(s.slip_ratio(), 1.0);
        assert_rel(s.void_fraction(), eps_g, 1e-15);
    }
}

#[test]
fn velocity_round_trip() {
    let s = state(0.5);
    for u_l in [0.0, 1e-3, 0.37, 2.5, 40.0] {
        let gamma_l = s.gamma_l_from_velocity(u_l).unwrap();
        assert_rel(s.liquid_velocity(gamma_l).unwrap(), u_l, 1e-12);
    }
    let k = state(0.9);
    let u_l = k.liquid_velocity(4.0).unwrap();
    assert_rel(k.gas_velocity(4.0).unwrap(), 3.0 * u_l, 1e-12);
    // Γ_l = U_l L sqrt(M_l / EI).
    let pipe = k.pipe().unwrap();
    let m_l = k.liquid_mass_per_length().unwrap();
    assert_rel(4.0, u_l * pipe.length * (m_l / pipe.ei).sqrt(), 1e-12);
}

#[test]
fn frequency_round_trip() {
    let s = state(0.5);
    let pipe = s.pipe().unwrap();
    let total = s.liquid_mass_per_length().unwrap()
        + s.gas_mass_per_length().unwrap()
        + pipe.mass_per_length;
    let scale = pipe.length * pipe.length * (total / pipe.ei).sqrt();
    assert_rel(s.time_scale().unwrap(), scale, 1e-14);
    for omega in [-3.0, 0.5, 9.8696, 120.0] {
        let hz = s.omega_to_hz(omega).unwrap();
        assert_rel(hz, omega / (std::f64::consts::TAU * scale), 1e-14);
        assert_rel(s.hz_to_omega(hz).unwrap(), omega, 1e-12);
        let w = s.omega_to_rad_per_s(omega).unwrap();
        assert_rel(s.rad_per_s_to_omega(w).unwrap(), omega, 1e-12);
    }
}

// A constant state has one definition of each scale: U_l = Γ_l × the
// velocity scale and Hz = ω / (2π t), the same expression as the operating
// point's `omega_to_hz_at`, bit for bit.
#[test]
fn constant_state_scales_are_one_expression() {
    for eps_g in [0.0, 0.5, 0.9] {
        let s = state(eps_g);
        let per = s.liquid_velocity_per_gamma_l().unwrap();
        let t = s.time_scale().unwrap();
        for gamma_l in [0.0, 1.0, 0.37, 4.0, 9.8696, 25.0] {
            let u_l = s.liquid_velocity(gamma_l).unwrap();
            assert_eq!(
                u_l.to_bits(),
                (gamma_l * per).to_bits(),
                "{eps_g} {gamma_l}"
            );
            for omega in [-3.0, 0.5, 9.8696, 120.0] {
                let hz = s.omega_to_hz(omega).unwrap();
                let at = s.omega_to_hz_at(omega, gamma_l).unwrap();
                assert_eq!(hz.to_bits(), at.to_bits(), "{eps_g} {gamma_l} {omega}");
            }
        }
        for tau in [-2.0, 0.0, 0.25, 30.0] {
            assert_eq!(
                s.tau_to_seconds(tau).unwrap().to_bits(),
                (tau * t).to_bits()
            );
        }
    }
}

// Independent hand computation from the pipe's SI parameters, with the
// dimensionless groups of docs/model.md §2 (Γ_l = U_l L sqrt(M_l / EI),
// τ = (t / L²) sqrt(EI / (M_l + M_g + m))): at ε_g = 0.5 Monette–Pettigrew
// gives K = sqrt(ε_g / (1 − ε_g)) = 1, hence α = 0.5 (docs/model.md §4).
#[test]
fn constant_state_scales_match_the_dimensionless_groups_by_hand() {
    let table = Table3::load();
    let s = state(0.5);
    let p = &table.pipe;
    let area = std::f64::consts::PI * p.inner_diameter * p.inner_diameter / 4.0;
    let m_l = table.rho_liquid * area * 0.5;
    let m_g = table.rho_gas * area * 0.5;
    let per = 1.0 / (p.length * (m_l / p.ei).sqrt());
    let t = p.length * p.length * ((m_l + m_g + p.mass_per_length) / p.ei).sqrt();
    assert_rel(s.liquid_velocity_per_gamma_l().unwrap(), per, 1e-12);
    assert_rel(s.liquid_velocity(4.0).unwrap(), 4.0 * per, 1e-12);
    assert_rel(
        s.omega_to_hz(9.8696).unwrap(),
        9.8696 / (2.0 * std::f64::consts::PI * t),
        1e-12,
    );
    assert_rel(s.tau_to_seconds(0.25).unwrap(), 0.25 * t, 1e-12);
}

#[test]
fn dimensionless_state_has_no_scales() {
    let s = TwoPhaseState::dimensionless(0.3, 0.0, 1.0, 0.0).unwrap();
    assert_eq!(s.liquid_velocity_per_gamma_l(), Err(FlowError::NoPipe));
    assert_eq!(s.tau_to_seconds(1.0), Err(FlowError::NoPipe));
}

#[test]
fn conversions_reject_bad_inputs() {
    let s = state(0.5);
    let message = |err: FlowError| err.to_string();
    assert!(message(s.gamma_l_from_velocity(-1.0).unwrap_err()).starts_with("u_l = -1 "));
    assert!(message(s.gamma_l_from_velocity(f64::NAN).unwrap_err()).starts_with("u_l = NaN "));
    assert!(message(s.liquid_velocity(f64::INFINITY).unwrap_err()).starts_with("gamma_l = inf "));
    assert!(message(s.gas_velocity(-2.0).unwrap_err()).starts_with("gamma_l = -2 "));
    assert!(message(s.omega_to_hz(f64::NAN).unwrap_err()).starts_with("omega = NaN "));
    assert!(message(s.tau_to_seconds(f64::INFINITY).unwrap_err()).starts_with("tau = inf "));
    assert!(message(s.rad_per_s_to_omega(f64::NEG_INFINITY).unwrap_err()).starts_with("w = -inf "));
    assert!(message(s.gamma_l_from_velocity(f64::MAX).unwrap_err()).starts_with("u_l = "));
}
