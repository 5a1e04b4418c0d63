//! The `pipedyn` binary: the built-in models only. A binary with extra
//! plugin crates is the same three lines plus `use my_plugins as _;`.

fn main() -> std::process::ExitCode {
    pipedyn_cli::main()
}
