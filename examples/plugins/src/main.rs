use pipedyn_example_plugins as _;

fn main() -> std::process::ExitCode {
    pipedyn_cli::main()
}
