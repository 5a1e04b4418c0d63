//! The options every analysis subcommand takes (`--case`, `--set`,
//! `--json`), loading the case they name, and the case summary printed at
//! the top of every output (text and JSON).

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::accuracy::{AutoTruncation, auto_truncation};
use pipedyn::case::Method;
use pipedyn::flow::FlowSpec;
use pipedyn::stability::MAX_GAMMA_L;
use pipedyn::{Case, FU2025_CASE};
use serde_json::{Value, json};

use super::error::CliError;
use super::format::num;
use crate::stdio::warn;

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

/// A validated case and where it came from.
pub struct Loaded {
    /// The case. With `solver.modes = "auto"` (GITT) it is the case with
    /// the N_W that the adaptive truncation picked, so every subcommand
    /// runs, checks and reports that N_W.
    pub case: Case,
    /// `built-in paper case` or the file name.
    pub source: String,
    /// What `solver.modes = "auto"` picked, and its estimated error
    /// (`None` otherwise).
    pub auto: Option<AutoTruncation>,
    /// False with `--no-estimate`: results carry no error estimate.
    pub estimate: bool,
}

impl CaseArgs {
    /// Reads the case file (or the built-in one) and applies `--set`.
    pub fn load(&self) -> Result<Loaded, CliError> {
        let overrides = self
            .set
            .iter()
            .map(|s| Case::parse_override(s))
            .collect::<Result<Vec<_>, _>>()?;
        let (case, source) = match &self.case {
            Some(path) => (
                Case::from_file_with_overrides(path, &overrides)?,
                path.display().to_string(),
            ),
            None => match crate::embed::inline_case() {
                Some(text) => (
                    Case::from_toml_str_with_overrides(&text, &overrides)?,
                    "inline case (TOML text)".to_string(),
                ),
                None => (
                    Case::from_toml_str_with_overrides(FU2025_CASE, &overrides)?,
                    "built-in paper case (fixtures/fu2025.toml)".to_string(),
                ),
            },
        };
        if case.gamma_max() > MAX_GAMMA_L {
            return Err(CliError::Input(format!(
                "solver.gamma_max = {} is out of range: must be a finite number in (0, {MAX_GAMMA_L:e}]",
                num(case.gamma_max())
            )));
        }
        if let Some(f) = case.state().fluid()
            && f.rho_gas > f.rho_liquid
        {
            warn(&format!(
                "fluid.rho_gas = {} kg/m³ is larger than fluid.rho_liquid = {} kg/m³: \
                 a gas denser than its liquid is unusual; check the case",
                num(f.rho_gas),
                num(f.rho_liquid)
            ));
        }
        // Resolved once here, so that no subcommand can show or check the
        // fallback N_W instead of the one it computes with.
        let (case, auto) = if case.auto_modes() && case.method() == Method::Gitt {
            let pick = auto_truncation(&case).map_err(CliError::from)?;
            if !pick.met {
                warn(&format!(
                    "solver.modes = \"auto\" reached an estimated error of {:.1e}, not solver.tolerance = {:e} \
                     (best: {}); results carry their own estimates",
                    pick.estimate,
                    pick.tolerance,
                    pick.case_label()
                ));
            }
            (pick.case.clone(), Some(pick))
        } else {
            (case, None)
        };
        Ok(Loaded {
            case,
            source,
            auto,
            estimate: !self.no_estimate,
        })
    }
}

/// The case's main parameters, as JSON.
pub fn case_json(loaded: &Loaded) -> Value {
    let c = &loaded.case;
    let s = c.state();
    let mut out = json!({
        "source": loaded.source,
        "eps_g": s.eps_g(),
        "slip_ratio": s.slip_ratio(),
        "void_fraction": s.void_fraction(),
        "beta_l": s.beta_l(),
        "beta_g": s.beta_g(),
        "gamma": s.gamma(),
        "time_scale_s": s.time_scale().ok(),
        "flow": flow_json(c),
        "top": c.top().describe(),
        "bottom": c.bottom().describe(),
        "modes": c.n_w(),
        "orders": c.orders(),
        "gamma_max": c.gamma_max(),
    });
    if let (Some(a), Some(obj)) = (&loaded.auto, out.as_object_mut()) {
        obj.insert("auto_modes".into(), auto_json(a));
    }
    out
}

/// What `solver.modes = "auto"` picked, as JSON.
pub fn auto_json(a: &AutoTruncation) -> Value {
    json!({
        "n_w": a.n_w,
        "estimate": a.estimate,
        "quantity": a.quantity,
        "method": match a.method {
            Method::Gitt => "gitt",
            Method::Collocation => "collocation",
        },
        "met": a.met,
        "tolerance": a.tolerance,
    })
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
fn solver_summary(loaded: &Loaded) -> String {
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
pub fn case_header(loaded: &Loaded) -> String {
    let c = &loaded.case;
    let s = c.state();
    let mut out = String::new();
    let _ = writeln!(out, "case: {}", loaded.source);
    let eps = s.eps_g().map_or("–".to_string(), |e| format!("{e}"));
    if s.is_constant() {
        let _ = writeln!(
            out,
            "  ε_g = {eps} (slip ratio K = {:.4}, void fraction α = {}), β_l = {:.4}, β_g = {:.3e}, γ = {:.4}",
            s.slip_ratio(),
            // NaN where the groups do not determine α (a dimensionless
            // case with gas): never printed as a number.
            if s.void_fraction().is_finite() {
                format!("{:.4}", s.void_fraction())
            } else {
                "–".to_string()
            },
            s.beta_l(),
            s.beta_g(),
            s.gamma()
        );
    } else {
        let _ = writeln!(
            out,
            "  ε_g = {eps}; velocity-dependent slip: K, α, β_k, γ and the time scale are evaluated at each Γ_l"
        );
    }
    out.push_str(&flow_line(c));
    let _ = writeln!(
        out,
        "  top (x = 0): {}; bottom (x = L): {}; {}",
        c.top().describe(),
        c.bottom().describe(),
        solver_summary(loaded)
    );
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

/// Every form of the case's flow: ε_g, the quality, and the mass flow rates
/// with their operating point when the case gives them.
fn flow_json(c: &Case) -> Value {
    let (gas, liquid) = match c.flow_spec() {
        Some(FlowSpec::MassFlows { gas, liquid }) => (Some(gas), Some(liquid)),
        _ => (None, None),
    };
    let point = c.rated_operating_point().ok().flatten();
    json!({
        "slip": c.state().fluid().map(|f| f.slip.name()),
        "velocity_dependent": !c.state().is_constant(),
        "eps_g": c.state().eps_g(),
        "quality": c.quality(),
        "mass_flow_gas_kg_per_s": gas,
        "mass_flow_liquid_kg_per_s": liquid,
        "operating_gamma_l": point.map(|p| p.gamma_l),
        "operating_u_l_m_per_s": point.map(|p| p.liquid_velocity),
    })
}

/// The flow line of [`case_header`].
fn flow_line(c: &Case) -> String {
    let mut line = format!(
        "  flow: quality x = {}",
        c.quality().map_or("–".into(), |x| format!("{x:.6e}"))
    );
    if let Some(FlowSpec::MassFlows { gas, liquid }) = c.flow_spec() {
        let _ = write!(line, ", ṁ_g = {gas} kg/s, ṁ_l = {liquid} kg/s");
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
