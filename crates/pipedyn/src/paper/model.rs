//! The paper's pipe as a model: Table 3's parameters, the end conditions of
//! Tables 1 and 2, and the case a figure of the paper uses.

use super::fixtures::{Fixture, TABLE1_CSV, TABLE3_CSV};
use super::{PAPER_GRAVITY, PAPER_MODES, PaperError};
use crate::case::{Case, CaseError};
use pipedyn_eigen::{BoundaryCondition, Clamped, RotationalSpring, SimplySupported};
use pipedyn_flow::{Fluid, Pipe, TwoPhaseState};
use pipedyn_transform::{GittOperators, TruncatedModel};
use serde::Serialize;
use std::sync::{Arc, OnceLock};

/// Table 3's numbers, parsed once: every table entry builds a state from
/// them, and parsing the CSV again for each of Table 2's solves cost about
/// a tenth of that table's time.
#[derive(Clone, Copy, Debug)]
struct Table3 {
    ei: f64,
    length: f64,
    mass_per_length: f64,
    inner_diameter: f64,
    rho_gas: f64,
    rho_liquid: f64,
}

impl Table3 {
    fn parse() -> Result<Self, PaperError> {
        let csv = Fixture::parse("table3.csv", TABLE3_CSV)?;
        let row = csv
            .records()
            .first()
            .ok_or_else(|| csv.error("no data row".into()))?;
        let col = |name: &str| -> Result<f64, PaperError> { csv.number(row, csv.column(name)?) };
        Ok(Self {
            ei: col("ei_n_m2")?,
            length: col("length_m")?,
            mass_per_length: col("mass_per_length_kg_m")?,
            inner_diameter: col("inner_diameter_m")?,
            rho_gas: col("rho_gas_kg_m3")?,
            rho_liquid: col("rho_liquid_kg_m3")?,
        })
    }

    /// The parsed table (an error, re-derived on each call, only if the
    /// embedded fixture is broken).
    fn get() -> Result<Self, PaperError> {
        static PARSED: OnceLock<Table3> = OnceLock::new();
        if let Some(t) = PARSED.get() {
            return Ok(*t);
        }
        let t = Self::parse()?;
        Ok(*PARSED.get_or_init(|| t))
    }
}

/// Table 3's pipe with the paper's fluid at gas volume fraction `eps_g`
/// (Monette–Pettigrew slip).
pub fn paper_state(eps_g: f64) -> Result<TwoPhaseState, PaperError> {
    let t = Table3::get()?;
    let pipe = Pipe {
        ei: t.ei,
        length: t.length,
        mass_per_length: t.mass_per_length,
        inner_diameter: t.inner_diameter,
        gravity: PAPER_GRAVITY,
    };
    let slip = pipedyn_flow::slip_model("monette-pettigrew", &pipedyn_flow::Params::new())?;
    let fluid = Fluid {
        rho_gas: t.rho_gas,
        rho_liquid: t.rho_liquid,
        eps_g,
        slip: Arc::from(slip),
    };
    Ok(TwoPhaseState::new(pipe, fluid)?)
}

/// The truncated model of the paper's pipe: N_W = `n_w` beam modes under
/// `top` and `bottom`, bound to the flow state at gas fraction `eps_g`.
pub fn paper_model(
    top: &dyn BoundaryCondition,
    bottom: &dyn BoundaryCondition,
    n_w: usize,
    eps_g: f64,
) -> Result<TruncatedModel, PaperError> {
    let beam_modes = pipedyn_eigen::solve(top, bottom, n_w)?;
    Ok(GittOperators::assemble(&beam_modes).bind(paper_state(eps_g)?))
}

/// The paper's case (the default case: Table 3's pipe, N_W = 10) with gas
/// volume fraction `eps_g` and rotational springs of stiffness factors `r1`
/// (top) and `r2` (bottom), as the paper's figures use it.
pub fn paper_case(eps_g: f64, r1: f64, r2: f64) -> Result<Case, CaseError> {
    Case::default_case().with_overrides(&[
        ("fluid.eps_g".to_string(), eps_g.to_string()),
        (
            "boundary.top.model".to_string(),
            "\"rotational-spring\"".to_string(),
        ),
        ("boundary.top.r".to_string(), r1.to_string()),
        (
            "boundary.bottom.model".to_string(),
            "\"rotational-spring\"".to_string(),
        ),
        ("boundary.bottom.r".to_string(), r2.to_string()),
        ("solver.modes".to_string(), PAPER_MODES.to_string()),
    ])
}

/// A boundary row of Tables 1 and 2.
#[derive(Clone, Debug, Serialize)]
pub struct BoundaryRow {
    /// The paper's name (SS, R-SS, SR, RR, CR, R-CC, CC).
    pub bc: String,
    /// λ1 as in the fixture ("0", "1e-7", …), and [`CLAMPED`] for the
    /// fixture's "inf": an infinite λ is a clamped end, and no table
    /// prints `inf` (issue 24 class 10).
    pub lambda1: String,
    /// λ2 likewise.
    pub lambda2: String,
    #[serde(skip)]
    pub(crate) top: Arc<dyn BoundaryCondition>,
    #[serde(skip)]
    pub(crate) bottom: Arc<dyn BoundaryCondition>,
}

/// The token of Tables 1 and 2 (CSV, JSON) for λ = ∞, a clamped end;
/// Markdown shows it as `∞ (clamped)`.
pub const CLAMPED: &str = "clamped";

/// A λ entry of the fixture as the tables show it: [`CLAMPED`] for "inf".
fn lambda_text(s: &str) -> String {
    if s == "inf" { CLAMPED } else { s }.to_string()
}

/// A λ key of Tables 1 and 2 as Markdown shows it: `∞ (clamped)` for
/// [`CLAMPED`].
pub(crate) fn lambda_markdown(s: &str) -> String {
    if s == CLAMPED {
        "∞ (clamped)".to_string()
    } else {
        s.to_string()
    }
}

/// An end condition from a Table 1 λ entry: "0" is exactly simply
/// supported, "inf" exactly clamped, anything else a spring of that λ.
fn end_from_lambda(csv: &Fixture, s: &str) -> Result<Arc<dyn BoundaryCondition>, PaperError> {
    Ok(match s {
        "0" => Arc::new(SimplySupported),
        "inf" => Arc::new(Clamped),
        other => Arc::new(RotationalSpring::from_lambda(csv.parse_number(other)?)?),
    })
}

/// Table 1's fixture and its boundary rows, in the paper's order.
pub(crate) fn boundary_rows() -> Result<(Fixture, Vec<BoundaryRow>), PaperError> {
    let csv = Fixture::parse("table1.csv", TABLE1_CSV)?;
    let (bc, l1, l2) = (
        csv.column("bc")?,
        csv.column("lambda1")?,
        csv.column("lambda2")?,
    );
    let rows = csv
        .records()
        .iter()
        .map(|r| {
            Ok(BoundaryRow {
                bc: csv.text(r, bc).to_string(),
                lambda1: lambda_text(csv.text(r, l1)),
                lambda2: lambda_text(csv.text(r, l2)),
                top: end_from_lambda(&csv, csv.text(r, l1))?,
                bottom: end_from_lambda(&csv, csv.text(r, l2))?,
            })
        })
        .collect::<Result<Vec<_>, PaperError>>()?;
    Ok((csv, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One source for the pipe: the default case `fixtures/fu2025.toml`
    /// repeats Table 3 (`fixtures/table3.csv`, the source) and must agree
    /// with it exactly, gravity included (docs/model.md §4: 9.81).
    #[test]
    fn default_case_repeats_table3_exactly() {
        let table3 = paper_state(0.5).unwrap();
        let case = Case::default_case();
        let state = case.state();
        let (p, q) = (table3.pipe().unwrap(), state.pipe().unwrap());
        assert_eq!(p.ei, q.ei, "pipe.ei");
        assert_eq!(p.length, q.length, "pipe.length");
        assert_eq!(p.mass_per_length, q.mass_per_length, "pipe.mass_per_length");
        assert_eq!(p.inner_diameter, q.inner_diameter, "pipe.inner_diameter");
        assert_eq!(p.gravity, q.gravity, "pipe.gravity");
        let (f, g) = (table3.fluid().unwrap(), state.fluid().unwrap());
        assert_eq!(f.rho_gas, g.rho_gas, "fluid.rho_gas");
        assert_eq!(f.rho_liquid, g.rho_liquid, "fluid.rho_liquid");
        assert_eq!(f.eps_g, g.eps_g, "fluid.eps_g");
        assert_eq!(f.slip.name(), g.slip.name(), "fluid.slip");
    }
}
