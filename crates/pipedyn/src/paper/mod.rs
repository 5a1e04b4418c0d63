//! Reproduction of the paper's Tables 1, 2 and 5 (Fu et al. 2025).
//!
//! The one home of everything specific to the paper: its pipe (Table 3),
//! its tables' settings and tolerances, its names for stability events
//! ([`labels`]), and the specifications of its figures ([`figures`]).
//! Every number here is computed by the library; the paper's values are
//! read from the transcriptions in this crate's `fixtures/` (embedded at
//! compile time, so the binary needs no files; [`fixtures`]) and only ever
//! used for comparison.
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
//!
//! Files: [`fixtures`] (the embedded CSV, read by header), `model` (the
//! paper's pipe and cases), `cell` (one compared entry), `render` (one
//! Markdown/CSV renderer for all tables), `table1`, `table2`, `table5`,
//! [`labels`], [`figures`], [`figure_data`] (the numbers each figure
//! plots) and `report` (the typed reproduction, [`reproduce_report`]).

mod cell;
pub mod figure_data;
pub mod figures;
pub mod fixtures;
pub mod labels;
mod model;
mod render;
mod report;
mod table1;
mod table2;
mod table5;

pub use cell::Cell;
pub use figure_data::{
    FIGURE_COUNT, FIGURE_GAMMA, FIGURE_ORDERS, Figure3Data, Figure3PanelData, Figure10Data,
    Figure10PanelData, FigureData, FrequencyFigure, MapFigure,
};
pub use figures::{
    FIGURES, Figure3Spec, Figure10Panel, Figure10Spec, FigureSpec, PanelSpec, figure3, figure10,
};
pub use fixtures::{TABLE1_CSV, TABLE2_CSV, TABLE3_CSV, TABLE5_CSV, TABLE5_ERRATA_CSV};
pub use labels::{EventLabel, StabilityEvent, find_label, label_events};
pub use model::{BoundaryRow, CLAMPED, paper_case, paper_model, paper_state};
pub use render::align_markdown;
pub use report::{ReproduceOptions, ReproduceReport, Tolerances, parse_tables, reproduce_report};
pub use table1::{Table1, Table1Row};
pub use table2::{Table2, Table2Row};
pub use table5::{Table5, Table5Row, table5_events, table5_mapping};

use crate::case::CaseError;
use pipedyn_eigen::EigenError;
use pipedyn_flow::FlowError;
use pipedyn_stability::StabilityError;
use serde::Serialize;
use std::fmt::Write as _;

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
                t.rows.len() * t.n_w.len(),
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
