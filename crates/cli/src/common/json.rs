//! JSON on standard output.

use serde_json::Value;

/// Prints one JSON object on stdout.
pub fn print_json(value: Value) {
    // Embedded (the Python package): the object is handed over, not printed.
    let Some(value) = crate::embed::capture(value) else {
        return;
    };
    let text = serde_json::to_string_pretty(&value).unwrap_or_else(|_| "{}".into());
    outln!("{text}");
}

/// Serializes to JSON (infallible for our types).
pub fn to_json<T: serde::Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}
