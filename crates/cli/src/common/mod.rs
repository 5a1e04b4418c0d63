//! What the subcommands share, one topic a module: exit codes and errors
//! ([`error`]), the case options and the case summary ([`case_args`]),
//! shared flags and the output files they name ([`flags`]), display unit
//! conversions ([`units`]), flag value parsers ([`parse`]),
//! JSON on stdout ([`json`]), a first instability's JSON and CSV fields
//! ([`onset`]), aligned tables ([`table`]) and number formats
//! ([`format`]). Output files are written by [`crate::outputs`], progress by
//! [`crate::progress`], stderr lines by [`crate::stdio`].
//!
//! The items are re-exported here so that a command imports what it uses
//! from one place.

pub mod case_args;
pub mod error;
pub mod estimate;
pub mod flags;
pub mod format;
pub mod json;
pub mod onset;
pub mod parse;
pub mod table;

pub use case_args::{CaseArgs, case_header, discretization_label};
pub use error::{CliError, EXIT_COMPUTE, EXIT_INPUT, EXIT_OK, EXIT_TOLERANCE};
pub use estimate::{pm, warn_all};
pub use flags::{
    CriticalSearchArgs, GammaLArg, GammaMaxArg, OutputArgs, OutputFiles, files_json, report_written,
};
pub use format::{csv_field, csv_num, fmt, fmt_opt, num};
pub use json::{command_json, print_json, print_json_streaming, to_json};
pub use onset::{OnsetColumns, add_onset};
pub use parse::{
    ModeList, Values, gamma_values, mode_list, non_negative_values, order_count, positive,
    unit_interval,
};
pub use pipedyn::units::Units;
pub use table::Table;

pub use crate::outputs::{OutFile, check_out_dir, check_out_file, prepare_out_dir};
pub use crate::stdio::warn;
