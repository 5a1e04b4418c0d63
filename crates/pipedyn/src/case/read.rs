//! Reading a case file's text and parsing its TOML, with positions and
//! one-line messages.

use super::*;

/// Largest case file read, in bytes (16 MiB; the paper's case is 1 KiB).
pub const MAX_CASE_FILE_BYTES: u64 = 16 << 20;

/// Reads a case file's text: a regular file of at most
/// [`MAX_CASE_FILE_BYTES`] (not a directory, device or pipe, which could
/// block or never end), read with that cap even if the file grows meanwhile.
pub(super) fn read_case_text(path: &Path) -> Result<String, CaseError> {
    use std::io::Read as _;
    let io = |message: String| CaseError::Io {
        path: path.to_path_buf(),
        message,
    };
    let meta = std::fs::metadata(path).map_err(|e| io(e.to_string()))?;
    if !meta.is_file() {
        return Err(io(
            "not a regular file (a directory, device or pipe cannot be a case file)".into(),
        ));
    }
    let too_big = || {
        io(format!(
            "larger than the limit of {MAX_CASE_FILE_BYTES} bytes (16 MiB)"
        ))
    };
    if meta.len() > MAX_CASE_FILE_BYTES {
        return Err(too_big());
    }
    let file = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(MAX_CASE_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io(e.to_string()))?;
    if bytes.len() as u64 > MAX_CASE_FILE_BYTES {
        return Err(too_big());
    }
    String::from_utf8(bytes).map_err(|_| io("not UTF-8 text".into()))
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
