//! Reproduction of the paper's Tables 1, 2 and 5 (Fu et al. 2025).
//!
//! Every number here is computed by the library; the paper's values are
//! read from the transcriptions in `fixtures/` (embedded at compile time,
//! so the binary needs no files) and only ever used for comparison.
//! docs/model.md §9 states the settings of each table:
//!
//! - Table 1: Γ_l,cr (first divergence) at N_W = 10 for seven end-condition
//!   rows given by λ1, λ2 (SS and CC as exact limits) and ε_g = 0.01, 0.5,
//!   0.9; tolerance ±0.005.
//! - Table 2: Re ω of the first four orders at Γ_l = 4 for N_W = 6, 8, 10,
//!   12; tolerance 0.05 % relative.
//! - Table 5: Γ_l of the stability events for ε_g = 0.5, r1, r2 ∈ {0.01,
//!   0.3, 0.5, 0.7, 0.99}, N_W = 10, Γ_l ≤ 15; tolerance ±0.015, and a "-"
//!   must have no such event. For r2 ≥ 0.3 the paper's V_23 row repeats
//!   V_34 (docs/model.md §8); the reproduction compares it with the computed V_34.

use crate::case::{Case, CaseError};
use pipedyn_eigen::{BoundaryCondition, Clamped, EigenError, RotationalSpring, SimplySupported};
use pipedyn_flow::{FlowError, Fluid, Pipe, TwoPhaseState};
use pipedyn_stability::{
    EventLabel, EventOptions, StabilityAnalyzer, StabilityError, StabilityEvent, critical_gamma,
    find_label, label_events,
};
use pipedyn_transform::{GittOperators, TruncatedModel};
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;
use std::sync::Arc;

/// `fixtures/table1.csv`.
pub const TABLE1_CSV: &str = include_str!("../../../fixtures/table1.csv");
/// `fixtures/table2.csv`.
pub const TABLE2_CSV: &str = include_str!("../../../fixtures/table2.csv");
/// `fixtures/table3.csv` (pipe and fluid parameters).
pub const TABLE3_CSV: &str = include_str!("../../../fixtures/table3.csv");
/// `fixtures/table5.csv`.
pub const TABLE5_CSV: &str = include_str!("../../../fixtures/table5.csv");
/// `fixtures/table5_errata.csv`: Table 5 entries the paper's text contradicts.
pub const TABLE5_ERRATA_CSV: &str = include_str!("../../../fixtures/table5_errata.csv");

/// g in m/s²: Table 3 has no gravity column; docs/model.md §4 gives 9.81.
pub const PAPER_GRAVITY: f64 = 9.81;
/// Truncation order of Tables 1 and 5.
pub const PAPER_MODES: usize = 10;
/// Γ_l of Table 2 (the paper's working velocity).
pub const TABLE2_GAMMA_L: f64 = 4.0;
/// Upper Γ_l of Table 5.
pub const TABLE5_GAMMA_MAX: f64 = 15.0;
/// Upper Γ_l searched for Table 1's divergence.
pub const TABLE1_GAMMA_MAX: f64 = 30.0;
/// ε_g of Table 5.
pub const TABLE5_EPS_G: f64 = 0.5;

/// Tolerances of the acceptance test (issue #3).
pub mod tolerance {
    /// Table 1, absolute.
    pub const TABLE1: f64 = 0.005;
    /// Table 2, relative.
    pub const TABLE2: f64 = 5e-4;
    /// Table 5, absolute.
    pub const TABLE5: f64 = 0.015;
}

/// Why a reproduction could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum PaperError {
    /// A fixture is malformed.
    #[error("fixture {file}: {message}")]
    Fixture {
        /// File name.
        file: &'static str,
        /// What is wrong.
        message: String,
    },
    /// Building the flow state failed.
    #[error(transparent)]
    Flow(#[from] FlowError),
    /// Building the modes failed.
    #[error(transparent)]
    Eigen(#[from] EigenError),
    /// The stability analysis failed.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// A case could not be built.
    #[error(transparent)]
    Case(#[from] CaseError),
}

/// Which table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum TableId {
    /// Table 1: first-order critical velocity.
    One,
    /// Table 2: frequencies against truncation order.
    Two,
    /// Table 5: stability events.
    Five,
}

impl TableId {
    /// All reproduced tables.
    pub const ALL: [TableId; 3] = [TableId::One, TableId::Two, TableId::Five];

    /// Parses "1", "2", "5".
    pub fn parse(s: &str) -> Option<Self> {
        match s.trim() {
            "1" => Some(TableId::One),
            "2" => Some(TableId::Two),
            "5" => Some(TableId::Five),
            _ => None,
        }
    }
}

/// One compared entry.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Cell {
    /// The computed value; `None` where the event does not occur.
    pub computed: Option<f64>,
    /// The paper's value; `None` for "-".
    pub paper: Option<f64>,
    /// computed − paper (absolute) where both exist.
    pub deviation: Option<f64>,
    /// Whether the entry is within tolerance (both absent counts as within).
    pub within: bool,
    /// Where the paper's text gives a different value than its table
    /// (`fixtures/table5_errata.csv`): the text's value, which the
    /// comparison uses instead.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper_text: Option<f64>,
    /// With `paper_text`: computed − the table's value, shown beside the
    /// deviation from the text.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub table_deviation: Option<f64>,
}

impl Cell {
    fn absolute(computed: Option<f64>, paper: Option<f64>, tol: f64) -> Self {
        let deviation = match (computed, paper) {
            (Some(c), Some(p)) => Some(c - p),
            _ => None,
        };
        let within = match (computed, paper) {
            (Some(_), Some(_)) => deviation.is_some_and(|d| d.abs() <= tol),
            (None, None) => true,
            _ => false,
        };
        Self {
            computed,
            paper,
            deviation,
            within,
            paper_text: None,
            table_deviation: None,
        }
    }

    /// Compares against `text` (the paper's text) instead of the table value.
    fn with_text_value(self, text: f64, tol: f64) -> Self {
        let reference = Self::absolute(self.computed, Some(text), tol);
        Self {
            deviation: reference.deviation,
            within: reference.within,
            paper_text: Some(text),
            table_deviation: self.deviation,
            ..self
        }
    }

    fn relative(computed: f64, paper: f64, tol: f64) -> Self {
        let deviation = computed - paper;
        Self {
            computed: Some(computed),
            paper: Some(paper),
            deviation: Some(deviation),
            within: (deviation / paper).abs() <= tol,
            paper_text: None,
            table_deviation: None,
        }
    }

    /// deviation / reference, where both exist.
    pub fn relative_deviation(&self) -> Option<f64> {
        Some(self.deviation? / self.paper_text.or(self.paper)?)
    }
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.digits$}"))
}

fn fmt_dev(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "".to_string(), |v| format!("{v:+.digits$}"))
}

/// A parsed fixture: header and data rows (comments and blank lines dropped).
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

fn parse_csv(file: &'static str, src: &str) -> Result<Csv, PaperError> {
    let mut lines = src
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    let split = |l: &str| {
        l.split(',')
            .map(|c| c.trim().to_string())
            .collect::<Vec<_>>()
    };
    let header = split(lines.next().ok_or(PaperError::Fixture {
        file,
        message: "no header".into(),
    })?);
    let rows: Vec<_> = lines.map(split).collect();
    if let Some(bad) = rows.iter().find(|r| r.len() != header.len()) {
        return Err(PaperError::Fixture {
            file,
            message: format!(
                "row {bad:?} has {} fields, header {}",
                bad.len(),
                header.len()
            ),
        });
    }
    Ok(Csv { header, rows })
}

fn number(file: &'static str, s: &str) -> Result<f64, PaperError> {
    s.parse().map_err(|_| PaperError::Fixture {
        file,
        message: format!("`{s}` is not a number"),
    })
}

fn optional_number(file: &'static str, s: &str) -> Result<Option<f64>, PaperError> {
    if s == "-" {
        Ok(None)
    } else {
        number(file, s).map(Some)
    }
}

/// Table 3's pipe with the paper's fluid at gas volume fraction `eps_g`
/// (Monette–Pettigrew slip).
pub fn paper_state(eps_g: f64) -> Result<TwoPhaseState, PaperError> {
    let csv = parse_csv("table3.csv", TABLE3_CSV)?;
    let row = csv.rows.first().ok_or(PaperError::Fixture {
        file: "table3.csv",
        message: "no data row".into(),
    })?;
    let col = |name: &str| -> Result<f64, PaperError> {
        let k = csv
            .header
            .iter()
            .position(|h| h == name)
            .ok_or(PaperError::Fixture {
                file: "table3.csv",
                message: format!("no column {name}"),
            })?;
        number("table3.csv", &row[k])
    };
    let pipe = Pipe {
        ei: col("ei_n_m2")?,
        length: col("length_m")?,
        mass_per_length: col("mass_per_length_kg_m")?,
        inner_diameter: col("inner_diameter_m")?,
        gravity: PAPER_GRAVITY,
    };
    let slip = pipedyn_flow::slip_model("monette-pettigrew", &pipedyn_flow::Params::new())?;
    let fluid = Fluid {
        rho_gas: col("rho_gas_kg_m3")?,
        rho_liquid: col("rho_liquid_kg_m3")?,
        eps_g,
        slip: Arc::from(slip),
    };
    Ok(TwoPhaseState::new(pipe, fluid)?)
}

/// An end condition from a Table 1 λ entry: "0" is exactly simply
/// supported, "inf" exactly clamped, anything else a spring of that λ.
fn end_from_lambda(s: &str) -> Result<Arc<dyn BoundaryCondition>, PaperError> {
    Ok(match s {
        "0" => Arc::new(SimplySupported),
        "inf" => Arc::new(Clamped),
        other => Arc::new(RotationalSpring::from_lambda(number("table1.csv", other)?)?),
    })
}

/// The truncated model of the paper's pipe.
pub fn paper_model(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    modes: usize,
    eps_g: f64,
) -> Result<TruncatedModel, PaperError> {
    let set = pipedyn_eigen::solve(top, bottom, modes)?;
    Ok(GittOperators::assemble(&set).bind(paper_state(eps_g)?))
}

/// A boundary row of Tables 1 and 2.
#[derive(Clone, Debug, Serialize)]
pub struct BoundaryRow {
    /// The paper's name (SS, R-SS, SR, RR, CR, R-CC, CC).
    pub bc: String,
    /// λ1 as in the fixture ("0", "1e-7", …, "inf").
    pub lambda1: String,
    /// λ2 likewise.
    pub lambda2: String,
    #[serde(skip)]
    top: Arc<dyn BoundaryCondition>,
    #[serde(skip)]
    bottom: Arc<dyn BoundaryCondition>,
}

fn boundary_rows() -> Result<(Csv, Vec<BoundaryRow>), PaperError> {
    let csv = parse_csv("table1.csv", TABLE1_CSV)?;
    let rows = csv
        .rows
        .iter()
        .map(|r| {
            Ok(BoundaryRow {
                bc: r[0].clone(),
                lambda1: r[1].clone(),
                lambda2: r[2].clone(),
                top: end_from_lambda(&r[1])?,
                bottom: end_from_lambda(&r[2])?,
            })
        })
        .collect::<Result<Vec<_>, PaperError>>()?;
    Ok((csv, rows))
}

fn eps_columns(
    file: &'static str,
    header: &[String],
    prefix: &str,
) -> Result<Vec<f64>, PaperError> {
    header
        .iter()
        .filter_map(|h| h.strip_prefix(prefix))
        .map(|v| number(file, v))
        .collect()
}

/// Table 1: Γ_l,cr by boundary row and ε_g.
#[derive(Clone, Debug, Serialize)]
pub struct Table1 {
    /// ε_g of the columns.
    pub eps_g: Vec<f64>,
    /// Rows in the paper's order.
    pub rows: Vec<Table1Row>,
}

/// One row of Table 1.
#[derive(Clone, Debug, Serialize)]
pub struct Table1Row {
    /// End conditions.
    #[serde(flatten)]
    pub boundary: BoundaryRow,
    /// One cell per ε_g.
    pub cells: Vec<Cell>,
}

impl Table1 {
    /// Computes the table.
    pub fn compute() -> Result<Self, PaperError> {
        let (csv, rows) = boundary_rows()?;
        let eps_g = eps_columns("table1.csv", &csv.header, "eps_")?;
        let jobs: Vec<(usize, usize)> = (0..rows.len())
            .flat_map(|i| (0..eps_g.len()).map(move |j| (i, j)))
            .collect();
        let values: Vec<Result<Option<f64>, PaperError>> = jobs
            .par_iter()
            .map(|&(i, j)| {
                let b = &rows[i];
                let model = paper_model(b.top.as_ref(), b.bottom.as_ref(), PAPER_MODES, eps_g[j])?;
                Ok(critical_gamma(&model, TABLE1_GAMMA_MAX)?)
            })
            .collect();
        let mut values = values.into_iter();
        let mut out = Vec::with_capacity(rows.len());
        for (i, b) in rows.into_iter().enumerate() {
            let mut cells = Vec::with_capacity(eps_g.len());
            for j in 0..eps_g.len() {
                let computed = values.next().expect("one value per job")?;
                let paper = optional_number("table1.csv", &csv.rows[i][3 + j])?;
                cells.push(Cell::absolute(computed, paper, tolerance::TABLE1));
            }
            out.push(Table1Row { boundary: b, cells });
        }
        Ok(Self { eps_g, rows: out })
    }

    /// Entries outside tolerance.
    pub fn failures(&self) -> usize {
        failures(self.rows.iter().flat_map(|r| &r.cells))
    }

    /// Largest |deviation|.
    pub fn worst_deviation(&self) -> f64 {
        worst(self.rows.iter().flat_map(|r| &r.cells), |c| c.deviation)
    }

    /// Markdown, one column group (computed, paper, Δ) per ε_g.
    pub fn to_markdown(&self) -> String {
        let groups: Vec<String> = self.eps_g.iter().map(|e| format!("ε_g={e}")).collect();
        let mut s = table_header(
            "Table 1: first-order critical velocity Γ_l,cr (N_W = 10), tolerance ±0.005",
            &["BC", "λ1", "λ2"],
            &groups,
            "Δ",
        );
        for r in &self.rows {
            let _ = write!(
                s,
                "| {} | {} | {} |",
                r.boundary.bc, r.boundary.lambda1, r.boundary.lambda2
            );
            for c in &r.cells {
                let _ = write!(
                    s,
                    " {} | {} | {}{} |",
                    fmt_opt(c.computed, 3),
                    fmt_opt(c.paper, 3),
                    fmt_dev(c.deviation, 4),
                    if c.within { "" } else { " ✗" }
                );
            }
            s.push('\n');
        }
        align_markdown(&s)
    }

    /// CSV: bc, lambda1, lambda2, eps_g, computed, paper, deviation, within.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("bc,lambda1,lambda2,eps_g,computed,paper,deviation,within\n");
        for r in &self.rows {
            for (e, c) in self.eps_g.iter().zip(&r.cells) {
                let _ = writeln!(
                    s,
                    "{},{},{},{e},{},{},{},{}",
                    r.boundary.bc,
                    r.boundary.lambda1,
                    r.boundary.lambda2,
                    csv_opt(c.computed),
                    csv_opt(c.paper),
                    csv_opt(c.deviation),
                    c.within
                );
            }
        }
        s
    }
}

/// Pads the cells of every Markdown table in `md` so columns line up in a
/// terminal; the result is still Markdown.
pub fn align_markdown(md: &str) -> String {
    let mut out = String::with_capacity(md.len() * 2);
    let lines: Vec<&str> = md.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        if !lines[i].starts_with('|') {
            out.push_str(lines[i]);
            out.push('\n');
            i += 1;
            continue;
        }
        let start = i;
        while i < lines.len() && lines[i].starts_with('|') {
            i += 1;
        }
        let rows: Vec<Vec<String>> = lines[start..i]
            .iter()
            .map(|l| {
                l.trim_matches('|')
                    .split('|')
                    .map(|c| c.trim().to_string())
                    .collect()
            })
            .collect();
        let cols = rows.iter().map(Vec::len).max().unwrap_or(0);
        let is_rule = |c: &str| c.len() >= 3 && c.chars().all(|ch| ch == '-' || ch == ':');
        let mut width = vec![3; cols];
        for r in &rows {
            for (k, c) in r.iter().enumerate() {
                if !is_rule(c) {
                    width[k] = width[k].max(c.chars().count());
                }
            }
        }
        for r in &rows {
            out.push('|');
            for (k, w) in width.iter().enumerate() {
                let c = r.get(k).map_or("", String::as_str);
                let cell = if is_rule(c) {
                    let right = c.ends_with(':');
                    let mut rule = "-".repeat(if right { w - 1 } else { *w });
                    if right {
                        rule.push(':');
                    }
                    rule
                } else {
                    let pad = w - c.chars().count();
                    if k == 0 || c.chars().next().is_some_and(char::is_alphabetic) {
                        format!("{c}{}", " ".repeat(pad))
                    } else {
                        format!("{}{c}", " ".repeat(pad))
                    }
                };
                let _ = write!(out, " {cell} |");
            }
            out.push('\n');
        }
    }
    out
}

fn csv_opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, |v| format!("{v}"))
}

fn failures<'a>(cells: impl Iterator<Item = &'a Cell>) -> usize {
    cells.filter(|c| !c.within).count()
}

/// The title and header rows of a comparison table: the key columns, then
/// (value, paper, Δ) per column group.
fn table_header(title: &str, keys: &[&str], groups: &[String], delta: &str) -> String {
    let mut s = format!("### {title}\n\n|");
    for k in keys {
        let _ = write!(s, " {k} |");
    }
    for g in groups {
        let _ = write!(s, " {g} | paper | {delta} |");
    }
    s.push_str("\n|");
    s.push_str(&"---|".repeat(keys.len()));
    s.push_str(&"---:|---:|---:|".repeat(groups.len()));
    s.push('\n');
    s
}

fn worst<'a>(cells: impl Iterator<Item = &'a Cell>, f: impl Fn(&Cell) -> Option<f64>) -> f64 {
    cells.filter_map(f).fold(0.0_f64, |m, d| m.max(d.abs()))
}

/// Table 2: Re ω of the first four orders at Γ_l = 4 against N_W.
#[derive(Clone, Debug, Serialize)]
pub struct Table2 {
    /// The truncation orders of the columns.
    pub modes: Vec<usize>,
    /// Rows in the paper's order.
    pub rows: Vec<Table2Row>,
}

/// One row of Table 2.
#[derive(Clone, Debug, Serialize)]
pub struct Table2Row {
    /// Mode order (1-based).
    pub order: usize,
    /// End-condition name (as in Table 1).
    pub bc: String,
    /// Gas volume fraction.
    pub eps_g: f64,
    /// One cell per N_W.
    pub cells: Vec<Cell>,
}

impl Table2 {
    /// Computes the table.
    pub fn compute() -> Result<Self, PaperError> {
        let (_, bcs) = boundary_rows()?;
        let csv = parse_csv("table2.csv", TABLE2_CSV)?;
        let modes: Vec<usize> = csv
            .header
            .iter()
            .filter_map(|h| h.strip_prefix("nw"))
            .map(|v| {
                v.parse().map_err(|_| PaperError::Fixture {
                    file: "table2.csv",
                    message: format!("bad column nw{v}"),
                })
            })
            .collect::<Result<_, _>>()?;
        // Each (bc, ε_g, N_W) needs one solve; all four orders come from it.
        let mut keys: Vec<(String, f64)> = Vec::new();
        for r in &csv.rows {
            let key = (r[1].clone(), number("table2.csv", &r[2])?);
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
        let jobs: Vec<(usize, usize)> = (0..keys.len())
            .flat_map(|k| (0..modes.len()).map(move |m| (k, m)))
            .collect();
        let spectra: Vec<Result<Vec<f64>, PaperError>> = jobs
            .par_iter()
            .map(|&(k, m)| {
                let (bc, eps) = &keys[k];
                let b = bcs
                    .iter()
                    .find(|b| &b.bc == bc)
                    .ok_or(PaperError::Fixture {
                        file: "table2.csv",
                        message: format!("boundary row {bc} is not in Table 1"),
                    })?;
                let model = paper_model(b.top.as_ref(), b.bottom.as_ref(), modes[m], *eps)?;
                let mut an = StabilityAnalyzer::new(&model);
                Ok(an
                    .orders(TABLE2_GAMMA_L)?
                    .iter()
                    .map(|o| o.omega.re)
                    .collect())
            })
            .collect();
        let spectra = spectra.into_iter().collect::<Result<Vec<_>, _>>()?;
        let mut rows = Vec::with_capacity(csv.rows.len());
        for r in &csv.rows {
            let order: usize = r[0].parse().map_err(|_| PaperError::Fixture {
                file: "table2.csv",
                message: format!("bad order {}", r[0]),
            })?;
            let eps_g = number("table2.csv", &r[2])?;
            let k = keys
                .iter()
                .position(|(bc, e)| bc == &r[1] && *e == eps_g)
                .expect("keys were collected from these rows");
            let mut cells = Vec::with_capacity(modes.len());
            for m in 0..modes.len() {
                let paper = number("table2.csv", &r[3 + m])?;
                let computed = spectra[k * modes.len() + m]
                    .get(order - 1)
                    .copied()
                    .unwrap_or(f64::NAN);
                cells.push(Cell::relative(computed, paper, tolerance::TABLE2));
            }
            rows.push(Table2Row {
                order,
                bc: r[1].clone(),
                eps_g,
                cells,
            });
        }
        Ok(Self { modes, rows })
    }

    /// Entries outside tolerance.
    pub fn failures(&self) -> usize {
        failures(self.rows.iter().flat_map(|r| &r.cells))
    }

    /// Largest |relative deviation|.
    pub fn worst_relative_deviation(&self) -> f64 {
        worst(
            self.rows.iter().flat_map(|r| &r.cells),
            Cell::relative_deviation,
        )
    }

    /// Markdown, one column group (computed, paper, Δ%) per N_W.
    pub fn to_markdown(&self) -> String {
        let groups: Vec<String> = self.modes.iter().map(|n| format!("N_W={n}")).collect();
        let mut s = table_header(
            "Table 2: Re ω of the first four orders at Γ_l = 4, tolerance 0.05 %",
            &["order", "BC", "ε_g"],
            &groups,
            "Δ%",
        );
        for r in &self.rows {
            let _ = write!(s, "| {} | {} | {} |", r.order, r.bc, r.eps_g);
            for c in &r.cells {
                let _ = write!(
                    s,
                    " {} | {} | {}{} |",
                    fmt_opt(c.computed, 3),
                    fmt_opt(c.paper, 3),
                    c.relative_deviation()
                        .map_or(String::new(), |d| format!("{:+.3}", 100.0 * d)),
                    if c.within { "" } else { " ✗" }
                );
            }
            s.push('\n');
        }
        align_markdown(&s)
    }

    /// CSV: order, bc, eps_g, n_w, computed, paper, deviation, within.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("order,bc,eps_g,n_w,computed,paper,deviation,within\n");
        for r in &self.rows {
            for (n, c) in self.modes.iter().zip(&r.cells) {
                let _ = writeln!(
                    s,
                    "{},{},{},{n},{},{},{},{}",
                    r.order,
                    r.bc,
                    r.eps_g,
                    csv_opt(c.computed),
                    csv_opt(c.paper),
                    csv_opt(c.deviation),
                    c.within
                );
            }
        }
        s
    }
}

/// All events of one Table 5 pair (ε_g = 0.5, N_W = 10, Γ_l ≤ 15).
pub fn table5_events(r1: f64, r2: f64) -> Result<Vec<StabilityEvent>, PaperError> {
    let top = RotationalSpring::from_factor(r1)?;
    let bottom = RotationalSpring::from_factor(r2)?;
    let model = paper_model(&top, &bottom, PAPER_MODES, TABLE5_EPS_G)?;
    let mut an = StabilityAnalyzer::new(&model);
    let changes = an.events(TABLE5_GAMMA_MAX, &EventOptions::default())?;
    Ok(label_events(&changes))
}

/// Table 5: Γ_l of the stability events by r2 (row group), event and r1.
#[derive(Clone, Debug, Serialize)]
pub struct Table5 {
    /// r1 of the columns.
    pub r1: Vec<f64>,
    /// Rows in the paper's order.
    pub rows: Vec<Table5Row>,
}

/// One row of Table 5.
#[derive(Clone, Debug, Serialize)]
pub struct Table5Row {
    /// Bottom stiffness factor.
    pub r2: f64,
    /// The paper's event label.
    pub event: EventLabel,
    /// The computed event compared in this row: the same label, except
    /// V_23 for r2 ≥ 0.3, which the paper fills with V_34.
    pub compared_with: EventLabel,
    /// One cell per r1.
    pub cells: Vec<Cell>,
}

/// The computed event that the paper's row `label` holds at bottom
/// factor `r2` (docs/model.md §8).
pub fn table5_mapping(label: EventLabel, r2: f64) -> EventLabel {
    if label == EventLabel::V23 && r2 >= 0.3 {
        EventLabel::V34
    } else {
        label
    }
}

impl Table5 {
    /// Computes the table (the 25 pairs in parallel).
    pub fn compute() -> Result<Self, PaperError> {
        let csv = parse_csv("table5.csv", TABLE5_CSV)?;
        let errata = parse_csv("table5_errata.csv", TABLE5_ERRATA_CSV)?;
        let mut matched = vec![false; errata.rows.len()];
        let r1 = eps_columns("table5.csv", &csv.header, "r1_")?;
        let mut r2s: Vec<f64> = Vec::new();
        for row in &csv.rows {
            let r2 = number("table5.csv", &row[0])?;
            if !r2s.contains(&r2) {
                r2s.push(r2);
            }
        }
        let pairs: Vec<(f64, f64)> = r2s
            .iter()
            .flat_map(|&b| r1.iter().map(move |&a| (a, b)))
            .collect();
        let events: Vec<Vec<StabilityEvent>> = pairs
            .par_iter()
            .map(|&(a, b)| table5_events(a, b))
            .collect::<Result<_, _>>()?;
        let mut rows = Vec::with_capacity(csv.rows.len());
        for row in &csv.rows {
            let r2 = number("table5.csv", &row[0])?;
            let event = EventLabel::parse(&row[1]).ok_or(PaperError::Fixture {
                file: "table5.csv",
                message: format!("unknown event {}", row[1]),
            })?;
            let compared_with = table5_mapping(event, r2);
            let mut cells = Vec::with_capacity(r1.len());
            for (j, &a) in r1.iter().enumerate() {
                let k = pairs
                    .iter()
                    .position(|&(x, y)| x == a && y == r2)
                    .expect("pairs cover the rows");
                let computed = find_label(&events[k], compared_with);
                let paper = optional_number("table5.csv", &row[2 + j])?;
                let mut cell = Cell::absolute(computed, paper, tolerance::TABLE5);
                for (row_index, e) in errata.rows.iter().enumerate() {
                    let same = number("table5_errata.csv", &e[0])? == r2
                        && EventLabel::parse(&e[1]) == Some(event)
                        && number("table5_errata.csv", &e[2])? == a;
                    if same {
                        if optional_number("table5_errata.csv", &e[3])? != paper {
                            return Err(PaperError::Fixture {
                                file: "table5_errata.csv",
                                message: format!("table value {} does not match table5.csv", e[3]),
                            });
                        }
                        let text = number("table5_errata.csv", &e[4])?;
                        cell = cell.with_text_value(text, tolerance::TABLE5);
                        matched[row_index] = true;
                    }
                }
                cells.push(cell);
            }
            rows.push(Table5Row {
                r2,
                event,
                compared_with,
                cells,
            });
        }
        if let Some(k) = matched.iter().position(|m| !m) {
            return Err(PaperError::Fixture {
                file: "table5_errata.csv",
                message: format!("row {:?} matches no entry of Table 5", errata.rows[k]),
            });
        }
        Ok(Self { r1, rows })
    }

    /// Entries compared with the paper's text instead of its table:
    /// (r2, event, r1, cell).
    pub fn text_comparisons(&self) -> Vec<(f64, EventLabel, f64, Cell)> {
        let mut out = Vec::new();
        for r in &self.rows {
            for (a, c) in self.r1.iter().zip(&r.cells) {
                if c.paper_text.is_some() {
                    out.push((r.r2, r.event, *a, *c));
                }
            }
        }
        out
    }

    /// Entries outside tolerance (including an event where the paper has
    /// "-", or none where it has a value).
    pub fn failures(&self) -> usize {
        failures(self.rows.iter().flat_map(|r| &r.cells))
    }

    /// Largest |deviation|.
    pub fn worst_deviation(&self) -> f64 {
        worst(self.rows.iter().flat_map(|r| &r.cells), |c| c.deviation)
    }

    /// Markdown, one column group (computed, paper, Δ) per r1.
    pub fn to_markdown(&self) -> String {
        let groups: Vec<String> = self.r1.iter().map(|a| format!("r1={a}")).collect();
        let mut s = table_header(
            "Table 5: Γ_l at stability events (ε_g = 0.5, N_W = 10, Γ_l ≤ 15), tolerance ±0.015",
            &["r2", "event"],
            &groups,
            "Δ",
        );
        for r in &self.rows {
            let mark = if r.compared_with != r.event {
                "†"
            } else {
                ""
            };
            let _ = write!(s, "| {} | {}{mark} |", r.r2, r.event);
            for c in &r.cells {
                let paper = match c.paper_text {
                    Some(t) => format!("{}‡{t:.2}", fmt_opt(c.paper, 2)),
                    None => fmt_opt(c.paper, 2),
                };
                let _ = write!(
                    s,
                    " {} | {paper} | {}{} |",
                    fmt_opt(c.computed, 2),
                    fmt_dev(c.deviation, 4),
                    if c.within { "" } else { " ✗" }
                );
            }
            s.push('\n');
        }
        s.push_str("\n† the paper lists V_34 under V_23 for r2 ≥ 0.3 (docs/model.md §8); compared with the computed V_34.\n");
        s.push_str("‡ the paper's table says the first value, its text the second (fixtures/table5_errata.csv); Δ is against the text.\n");
        for (r2, event, r1, c) in self.text_comparisons() {
            let _ = writeln!(
                s,
                "‡ r2 = {r2}, {event}, r1 = {r1}: computed {}, Δ from the table {}, from the text {}.",
                fmt_opt(c.computed, 4),
                fmt_dev(c.table_deviation, 4),
                fmt_dev(c.deviation, 4)
            );
        }
        align_markdown(&s)
    }

    /// CSV: r2, event, compared_with, r1, computed, paper, paper_text,
    /// deviation (from paper_text where given, else from paper),
    /// deviation_from_table, within.
    pub fn to_csv(&self) -> String {
        let mut s = String::from(
            "r2,event,compared_with,r1,computed,paper,paper_text,deviation,deviation_from_table,within\n",
        );
        for r in &self.rows {
            for (a, c) in self.r1.iter().zip(&r.cells) {
                let _ = writeln!(
                    s,
                    "{},{},{},{a},{},{},{},{},{},{}",
                    r.r2,
                    r.event,
                    r.compared_with,
                    csv_opt(c.computed),
                    csv_opt(c.paper),
                    csv_opt(c.paper_text),
                    csv_opt(c.deviation),
                    csv_opt(c.table_deviation.or(c.deviation)),
                    c.within
                );
            }
        }
        s
    }
}

/// The reproduced tables.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Reproduction {
    /// Table 1, if requested.
    pub table1: Option<Table1>,
    /// Table 2, if requested.
    pub table2: Option<Table2>,
    /// Table 5, if requested.
    pub table5: Option<Table5>,
}

/// Computes the requested tables.
pub fn reproduce(tables: &[TableId]) -> Result<Reproduction, PaperError> {
    let mut out = Reproduction::default();
    for t in tables {
        match t {
            TableId::One if out.table1.is_none() => out.table1 = Some(Table1::compute()?),
            TableId::Two if out.table2.is_none() => out.table2 = Some(Table2::compute()?),
            TableId::Five if out.table5.is_none() => out.table5 = Some(Table5::compute()?),
            _ => {}
        }
    }
    Ok(out)
}

impl Reproduction {
    /// Entries outside tolerance, over all tables.
    pub fn failures(&self) -> usize {
        self.table1.as_ref().map_or(0, Table1::failures)
            + self.table2.as_ref().map_or(0, Table2::failures)
            + self.table5.as_ref().map_or(0, Table5::failures)
    }

    /// All tables as Markdown, with a summary line each.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        if let Some(t) = &self.table1 {
            s.push_str(&t.to_markdown());
            let _ = writeln!(
                s,
                "\n{} of {} entries outside tolerance; largest |Δ| = {:.4}\n",
                t.failures(),
                t.rows.len() * t.eps_g.len(),
                t.worst_deviation()
            );
        }
        if let Some(t) = &self.table2 {
            s.push_str(&t.to_markdown());
            let _ = writeln!(
                s,
                "\n{} of {} entries outside tolerance; largest |Δ|/paper = {:.4} %\n",
                t.failures(),
                t.rows.len() * t.modes.len(),
                100.0 * t.worst_relative_deviation()
            );
        }
        if let Some(t) = &self.table5 {
            s.push_str(&t.to_markdown());
            let _ = writeln!(
                s,
                "\n{} of {} entries outside tolerance; largest |Δ| = {:.4}; {} compared with the paper's text (‡)\n",
                t.failures(),
                t.rows.len() * t.r1.len(),
                t.worst_deviation(),
                t.text_comparisons().len()
            );
        }
        s
    }
}

/// A figure of the paper to redraw: Re ω and Im ω of the first four orders
/// against Γ_l (Figures 5–9 and 11–14), for the paper's pipe.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FigureSpec {
    /// File stem, e.g. `fig07`.
    pub id: &'static str,
    /// Caption.
    pub title: &'static str,
    /// Gas volume fraction.
    pub eps_g: f64,
    /// Top stiffness factor.
    pub r1: f64,
    /// Bottom stiffness factor.
    pub r2: f64,
}

/// Figures 5–9 (r1 = r2 = 0.5, ε_g varies) and 11–14 (ε_g = 0.5, r1 = 0.5,
/// r2 varies), as captioned in the paper.
pub const FIGURES: [FigureSpec; 9] = [
    FigureSpec {
        id: "fig05",
        title: "Figure 5: first four orders, ε_g = 0, r1 = r2 = 0.5",
        eps_g: 0.0,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig06",
        title: "Figure 6: first four orders, ε_g = 0.1, r1 = r2 = 0.5",
        eps_g: 0.1,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig07",
        title: "Figure 7: first four orders, ε_g = 0.5, r1 = r2 = 0.5",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig08",
        title: "Figure 8: first four orders, ε_g = 0.9, r1 = r2 = 0.5",
        eps_g: 0.9,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig09",
        title: "Figure 9: first four orders, ε_g = 0.99, r1 = r2 = 0.5",
        eps_g: 0.99,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig11",
        title: "Figure 11: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.01",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.01,
    },
    FigureSpec {
        id: "fig12",
        title: "Figure 12: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.3",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.3,
    },
    FigureSpec {
        id: "fig13",
        title: "Figure 13: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.7",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.7,
    },
    FigureSpec {
        id: "fig14",
        title: "Figure 14: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.99",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.99,
    },
];

impl FigureSpec {
    /// The paper's case (Table 3 pipe, N_W = 10) with this figure's ε_g and
    /// stiffness factors.
    pub fn case(&self) -> Result<Case, CaseError> {
        Case::default_case().with_overrides(&[
            ("fluid.eps_g".to_string(), self.eps_g.to_string()),
            (
                "boundary.top.model".to_string(),
                "\"rotational-spring\"".to_string(),
            ),
            ("boundary.top.r".to_string(), self.r1.to_string()),
            (
                "boundary.bottom.model".to_string(),
                "\"rotational-spring\"".to_string(),
            ),
            ("boundary.bottom.r".to_string(), self.r2.to_string()),
            ("solver.modes".to_string(), PAPER_MODES.to_string()),
        ])
    }
}
