//! The options every analysis subcommand takes (`--case`, `--set`,
//! `--json`), loading the case they name, and the case summary printed at
//! the top of every output (text and JSON).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::case::Method;
use pipedyn::flow::FlowSpec;
use pipedyn::prepared::BUILT_IN_SOURCE;
use pipedyn::{Case, FU2025_CASE, Prepared};

use super::error::CliError;
use super::format::{fmt, fmt_opt, num};
use crate::stdio::warn;
use pipedyn::report::CaseGroups;

/// The options every subcommand takes.
#[derive(Args, Debug, Clone)]
pub struct CaseArgs {
    /// Case file (TOML, SI units). Default: the paper's pipe, Table 3
    /// (fixtures/fu2025.toml, built into the binary: ε_g = 0.5,
    /// r1 = r2 = 0.5, N_W = 10).
    #[arg(long, value_name = "FILE")]
    pub case: Option<PathBuf>,

    /// Override one case key, e.g. `--set fluid.eps_g=0.9`,
    /// `--set boundary.top.r=0.3`, `--set solver.modes=12`,
    /// `--set fluid.slip=homogeneous`. VALUE is a TOML value; a bare word
    /// that is not a number or boolean is a string. Repeatable. Unknown
    /// keys are errors.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Print exactly one JSON object on stdout (nothing else) instead of
    /// the table.
    #[arg(long)]
    pub json: bool,

    /// Skip the error estimates (for benchmarks): no coarser companion
    /// solves, `error_estimate` is null in JSON and no ± in the text.
    #[arg(long)]
    pub no_estimate: bool,
}

impl CaseArgs {
    /// Reads the case file (or the built-in one), applies `--set`, and
    /// prepares the case (`pipedyn::Prepared::new`), printing its warnings.
    pub fn load(&self) -> Result<Prepared, CliError> {
        let overrides = self
            .set
            .iter()
            .map(|s| Case::parse_override(s))
            .collect::<Result<Vec<_>, _>>()?;
        let (case, source) = match &self.case {
            Some(path) => (
                {
                    crate::outputs::input_file("--case", path);
                    Case::from_file_with_overrides(path, &overrides)?
                },
                path.display().to_string(),
            ),
            None => (
                Case::from_toml_str_with_overrides(FU2025_CASE, &overrides)?,
                BUILT_IN_SOURCE.to_string(),
            ),
        };
        let prepared = Prepared::new(case, source, !self.no_estimate)?;
        for w in &prepared.warnings {
            warn(w);
        }
        Ok(prepared)
    }
}

/// The discretization a case computes with, as labels say it:
/// `N_W = 10` for GITT, `collocation, 32 points` for collocation (which has
/// no N_W).
pub fn discretization_label(c: &Case) -> String {
    match c.method() {
        Method::Collocation => format!("collocation, {} points", c.points()),
        Method::Gitt => format!("N_W = {}", c.n_w()),
    }
}

/// The discretization, as the header says it: [`discretization_label`],
/// and with `solver.modes = "auto"` the N_W picked and its estimated error.
fn solver_summary(loaded: &Prepared) -> String {
    let c = &loaded.case;
    match (c.method(), &loaded.auto) {
        (Method::Gitt, Some(a)) => format!(
            "N_W = {} (solver.modes = \"auto\": estimated error {:.2e} on {}, solver.tolerance = {:e})",
            a.n_w,
            a.estimate,
            a.quantity,
            c.tolerance()
        ),
        (Method::Collocation, Some(a)) => format!(
            "collocation, {} points (solver.modes = \"auto\": GITT did not meet the tolerance; estimated error {:.2e} on {}, solver.tolerance = {:e})",
            a.n_w,
            a.estimate,
            a.quantity,
            c.tolerance()
        ),
        _ => discretization_label(c),
    }
}

/// The case's main parameters, as lines for the human-readable output.
pub fn case_header(loaded: &Prepared) -> String {
    let c = &loaded.case;
    let s = c.state();
    let mut out = String::new();
    let _ = writeln!(out, "case: {}", loaded.source);
    let eps = s.eps_g().map_or("–".to_string(), num);
    // Every number through `fmt`/`num`: γ = 1.6e291 (pipe.ei = 1e-290) is
    // printed in scientific notation, not with 290 digits; a group the
    // case does not determine is "–", never NaN (issue 24 classes 10, 11).
    let g = CaseGroups::of(c);
    let groups = format!(
        "slip ratio K = {}, void fraction α = {}), β_l = {}, β_g = {}, γ = {}",
        fmt_opt(g.slip_ratio, 4),
        fmt_opt(g.void_fraction, 4),
        fmt_opt(g.beta_l, 4),
        g.beta_g.map_or("–".into(), |b| format!("{b:.3e}")),
        fmt_opt(g.gamma, 4)
    );
    if s.is_constant() {
        let _ = writeln!(out, "  ε_g = {eps} ({groups}");
    } else {
        let _ = writeln!(
            out,
            "  ε_g = {eps}; velocity-dependent slip: K, α, β_k, γ and the time scale are evaluated at each Γ_l"
        );
        if let Some(at) = g.at_gamma_l {
            let _ = writeln!(
                out,
                "  at the rated operating point Γ_l = {} ({groups}",
                fmt(at, 5)
            );
        }
    }
    out.push_str(&flow_line(c));
    let _ = writeln!(
        out,
        "  top (x = 0): {}; bottom (x = L): {}; {}",
        c.top().describe(),
        c.bottom().describe(),
        solver_summary(loaded)
    );
    if !c.terms().is_empty() {
        let terms: Vec<String> = c.terms().iter().map(|t| t.describe()).collect();
        let _ = writeln!(out, "  terms: {}", terms.join("; "));
    }
    if let Ok(ts) = s.time_scale() {
        let per = s.liquid_velocity_per_gamma_l().ok();
        let _ = writeln!(
            out,
            "  units: τ = t / {ts:.5} s; Γ_l = 1 ↔ U_l = {} m/s",
            per.map_or("–".into(), |u| format!("{u:.5}"))
        );
    }
    out
}

/// The flow line of [`case_header`].
fn flow_line(c: &Case) -> String {
    let mut line = format!(
        "  flow: quality x = {}",
        c.quality().map_or("–".into(), |x| format!("{x:.6e}"))
    );
    if let Some(FlowSpec::MassFlows { gas, liquid }) = c.flow_spec() {
        let _ = write!(
            line,
            ", ṁ_g = {} kg/s, ṁ_l = {} kg/s",
            num(gas),
            num(liquid)
        );
        if let Ok(Some(p)) = c.rated_operating_point() {
            let _ = write!(
                line,
                " → operating point Γ_l = {:.5} (U_l = {:.5} m/s)",
                p.gamma_l, p.liquid_velocity
            );
        }
    }
    if let Some(f) = c.state().fluid() {
        let _ = write!(line, "; slip model {}", f.slip.name());
    }
    line.push('\n');
    line
}
