//! Running a subcommand in-process and taking its JSON object, for
//! embedding the command in another program (the Python package).
//!
//! Every analysis of the command line is available this way with exactly
//! the numbers `pipedyn <subcommand> --json` prints, because it is the same
//! code: the subcommand runs as usual, and its one JSON object is handed
//! back instead of being printed. A case can come from TOML text instead of
//! a file.
//!
//! [`sweep_flat`] is the one analysis with a second, array-shaped entry: a
//! long sweep is dominated by building and parsing its JSON, so it hands
//! back flat numbers computed by the very function `pipedyn sweep` uses
//! (`pipedyn::sweep::sweep`, then `SweepReport::arrays`).

use std::cell::RefCell;

use clap::Parser;
use serde_json::Value;

use crate::Cli;
use crate::common::{CaseArgs, CliError, EXIT_INPUT};
use crate::stdio::join_lines;
use pipedyn::map::MAX_VALUES;
use pipedyn::stability::MAX_GAMMA_L;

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

/// Stores `value` if this thread captures output and gives it back if not
/// (the caller prints it).
pub(crate) fn capture(value: Value) -> Option<Value> {
    CAPTURE.with(|c| match c.borrow_mut().as_mut() {
        Some(slot) => {
            *slot = Some(value);
            None
        }
        None => Some(value),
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

impl From<CliError> for EmbedError {
    fn from(e: CliError) -> Self {
        EmbedError {
            code: e.code(),
            message: join_lines(e.message()),
        }
    }
}

/// The first error line of a rejected command line, as an input error.
fn parse_error(e: &clap::Error) -> EmbedError {
    let text = e.render().to_string();
    EmbedError {
        code: EXIT_INPUT,
        message: join_lines(text.lines().next().unwrap_or("invalid arguments"))
            .trim_start_matches("error: ")
            .to_string(),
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
    let cli = Cli::try_parse_from(&argv).map_err(|e| parse_error(&e))?;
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
        Err(e) => Err(e.into()),
    }
}

/// The case flags alone (`--case`, `--set`), parsed as the subcommands do.
#[derive(clap::Parser, Debug)]
#[command(name = "pipedyn sweep")]
struct CaseOnly {
    #[command(flatten)]
    case: CaseArgs,
}

/// A sweep as flat numbers: what `pipedyn sweep --no-events --json` reports
/// as `points[i].orders[j].re / .im`, without the JSON.
#[derive(Clone, Debug, PartialEq)]
pub struct FlatSweep {
    /// Number of orders per point (`--orders`, default `solver.orders`).
    pub orders: usize,
    /// Re ω, Im ω (–) of order j at point i at `2 (i·orders + j)` and the
    /// next index (row-major, interleaved: complex128 when reinterpreted).
    /// NaN where a point failed or has fewer orders (the JSON's missing
    /// entries).
    pub omega: Vec<f64>,
    /// The failed points: index into the grid and the solver's message
    /// (the JSON's `points[i].error`).
    pub failed: Vec<(usize, String)>,
    /// The error estimate of order j at point i at `i·orders + j` (the
    /// JSON's `points[i].orders[j].error_estimate`; docs/model.md §17),
    /// NaN where none could be made; empty unless asked for.
    pub errors: Vec<f64>,
}

/// Runs the computation of `pipedyn sweep --gamma-l <gamma> --no-events
/// [--orders K] <case_args…>` in-process and returns its frequencies as flat
/// numbers (see [`FlatSweep`]); the same values `--json` prints, bit for bit.
///
/// `case_args` are the case flags (`--case FILE`, `--set KEY=VALUE`);
/// `case_toml`, if given, is the case text used when there is no `--case`.
/// Γ_l values must be finite, in [0, 1e6], at most 100000 of them (the
/// limits of `--gamma-l`).
///
/// # Errors
///
/// [`EmbedError`] code 2 for bad input (case, grid, `orders`), code 3 if the
/// case cannot be discretized. A point whose solve fails is not an error:
/// it is NaN and listed in [`FlatSweep::failed`].
pub fn sweep_flat(
    case_args: &[String],
    case_toml: Option<&str>,
    gamma: &[f64],
    orders: Option<usize>,
    estimate: bool,
) -> Result<FlatSweep, EmbedError> {
    let mut argv = vec!["pipedyn sweep".to_string()];
    argv.extend(case_args.iter().cloned());
    let parsed = <CaseOnly as Parser>::try_parse_from(&argv).map_err(|e| parse_error(&e))?;
    let input = |m: String| EmbedError {
        code: EXIT_INPUT,
        message: m,
    };
    if gamma.is_empty() || gamma.len() > MAX_VALUES {
        return Err(input(format!(
            "gamma_l has {} values: must have 1 to {MAX_VALUES}",
            gamma.len()
        )));
    }
    if let Some((i, g)) = gamma
        .iter()
        .enumerate()
        .find(|(_, g)| !(g.is_finite() && (0.0..=MAX_GAMMA_L).contains(*g)))
    {
        return Err(input(format!(
            "gamma_l[{i}] = {g} is out of range: values must be in [0, {MAX_GAMMA_L:e}]"
        )));
    }
    let _reset = Reset;
    INLINE_CASE.with(|c| *c.borrow_mut() = case_toml.map(str::to_string));
    crate::progress::set_quiet(true);
    let mut loaded = parsed.case.load()?;
    let case = &loaded.case;
    let k = orders.unwrap_or(case.orders());
    // The limits of `sweep --orders` (common::order_count, then solver.modes).
    if !(1..=200).contains(&k) || k > case.n_w() {
        return Err(input(format!(
            "--orders = {k} is out of range: must be an integer in [1, {}] (solver.modes)",
            case.n_w().min(200)
        )));
    }
    // The computation of `sweep --json` (`pipedyn::sweep::sweep`), without
    // events, estimated only if asked.
    loaded.estimate = estimate;
    let options = pipedyn::sweep::SweepOptions {
        gamma_l: gamma.to_vec(),
        orders: Some(k),
        events: false,
    };
    let report = pipedyn::sweep::sweep(&loaded, &options, None).map_err(CliError::from)?;
    let arrays = report.arrays();
    let omega = arrays.omega.iter().flat_map(|w| [w.re, w.im]).collect();
    let (failed, errors) = (arrays.failed, arrays.errors);
    Ok(FlatSweep {
        orders: k,
        omega,
        failed,
        errors,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    /// The flat route against `sweep --json` (the JSON route's own numbers):
    /// bit for bit, with an override, fewer orders than the case's and NaN
    /// nowhere.
    #[test]
    fn sweep_flat_equals_sweep_json_bit_for_bit() {
        let case = args(&["--set", "fluid.eps_g=0.9"]);
        let grid = [0.0, 3.5, 7.0, 12.25];
        let flat = sweep_flat(&case, None, &grid, Some(3), true).expect("a valid sweep");
        let mut cmd = args(&["sweep", "--gamma-l", "0,3.5,7,12.25", "--orders", "3"]);
        cmd.push("--no-events".into());
        cmd.extend(case);
        let json = run_json(&cmd, None).expect("a valid sweep");
        assert_eq!(flat.orders, 3);
        assert!(flat.failed.is_empty());
        let points = json["points"].as_array().expect("points");
        assert_eq!(flat.omega.len(), 2 * 3 * points.len());
        for (i, p) in points.iter().enumerate() {
            for (j, o) in p["orders"].as_array().expect("orders").iter().enumerate() {
                let re = o["re"].as_f64().expect("re");
                let im = o["im"].as_f64().expect("im");
                assert_eq!(flat.omega[2 * (i * 3 + j)].to_bits(), re.to_bits());
                assert_eq!(flat.omega[2 * (i * 3 + j) + 1].to_bits(), im.to_bits());
                // The estimates too (issue 22).
                let e = o["error_estimate"].as_f64().expect("an estimate");
                assert_eq!(flat.errors[i * 3 + j].to_bits(), e.to_bits());
            }
        }
    }

    #[test]
    fn sweep_flat_rejects_bad_input_as_code_2_naming_it() {
        let e = sweep_flat(&[], None, &[1.0, -1.0], None, false).expect_err("negative Γ_l");
        assert_eq!(e.code, 2);
        assert!(e.message.contains("gamma_l[1]"), "{e}");
        let e = sweep_flat(&[], None, &[f64::NAN], None, false).expect_err("NaN");
        assert_eq!(e.code, 2);
        let e = sweep_flat(&[], None, &[], None, false).expect_err("empty");
        assert!(e.message.contains("gamma_l has 0 values"), "{e}");
        let e = sweep_flat(&[], None, &[1.0], Some(11), false).expect_err("more orders than N_W");
        assert!(e.message.contains("--orders = 11"), "{e}");
        let e = sweep_flat(
            &args(&["--set", "fluid.eps_g=2"]),
            None,
            &[1.0],
            None,
            false,
        )
        .expect_err("bad case");
        assert!(e.code == 2 && e.message.contains("fluid.eps_g"), "{e}");
        let e = sweep_flat(&args(&["--bogus"]), None, &[1.0], None, false).expect_err("bad flag");
        assert_eq!(e.code, 2);
    }

    #[test]
    fn sweep_flat_uses_the_inline_case_text() {
        let text = "[dimensionless]\nthis is not a case";
        let e = sweep_flat(&[], Some(text), &[1.0], None, false).expect_err("bad TOML");
        assert_eq!(e.code, 2);
    }
}
