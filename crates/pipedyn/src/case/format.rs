//! Writing the effective case back as TOML, and dotted keys.

use super::*;

// ------------------------------------------------------------ formatting

/// Writes `[header]` and the table's values except `skip`: the keys of
/// `first` in that order, then the others sorted. Nested values are written
/// inline.
pub(super) fn write_table(
    out: &mut String,
    header: &str,
    table: &Table,
    first: &[&str],
    skip: &[&str],
) {
    if !out.is_empty() {
        out.push('\n');
    }
    let _ = writeln!(out, "[{header}]");
    let rest = table
        .keys()
        .filter(|k| !first.contains(&k.as_str()))
        .map(String::as_str);
    for key in first.iter().copied().chain(rest) {
        if skip.contains(&key) {
            continue;
        }
        if let Some(value) = table.get(key) {
            let _ = writeln!(out, "{} = {value}", key_segment(key));
        }
    }
}

/// `prefix.key`, with a non-bare key quoted.
pub(super) fn dotted(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key_segment(key)
    } else {
        format!("{prefix}.{}", key_segment(key))
    }
}

pub(super) use pipedyn_params::key_segment;
