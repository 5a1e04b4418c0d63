//! JSON on standard output.

use serde_json::Value;

/// Prints one JSON object on stdout.
pub fn print_json(value: Value) {
    let text = serde_json::to_string_pretty(&value).unwrap_or_else(|_| "{}".into());
    outln!("{text}");
}

/// Serializes to JSON (infallible for our types).
pub fn to_json<T: serde::Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

/// A report's JSON with the `command` field the command line adds (the
/// report's own fields are its serde form, `pipedyn::…::…Report`).
pub fn command_json<T: serde::Serialize>(command: &str, report: &T) -> Value {
    let mut v = to_json(report);
    if let Some(obj) = v.as_object_mut() {
        obj.insert("command".into(), Value::String(command.into()));
    }
    v
}
