//! Errors of term construction and model assembly.

use pipedyn_params::{RangeError, key_prefix};
use thiserror::Error;

/// Everything that can go wrong while building a [`Term`](crate::Term) from
/// its parameters or binding terms into a
/// [`TruncatedModel`](crate::TruncatedModel). Messages name the offending
/// parameter (case-file key below `[[terms]]`) and its valid range.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum TransformError {
    /// A parameter is NaN, infinite or outside its valid range.
    #[error("{field} = {value:?} is out of range: must be {expected}")]
    OutOfRange {
        /// Parameter key, e.g. `k_star`.
        field: String,
        /// The rejected value.
        value: f64,
        /// Human-readable valid range.
        expected: &'static str,
    },
    /// No term is registered under this name.
    #[error("unknown term `{name}`; known terms: {}", known.join(", "))]
    UnknownModel {
        /// The name asked for.
        name: String,
        /// Registered names, sorted.
        known: Vec<String>,
    },
    /// A term's parameter table did not parse (unknown key, wrong type,
    /// missing or conflicting alternatives).
    #[error("invalid parameters for term `{model}`: {}{message}", key_prefix(key))]
    InvalidParameters {
        /// Registered term name.
        model: String,
        /// The parameter it is about (`k_star`), or its full path once a
        /// caller has prefixed it; `None` for the table as a whole.
        key: Option<String>,
        /// What was wrong.
        message: String,
    },
    /// A term cannot act on this basis or returned an unusable block (wrong
    /// size, non-finite entries, a declared symmetry that does not hold).
    #[error("term `{term}`: {message}")]
    InvalidBlock {
        /// Registered term name.
        term: String,
        /// What is wrong.
        message: String,
    },
}

impl TransformError {
    /// A parameter error of term `model` (its key kept as data).
    pub fn params(model: &str, err: pipedyn_params::ParamError) -> Self {
        TransformError::InvalidParameters {
            model: model.to_string(),
            key: err.key,
            message: err.message,
        }
    }
}

impl RangeError for TransformError {
    fn out_of_range(field: String, value: f64, expected: &'static str) -> Self {
        TransformError::OutOfRange {
            field,
            value,
            expected,
        }
    }
}
