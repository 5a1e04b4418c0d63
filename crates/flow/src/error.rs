//! The error type of the crate.

use pipedyn_numeric::display_number;
use pipedyn_params::key_prefix;

/// Everything that can go wrong while building or converting a flow state.
///
/// Every message names the offending input by its case-file key (`pipe.ei`,
/// `fluid.eps_g`, ...) or, for a converted value, by the argument name
/// (`u_l`, `gamma_l`, `omega`, `w`).
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum FlowError {
    /// A number outside its valid range, e.g.
    /// `pipe.ei = -1 is out of range: must be a finite number > 0`.
    #[error("{field} = {} is out of range: {expected}", display_number(*value))]
    OutOfRange {
        /// The case-file key or argument name of the value.
        field: String,
        /// The rejected value.
        value: f64,
        /// The valid range, human readable (`must be ...`).
        expected: &'static str,
    },
    /// No slip model is registered under `name`.
    #[error("unknown slip model `{name}`; known models: {}", .known.join(", "))]
    UnknownModel {
        /// The name that was asked for.
        name: String,
        /// The registered names, sorted.
        known: Vec<String>,
    },
    /// The parameters of a slip model were rejected (unknown key, missing key,
    /// wrong type, invalid value or conflicting alternatives).
    #[error(
        "invalid parameters for slip model `{model}`: {}{message}",
        key_prefix(key)
    )]
    InvalidParameters {
        /// The registered name of the model.
        model: String,
        /// The parameter it is about (`k`), or its full path once a caller
        /// has prefixed it (`fluid.slip_params.k`); `None` for the table as
        /// a whole.
        key: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// A dimensional conversion was asked of a state built from dimensionless
    /// groups only ([`TwoPhaseState::dimensionless`](crate::TwoPhaseState::dimensionless)).
    #[error(
        "this flow state was built from dimensionless groups only and has no pipe; \
         dimensional conversions need a state built with TwoPhaseState::new"
    )]
    NoPipe,
    /// A velocity-dependent slip model was asked for K without the flow
    /// conditions (mixture velocity, `pipe.inner_diameter`, inclination,
    /// gravity), e.g. for a state without a pipe.
    #[error(
        "slip model `{model}` depends on the mixture velocity and on pipe.inner_diameter, \
         the inclination and pipe.gravity; it needs a dimensional [pipe] (none is given)"
    )]
    NeedsFlow {
        /// The registered name of the model.
        model: String,
    },
    /// A Γ_l-independent quantity was asked of a velocity-dependent state,
    /// whose groups (α, β_k, γ, the time scale) vary with Γ_l.
    #[error(
        "{what} of this flow state depends on Gamma_l (its slip model `{model}` is \
         velocity-dependent); evaluate it at a Gamma_l (TwoPhaseState::operating_point)"
    )]
    VelocityDependent {
        /// What was asked for, e.g. `the time scale`.
        what: &'static str,
        /// The registered name of the slip model.
        model: String,
    },
}

impl FlowError {
    /// A parameter error of slip model `model` (its key kept as data).
    pub fn params(model: &str, err: pipedyn_params::ParamError) -> Self {
        FlowError::InvalidParameters {
            model: model.to_string(),
            key: err.key,
            message: err.message,
        }
    }

    /// Shorthand for [`FlowError::OutOfRange`].
    pub fn out_of_range(field: impl Into<String>, value: f64, expected: &'static str) -> Self {
        Self::OutOfRange {
            field: field.into(),
            value,
            expected,
        }
    }
}

/// The valid-range phrase for "finite and strictly positive".
pub(crate) const POSITIVE: &str = "must be a finite number > 0";
/// The valid-range phrase for "finite and non-negative".
pub(crate) const NON_NEGATIVE: &str = "must be a finite number >= 0";
/// The valid-range phrase for "finite".
pub(crate) const FINITE: &str = "must be a finite number";

/// Whether `value` is finite and > 0.
pub(crate) fn is_positive(value: f64) -> bool {
    value.is_finite() && value > 0.0
}

/// `Ok(value)` if `value` is finite and > 0.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, FlowError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FlowError::out_of_range(field, value, POSITIVE))
    }
}

/// `Ok(value)` if `value` is finite and >= 0.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<f64, FlowError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(FlowError::out_of_range(field, value, NON_NEGATIVE))
    }
}

/// `Ok(value)` if `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, FlowError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(FlowError::out_of_range(field, value, FINITE))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_range_message_names_field_value_and_range() {
        let err = positive("pipe.ei", -1.0).unwrap_err();
        assert_eq!(
            err.to_string(),
            "pipe.ei = -1 is out of range: must be a finite number > 0"
        );
    }

    #[test]
    fn helpers_reject_non_finite_values() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(positive("x", bad).is_err());
            assert!(non_negative("x", bad).is_err());
            assert!(finite("x", bad).is_err());
        }
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert!(positive("x", 0.0).is_err());
        assert!(non_negative("x", -0.5).is_err());
        assert_eq!(finite("x", -0.5), Ok(-0.5));
    }

    #[test]
    fn unknown_model_lists_known_names() {
        let err = FlowError::UnknownModel {
            name: "foo".into(),
            known: vec!["homogeneous".into(), "monette-pettigrew".into()],
        };
        assert_eq!(
            err.to_string(),
            "unknown slip model `foo`; known models: homogeneous, monette-pettigrew"
        );
    }
}
