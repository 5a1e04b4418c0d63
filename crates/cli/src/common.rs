//! Shared pieces of the subcommands: case loading, errors and exit codes,
//! argument parsers, aligned tables, output-path checks and unit
//! conversions. Output files are written by [`crate::outputs`], progress by
//! [`crate::progress`].

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use pipedyn::flow::FlowSpec;
use pipedyn::map::{MAX_VALUES, parse_values};
use pipedyn::stability::MAX_GAMMA_L;
use pipedyn::{Case, CaseError, FU2025_CASE};
use serde_json::{Value, json};

pub use crate::outputs::{
    OutFile, check_distinct_outputs, check_out_dir, check_out_file, prepare_out_dir,
};
use crate::stdio::{ECHO_MAX_CHARS, bounded, elide, stderr_line};

/// Exit code: success.
pub const EXIT_OK: u8 = 0;
/// Exit code: `reproduce` found entries outside tolerance.
pub const EXIT_TOLERANCE: u8 = 1;
/// Exit code: bad input (file, key, value, range, output path).
pub const EXIT_INPUT: u8 = 2;
/// Exit code: a computation failed (solver did not converge, ill-conditioned
/// modal basis), or writing an output file failed.
pub const EXIT_COMPUTE: u8 = 3;

/// A failure that ends the command, with its exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit code 2.
    Input(String),
    /// A computation or an output write failed: exit code 3.
    Compute(String),
}

impl CliError {
    /// The process exit code.
    pub fn code(&self) -> u8 {
        match self {
            CliError::Input(_) => EXIT_INPUT,
            CliError::Compute(_) => EXIT_COMPUTE,
        }
    }

    /// The one-line message (without the `error: ` prefix).
    pub fn message(&self) -> &str {
        match self {
            CliError::Input(m) | CliError::Compute(m) => m,
        }
    }
}

impl From<CaseError> for CliError {
    fn from(e: CaseError) -> Self {
        CliError::Input(e.to_string())
    }
}

impl From<pipedyn::stability::StabilityError> for CliError {
    fn from(e: pipedyn::stability::StabilityError) -> Self {
        match e {
            // An argument out of range is bad input, not a failed computation.
            pipedyn::stability::StabilityError::OutOfRange { .. } => CliError::Input(e.to_string()),
            _ => CliError::Compute(e.to_string()),
        }
    }
}

/// Replaces line breaks so a message stays on one line.
pub fn one_line(s: &str) -> String {
    s.split(['\n', '\r'])
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

// ------------------------------------------------------------------ case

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
    /// keys are errors. `[[terms]]` are reached by index:
    /// `--set terms.0.k_star=100` (or `terms[0].k_star`); index = count
    /// appends a term (`--set terms.0.model=elastic-foundation`).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Print exactly one JSON object on stdout (nothing else) instead of
    /// the table.
    #[arg(long)]
    pub json: bool,
}

/// A validated case and where it came from.
pub struct Loaded {
    /// The case.
    pub case: Case,
    /// `built-in paper case` or the file name.
    pub source: String,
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
        Ok(Loaded { case, source })
    }
}

/// The case's main parameters, as JSON.
pub fn case_json(loaded: &Loaded) -> Value {
    let c = &loaded.case;
    let s = c.state();
    json!({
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
        "modes": c.modes_count(),
        "orders": c.orders(),
        "gamma_max": c.gamma_max(),
    })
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
            "  ε_g = {eps} (slip ratio K = {:.4}, void fraction α = {:.4}), β_l = {:.4}, β_g = {:.3e}, γ = {:.4}",
            s.slip_ratio(),
            s.void_fraction(),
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
        "  top (x = 0): {}; bottom (x = L): {}; N_W = {}",
        c.top().describe(),
        c.bottom().describe(),
        c.modes_count()
    );
    if let Ok(ts) = s.time_scale() {
        let per = s.liquid_velocity(1.0).ok();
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

/// Unit conversions of a case (all `None` for a dimensionless state).
#[derive(Clone, Copy, Debug)]
pub struct Units {
    /// U_l (m/s) per unit Γ_l.
    pub u_per_gamma: Option<f64>,
    /// Seconds per unit τ.
    pub time_scale: Option<f64>,
}

impl Units {
    /// The conversions of `case`.
    pub fn of(case: &Case) -> Self {
        let s = case.state();
        if !s.is_constant() {
            // U_l and the time scale are not proportional to Γ_l and τ then.
            return Self {
                u_per_gamma: None,
                time_scale: None,
            };
        }
        Self {
            u_per_gamma: s.liquid_velocity(1.0).ok(),
            time_scale: s.time_scale().ok(),
        }
    }

    /// U_l in m/s at Γ_l.
    pub fn u_l(&self, gamma_l: f64) -> Option<f64> {
        self.u_per_gamma.map(|k| k * gamma_l)
    }

    /// ω in Hz.
    pub fn hz(&self, omega: f64) -> Option<f64> {
        self.time_scale
            .map(|t| omega / (2.0 * std::f64::consts::PI * t))
    }

    /// A rate (Im ω) in 1/s.
    pub fn per_s(&self, rate: f64) -> Option<f64> {
        self.time_scale.map(|t| rate / t)
    }

    /// τ in seconds.
    pub fn seconds(&self, tau: f64) -> Option<f64> {
        self.time_scale.map(|t| tau * t)
    }
}

// --------------------------------------------------------------- parsers

/// A dimensionless liquid velocity Γ_l in [0, 1e6] (the library's
/// `MAX_GAMMA_L`).
pub fn gamma_l_value(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.0..=MAX_GAMMA_L).contains(&v) => Ok(v),
        Ok(_) => Err(format!("must be a finite number in [0, {MAX_GAMMA_L:e}]")),
        Err(_) => Err(format!(
            "not a number; must be a finite number in [0, {MAX_GAMMA_L:e}]"
        )),
    }
}

/// An upper end of a search in Γ_l, in (0, 1e6].
pub fn gamma_max_value(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= MAX_GAMMA_L => Ok(v),
        Ok(_) => Err(format!("must be a finite number in (0, {MAX_GAMMA_L:e}]")),
        Err(_) => Err(format!(
            "not a number; must be a finite number in (0, {MAX_GAMMA_L:e}]"
        )),
    }
}

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        Ok(_) => Err("must be a finite number > 0".into()),
        Err(_) => Err("not a number; must be a finite number > 0".into()),
    }
}

/// Any finite number.
pub fn finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err("must be a finite number".into()),
        Err(_) => Err("not a number; must be a finite number".into()),
    }
}

/// A position x/L in [0, 1].
pub fn unit_interval(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.0..=1.0).contains(&v) => Ok(v),
        Ok(_) => Err("must be a finite number in [0, 1] (x/L)".into()),
        Err(_) => Err("not a number; must be a finite number in [0, 1] (x/L)".into()),
    }
}

/// A parsed value list.
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f64>);

/// A value list `START:END:STEP`, `A` or `a,b,c` of numbers ≥ 0, at most
/// [`MAX_VALUES`] values.
pub fn non_negative_values(s: &str) -> Result<Values, String> {
    let values = parse_values(s, MAX_VALUES).map_err(|e| e.to_string())?;
    if values.iter().any(|v| *v < 0.0) {
        return Err(format!(
            "`{}`: values must be >= 0",
            elide(s, ECHO_MAX_CHARS)
        ));
    }
    Ok(Values(values))
}

/// A value list of Γ_l, each in [0, 1e6] (see [`non_negative_values`]).
pub fn gamma_values(s: &str) -> Result<Values, String> {
    let values = parse_values(s, MAX_VALUES).map_err(|e| e.to_string())?;
    if values.iter().any(|v| *v < 0.0 || *v > MAX_GAMMA_L) {
        return Err(format!(
            "`{}`: values must be in [0, {MAX_GAMMA_L:e}]",
            elide(s, ECHO_MAX_CHARS)
        ));
    }
    Ok(Values(values))
}

/// A parsed list of truncation orders.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeList(pub Vec<usize>);

/// A list of truncation orders, e.g. `6,8,10,12` or `4:20:2`.
pub fn mode_list(s: &str) -> Result<ModeList, String> {
    let values = parse_values(s, 200).map_err(|e| e.to_string())?;
    values
        .iter()
        .map(|&v| {
            if v.fract() == 0.0 && (1.0..=200.0).contains(&v) {
                Ok(v as usize)
            } else {
                Err(format!("{v} is not an integer in [1, 200]"))
            }
        })
        .collect::<Result<Vec<_>, _>>()
        .map(ModeList)
}

/// A count of mode orders in [1, 200].
pub fn order_count(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(v) if (1..=200).contains(&v) => Ok(v),
        _ => Err("must be an integer in [1, 200]".into()),
    }
}

// ---------------------------------------------------------------- output

/// Prints one JSON object on stdout.
pub fn print_json(value: &Value) {
    if crate::embed::capture(value) {
        return;
    }
    let text = serde_json::to_string_pretty(value).unwrap_or_else(|_| "{}".into());
    outln!("{text}");
}

/// Serializes to JSON (infallible for our types).
pub fn to_json<T: serde::Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

// ---------------------------------------------------------------- tables

/// Column alignment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Align {
    /// Left.
    Left,
    /// Right (numbers).
    Right,
}

/// A plain-text table with aligned columns.
#[derive(Clone, Debug, Default)]
pub struct Table {
    headers: Vec<String>,
    align: Vec<Align>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column headers; columns are right-aligned unless
    /// the header is listed in [`Table::left`].
    pub fn new<S: AsRef<str>>(headers: &[S]) -> Self {
        Self {
            headers: headers.iter().map(|h| h.as_ref().to_string()).collect(),
            align: vec![Align::Right; headers.len()],
            rows: Vec::new(),
        }
    }

    /// Left-aligns column `i`.
    pub fn left(mut self, i: usize) -> Self {
        if let Some(a) = self.align.get_mut(i) {
            *a = Align::Left;
        }
        self
    }

    /// Appends a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    /// True without rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The table as text.
    pub fn render(&self) -> String {
        let ncol = self.headers.len();
        let width = |s: &str| s.chars().count();
        let mut widths: Vec<usize> = self.headers.iter().map(|h| width(h)).collect();
        for r in &self.rows {
            for (i, c) in r.iter().enumerate().take(ncol) {
                widths[i] = widths[i].max(width(c));
            }
        }
        let mut out = String::new();
        let line = |cells: &[String], out: &mut String| {
            let mut s = String::new();
            for (i, w) in widths.iter().enumerate() {
                let c = cells.get(i).map_or("", String::as_str);
                let pad = w.saturating_sub(width(c));
                if i > 0 {
                    s.push_str("  ");
                }
                match self.align[i] {
                    Align::Left => {
                        s.push_str(c);
                        s.push_str(&" ".repeat(pad));
                    }
                    Align::Right => {
                        s.push_str(&" ".repeat(pad));
                        s.push_str(c);
                    }
                }
            }
            out.push_str(s.trim_end());
            out.push('\n');
        };
        line(&self.headers, &mut out);
        let rule: Vec<String> = widths.iter().map(|w| "─".repeat(*w)).collect();
        line(&rule, &mut out);
        for r in &self.rows {
            line(r, &mut out);
        }
        out
    }
}

/// Magnitudes from this on are shown in scientific notation in tables.
pub const SCIENTIFIC_FROM: f64 = 1e12;

/// `v` with `d` decimals, or `–`. A value that `d` decimals would show as
/// zero (1.8e-10 with 6 decimals), or that is at least [`SCIENTIFIC_FROM`],
/// is shown in scientific notation with `d` decimals instead.
pub fn fmt_opt(v: Option<f64>, d: usize) -> String {
    match v {
        Some(x) if x.is_finite() => {
            let a = x.abs();
            let vanishes = a > 0.0 && a < 0.5 * 10f64.powi(-(d.min(300) as i32));
            if vanishes || a >= SCIENTIFIC_FROM {
                format!("{x:.d$e}")
            } else {
                format!("{x:.d$}")
            }
        }
        Some(_) => "nan".into(),
        None => "–".into(),
    }
}

/// `v` with `d` decimals.
pub fn fmt(v: f64, d: usize) -> String {
    fmt_opt(Some(v), d)
}

/// An echoed number (a flag's value, an axis value): shortest round-trip
/// form between 1e-4 and 1e12, scientific notation outside (no 300-digit
/// numbers).
pub fn num(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..SCIENTIFIC_FROM).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A CSV field: quoted if it contains a comma, quote or line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A CSV number (empty for `None`).
pub fn csv_num(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x}"),
        _ => String::new(),
    }
}

// ------------------------------------------------------------- messages

/// Prints a warning line on stderr.
pub fn warn(msg: &str) {
    stderr_line(&format!("warning: {}", bounded(msg)));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_switch_to_scientific_notation_outside_a_sane_range() {
        // Issue 13: 1.8e-10 was printed as 0.000000, 1e300 as 301 digits.
        assert_eq!(fmt(1.8e-10, 6), "1.800000e-10");
        assert_eq!(fmt(1e300, 4), "1.0000e300");
        // Ordinary values, and exact zeros, keep the fixed format.
        assert_eq!(fmt(0.0, 6), "0.000000");
        assert_eq!(fmt(-0.5, 4), "-0.5000");
        assert_eq!(fmt(123456.789, 3), "123456.789");
        assert_eq!(fmt(4e-7, 6), "4.000000e-7");
        assert_eq!(fmt(6e-7, 6), "0.000001");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(0.05), "0.05");
        assert_eq!(num(1e-9), "1e-9");
    }

    #[test]
    fn gamma_flags_stop_at_the_library_limit() {
        assert_eq!(gamma_l_value("1e6"), Ok(1e6));
        assert!(
            gamma_l_value("1.0000001e6")
                .unwrap_err()
                .contains("[0, 1e6]")
        );
        assert!(gamma_max_value("0").unwrap_err().contains("(0, 1e6]"));
        assert!(gamma_values("0:2e6:1e5").unwrap_err().contains("[0, 1e6]"));
        assert_eq!(gamma_values("0:1:0.5"), Ok(Values(vec![0.0, 0.5, 1.0])));
    }
}
