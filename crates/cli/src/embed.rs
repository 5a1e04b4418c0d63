//! Running a subcommand in-process and taking its JSON object, for
//! embedding the command in another program (the Python package).
//!
//! Every analysis of the command line is available this way with exactly
//! the numbers `pipedyn <subcommand> --json` prints, because it is the same
//! code: the subcommand runs as usual, and its one JSON object is handed
//! back instead of being printed. A case can come from TOML text instead of
//! a file.

use std::cell::RefCell;

use clap::Parser;
use serde_json::Value;

use crate::Cli;
use crate::common::{CliError, EXIT_INPUT, one_line};

thread_local! {
    /// The JSON object of the subcommand running on this thread, when
    /// captured (None: print as usual).
    static CAPTURE: RefCell<Option<Option<Value>>> = const { RefCell::new(None) };
    /// Case-file text used instead of the built-in case when `--case` is
    /// not given.
    static INLINE_CASE: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Why an embedded run failed: the command's exit code (2 bad input, 3 a
/// failed computation) and its one-line message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EmbedError {
    /// The exit code the command line would have returned.
    pub code: u8,
    /// The one-line message it would have printed (without `error: `).
    pub message: String,
}

impl std::fmt::Display for EmbedError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for EmbedError {}

/// Stores `value` if this thread captures output; returns false if not
/// (the caller prints it).
pub(crate) fn capture(value: &Value) -> bool {
    CAPTURE.with(|c| match c.borrow_mut().as_mut() {
        Some(slot) => {
            *slot = Some(value.clone());
            true
        }
        None => false,
    })
}

/// The inline case text of this thread, if any.
pub(crate) fn inline_case() -> Option<String> {
    INLINE_CASE.with(|c| c.borrow().clone())
}

/// Restores the thread-local state however the run ends.
struct Reset;

impl Drop for Reset {
    fn drop(&mut self) {
        CAPTURE.with(|c| *c.borrow_mut() = None);
        INLINE_CASE.with(|c| *c.borrow_mut() = None);
    }
}

/// Runs `pipedyn <args…> --json` in-process and returns its JSON object.
///
/// `args` are the subcommand and its flags, as on the command line
/// (without the program name and without `--json`). `case_toml`, if given,
/// is the case-file text used when `args` has no `--case`.
///
/// # Errors
///
/// [`EmbedError`] with code 2 for bad input (including flags the parser
/// rejects) and 3 for a failed computation, with the command's message.
/// A subcommand that writes files (`--out`, `--plot`) writes them as usual.
pub fn run_json(args: &[String], case_toml: Option<&str>) -> Result<Value, EmbedError> {
    let mut argv = vec!["pipedyn".to_string()];
    argv.extend(args.iter().cloned());
    argv.push("--json".into());
    let cli = Cli::try_parse_from(&argv).map_err(|e| {
        let text = e.render().to_string();
        EmbedError {
            code: EXIT_INPUT,
            message: one_line(text.lines().next().unwrap_or("invalid arguments"))
                .trim_start_matches("error: ")
                .to_string(),
        }
    })?;
    let _reset = Reset;
    CAPTURE.with(|c| *c.borrow_mut() = Some(None));
    INLINE_CASE.with(|c| *c.borrow_mut() = case_toml.map(str::to_string));
    // Embedded: no progress lines or cost notes on the host's stderr.
    crate::progress::set_quiet(true);
    let result: Result<u8, CliError> = crate::dispatch(&cli);
    let captured = CAPTURE.with(|c| c.borrow_mut().take().flatten());
    match result {
        Ok(_) => captured.ok_or_else(|| EmbedError {
            code: 3,
            message: "the subcommand produced no JSON object".into(),
        }),
        Err(e) => Err(EmbedError {
            code: e.code(),
            message: one_line(e.message()),
        }),
    }
}
