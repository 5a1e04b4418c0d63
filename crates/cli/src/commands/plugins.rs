//! `pipedyn plugins`: every registered boundary model, slip model and term
//! of the equation of motion, with its parameters.
//!
//! The lists come from the registries (`pipedyn::eigen::boundary_models`,
//! `pipedyn::flow::slip_models`, `pipedyn::transform::term_models`), so a
//! binary that links extra plugin crates lists their models too; nothing
//! here knows a model by name.

use clap::Args;
use serde_json::{Value, json};

use crate::common::{CliError, EXIT_OK, Table, print_json};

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

/// One registry entry, whatever its registry.
struct Entry {
    name: &'static str,
    summary: &'static str,
    params: &'static [(&'static str, &'static str)],
}

/// The entries of one registry: each registry has its own entry type with
/// the same three fields.
macro_rules! entries {
    ($registry:expr) => {
        $registry
            .into_iter()
            .map(|e| Entry {
                name: e.name,
                summary: e.summary,
                params: e.params,
            })
            .collect::<Vec<Entry>>()
    };
}

fn entries_json(entries: &[Entry]) -> Value {
    entries
        .iter()
        .map(|e| {
            json!({
                "name": e.name,
                "params": e
                    .params
                    .iter()
                    .map(|(key, meaning)| json!({ "name": key, "description": meaning }))
                    .collect::<Vec<_>>(),
                "description": e.summary,
            })
        })
        .collect()
}

/// A table with one row per model (name and description) followed by one
/// row per parameter (key and meaning).
fn entries_table(entries: &[Entry]) -> String {
    let mut t = Table::new(&["model", "parameter", "description"])
        .left(0)
        .left(1)
        .left(2);
    for e in entries {
        t.row(vec![
            e.name.to_string(),
            String::new(),
            e.summary.to_string(),
        ]);
        for (key, meaning) in e.params {
            t.row(vec![String::new(), key.to_string(), meaning.to_string()]);
        }
    }
    t.render()
}

/// Runs the subcommand.
pub fn run(args: &PluginsArgs) -> Result<u8, CliError> {
    let boundary = entries!(pipedyn::eigen::boundary_models());
    let slip = entries!(pipedyn::flow::slip_models());
    let terms = entries!(pipedyn::transform::term_models());
    if args.json {
        print_json(json!({
            "boundary": entries_json(&boundary),
            "slip": entries_json(&slip),
            "terms": entries_json(&terms),
        }));
        return Ok(EXIT_OK);
    }
    outln!(
        "Boundary models ({}), chosen by `model` in [boundary.top] and [boundary.bottom];",
        boundary.len()
    );
    outln!("parameters are the other keys of that table:\n");
    out!("{}", entries_table(&boundary));
    outln!(
        "\nSlip models ({}), chosen by fluid.slip; parameters go in [fluid.slip_params]:\n",
        slip.len()
    );
    out!("{}", entries_table(&slip));
    outln!(
        "\nTerms ({}) added to the paper's equation of motion, each chosen by `model` in a\n\
         [[terms]] table; parameters are the other keys of that table:\n",
        terms.len()
    );
    out!("{}", entries_table(&terms));
    Ok(EXIT_OK)
}
