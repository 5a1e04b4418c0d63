//! Typed reads of raw values the schema structs leave to the builders
//! (model names, integers whose range the builder knows), and the type
//! error wording shared with [`super::de`].

use super::*;

pub(super) fn required<'a>(
    table: &'a Table,
    prefix: &str,
    key: &str,
) -> Result<&'a Value, CaseError> {
    table.get(key).ok_or_else(|| CaseError::MissingKey {
        key: dotted(prefix, key),
    })
}

pub(super) fn required_string<'a>(
    table: &'a Table,
    prefix: &str,
    key: &str,
) -> Result<&'a str, CaseError> {
    match required(table, prefix, key)? {
        Value::String(s) => Ok(s),
        other => Err(type_error(prefix, key, "a string", other)),
    }
}

/// An optional integer in `[lo, hi]`; `expected` gives the range.
pub(super) fn optional_integer(
    value: Option<&Value>,
    prefix: &str,
    key: &str,
    lo: i64,
    hi: i64,
    expected: &str,
) -> Result<Option<usize>, CaseError> {
    match value {
        None => Ok(None),
        Some(Value::Integer(i)) if (lo..=hi).contains(i) => usize::try_from(*i)
            .map(Some)
            .map_err(|_| out_of_range(prefix, key, i.to_string(), expected)),
        Some(Value::Integer(i)) => Err(out_of_range(prefix, key, i.to_string(), expected)),
        Some(Value::Float(f)) => Err(CaseError::Invalid {
            key: dotted(prefix, key),
            message: format!(
                "must be {expected}, found the float {f:?} (write integers without a decimal point)"
            ),
        }),
        Some(other) => Err(type_error(prefix, key, "an integer", other)),
    }
}

pub(super) fn out_of_range(prefix: &str, key: &str, value: String, expected: &str) -> CaseError {
    CaseError::OutOfRange {
        key: dotted(prefix, key),
        value,
        expected: expected.to_string(),
    }
}

pub(super) fn type_error(prefix: &str, key: &str, expected: &str, found: &Value) -> CaseError {
    type_error_keyed(dotted(prefix, key), expected, found)
}

/// A value of the wrong type at `path`.
pub(super) fn type_error_at(path: &FieldPath, expected: &str, found: &Value) -> CaseError {
    type_error_keyed(path.to_string(), expected, found)
}

fn type_error_keyed(key: String, expected: &str, found: &Value) -> CaseError {
    let shown = match found {
        Value::Table(_) => String::new(),
        Value::Array(a) => format!(" of length {}", a.len()),
        scalar => {
            let text = one_line(&scalar.to_string());
            if text.chars().count() > 40 {
                let cut: String = text.chars().take(40).collect();
                format!(" {cut}…")
            } else {
                format!(" {text}")
            }
        }
    };
    CaseError::Invalid {
        key,
        message: format!("must be {expected}, found {}{shown}", article(found)),
    }
}

pub(super) fn article(value: &Value) -> String {
    let t = value.type_str();
    if t.starts_with(['a', 'e', 'i', 'o', 'u']) {
        format!("an {t}")
    } else {
        format!("a {t}")
    }
}
