//! The `pipedyn-with-plugins` binary: the `pipedyn` command with this crate's
//! example models (a boundary condition, a slip model and a term) linked in.
//! `use … as _` keeps the crate in the link so its `inventory` registrations
//! are seen by the registries.

use pipedyn_example_plugins as _;

fn main() -> std::process::ExitCode {
    pipedyn_cli::main()
}
