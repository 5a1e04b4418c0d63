//! The case file's `[[terms]]` tables: extra terms of the equation of motion
//! (pipedyn_transform::term_models), each `model = "<name>"` plus the term's
//! parameters.

use std::fmt::Write as _;
use std::sync::Arc;

use pipedyn_transform::{Term, TermContext, TransformError, term_model};
use toml::{Table, Value};

use pipedyn_params::FieldPath;

use super::{CaseError, dotted, model_params, one_line, type_error, write_table};

/// The root key of the terms array.
pub(super) const TERMS_KEY: &str = "terms";

/// `terms[i]`, the case key of one table of the array.
fn item_key(i: usize) -> String {
    format!("{TERMS_KEY}[{i}]")
}

/// Builds every `[[terms]]` entry, in order (none if the key is absent).
pub(super) fn build_terms(raw: &Table, ctx: &TermContext) -> Result<Vec<Arc<dyn Term>>, CaseError> {
    let Some(value) = raw.get(TERMS_KEY) else {
        return Ok(Vec::new());
    };
    let Value::Array(items) = value else {
        return Err(type_error(
            "",
            TERMS_KEY,
            "an array of tables ([[terms]])",
            value,
        ));
    };
    let mut out = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let prefix = item_key(i);
        let Value::Table(table) = item else {
            return Err(type_error(TERMS_KEY, &format!("[{i}]"), "a table", item).rekey(&prefix));
        };
        let model = match table.get("model") {
            Some(Value::String(s)) => s.as_str(),
            Some(other) => return Err(type_error(&prefix, "model", "a string", other)),
            None => {
                return Err(CaseError::MissingKey {
                    key: dotted(&prefix, "model"),
                });
            }
        };
        let params = model_params(table, &FieldPath::of(TERMS_KEY).index(i))?;
        let term = term_model(model, &params, ctx).map_err(|e| term_error(e, &prefix))?;
        out.push(Arc::from(term));
    }
    Ok(out)
}

impl CaseError {
    /// The same `Invalid` error under another key (for array items, whose
    /// key is not a dotted path).
    fn rekey(self, key: &str) -> CaseError {
        match self {
            CaseError::Invalid { message, .. } => CaseError::Invalid {
                key: key.to_string(),
                message,
            },
            other => other,
        }
    }
}

/// Puts the case key (`terms[i].<param>`) on a term builder's error; the
/// builder's errors carry the parameter's key as data.
pub(super) fn term_error(err: TransformError, prefix: &str) -> CaseError {
    match err {
        TransformError::UnknownModel { .. } => CaseError::Invalid {
            key: dotted(prefix, "model"),
            message: one_line(&err.to_string()),
        },
        TransformError::InvalidParameters {
            model,
            key,
            message,
        } => CaseError::Invalid {
            key: match key {
                Some(k) => dotted(prefix, &k),
                None => prefix.to_string(),
            },
            // The key leads the line; the message names the term.
            message: one_line(
                &TransformError::InvalidParameters {
                    model,
                    key: None,
                    message,
                }
                .to_string(),
            ),
        },
        TransformError::OutOfRange {
            field,
            value,
            expected,
        } => CaseError::OutOfRange {
            key: dotted(prefix, &field),
            value: format!("{value:?}"),
            expected: expected.to_string(),
        },
        TransformError::InvalidBlock { .. } => CaseError::Invalid {
            key: prefix.to_string(),
            message: one_line(&err.to_string()),
        },
    }
}

/// An error of binding the terms to the basis (raised by `Case::model`),
/// keyed by the first `[[terms]]` entry of that name (a parameter's error,
/// e.g. a point support's `x0` that repeats another's, as `terms[i].x0`;
/// its message gives the value).
pub(super) fn bind_error(err: TransformError, terms: &[Arc<dyn Term>]) -> CaseError {
    if let TransformError::InvalidParameters { model, .. } = &err
        && let Some(i) = terms.iter().position(|t| t.name() == model)
    {
        return term_error(err, &item_key(i));
    }
    let key = match &err {
        TransformError::InvalidBlock { term, .. } => terms
            .iter()
            .position(|t| t.name() == term)
            .map_or_else(|| TERMS_KEY.to_string(), item_key),
        _ => TERMS_KEY.to_string(),
    };
    CaseError::Invalid {
        key,
        message: one_line(&err.to_string()),
    }
}

/// Appends the `[[terms]]` tables of `raw`, `model` first.
pub(super) fn write_terms(out: &mut String, raw: &Table) {
    let Some(Value::Array(items)) = raw.get(TERMS_KEY) else {
        return;
    };
    for item in items {
        if let Value::Table(t) = item {
            // write_table writes `[terms]`; an array item needs `[[terms]]`.
            let mut one = String::new();
            write_table(&mut one, TERMS_KEY, t, &["model"], &[]);
            let body = one
                .trim_start_matches('\n')
                .replacen("[terms]", "[[terms]]", 1);
            if !out.is_empty() {
                out.push('\n');
            }
            let _ = write!(out, "{body}");
        }
    }
}
