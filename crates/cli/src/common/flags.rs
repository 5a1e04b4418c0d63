//! Flags that several subcommands share, as clap argument structs that a
//! command flattens (`#[command(flatten)]`), and the handling of the output
//! files they name: checked before any work, reported in the JSON `files`
//! object and in `wrote …` lines after the table.
//!
//! A command whose flag means something more specific keeps its own help
//! text with `#[command(mut_arg("out", |a| a.help("…")))]` on its struct.

use std::path::PathBuf;

use clap::Args;
use serde_json::{Map, Value, json};

use super::case_args::CaseArgs;
use super::error::CliError;
use super::parse::{gamma_l_value, gamma_max_value};
use crate::outputs::{OutFile, check_distinct_outputs, check_out_file};
use pipedyn::Prepared;

/// `--out FILE` (CSV) and `--plot FILE.svg` (figure).
#[derive(Args, Debug, Clone, Default)]
pub struct OutputArgs {
    /// Write the data as CSV to FILE (atomically)
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,

    /// Write the figure to FILE.svg
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// The checked paths of [`OutputArgs`].
#[derive(Debug, Clone, Default)]
pub struct OutputFiles {
    /// `--out`, checked writable.
    pub csv: Option<OutFile>,
    /// `--plot`, checked writable and ending in `.svg`.
    pub plot: Option<OutFile>,
}

impl OutputArgs {
    /// Checks before any work that `--out`, `--plot` and the command's
    /// `extra` output flags name pairwise different files, then that
    /// `--out` and `--plot` are writable (the caller checks `extra` itself,
    /// in its order, after this).
    pub fn check(&self, extra: &[(&str, &Option<PathBuf>)]) -> Result<OutputFiles, CliError> {
        let mut flags = vec![("--out", &self.out), ("--plot", &self.plot)];
        flags.extend_from_slice(extra);
        check_distinct_outputs(&flags)?;
        Ok(OutputFiles {
            csv: check_out_file("--out", &self.out, None)?,
            plot: check_out_file("--plot", &self.plot, Some("svg"))?,
        })
    }
}

/// The JSON `files` object: each key with its file's path, or `null`.
pub fn files_json(files: &[(&str, &Option<OutFile>)]) -> Value {
    let map: Map<String, Value> = files
        .iter()
        .map(|(key, f)| ((*key).to_string(), json!(OutFile::shown(f))))
        .collect();
    Value::Object(map)
}

/// Prints `wrote WHAT: PATH` for each file that was written.
pub fn report_written(files: &[(&str, &Option<OutFile>)]) {
    for (what, f) in files {
        if let Some(f) = f {
            outln!("wrote {what}: {}", f.0.display());
        }
    }
}

/// `--gamma-l G`: one dimensionless liquid velocity, default 4.
#[derive(Args, Debug, Clone)]
pub struct GammaLArg {
    /// Dimensionless liquid velocity Γ_l (–), finite, in [0, 1e6]
    #[arg(long = "gamma-l", value_name = "G", default_value = "4", value_parser = gamma_l_value,
          allow_hyphen_values = true)]
    pub gamma_l: f64,
}

/// `--gamma-max G`: the upper end of a search in Γ_l, default the case's
/// `solver.gamma_max`.
#[derive(Args, Debug, Clone)]
pub struct GammaMaxArg {
    /// Upper end of the search in Γ_l (–), in (0, 1e6] [default: solver.gamma_max of the case,
    /// 30]
    #[arg(long = "gamma-max", value_name = "G", value_parser = gamma_max_value,
          allow_hyphen_values = true)]
    pub gamma_max: Option<f64>,
}

/// The flags of a command that searches Γ_l,cr at each of a set of cases
/// (`compare-slip`, `map`): `--gamma-max`, `--out`, `--plot` and the case
/// flags, in that order. Each command sets its own help for `gamma_max`,
/// `out` and `plot` with `mut_arg`.
#[derive(Args, Debug, Clone)]
pub struct CriticalSearchArgs {
    /// `--gamma-max`.
    #[command(flatten)]
    pub search: GammaMaxArg,

    /// `--out` and `--plot`.
    #[command(flatten)]
    pub output: OutputArgs,

    /// `--case`, `--set`, `--json`.
    #[command(flatten)]
    pub case: CaseArgs,
}

impl CriticalSearchArgs {
    /// Loads the case, then checks `--out` and `--plot` before any work,
    /// and returns them with the upper end of the search (`--gamma-max`,
    /// else the case's `solver.gamma_max`).
    pub fn prepare(&self) -> Result<(Prepared, OutputFiles, f64), CliError> {
        let loaded = self.case.load()?;
        let files = self.output.check(&[])?;
        let gamma_max = self.search.gamma_max.unwrap_or(loaded.case.gamma_max());
        Ok((loaded, files, gamma_max))
    }
}
