//! JSON on standard output.

use serde_json::Value;

/// Prints one JSON object on stdout.
pub fn print_json(value: Value) {
    let text = serde_json::to_string_pretty(&value).unwrap_or_else(|_| "{}".into());
    outln!("{text}");
}

/// Prints `head`, an object, with the array `items` under `key`, as
/// [`print_json`] would print `head` with `key` set to that array (same
/// bytes: keys sorted, two-space indent), but writing one item at a time:
/// a large array (a sweep's points) never exists as one `Value` or one
/// `String` (issue 24, class 3; that took 754 MB for 75001 points).
pub fn print_json_streaming<T: serde::Serialize>(head: Value, key: &str, items: &[T]) {
    write_json_streaming(head, key, items, &mut |s| out!("{s}"));
}

/// [`print_json_streaming`] to `emit`, a piece of text at a time.
fn write_json_streaming<T: serde::Serialize>(
    head: Value,
    key: &str,
    items: &[T],
    emit: &mut dyn FnMut(&str),
) {
    let Value::Object(mut map) = head else {
        let text = serde_json::to_string_pretty(&head).unwrap_or_else(|_| "{}".into());
        return emit(&format!("{text}\n"));
    };
    // A placeholder takes the array's place among the sorted keys.
    map.insert(key.into(), Value::Null);
    let pretty = |v: &Value| serde_json::to_string_pretty(v).unwrap_or_else(|_| "null".into());
    emit("{\n");
    let n = map.len();
    for (i, (k, v)) in map.iter().enumerate() {
        emit(&format!("  {}: ", Value::String(k.clone())));
        if k == key {
            if items.is_empty() {
                emit("[]");
            } else {
                emit("[\n");
                for (j, item) in items.iter().enumerate() {
                    let text = indented(&pretty(&to_json(item)), "    ");
                    let sep = if j + 1 < items.len() { "," } else { "" };
                    emit(&format!("    {text}{sep}\n"));
                }
                emit("  ]");
            }
        } else {
            emit(&indented(&pretty(v), "  "));
        }
        emit(if i + 1 < n { ",\n" } else { "\n" });
    }
    emit("}\n");
}

/// `text` with every line after the first prefixed by `pad`.
fn indented(text: &str, pad: &str) -> String {
    text.replace('\n', &format!("\n{pad}"))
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

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn streaming_prints_the_same_bytes_as_the_whole_value() {
        let items = vec![
            json!({"b": [1, {"z": null, "a": 2.5}], "a": "x"}),
            json!([]),
            json!({}),
        ];
        for items in [items.clone(), Vec::new()] {
            let head = json!({"zeta": {"q": [1, 2]}, "alpha": 1, "files": {}, "m": []});
            let mut whole = head.clone();
            whole["points"] = Value::Array(items.clone());
            let expected = format!("{}\n", serde_json::to_string_pretty(&whole).unwrap());
            let mut got = String::new();
            write_json_streaming(head, "points", &items, &mut |s| got.push_str(s));
            assert_eq!(got, expected);
        }
    }
}
