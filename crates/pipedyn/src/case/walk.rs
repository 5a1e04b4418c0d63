//! The fixed schema's keys and typed reads of the raw table, with errors
//! naming the full dotted key.

use super::*;

// ------------------------------------------------------------ schema walk

pub(super) fn check_unknown_keys(raw: &Table) -> Result<(), CaseError> {
    unknown_in(raw, "", ROOT_KEYS)?;
    for (name, keys) in [
        ("pipe", PIPE_KEYS),
        ("fluid", FLUID_KEYS),
        ("dimensionless", DIMENSIONLESS_KEYS),
        ("boundary", BOUNDARY_KEYS),
        ("solver", SOLVER_KEYS),
    ] {
        if let Some(Value::Table(t)) = raw.get(name) {
            unknown_in(t, name, keys)?;
        }
    }
    Ok(())
}

pub(super) fn unknown_in(table: &Table, prefix: &str, known: &[&str]) -> Result<(), CaseError> {
    match table.keys().find(|k| !known.contains(&k.as_str())) {
        Some(k) => Err(CaseError::UnknownKey {
            key: dotted(prefix, k),
        }),
        None => Ok(()),
    }
}

pub(super) fn required<'a>(
    table: &'a Table,
    prefix: &str,
    key: &str,
) -> Result<&'a Value, CaseError> {
    table.get(key).ok_or_else(|| CaseError::MissingKey {
        key: dotted(prefix, key),
    })
}

pub(super) fn required_table<'a>(
    table: &'a Table,
    prefix: &str,
    key: &str,
) -> Result<&'a Table, CaseError> {
    match required(table, prefix, key)? {
        Value::Table(t) => Ok(t),
        other => Err(type_error(prefix, key, "a table", other)),
    }
}

pub(super) fn optional_table<'a>(
    table: &'a Table,
    prefix: &str,
    key: &str,
) -> Result<Option<&'a Table>, CaseError> {
    match table.get(key) {
        None => Ok(None),
        Some(Value::Table(t)) => Ok(Some(t)),
        Some(other) => Err(type_error(prefix, key, "a table", other)),
    }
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

pub(super) fn number(prefix: &str, key: &str, value: &Value) -> Result<f64, CaseError> {
    match value {
        Value::Float(f) => Ok(*f),
        Value::Integer(i) => Ok(*i as f64),
        other => Err(type_error(prefix, key, "a number", other)),
    }
}

/// A number; range checks are the consumer's (flow validates pipe and fluid).
pub(super) fn required_number(table: &Table, prefix: &str, key: &str) -> Result<f64, CaseError> {
    number(prefix, key, required(table, prefix, key)?)
}

pub(super) fn optional_number(
    table: &Table,
    prefix: &str,
    key: &str,
) -> Result<Option<f64>, CaseError> {
    table.get(key).map(|v| number(prefix, key, v)).transpose()
}

pub(super) fn optional_integer(
    table: &Table,
    prefix: &str,
    key: &str,
    lo: i64,
    hi: i64,
    expected: &str,
) -> Result<Option<usize>, CaseError> {
    match table.get(key) {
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
        key: dotted(prefix, key),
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
