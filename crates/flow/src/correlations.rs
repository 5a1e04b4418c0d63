//! Closed-form slip correlations: K from ε_g (or the quality x) and the
//! density ratio only (constant models, see [`SlipModel::is_constant`]).
//!
//! ε_g in this crate is the volumetric flow fraction β = Q_g / (Q_g + Q_l)
//! (Armand's β_v), not the void fraction α. The quality x = ṁ_g / (ṁ_g + ṁ_l)
//! then follows from ε_g and the densities alone,
//! x = ρ_g ε_g / (ρ_g ε_g + ρ_l (1 − ε_g)) ([`quality_from_eps_g`]): it does
//! not depend on K, because ṁ_k = ρ_k Q_k whatever the phases' velocities.
//! Correlations written in x (Smith, Chisholm) are therefore explicit in ε_g;
//! no fixed point is needed (docs/model.md §14 §quality).

use crate::rates::quality_from_eps_g;
use crate::slip::{NoParams, two_phase_eps_g};
use crate::{FlowError, SlipModel, SlipModelEntry, parse_params};
use pipedyn_params::Params;

/// Zivi (1964): K = (ρ_l / ρ_g)^(1/3), registered as `"zivi"`. No parameters.
///
/// The slip ratio that minimizes the kinetic-energy flux of annular flow.
/// S. M. Zivi, "Estimation of steady-state steam void-fraction by means of
/// the principle of minimum entropy production", *J. Heat Transfer* **86**
/// (1964) 247–252.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Zivi;

impl SlipModel for Zivi {
    fn name(&self) -> &'static str {
        "zivi"
    }

    fn slip_ratio(&self, eps_g: f64, rho_gas: f64, rho_liquid: f64) -> Result<f64, FlowError> {
        two_phase_eps_g(eps_g)?;
        Ok((rho_liquid / rho_gas).cbrt())
    }
}

/// Smith (1969), registered as `"smith"`, parameter `e` (entrainment
/// factor, in [0, 1], default 0.4):
///
/// ```text
/// K = e + (1 − e) sqrt( (ρ_l/ρ_g + e (1 − x)/x) / (1 + e (1 − x)/x) )
/// ```
///
/// with x the quality ([`quality_from_eps_g`]). e is the fraction of the
/// liquid entrained as droplets in the gas core; e = 0.4 is Smith's
/// recommended value. S. L. Smith, "Void fractions in two-phase flow: a
/// correlation based upon an equal velocity head model", *Proc. Inst. Mech.
/// Eng.* **184** (1969) 647–664.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smith {
    /// Entrainment factor e in [0, 1].
    pub entrainment: f64,
}

impl Default for Smith {
    fn default() -> Self {
        Self { entrainment: 0.4 }
    }
}

impl SlipModel for Smith {
    fn name(&self) -> &'static str {
        "smith"
    }

    fn slip_ratio(&self, eps_g: f64, rho_gas: f64, rho_liquid: f64) -> Result<f64, FlowError> {
        let eps_g = two_phase_eps_g(eps_g)?;
        let x = quality_from_eps_g(eps_g, rho_gas, rho_liquid);
        let e = self.entrainment;
        let ratio = e * (1.0 - x) / x;
        Ok(e + (1.0 - e) * ((rho_liquid / rho_gas + ratio) / (1.0 + ratio)).sqrt())
    }
}

/// Chisholm (1973): K = sqrt(1 − x (1 − ρ_l/ρ_g)), x the quality
/// ([`quality_from_eps_g`]); registered as `"chisholm"`. No parameters.
///
/// D. Chisholm, "Pressure gradients due to friction during the flow of
/// evaporating two-phase mixtures in smooth tubes and channels", *Int. J.
/// Heat Mass Transfer* **16** (1973) 347–358.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Chisholm;

impl SlipModel for Chisholm {
    fn name(&self) -> &'static str {
        "chisholm"
    }

    fn slip_ratio(&self, eps_g: f64, rho_gas: f64, rho_liquid: f64) -> Result<f64, FlowError> {
        let eps_g = two_phase_eps_g(eps_g)?;
        let x = quality_from_eps_g(eps_g, rho_gas, rho_liquid);
        Ok((1.0 - x * (1.0 - rho_liquid / rho_gas)).sqrt())
    }
}

/// Armand's coefficient in α = 0.833 β_v.
pub const ARMAND_COEFFICIENT: f64 = 0.833;

/// Armand (1946): α = 0.833 β_v with β_v = ε_g the volumetric quality;
/// registered as `"armand"`. No parameters.
///
/// Converted to a slip ratio with (1 − ε_g)/ε_g = ((1 − α)/α)(1/K):
/// K = (1 − 0.833 ε_g) / (0.833 (1 − ε_g)). A. A. Armand, "The resistance
/// during the movement of a two-phase system in horizontal pipes", *Izv.
/// Vses. Teplotekh. Inst.* **1** (1946) 16–23 (AERE-Lib/Trans 828).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Armand;

impl SlipModel for Armand {
    fn name(&self) -> &'static str {
        "armand"
    }

    fn slip_ratio(&self, eps_g: f64, _rho_gas: f64, _rho_liquid: f64) -> Result<f64, FlowError> {
        let eps_g = two_phase_eps_g(eps_g)?;
        Ok((1.0 - ARMAND_COEFFICIENT * eps_g) / (ARMAND_COEFFICIENT * (1.0 - eps_g)))
    }
}

fn build_zivi(params: &Params) -> Result<Box<dyn SlipModel>, FlowError> {
    let NoParams {} = parse_params(Zivi.name(), params)?;
    Ok(Box::new(Zivi))
}

fn build_chisholm(params: &Params) -> Result<Box<dyn SlipModel>, FlowError> {
    let NoParams {} = parse_params(Chisholm.name(), params)?;
    Ok(Box::new(Chisholm))
}

fn build_armand(params: &Params) -> Result<Box<dyn SlipModel>, FlowError> {
    let NoParams {} = parse_params(Armand.name(), params)?;
    Ok(Box::new(Armand))
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct SmithParams {
    #[serde(default = "default_entrainment")]
    e: f64,
}

fn default_entrainment() -> f64 {
    Smith::default().entrainment
}

fn build_smith(params: &Params) -> Result<Box<dyn SlipModel>, FlowError> {
    let SmithParams { e } = parse_params("smith", params)?;
    if !(0.0..=1.0).contains(&e) {
        return Err(FlowError::out_of_range(
            "e",
            e,
            "must be a number in [0, 1]",
        ));
    }
    Ok(Box::new(Smith { entrainment: e }))
}

inventory::submit! {
    SlipModelEntry {
        alternatives: &[],
        params: &[],
        name: "zivi",
        summary: "K = (rho_l / rho_g)^(1/3) (Zivi 1964); no parameters",
        build: build_zivi,
    }
}

inventory::submit! {
    SlipModelEntry {
        alternatives: &[],
        params: &[("e", "entrainment factor, in [0, 1]; default 0.4")],
        name: "smith",
        summary: "K = e + (1-e) sqrt((rho_l/rho_g + e(1-x)/x) / (1 + e(1-x)/x)), x the quality (Smith 1969)",
        build: build_smith,
    }
}

inventory::submit! {
    SlipModelEntry {
        alternatives: &[],
        params: &[],
        name: "chisholm",
        summary: "K = sqrt(1 - x (1 - rho_l/rho_g)), x the quality (Chisholm 1973); no parameters",
        build: build_chisholm,
    }
}

inventory::submit! {
    SlipModelEntry {
        alternatives: &[],
        params: &[],
        name: "armand",
        summary: "alpha = 0.833 eps_g (Armand 1946), i.e. K = (1 - 0.833 eps_g) / (0.833 (1 - eps_g)); no parameters",
        build: build_armand,
    }
}
