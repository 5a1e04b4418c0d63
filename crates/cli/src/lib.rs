//! # pipedyn-cli: the `pipedyn` command as a library
//!
//! Linear dynamics and stability of a vertical pipe conveying gas–liquid
//! two-phase flow (after Fu et al., J. Mar. Sci. Eng. 2025, 13, 1524) from
//! the command line. See `pipedyn --help`.
//!
//! The command is a library so that a user's own binary can link extra
//! plugin crates (boundary models, slip models, terms) and still be the full
//! `pipedyn` command. Plugins register through `inventory` at link time, and
//! the linker drops a crate that nothing references, so the binary names
//! each plugin crate:
//!
//! ```text
//! use my_plugins as _;
//! fn main() -> std::process::ExitCode {
//!     pipedyn_cli::main()
//! }
//! ```

#[macro_use]
mod stdio;
mod alloc;
mod animate;
mod commands;
mod common;
mod outputs;
mod plot;
mod progress;
mod runtime;

use std::process::ExitCode;

use clap::error::ErrorKind;
use clap::{CommandFactory, Parser, Subcommand};

use crate::common::CliError;
use crate::stdio::{StdoutStatus, bounded, stderr_line, stdout_status};

/// A refused allocation is exit 3 with one line and no temporary file
/// left, not an abort ([`alloc::Guarded`]); in the library, so that a
/// binary with plugin crates gets it too.
#[global_allocator]
static ALLOCATOR: alloc::Guarded = alloc::Guarded;

const ABOUT: &str = "Linear dynamics and stability of a vertical pipe conveying gas–liquid two-phase flow \
(Fu et al., J. Mar. Sci. Eng. 2025, 13, 1524)";

const LONG_ABOUT: &str = "\
Linear dynamics and stability of a vertical pipe conveying gas–liquid two-phase flow
(Fu et al., J. Mar. Sci. Eng. 2025, 13, 1524), with rotationally restrained ends.

Every analysis subcommand reads a case file (--case FILE, TOML in SI units or with a
[dimensionless] table; default: the paper's pipe of Table 3, built in), applies --set
KEY=VALUE overrides, prints an aligned table, or exactly one JSON object with --json.
`pipedyn plugins` lists the boundary models, slip models and terms a case can name.

Units: Γ_l is the dimensionless liquid velocity (the paper's \"flow velocity\") and is
shown with U_l in m/s; ω is the dimensionless complex frequency of w̄ ∝ e^(iωτ)
(Re ω: frequency, also in Hz; Im ω < 0: growth, also in 1/s); τ is dimensionless time
(also in s); x is x/L. Dimensionless quantities are marked (–).";

const AFTER_HELP: &str = "\
Exit codes:
  0  success
  1  reproduce: some entry is outside its tolerance
  2  bad input: missing or malformed file, unknown key or model, value out of range,
     malformed range, unusable output path or one naming an input file, an input
     file that is not a regular file of at most 16 MiB, an output whose estimated
     memory is above the limit of 2 GiB (one line on stderr; no file is written)
  3  a computation failed (e.g. the eigensolver did not converge), the system refused
     memory, or an output file or standard output could not be written (no output
     file is left behind: files are renamed into place only after stdout is written;
     warnings are printed only after a run that succeeded, so an error is one line)
  130  interrupted by SIGINT or SIGTERM (temporary files removed, no output written)

Examples:
  pipedyn reproduce --out results
  pipedyn critical --set fluid.eps_g=0.9
  pipedyn sweep --gamma-l 0:15:0.02 --plot fig.svg --argand argand.svg
  pipedyn map --x boundary.top.r=0:1:0.05 --y boundary.bottom.r=0:1:0.05 --plot map.svg
  pipedyn curve --set boundary.bottom.model=free --x dimensionless.beta=0.05:0.95:0.01 --plot chart.svg
  pipedyn plugins              # the boundary models, slip models and terms this binary knows
  pipedyn shapes --gamma-l 7 --orders 4 --plot shapes.svg
  pipedyn response --w0 mode:1 --v0 zero --tau 0:20:0.05 --animate pipe.svg --energy";

#[derive(Parser, Debug)]
#[command(
    name = "pipedyn",
    version,
    about = ABOUT,
    long_about = LONG_ABOUT,
    after_help = AFTER_HELP,
    propagate_version = true
)]
struct Cli {
    /// No cost estimate and no progress lines on stderr (warnings and errors stay)
    #[arg(long, global = true)]
    quiet: bool,

    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Eigenvalues μ_i of the end conditions (the beam's auxiliary problem)
    #[command(long_about = commands::modes::LONG_ABOUT)]
    Modes(commands::modes::ModesArgs),
    /// Complex frequencies ω at one liquid velocity Γ_l, with slot pattern and Hz
    #[command(long_about = commands::frequencies::LONG_ABOUT)]
    Frequencies(commands::frequencies::FrequenciesArgs),
    /// First divergence velocity Γ_l,cr (with U_l,cr in m/s)
    #[command(long_about = commands::critical::LONG_ABOUT)]
    Critical(commands::critical::CriticalArgs),
    /// Every change of stability up to Γ_max, by mode; the paper's labels where its patterns apply
    #[command(long_about = commands::events::LONG_ABOUT)]
    Events(commands::events::EventsArgs),
    /// Re ω and Im ω of the lowest orders along a range of Γ_l (table, CSV, figures)
    #[command(long_about = commands::sweep::LONG_ABOUT)]
    Sweep(commands::sweep::SweepArgs),
    /// Frequencies against truncation order N_W (Table 2 for this case)
    #[command(long_about = commands::convergence::LONG_ABOUT)]
    Convergence(commands::convergence::ConvergenceArgs),
    /// Every Γ_l where the stability changes, over one case parameter (stability curve and chart)
    #[command(long_about = commands::curve::LONG_ABOUT)]
    Curve(commands::curve::CurveArgs),
    /// First loss of stability Γ_l,cr (kind, ω at onset) over a grid of two case parameters (table, CSV, heat map)
    #[command(long_about = commands::map::LONG_ABOUT)]
    Map(commands::map::MapArgs),
    /// Free vibration w(x, τ) from any initial w and ∂w/∂τ, solved exactly (field, animation, energy)
    #[command(long_about = commands::response::LONG_ABOUT)]
    Response(commands::response::ResponseArgs),
    /// First loss of stability Γ_l,cr against ε_g for every registered slip model (table, CSV, figure)
    #[command(name = "compare-slip", long_about = commands::compare_slip::LONG_ABOUT)]
    CompareSlip(commands::compare_slip::CompareSlipArgs),
    /// Complex mode shapes w_k(x) of the lowest orders at one Γ_l (table, CSV, figure)
    #[command(long_about = commands::shapes::LONG_ABOUT)]
    Shapes(commands::shapes::ShapesArgs),
    /// One scalar analysis (first loss of stability, or first divergence) over the samples of a CSV file (summary, quantiles, CSV)
    #[command(long_about = commands::study::LONG_ABOUT)]
    Study(commands::study::StudyArgs),
    /// Tables 1, 2 and 5 against the paper, plus Figures 3 and 5–14 (exit 1 if out of tolerance)
    #[command(long_about = commands::reproduce::LONG_ABOUT)]
    Reproduce(commands::reproduce::ReproduceArgs),
    /// Every registered boundary model, slip model and term (built-in and plugins), with its parameters
    #[command(long_about = commands::plugins::LONG_ABOUT)]
    Plugins(commands::plugins::PluginsArgs),
}

/// Runs the `pipedyn` command on the process's arguments and returns its
/// exit code (0 ok, 1 table check failed, 2 bad input, 3 computation or
/// output failed, 130 interrupted). Never panics on its environment: a
/// closed stdout ends quietly, a full disk is exit 3, a refused thread pool
/// falls back to one thread.
pub fn main() -> ExitCode {
    ExitCode::from(runtime::run_off_main(command))
}

/// The subcommand the arguments name, for the `--help` hint of an error.
fn subcommand_named() -> Option<String> {
    let cmd = Cli::command();
    let names: Vec<String> = cmd
        .get_subcommands()
        .map(|c| c.get_name().to_string())
        .collect();
    // `args_os`: an argument that is not valid UTF-8 must not panic here
    // (clap reports it as an invalid value); such an argument names no
    // subcommand.
    std::env::args_os()
        .skip(1)
        .filter_map(|a| a.into_string().ok())
        .find(|a| !a.starts_with('-'))
        .filter(|a| names.contains(a))
}

/// A parser error as one line with a `--help` hint.
fn parse_error_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or("error: invalid arguments");
    let first = first.strip_prefix("error: ").unwrap_or(first);
    let hint = match subcommand_named() {
        Some(sub) => format!("pipedyn {sub} --help"),
        None => "pipedyn --help".into(),
    };
    match e.kind() {
        // A rejected value names the flag and its range already.
        ErrorKind::ValueValidation | ErrorKind::InvalidValue => {
            format!("error: {}", bounded(first))
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand | ErrorKind::MissingSubcommand => {
            format!("error: no subcommand given; try '{hint}'")
        }
        _ => format!("error: {}; try '{hint}'", bounded(first)),
    }
}

/// Parses the arguments and runs the subcommand (on a pool thread).
fn command() -> u8 {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => match e.kind() {
            ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                out!("{}", e.render());
                return finish(Ok(common::EXIT_OK));
            }
            _ => {
                stderr_line(&parse_error_line(&e));
                return common::EXIT_INPUT;
            }
        },
    };
    progress::set_quiet(cli.quiet);
    let result = dispatch(&cli);
    finish(result)
}

/// Runs the parsed subcommand.
fn dispatch(cli: &Cli) -> Result<u8, CliError> {
    match &cli.command {
        Command::Modes(a) => commands::modes::run(a),
        Command::Frequencies(a) => commands::frequencies::run(a),
        Command::Critical(a) => commands::critical::run(a),
        Command::Events(a) => commands::events::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Convergence(a) => commands::convergence::run(a),
        Command::Curve(a) => commands::curve::run(a),
        Command::Map(a) => commands::map::run(a),
        Command::Response(a) => commands::response::run(a),
        Command::CompareSlip(a) => commands::compare_slip::run(a),
        Command::Shapes(a) => commands::shapes::run(a),
        Command::Study(a) => commands::study::run(a),
        Command::Reproduce(a) => commands::reproduce::run(a),
        Command::Plugins(a) => commands::plugins::run(a),
    }
}

/// The exit code of a finished command, after flushing stdout: a command
/// error is one line; a closed stdout is quiet; another stdout error is
/// one line and exit 3. The output files are renamed into place only when
/// the command and stdout both succeeded, and the warnings held back
/// during the run are printed only then: a failed run prints its error
/// line alone and leaves no file (issue 24 classes 5 and 11).
fn finish(result: Result<u8, CliError>) -> u8 {
    let status = stdout_status();
    let result = result.and_then(|code| match status {
        StdoutStatus::Ok | StdoutStatus::Closed => outputs::commit_pending().map(|()| code),
        StdoutStatus::Failed(why) => Err(CliError::Compute(format!(
            "cannot write to standard output: {why}"
        ))),
    });
    match result {
        Ok(code) => {
            stdio::print_held_warnings();
            code
        }
        Err(e) => {
            outputs::discard_pending();
            stdio::drop_held_warnings();
            stderr_line(&format!("error: {}", bounded(e.message())));
            e.code()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_is_consistent() {
        Cli::command().debug_assert();
    }
}
