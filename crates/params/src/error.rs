//! The keyed error of parameter reads.

use super::*;

/// serde's `unknown field` message, for a borrowed list of known keys.
pub(crate) fn unknown_key(field: &str, expected: &[&str]) -> ParamError {
    let message = if expected.is_empty() {
        format!("unknown field `{field}`, there are no fields")
    } else {
        format!(
            "unknown field `{field}`, expected {}",
            one_of(expected.iter().copied())
        )
    };
    ParamError::at(field, message)
}

/// What is wrong with a model's parameters.
///
/// `key` is the parameter the error is about (`r`, `k_star`), or `None`
/// when it is about the table as a whole (conflicting alternatives). A
/// caller names it by its full path, e.g. `boundary.top.r`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The parameter's key, relative to its table.
    pub key: Option<String>,
    /// What is wrong, one line (e.g. `invalid type: string "half", expected
    /// f64` or `unknown field `rr`, expected one of `r`, `lambda``).
    pub message: String,
}

impl ParamError {
    /// An error about the table as a whole.
    pub fn table(message: impl Into<String>) -> Self {
        Self {
            key: None,
            message: message.into(),
        }
    }

    /// An error about parameter `key`.
    pub fn at(key: &str, message: impl Into<String>) -> Self {
        Self {
            key: Some(key.to_string()),
            message: message.into(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(k) => write!(f, "{k}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ParamError {}

impl de::Error for ParamError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self::table(msg.to_string())
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        unknown_key(field, expected)
    }

    fn missing_field(field: &'static str) -> Self {
        Self::at(field, format!("missing field `{field}`"))
    }

    fn duplicate_field(field: &'static str) -> Self {
        Self::at(field, format!("duplicate field `{field}`"))
    }
}

/// serde's wording: "`a`", "`a` or `b`", "one of `a`, `b`, `c`".
pub(crate) fn one_of<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<String> = names.map(|n| format!("`{n}`")).collect();
    match names.as_slice() {
        [one] => one.clone(),
        [a, b] => format!("{a} or {b}"),
        all => format!("one of {}", all.join(", ")),
    }
}

/// `"key: "` for a keyed message, nothing otherwise: how the eigen, flow and
/// transform errors put an `InvalidParameters` key before its message.
pub fn key_prefix(key: &Option<String>) -> String {
    key.as_ref().map(|k| format!("{k}: ")).unwrap_or_default()
}
