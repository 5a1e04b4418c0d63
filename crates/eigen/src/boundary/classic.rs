//! The paper's end conditions: simply supported, clamped, and a pinned end
//! with a torsion spring (docs/model.md §3 Boundary conditions).

use super::{
    BoundaryCondition, BoundaryModelEntry, BuildContext, fixed_end, parse_params, pipe_scales,
};
use crate::error::EigenError;
use pipedyn_params::{Alternatives, Params, RangeError};
use serde::Deserialize;

fixed_end! {
    /// Simply supported (pinned) end: X = 0, X'' = 0.
    SimplySupported,
    "simply-supported",
    "pinned end: X = 0, X'' = 0",
    [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]]
}

fixed_end! {
    /// Clamped end: X = 0, X' = 0.
    Clamped,
    "clamped",
    "clamped end: X = 0, X' = 0",
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
}

/// Pinned end held against rotation by a linear torsion spring.
///
/// In the outward coordinate the spring condition is X_ss + λ X_s = 0 with
/// λ = kL/EI (docs/model.md §3 Boundary conditions: w''(0) = λ1 w'(0), w''(1) = −λ2 w'(1)). It is
/// stored as the rotational stiffness factor r = λ/(λ + 3) ∈ [0, 1] and
/// applied as (1 − r) X_ss + 3r X_s = 0, so r = 0 is exactly
/// [`SimplySupported`] and r = 1 exactly [`Clamped`], with no infinities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotationalSpring {
    r: f64,
}

impl RotationalSpring {
    /// From the stiffness factor r ∈ [0, 1].
    pub fn from_factor(r: f64) -> Result<Self, EigenError> {
        EigenError::check_range("r", r, 0.0, 1.0, "a finite number in [0, 1]").map(|r| Self { r })
    }

    /// From the dimensionless stiffness λ = kL/EI ≥ 0 (finite; use
    /// [`Clamped`] or r = 1 for a rigid end).
    pub fn from_lambda(lambda: f64) -> Result<Self, EigenError> {
        let lambda =
            EigenError::check_range("lambda", lambda, 0.0, f64::MAX, "a finite number >= 0")?;
        Ok(Self {
            r: lambda / (lambda + 3.0),
        })
    }

    /// From a spring stiffness k in N·m/rad, with the pipe's EI (N·m²) and
    /// length L (m).
    pub fn from_stiffness(k: f64, ei: f64, length: f64) -> Result<Self, EigenError> {
        let k = EigenError::check_range(
            "stiffness",
            k,
            0.0,
            f64::MAX,
            "a finite number >= 0 (N·m/rad)",
        )?;
        let (ei, length) = pipe_scales(ei, length)?;
        Self::from_lambda(k * length / ei).map_err(|_| EigenError::OutOfRange {
            field: "stiffness".into(),
            value: k,
            expected: "a stiffness whose kL/EI is finite",
        })
    }

    /// The stiffness factor r = λ/(λ + 3).
    pub fn factor(&self) -> f64 {
        self.r
    }

    /// The dimensionless stiffness λ = 3r/(1 − r); infinite for r = 1.
    pub fn lambda(&self) -> f64 {
        if self.r >= 1.0 {
            f64::INFINITY
        } else {
            3.0 * self.r / (1.0 - self.r)
        }
    }
}

impl BoundaryCondition for RotationalSpring {
    fn name(&self) -> &'static str {
        "rotational-spring"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [[1.0, 0.0, 0.0, 0.0], [0.0, 3.0 * self.r, 1.0 - self.r, 0.0]]
    }
    fn describe(&self) -> String {
        format!(
            "rotational-spring (r = {}, lambda = {})",
            super::describe_number(self.r, "rigid"),
            super::describe_number(self.lambda(), "clamped")
        )
    }
}

/// The three forms of the torsion spring: exactly one is given.
const SPRING_FORMS: Alternatives = Alternatives {
    forms: &[&["r"], &["lambda"], &["stiffness"]],
    required: true,
};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpringParams {
    r: Option<f64>,
    lambda: Option<f64>,
    stiffness: Option<f64>,
}

fn build_spring(
    params: &Params,
    ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, EigenError> {
    let p: SpringParams = parse_params("rotational-spring", params)?;
    let spring = match (p.r, p.lambda, p.stiffness) {
        (Some(r), None, None) => RotationalSpring::from_factor(r)?,
        (None, Some(l), None) => RotationalSpring::from_lambda(l)?,
        (None, None, Some(k)) => match (ctx.ei, ctx.length) {
            (Some(ei), Some(len)) => RotationalSpring::from_stiffness(k, ei, len)?,
            _ => {
                return Err(EigenError::InvalidParameters {
                    model: "rotational-spring".into(),
                    key: None,
                    message: "`stiffness` (N·m/rad) needs the pipe's EI and length".into(),
                });
            }
        },
        _ => {
            return Err(EigenError::InvalidParameters {
                model: "rotational-spring".into(),
                key: None,
                message: "give exactly one of `r` (in [0, 1]), `lambda` (>= 0) or `stiffness` (N·m/rad, >= 0)".into(),
            });
        }
    };
    Ok(Box::new(spring))
}

inventory::submit! {
    BoundaryModelEntry {
        name: "rotational-spring",
        summary: "pinned end with a torsion spring: one of r in [0, 1], lambda = kL/EI >= 0, or stiffness k (N·m/rad)",
        params: &[
            ("r", "rotational stiffness factor r = lambda/(lambda + 3), in [0, 1] (0 pinned, 1 clamped)"),
            ("lambda", "dimensionless rotational stiffness lambda = kL/EI, >= 0 (alternative to r)"),
            ("stiffness", "torsion spring stiffness k in N·m/rad, >= 0 (alternative to r; needs pipe.ei, pipe.length)"),
        ],
        alternatives: &[SPRING_FORMS],
        build: build_spring,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 24 class 10: λ = 1e300 rounds r = λ/(λ + 3) to 1, and the
    /// description printed `lambda = inf`; λ = 1e-300 printed 300 digits.
    #[test]
    fn descriptions_print_no_inf_and_no_300_digit_numbers() {
        let rigid = RotationalSpring::from_lambda(1e300).unwrap();
        assert_eq!(rigid.factor(), 1.0);
        assert_eq!(
            rigid.describe(),
            "rotational-spring (r = 1, lambda = ∞ (clamped))"
        );
        let soft = RotationalSpring::from_lambda(1e-300).unwrap().describe();
        assert!(soft.len() < 70, "{soft}");
        assert!(soft.contains("lambda = 1e-300"), "{soft}");
        // An ordinary spring keeps its shortest form (the JSON golden's).
        assert_eq!(
            RotationalSpring::from_factor(0.5).unwrap().describe(),
            "rotational-spring (r = 0.5, lambda = 3)"
        );
    }
}
