//! Errors of term construction and model assembly.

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
    #[error("invalid parameters for term `{model}`: {message}")]
    InvalidParameters {
        /// Registered term name.
        model: String,
        /// What was wrong, naming the key.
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

/// Rejects NaN and infinities and values outside `[lo, hi]`.
pub(crate) fn check_range(
    field: &str,
    value: f64,
    lo: f64,
    hi: f64,
    expected: &'static str,
) -> Result<f64, TransformError> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(TransformError::OutOfRange {
            field: field.to_string(),
            value,
            expected,
        })
    }
}
