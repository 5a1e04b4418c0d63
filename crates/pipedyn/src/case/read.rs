//! Reading a case file's text and parsing its TOML, with positions and
//! one-line messages.

use super::*;

/// Largest case file read, in bytes (16 MiB; the paper's case is 1 KiB).
pub const MAX_CASE_FILE_BYTES: u64 = crate::input_file::MAX_INPUT_FILE_BYTES;

/// Reads a case file's text: a regular file of at most
/// [`MAX_CASE_FILE_BYTES`] (not a directory, device or pipe, which could
/// block or never end), read with that cap even if the file grows meanwhile
/// ([`crate::input_file::read_text`]).
pub(super) fn read_case_text(path: &Path) -> Result<String, CaseError> {
    crate::input_file::read_text(path, "a case file").map_err(|message| CaseError::Io {
        path: path.to_path_buf(),
        message,
    })
}

pub(super) fn one_line(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

pub(super) fn parse_document(src: &str) -> Result<Table, CaseError> {
    src.parse().map_err(|e| parse_error(src, &e))
}

pub(super) fn parse_error(src: &str, err: &toml::de::Error) -> CaseError {
    let message = one_line(err.message().trim());
    let message = match err.span() {
        Some(span) => {
            let (line, column) = line_column(src, span.start);
            format!("TOML parse error at line {line}, column {column}: {message}")
        }
        None => format!("TOML parse error: {message}"),
    };
    CaseError::Parse { message }
}

/// 1-based line and column (in characters) of a byte offset.
pub(super) fn line_column(src: &str, offset: usize) -> (usize, usize) {
    let bytes = src.as_bytes();
    let before = &bytes[..offset.min(bytes.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    let column = before[start..]
        .iter()
        .filter(|&&b| (b & 0xC0) != 0x80)
        .count()
        + 1;
    (line, column)
}
