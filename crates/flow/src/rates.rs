//! The flow given as rates: conversions among the gas volume fraction ε_g,
//! the quality x and the mass flow rates ṁ_g, ṁ_l (docs/model.md §14 §rates).
//!
//! With Q_k the volume flow rates, ε_g = Q_g / (Q_g + Q_l) and ṁ_k = ρ_k Q_k,
//! so x = ṁ_g / (ṁ_g + ṁ_l) = ρ_g ε_g / (ρ_g ε_g + ρ_l (1 − ε_g)) and back
//! ε_g = (x / ρ_g) / (x / ρ_g + (1 − x) / ρ_l). Neither depends on the slip
//! ratio. The mass flow rates also fix the mixture velocity,
//! j = (Q_g + Q_l) / A = ṁ_l / (ρ_l A (1 − ε_g)) (or ṁ_g / (ρ_g A ε_g)).

use crate::FlowError;

/// The quality x = ṁ_g / (ṁ_g + ṁ_l) of a flow with gas volume fraction
/// `eps_g` in [0, 1] and densities `rho_gas`, `rho_liquid` (kg/m³, > 0).
/// A pure formula; x is in [0, 1] for inputs in range.
pub fn quality_from_eps_g(eps_g: f64, rho_gas: f64, rho_liquid: f64) -> f64 {
    let gas = rho_gas * eps_g;
    gas / (gas + rho_liquid * (1.0 - eps_g))
}

/// The gas volume fraction ε_g = (x/ρ_g) / (x/ρ_g + (1 − x)/ρ_l) of a flow
/// with quality `quality` in [0, 1]; the inverse of [`quality_from_eps_g`].
/// A pure formula.
pub fn eps_g_from_quality(quality: f64, rho_gas: f64, rho_liquid: f64) -> f64 {
    let gas = quality / rho_gas;
    gas / (gas + (1.0 - quality) / rho_liquid)
}

/// How a case gives the flow: exactly one of these forms
/// (`fluid.eps_g`, `fluid.quality`, or `fluid.mass_flow_gas` with
/// `fluid.mass_flow_liquid`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FlowSpec {
    /// `fluid.eps_g`: gas volume fraction in [0, 1).
    EpsG(f64),
    /// `fluid.quality`: x in [0, 1) (x = 1 leaves no liquid).
    Quality(f64),
    /// `fluid.mass_flow_gas`, `fluid.mass_flow_liquid`: ṁ_g >= 0 and
    /// ṁ_l > 0 in kg/s (the model always has liquid).
    MassFlows {
        /// ṁ_g, kg/s.
        gas: f64,
        /// ṁ_l, kg/s.
        liquid: f64,
    },
}

impl FlowSpec {
    /// The gas volume fraction ε_g of this flow, after validating the form's
    /// own keys (the error names the case key and its range).
    pub fn eps_g(&self, rho_gas: f64, rho_liquid: f64) -> Result<f64, FlowError> {
        crate::error::positive("fluid.rho_gas", rho_gas)?;
        crate::error::positive("fluid.rho_liquid", rho_liquid)?;
        match *self {
            FlowSpec::EpsG(eps_g) => Ok(eps_g),
            FlowSpec::Quality(x) => {
                if !(x.is_finite() && (0.0..1.0).contains(&x)) {
                    return Err(FlowError::out_of_range(
                        "fluid.quality",
                        x,
                        "must be in [0, 1) (x = 1 is all gas; the model needs liquid)",
                    ));
                }
                liquid_left(
                    "fluid.quality",
                    x,
                    eps_g_from_quality(x, rho_gas, rho_liquid),
                    "must be small enough that the gas volume fraction it gives, \
                     eps_g = (x/rho_g) / (x/rho_g + (1 - x)/rho_l), is below 1 in double \
                     precision (the model needs liquid)",
                )
            }
            FlowSpec::MassFlows { gas, liquid } => {
                crate::error::non_negative("fluid.mass_flow_gas", gas)?;
                crate::error::positive("fluid.mass_flow_liquid", liquid)?;
                // x = ṁ_g / (ṁ_g + ṁ_l) without the sum, which overflows
                // for two huge rates (and would then give x = 0).
                let x = if gas == 0.0 {
                    0.0
                } else {
                    1.0 / (1.0 + liquid / gas)
                };
                // The key the user set, not `fluid.eps_g` (issue 24 class 11).
                liquid_left(
                    "fluid.mass_flow_gas",
                    gas,
                    eps_g_from_quality(x, rho_gas, rho_liquid),
                    "must be small enough against fluid.mass_flow_liquid that the gas \
                     volume fraction they give is below 1 in double precision (the model \
                     needs liquid)",
                )
            }
        }
    }

    /// The mixture velocity j in m/s that mass flow rates imply in a pipe of
    /// flow area `area` (m²): j = (ṁ_g/ρ_g + ṁ_l/ρ_l) / A. `None` for the
    /// forms that give no rate.
    pub fn mixture_velocity(&self, rho_gas: f64, rho_liquid: f64, area: f64) -> Option<f64> {
        match *self {
            FlowSpec::MassFlows { gas, liquid } => {
                Some((gas / rho_gas + liquid / rho_liquid) / area)
            }
            _ => None,
        }
    }
}

/// `Ok(eps_g)` if it leaves liquid (ε_g < 1), else an error naming the
/// key the flow was given by (`field` = `value`).
fn liquid_left(
    field: &str,
    value: f64,
    eps_g: f64,
    expected: &'static str,
) -> Result<f64, FlowError> {
    if eps_g.is_finite() && (0.0..1.0).contains(&eps_g) {
        Ok(eps_g)
    } else {
        Err(FlowError::out_of_range(field, value, expected))
    }
}

/// The mass flow rates (ṁ_g, ṁ_l) in kg/s of a flow with gas volume
/// fraction `eps_g`, mixture velocity `j` (m/s) and flow area `area` (m²):
/// ṁ_g = ρ_g A ε_g j, ṁ_l = ρ_l A (1 − ε_g) j. A pure formula.
pub fn mass_flows(eps_g: f64, j: f64, rho_gas: f64, rho_liquid: f64, area: f64) -> (f64, f64) {
    (
        rho_gas * area * eps_g * j,
        rho_liquid * area * (1.0 - eps_g) * j,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quality_and_eps_g_round_trip() {
        for (eps_g, rho_g, rho_l) in [
            (0.0, 1.2, 1000.0),
            (0.1, 1.2, 1000.0),
            (0.5, 1.2, 1000.0),
            (0.9, 50.0, 700.0),
            (0.999, 5.0, 900.0),
        ] {
            let x = quality_from_eps_g(eps_g, rho_g, rho_l);
            let back = eps_g_from_quality(x, rho_g, rho_l);
            assert!((back - eps_g).abs() <= 1e-15, "{eps_g} -> {x} -> {back}");
            // Definition: x = ṁ_g / (ṁ_g + ṁ_l) with ṁ_k = ρ_k Q_k.
            let (q_g, q_l) = (eps_g, 1.0 - eps_g);
            let direct = rho_g * q_g / (rho_g * q_g + rho_l * q_l);
            assert!((x - direct).abs() <= 1e-15);
        }
    }

    #[test]
    fn mass_flows_round_trip_through_the_spec() {
        let (rho_g, rho_l, area) = (1.2, 1000.0, 6.7e-5);
        for (eps_g, j) in [(0.2, 1.5), (0.5, 3.0), (0.8, 0.4)] {
            let (gas, liquid) = mass_flows(eps_g, j, rho_g, rho_l, area);
            let spec = FlowSpec::MassFlows { gas, liquid };
            let back = spec.eps_g(rho_g, rho_l).unwrap();
            assert!((back - eps_g).abs() < 1e-14, "{eps_g} {back}");
            let j_back = spec.mixture_velocity(rho_g, rho_l, area).unwrap();
            assert!((j_back - j).abs() < 1e-14 * j, "{j} {j_back}");
        }
    }

    /// Issue 24 class 11: ṁ_g = 1e300 with ṁ_l = 1 gives ε_g = 1 in double
    /// precision; the error named `fluid.eps_g`, a key the user never set.
    #[test]
    fn a_flow_without_liquid_names_the_key_given() {
        let e = FlowSpec::MassFlows {
            gas: 1e300,
            liquid: 1.0,
        }
        .eps_g(1.2, 1000.0)
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("fluid.mass_flow_gas = 1e300 "), "{e}");
        assert!(e.contains("fluid.mass_flow_liquid"), "{e}");
        // x = 1 − 1e-17 rounds ε_g to 1 with these densities as well.
        let e = FlowSpec::Quality(1.0 - 1e-16)
            .eps_g(1e-3, 1e3)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("fluid.quality = "), "{e}");
        // Two huge rates of equal size are half gas by mass: x = 1/2, not 0.
        let big = FlowSpec::MassFlows {
            gas: f64::MAX,
            liquid: f64::MAX,
        };
        let eps = big.eps_g(1.0, 1.0).unwrap();
        assert!((eps - 0.5).abs() < 1e-15, "{eps}");
    }

    #[test]
    fn bad_rates_name_their_key() {
        let cases = [
            (FlowSpec::Quality(1.0), "fluid.quality = 1 "),
            (FlowSpec::Quality(-0.1), "fluid.quality = -0.1 "),
            (FlowSpec::Quality(f64::NAN), "fluid.quality = NaN "),
            (
                FlowSpec::MassFlows {
                    gas: -1.0,
                    liquid: 1.0,
                },
                "fluid.mass_flow_gas = -1 ",
            ),
            (
                FlowSpec::MassFlows {
                    gas: 0.1,
                    liquid: -2.0,
                },
                "fluid.mass_flow_liquid = -2 ",
            ),
            (
                FlowSpec::MassFlows {
                    gas: 0.1,
                    liquid: 0.0,
                },
                "fluid.mass_flow_liquid = 0 ",
            ),
        ];
        for (spec, prefix) in cases {
            let err = spec.eps_g(1.2, 1000.0).unwrap_err().to_string();
            assert!(err.starts_with(prefix), "{err}");
        }
        assert_eq!(FlowSpec::Quality(0.0).eps_g(1.2, 1000.0), Ok(0.0));
    }
}
