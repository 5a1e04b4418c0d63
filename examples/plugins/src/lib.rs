//! # pipedyn-example-plugins: an end condition, a slip model and a term, outside the core
//!
//! A worked example of pipedyn's plugin registries. Nothing in the pipedyn
//! crates knows these three models; they become usable from case files by
//! name as soon as this crate is linked into a binary:
//!
//! - boundary model **`rotational-compliance`**: a pinned end whose torsion
//!   spring is given by its dimensionless *compliance* c = EI/(kL) = 1/λ
//!   (rotation per unit end moment) instead of a stiffness. c = 0 is a
//!   clamped end (bit for bit), c → ∞ a pinned one. A compliance is the
//!   natural input when the joint is measured by loading it, and it reaches
//!   the rigid limit without an infinity.
//! - slip model **`constant-slip`**: K = U_g/U_l = k, a fixed slip ratio for
//!   every ε_g (k = 1 is homogeneous flow, bit for bit).
//! - term **`pasternak-foundation`** ([`term`]): a two-parameter elastic
//!   foundation k* w − g* w'', a spring bed whose springs are tied by a
//!   shear layer (g* = 0 is the built-in `elastic-foundation`).
//!
//! The binary `pipedyn-with-plugins` is the full `pipedyn` command with
//! this crate linked in (`src/main.rs`, three lines). Because `inventory`
//! registrations are collected at link time and the linker drops crates
//! nothing references, the binary names the crate with
//! `use pipedyn_example_plugins as _;`.
//!
//! ```toml
//! [boundary.bottom]
//! model = "rotational-compliance"
//! c = 0.5                    # = EI/(kL), >= 0; 0 is clamped
//!
//! [fluid]
//! slip = "constant-slip"
//! slip_params = { k = 2.0 }  # K = U_g/U_l, > 0
//!
//! [[terms]]
//! model = "pasternak-foundation"
//! k_star = 100.0             # = kL^4/EI, >= 0
//! g_star = 2.0               # = G_p L^2/EI, >= 0
//! ```
//!
//! The crate depends on `pipedyn` alone: everything it uses comes from the
//! prelude `use pipedyn::plugin::*;` (the traits, the errors, `faer`,
//! serde) and each model is registered by one macro (`register_boundary!`,
//! `register_slip!`, `register_term!`). Builders receive a [`Params`],
//! pipedyn's own parameter type, so this crate does not depend on the TOML
//! parser's version; a `#[serde(deny_unknown_fields)]` struct reads it
//! through `parse_boundary_params` / `parse_slip_params` /
//! `parse_term_params`, the derive going through the prelude's serde
//! (`#[serde(crate = "pipedyn::plugin::serde")]`).
//!
//! Conventions are the core's (docs/model.md §3): a boundary model gives two
//! relations among X, X', X'', X''' in the outward coordinate s of its end,
//! where the torsion spring reads X_ss + λ X_s = 0.

pub mod term;

pub use term::PasternakFoundation;

use pipedyn::plugin::*;

// ------------------------------------------------------------ boundary model

/// A pinned end with a torsion spring of dimensionless compliance
/// c = EI/(kL) = 1/λ ≥ 0, registered as `"rotational-compliance"`.
///
/// In the outward coordinate the end satisfies X = 0 and
/// c X_ss + X_s = 0 (the spring condition X_ss + λ X_s = 0 multiplied by
/// c). The second row is divided by 1 + c, so its entries stay in [0, 1]
/// for every c; at c = 0 the rows are exactly those of a clamped end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotationalCompliance {
    c: f64,
}

impl RotationalCompliance {
    /// From the compliance c = EI/(kL), finite and ≥ 0.
    ///
    /// # Errors
    ///
    /// [`EigenError::OutOfRange`] for field `c` if it is negative, NaN or
    /// infinite (an infinitely soft spring is `simply-supported`).
    pub fn new(c: f64) -> Result<Self, EigenError> {
        if c.is_finite() && c >= 0.0 {
            Ok(Self { c })
        } else {
            Err(EigenError::OutOfRange {
                field: "c".into(),
                value: c,
                expected: "a finite number >= 0 (0 is clamped; use simply-supported for a free rotation)",
            })
        }
    }

    /// The compliance c = EI/(kL).
    pub fn compliance(&self) -> f64 {
        self.c
    }
}

impl BoundaryCondition for RotationalCompliance {
    fn name(&self) -> &'static str {
        "rotational-compliance"
    }

    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        let scale = 1.0 + self.c;
        [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0 / scale, self.c / scale, 0.0],
        ]
    }

    fn describe(&self) -> String {
        format!("rotational-compliance (c = {})", self.c)
    }
}

#[derive(Deserialize)]
#[serde(crate = "pipedyn::plugin::serde", deny_unknown_fields)]
struct ComplianceParams {
    c: f64,
}

fn build_compliance(
    params: &Params,
    _ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, EigenError> {
    let ComplianceParams { c } = parse_boundary_params("rotational-compliance", params)?;
    Ok(Box::new(RotationalCompliance::new(c)?))
}

register_boundary! {
    name: "rotational-compliance",
    summary: "pinned end with a torsion spring given by its compliance c = EI/(kL) = 1/lambda (0 clamped)",
    params: &[("c", "dimensionless compliance c = EI/(kL) = 1/lambda, finite, >= 0 (0 is clamped)")],
    build: build_compliance,
}

// ---------------------------------------------------------------- slip model

/// A constant slip ratio K = U_g/U_l = k > 0 for every ε_g, registered as
/// `"constant-slip"`.
///
/// The void fraction then is α = ε_g / (ε_g + k (1 − ε_g)) (docs/model.md §4).
/// k = 1 is homogeneous flow.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantSlip {
    k: f64,
}

impl ConstantSlip {
    /// From the slip ratio k, finite and > 0.
    ///
    /// # Errors
    ///
    /// [`FlowError::OutOfRange`] for field `k` otherwise.
    pub fn new(k: f64) -> Result<Self, FlowError> {
        if k.is_finite() && k > 0.0 {
            Ok(Self { k })
        } else {
            Err(FlowError::out_of_range(
                "k",
                k,
                "must be a finite number > 0 (1 is homogeneous flow)",
            ))
        }
    }
}

impl SlipModel for ConstantSlip {
    fn name(&self) -> &'static str {
        "constant-slip"
    }

    fn slip_ratio(&self, eps_g: f64, _rho_gas: f64, _rho_liquid: f64) -> Result<f64, FlowError> {
        // The trait's domain; TwoPhaseState only asks for ε_g in (0, 1).
        if eps_g > 0.0 && eps_g < 1.0 {
            Ok(self.k)
        } else {
            Err(FlowError::out_of_range(
                "fluid.eps_g",
                eps_g,
                "must be in (0, 1) for a slip model",
            ))
        }
    }
}

#[derive(Deserialize)]
#[serde(crate = "pipedyn::plugin::serde", deny_unknown_fields)]
struct SlipParams {
    k: f64,
}

fn build_constant_slip(params: &Params) -> Result<Box<dyn SlipModel>, FlowError> {
    let SlipParams { k } = parse_slip_params("constant-slip", params)?;
    Ok(Box::new(ConstantSlip::new(k)?))
}

register_slip! {
    name: "constant-slip",
    summary: "constant slip ratio K = U_g/U_l = k for every eps_g (k = 1 is homogeneous)",
    params: &[("k", "slip ratio K = U_g/U_l, finite, > 0")],
    build: build_constant_slip,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_compliance_has_the_rows_of_a_clamped_end() {
        let rows = RotationalCompliance::new(0.0).unwrap().relations(3.0);
        assert_eq!(rows, pipedyn::eigen::Clamped.relations(3.0));
    }

    #[test]
    fn bad_parameters_name_the_key() {
        let err = RotationalCompliance::new(-1.0).unwrap_err();
        assert!(err.to_string().starts_with("c = -1 "), "{err}");
        let err = ConstantSlip::new(0.0).unwrap_err();
        assert!(err.to_string().starts_with("k = 0 "), "{err}");
        let err = ConstantSlip::new(f64::NAN).unwrap_err();
        assert!(err.to_string().starts_with("k = NaN "), "{err}");
    }
}
