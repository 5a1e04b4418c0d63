//! Developer tasks for the pipedyn workspace.
//!
//! ```text
//! cargo xtask reproduce [--table 1|2|5|all] [--check]
//! cargo xtask bench-report
//! cargo xtask test [--rust-only | --python-only]
//! cargo xtask same-output --base REV
//! ```

mod bench_report;
mod same_output;
mod test_all;

use pipedyn::paper::{TableId, reproduce};
use std::process::ExitCode;

const USAGE: &str = "usage:
  cargo xtask reproduce [--table 1|2|5|all] [--check] [--json]
      Reproduce the paper's tables: computed value, paper value (fixtures/), deviation.
      --check  exit 1 if any entry is outside tolerance (Table 1 ±0.005,
               Table 2 0.05 % relative, Table 5 ±0.015 and '-' means no event)
      --json   print the tables as one JSON object instead of Markdown
  cargo xtask bench-report [--skip-bench] [--skip-baseline] [--runs N]
      Run the criterion benches and the NumPy baseline; write docs/benchmarks.md.
  cargo xtask test [--rust-only | --python-only] [--venv DIR]
      The project's test command: cargo test --workspace, then the Python package
      (venv in target/py-venv, pip install ./crates/python, pytest, example notebook).
  cargo xtask same-output --base REV
      Build this tree's and REV's pipedyn and compare every subcommand's output on
      the default case (JSON and text) and reproduce's table files byte for byte.";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("reproduce") => run_reproduce(&args[1..]),
        Some("bench-report") => bench_report::run(&args[1..]),
        Some("test") => test_all::run(&args[1..]),
        Some("same-output") => same_output::run(&args[1..]),
        Some("-h" | "--help") | None => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        Some(other) => {
            eprintln!("error: unknown task `{other}`\n{USAGE}");
            ExitCode::from(2)
        }
    }
}

fn run_reproduce(args: &[String]) -> ExitCode {
    let mut tables = TableId::ALL.to_vec();
    let mut check = false;
    let mut json = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--check" => check = true,
            "--json" => json = true,
            "--table" => match it.next().map(String::as_str) {
                Some("all") => tables = TableId::ALL.to_vec(),
                Some(t) => match TableId::parse(t) {
                    Some(id) => tables = vec![id],
                    None => {
                        eprintln!("error: --table must be 1, 2, 5 or all, not `{t}`");
                        return ExitCode::from(2);
                    }
                },
                None => {
                    eprintln!("error: --table needs a value: 1, 2, 5 or all");
                    return ExitCode::from(2);
                }
            },
            other => {
                eprintln!("error: unknown argument `{other}`\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let t0 = std::time::Instant::now();
    let repro = match reproduce(&tables) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let elapsed = t0.elapsed();
    if json {
        match serde_json::to_string_pretty(&repro) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(2);
            }
        }
    } else {
        print!("{}", repro.to_markdown());
        eprintln!("computed in {:.3} s", elapsed.as_secs_f64());
    }
    let failures = repro.failures();
    if check && failures > 0 {
        eprintln!("check failed: {failures} entries outside tolerance");
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}
