//! Free, guided and elastically supported ends (docs/model.md §3 Boundary
//! conditions).
//!
//! All three are one family: an end held by a translational spring
//! (stiffness κ = k_t L³/EI) and a rotational spring (λ = k_r L/EI). The
//! natural boundary conditions of the energy
//! ½∫ EI w''² + ½ k_t w² + ½ k_r w_s² at an end with outward coordinate s are
//!
//! ```text
//!     X_sss − κ X   = 0   (shear balances the translational spring)
//!     X_ss  + λ X_s = 0   (moment balances the rotational spring)
//! ```
//!
//! (vary the energy: ∫ X'' δX'' = [X_ss δX_s − X_sss δX]_end + ∫ X'''' δX,
//! so the end terms are (X_ss + λX_s) δX_s − (X_sss − κX) δX). Both
//! stiffnesses enter with a positive sign in the energy, so raising κ or λ
//! raises every eigenvalue, and κ → ∞ forces X = 0, λ → ∞ forces X_s = 0.
//!
//! The stiffnesses are stored as bounded factors t = κ/(κ + 3) and
//! r = λ/(λ + 3) in [0, 1] (3EI/L³ and 3EI/L are the cantilever's tip
//! stiffnesses, the natural scale), and the rows are written
//!
//! ```text
//!     [3t, 0,  0,     −(1 − t)]   (3t X − (1 − t) X_sss = 0)
//!     [0,  3r, 1 − r, 0       ]   (3r X_s + (1 − r) X_ss = 0)
//! ```
//!
//! so that (t, r) = (0, 0), (1, 0), (1, 1), (0, 1) give exactly [`Free`],
//! [`SimplySupported`](super::classic::SimplySupported),
//! [`Clamped`](super::classic::Clamped) and [`Guided`], row for row after the
//! solver's row scaling, with no infinities.

use super::{
    BoundaryCondition, BoundaryModelEntry, BuildContext, fixed_end, parse_params, pipe_scales,
};
use crate::error::EigenError;
use pipedyn_params::{Alternatives, Params, RangeError};
use serde::Deserialize;

fixed_end! {
    /// Free end: no moment, no shear: X_ss = 0, X_sss = 0.
    ///
    /// Rows (outward coordinate) `[[0, 0, 0, −1], [0, 0, 1, 0]]`: the limit
    /// t = 0, r = 0 of [`Elastic`], in the same order and sign.
    Free,
    "free",
    "free end: X'' = 0, X''' = 0 (rigid-body modes at mu = 0 are kept)",
    [[0.0, 0.0, 0.0, -1.0], [0.0, 0.0, 1.0, 0.0]]
}

fixed_end! {
    /// Guided (sliding) end: no rotation, no shear: X_s = 0, X_sss = 0.
    ///
    /// Rows (outward coordinate) `[[0, 0, 0, −1], [0, 1, 0, 0]]`: the limit
    /// t = 0, r = 1 of [`Elastic`], in the same order and sign.
    Guided,
    "guided",
    "guided (sliding) end: X' = 0, X''' = 0",
    [[0.0, 0.0, 0.0, -1.0], [0.0, 1.0, 0.0, 0.0]]
}

/// An end on a translational and a rotational spring (see the module doc for
/// the relations and their derivation).
///
/// Stored as the factors t = κ/(κ + 3) (translation) and r = λ/(λ + 3)
/// (rotation), both in [0, 1], with κ = k_t L³/EI and λ = k_r L/EI
/// dimensionless. Limits: (t, r) = (0, 0) free, (1, 0) pinned, (1, 1)
/// clamped, (0, 1) guided; t = 1, 0 < r < 1 is exactly
/// [`RotationalSpring`](super::classic::RotationalSpring).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Elastic {
    t: f64,
    r: f64,
}

/// κ or λ = 3f/(1 − f) for a factor f; infinite for f = 1.
fn stiffness_of(f: f64) -> f64 {
    if f >= 1.0 {
        f64::INFINITY
    } else {
        3.0 * f / (1.0 - f)
    }
}

impl Elastic {
    /// From the factors t (translation) and r (rotation), each in [0, 1].
    pub fn from_factors(t: f64, r: f64) -> Result<Self, EigenError> {
        let t = EigenError::check_range("t", t, 0.0, 1.0, "a finite number in [0, 1]")?;
        let r = EigenError::check_range("r", r, 0.0, 1.0, "a finite number in [0, 1]")?;
        Ok(Self { t, r })
    }

    /// From the dimensionless stiffnesses κ = k_t L³/EI ≥ 0 and
    /// λ = k_r L/EI ≥ 0 (finite; use a factor of 1 for a rigid support).
    pub fn from_stiffnesses(kappa: f64, lambda: f64) -> Result<Self, EigenError> {
        Ok(Self {
            t: factor_of("kappa", kappa)?,
            r: factor_of("lambda", lambda)?,
        })
    }

    /// The translational factor t = κ/(κ + 3).
    pub fn translation_factor(&self) -> f64 {
        self.t
    }

    /// The rotational factor r = λ/(λ + 3).
    pub fn rotation_factor(&self) -> f64 {
        self.r
    }

    /// κ = k_t L³/EI = 3t/(1 − t); infinite for t = 1.
    pub fn kappa(&self) -> f64 {
        stiffness_of(self.t)
    }

    /// λ = k_r L/EI = 3r/(1 − r); infinite for r = 1.
    pub fn lambda(&self) -> f64 {
        stiffness_of(self.r)
    }
}

/// The factor f = s/(s + 3) of a dimensionless stiffness s ≥ 0.
fn factor_of(field: &str, s: f64) -> Result<f64, EigenError> {
    let s = EigenError::check_range(field, s, 0.0, f64::MAX, "a finite number >= 0")?;
    Ok(s / (s + 3.0))
}

impl BoundaryCondition for Elastic {
    fn name(&self) -> &'static str {
        "elastic"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        [
            [3.0 * self.t, 0.0, 0.0, -(1.0 - self.t)],
            [0.0, 3.0 * self.r, 1.0 - self.r, 0.0],
        ]
    }
    fn describe(&self) -> String {
        format!(
            "elastic (t = {}, kappa = {}, r = {}, lambda = {})",
            super::describe_number(self.t, "rigid"),
            super::describe_number(self.kappa(), "pinned"),
            super::describe_number(self.r, "rigid"),
            super::describe_number(self.lambda(), "clamped")
        )
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ElasticParams {
    t: Option<f64>,
    kappa: Option<f64>,
    translational_stiffness: Option<f64>,
    r: Option<f64>,
    lambda: Option<f64>,
    rotational_stiffness: Option<f64>,
}

/// Which spring a parameter belongs to, for messages and the SI conversion.
struct SpringKeys {
    factor: &'static str,
    dimensionless: &'static str,
    si: &'static str,
    si_unit: &'static str,
    /// The power of L in the conversion s = k L^p / EI.
    length_power: i32,
}

const TRANSLATION: SpringKeys = SpringKeys {
    factor: "t",
    dimensionless: "kappa",
    si: "translational_stiffness",
    si_unit: "N/m",
    length_power: 3,
};

const ROTATION: SpringKeys = SpringKeys {
    factor: "r",
    dimensionless: "lambda",
    si: "rotational_stiffness",
    si_unit: "N·m/rad",
    length_power: 1,
};

fn invalid(message: String) -> EigenError {
    EigenError::InvalidParameters {
        model: "elastic".into(),
        key: None,
        message,
    }
}

/// The factor of one spring from at most one of its three forms; 0 (no
/// spring) if none is given.
fn spring_factor(
    keys: &SpringKeys,
    factor: Option<f64>,
    dimensionless: Option<f64>,
    si: Option<f64>,
    ctx: &BuildContext,
) -> Result<f64, EigenError> {
    match (factor, dimensionless, si) {
        (None, None, None) => Ok(0.0),
        (Some(f), None, None) => {
            EigenError::check_range(keys.factor, f, 0.0, 1.0, "a finite number in [0, 1]")
        }
        (None, Some(s), None) => factor_of(keys.dimensionless, s),
        (None, None, Some(k)) => {
            let (Some(ei), Some(length)) = (ctx.ei, ctx.length) else {
                return Err(invalid(format!(
                    "`{}` ({}) needs the pipe's EI and length",
                    keys.si, keys.si_unit
                )));
            };
            let k = EigenError::check_range(keys.si, k, 0.0, f64::MAX, "a finite number >= 0")?;
            let (ei, length) = pipe_scales(ei, length)?;
            let s = k * length.powi(keys.length_power) / ei;
            if !s.is_finite() {
                return Err(EigenError::OutOfRange {
                    field: keys.si.into(),
                    value: k,
                    expected: "a stiffness whose dimensionless value k L^p / EI is finite",
                });
            }
            factor_of(keys.si, s)
        }
        _ => Err(invalid(format!(
            "give at most one of `{}` (in [0, 1]), `{}` (>= 0) or `{}` ({}, >= 0)",
            keys.factor, keys.dimensionless, keys.si, keys.si_unit
        ))),
    }
}

fn build_elastic(
    params: &Params,
    ctx: &BuildContext,
) -> Result<Box<dyn BoundaryCondition>, EigenError> {
    let p: ElasticParams = parse_params("elastic", params)?;
    let t = spring_factor(&TRANSLATION, p.t, p.kappa, p.translational_stiffness, ctx)?;
    let r = spring_factor(&ROTATION, p.r, p.lambda, p.rotational_stiffness, ctx)?;
    Ok(Box::new(Elastic::from_factors(t, r)?))
}

inventory::submit! {
    BoundaryModelEntry {
        name: "elastic",
        summary: "end on a translational and a rotational spring (each: a factor, a dimensionless or an SI stiffness; a spring not given is 0)",
        params: &[
            ("t", "translational stiffness factor t = kappa/(kappa + 3), in [0, 1] (0 free, 1 no displacement); default 0"),
            ("kappa", "dimensionless translational stiffness kappa = k_t L^3/EI, >= 0 (alternative to t)"),
            ("translational_stiffness", "translational spring k_t in N/m, >= 0 (alternative to t; needs pipe.ei, pipe.length)"),
            ("r", "rotational stiffness factor r = lambda/(lambda + 3), in [0, 1] (0 no moment, 1 no rotation); default 0"),
            ("lambda", "dimensionless rotational stiffness lambda = k_r L/EI, >= 0 (alternative to r)"),
            ("rotational_stiffness", "torsion spring k_r in N·m/rad, >= 0 (alternative to r; needs pipe.ei, pipe.length)"),
        ],
        alternatives: &[
            Alternatives {
                forms: &[&["t"], &["kappa"], &["translational_stiffness"]],
                required: false,
            },
            Alternatives {
                forms: &[&["r"], &["lambda"], &["rotational_stiffness"]],
                required: false,
            },
        ],
        build: build_elastic,
    }
}
