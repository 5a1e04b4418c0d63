//! Standard output and standard error that never panic, and messages cut
//! to a bounded length.
//!
//! `println!` panics when stdout is a closed pipe (`pipedyn sweep | head -1`)
//! or a full disk (`> /dev/full`). Every line the command prints goes through
//! [`out!`] / [`outln!`] instead: the first write error is remembered, later
//! writes are skipped, and `main` turns the error into the exit status at the
//! end ([`stdout_status`]): a closed pipe ends quietly with the command's own
//! code (as ripgrep does), any other error is one line on stderr and exit 3.
//! Writes to stderr ignore errors: there is nowhere left to report them.

use std::fmt;
use std::io::{self, Write};
use std::sync::Mutex;

/// The first stdout write error, if any.
static STDOUT_ERROR: Mutex<Option<io::ErrorKind>> = Mutex::new(None);
static STDOUT_MESSAGE: Mutex<String> = Mutex::new(String::new());

/// Writes to stdout; see the module docs.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::stdio::write_stdout(format_args!($($arg)*))
    };
}

/// Writes a line to stdout; see the module docs.
macro_rules! outln {
    () => {
        $crate::stdio::write_stdout(format_args!("\n"))
    };
    ($($arg:tt)*) => {
        $crate::stdio::write_stdout(format_args!("{}\n", format_args!($($arg)*)))
    };
}

/// Writes `args` to stdout unless an earlier write failed; remembers the
/// first failure.
pub fn write_stdout(args: fmt::Arguments<'_>) {
    let Ok(mut failed) = STDOUT_ERROR.lock() else {
        return;
    };
    if failed.is_some() {
        return;
    }
    if let Err(e) = io::stdout().lock().write_fmt(args) {
        *failed = Some(e.kind());
        if let Ok(mut m) = STDOUT_MESSAGE.lock() {
            *m = e.to_string();
        }
    }
}

/// How writing stdout went, after a final flush.
#[derive(Debug, PartialEq)]
pub enum StdoutStatus {
    /// Everything was written.
    Ok,
    /// The reader went away (closed pipe): end quietly.
    Closed,
    /// Another write error (full disk, I/O error), with its message.
    Failed(String),
}

/// Flushes stdout and reports the first write error.
pub fn stdout_status() -> StdoutStatus {
    let Ok(mut failed) = STDOUT_ERROR.lock() else {
        return StdoutStatus::Failed("stdout lock poisoned".into());
    };
    if failed.is_none()
        && let Err(e) = io::stdout().lock().flush()
    {
        *failed = Some(e.kind());
        if let Ok(mut m) = STDOUT_MESSAGE.lock() {
            *m = e.to_string();
        }
    }
    match *failed {
        None => StdoutStatus::Ok,
        Some(io::ErrorKind::BrokenPipe) => StdoutStatus::Closed,
        Some(_) => {
            StdoutStatus::Failed(STDOUT_MESSAGE.lock().map(|m| m.clone()).unwrap_or_default())
        }
    }
}

/// Writes one line to stderr, ignoring errors.
pub fn stderr_line(line: &str) {
    let mut e = io::stderr().lock();
    let _ = writeln!(e, "{line}");
    let _ = e.flush();
}

/// Echoed values longer than this many characters are cut (a 50 MB model
/// name is not repeated whole).
pub const ECHO_MAX_CHARS: usize = 80;

/// Joins the lines of a message with `; ` (each line trimmed, empty lines
/// dropped), so that a multi-line error text (an I/O error, a clap message)
/// stays on one stderr line. Unlike the case parser's escaping of control
/// characters in echoed user input, this keeps a message readable.
pub fn join_lines(s: &str) -> String {
    s.split(['\n', '\r'])
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

/// Warnings of this run not yet printed (see [`warn`]).
static HELD_WARNINGS: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// Holds a warning line for stderr until the run ends: `main` prints the
/// warnings after a run that succeeded ([`print_held_warnings`]) and drops
/// them when it fails, so that a failed run's stderr is its one error line
/// (issue 24 class 11: a tolerance warning followed by a write error made
/// two lines). Cost notes and progress are not warnings and appear at once.
pub fn warn(msg: &str) {
    if let Ok(mut held) = HELD_WARNINGS.lock() {
        held.push(format!("warning: {}", bounded(msg)));
    }
}

/// Prints the warnings [`warn`] held, in order, and forgets them.
pub fn print_held_warnings() {
    let held = HELD_WARNINGS
        .lock()
        .map(|mut h| std::mem::take(&mut *h))
        .unwrap_or_default();
    for line in held {
        stderr_line(&line);
    }
}

/// Forgets the warnings [`warn`] held (the run failed; its error says why).
pub fn drop_held_warnings() {
    if let Ok(mut held) = HELD_WARNINGS.lock() {
        held.clear();
    }
}

/// A whole message longer than this many characters is cut.
pub const MESSAGE_MAX_CHARS: usize = 480;

/// `s` cut to `max` characters, with `…` marking the cut.
pub fn elide(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        return s.to_string();
    }
    let mut out: String = s.chars().take(max.saturating_sub(1)).collect();
    out.push('…');
    out
}

/// A message fit for one stderr line: on one line, every quoted value
/// (between backticks, double quotes, or single quotes that open after a
/// space) cut to [`ECHO_MAX_CHARS`], any other run without spaces cut
/// likewise, and the whole cut to [`MESSAGE_MAX_CHARS`].
pub fn bounded(msg: &str) -> String {
    let msg = join_lines(msg);
    let mut out = String::new();
    let mut rest = msg.as_str();
    let mut prev = ' ';
    while let Some((i, q)) = rest.char_indices().find(|&(i, c)| {
        let before = if i == 0 {
            prev
        } else {
            rest[..i].chars().next_back().unwrap_or(' ')
        };
        c == '`' || c == '"' || (c == '\'' && !before.is_alphanumeric())
    }) {
        out.push_str(&rest[..=i]);
        let after = &rest[i + 1..];
        match after.find(q) {
            Some(close) => {
                out.push_str(&elide(&after[..close], ECHO_MAX_CHARS));
                out.push(q);
                rest = &after[close + 1..];
                prev = q;
            }
            None => {
                rest = after;
                prev = q;
            }
        }
        if out.len() > 4 * MESSAGE_MAX_CHARS {
            break;
        }
    }
    out.push_str(rest);
    let words: Vec<String> = out
        .split(' ')
        .map(|w| elide(w, ECHO_MAX_CHARS + 2))
        .collect();
    elide(&words.join(" "), MESSAGE_MAX_CHARS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_bounded_and_keep_short_values() {
        let short = "unknown model `hinged` for boundary.top.model";
        assert_eq!(bounded(short), short);
        let long = format!(
            "unknown model `{}` for boundary.top.model",
            "x".repeat(10_000)
        );
        let b = bounded(&long);
        assert!(b.chars().count() < 140, "{b}");
        assert!(b.ends_with("…` for boundary.top.model"), "{b}");
        // An apostrophe inside a word is not a quote.
        let text = format!("the paper's value '{}'", "y".repeat(200));
        let b = bounded(&text);
        assert!(b.starts_with("the paper's value 'yyy"), "{b}");
        assert!(b.chars().count() < 110, "{b}");
        assert_eq!(bounded("a\nb"), "a; b");
        assert!(bounded(&"z ".repeat(5000)).chars().count() <= MESSAGE_MAX_CHARS);
    }
}
