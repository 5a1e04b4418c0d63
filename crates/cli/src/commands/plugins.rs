//! `pipedyn plugins`: every registered boundary model, slip model and term
//! of the equation of motion, with its parameters.
//!
//! The lists are `pipedyn::registry::plugins` (from the registries), so a
//! binary that links extra plugin crates lists their models too; nothing
//! here knows a model by name.

use clap::Args;
use pipedyn::registry::{PluginEntry, plugins};

use crate::common::{CliError, EXIT_OK, Table, print_json, to_json};

/// The long help of the subcommand.
pub const LONG_ABOUT: &str = "Every boundary model (the `model` key of boundary.top and boundary.bottom), every\n\
slip model (fluid.slip) and every extra term of the equation of motion (the `model` key of a\n\
[[terms]] table) this binary knows: the built-in ones and those of any plugin crate linked\n\
into it, sorted by name, each with its parameters (keys of its boundary table, of\n\
fluid.slip_params or of its [[terms]] table) and a one-line description.\n\
\n\
--json prints {\"boundary\": [...], \"slip\": [...], \"terms\": [...]}, each entry\n\
{\"name\": NAME, \"params\": [{\"name\": KEY, \"description\": MEANING}, ...], \"description\": SUMMARY}\n\
(params is [] for a model without parameters).";

/// Lists the registered boundary models, slip models and terms.
#[derive(Args, Debug)]
pub struct PluginsArgs {
    /// Print exactly one JSON object on stdout (nothing else) instead of
    /// the tables.
    #[arg(long)]
    pub json: bool,
}

/// A table with one row per model (name and description) followed by one
/// row per parameter (key and meaning).
fn entries_table(entries: &[PluginEntry]) -> String {
    let mut t = Table::new(&["model", "parameter", "description"])
        .left(0)
        .left(1)
        .left(2);
    for e in entries {
        t.row(vec![
            e.name.to_string(),
            String::new(),
            e.description.to_string(),
        ]);
        for p in &e.params {
            t.row(vec![
                String::new(),
                p.name.to_string(),
                p.description.to_string(),
            ]);
        }
    }
    t.render()
}

/// Runs the subcommand: `pipedyn::registry::plugins`, rendered.
pub fn run(args: &PluginsArgs) -> Result<u8, CliError> {
    let report = plugins();
    if args.json {
        print_json(to_json(&report));
        return Ok(EXIT_OK);
    }
    let (boundary, slip, terms) = (&report.boundary, &report.slip, &report.terms);
    outln!(
        "Boundary models ({}), chosen by `model` in [boundary.top] and [boundary.bottom];",
        boundary.len()
    );
    outln!("parameters are the other keys of that table:\n");
    out!("{}", entries_table(boundary));
    outln!(
        "\nSlip models ({}), chosen by fluid.slip; parameters go in [fluid.slip_params]:\n",
        slip.len()
    );
    out!("{}", entries_table(slip));
    outln!(
        "\nTerms ({}) added to the paper's equation of motion, each chosen by `model` in a\n\
         [[terms]] table; parameters are the other keys of that table:\n",
        terms.len()
    );
    out!("{}", entries_table(terms));
    Ok(EXIT_OK)
}
