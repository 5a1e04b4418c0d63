//! Table 1: the first-order critical velocity Γ_l,cr (first divergence) at
//! N_W = 10 for seven end-condition rows and three ε_g.

use super::cell::{Cell, failures, worst};
use super::model::{BoundaryRow, boundary_rows, lambda_markdown, paper_model};
use super::render::{Layout, groups};
use super::{PAPER_MODES, PaperError, TABLE1_GAMMA_MAX, tolerance};
use pipedyn_stability::critical_gamma;
use rayon::prelude::*;
use serde::Serialize;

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
        let columns = csv.prefixed::<f64>("eps_")?;
        let eps_g: Vec<f64> = columns.iter().map(|&(_, e)| e).collect();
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
        for (b, record) in rows.into_iter().zip(csv.records()) {
            let mut cells = Vec::with_capacity(eps_g.len());
            for &(k, _) in &columns {
                let computed = values.next().expect("one value per job")?;
                let paper = csv.optional_number(record, k)?;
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

    fn layout(&self) -> Layout<'_> {
        let mut layout = Layout {
            title: "Table 1: first-order critical velocity Γ_l,cr (N_W = 10), tolerance ±0.005",
            markdown_keys: &["BC", "λ1", "λ2"],
            csv_keys: &["bc", "lambda1", "lambda2"],
            group_key: "eps_g",
            groups: groups("ε_g", &self.eps_g),
            ..Layout::compared(&self.rows, |r| {
                let b = &r.boundary;
                let keys = vec![b.bc.clone(), b.lambda1.clone(), b.lambda2.clone()];
                (keys, &r.cells)
            })
        };
        for row in &mut layout.rows {
            for k in &mut row.markdown_keys {
                *k = lambda_markdown(k);
            }
        }
        layout
    }

    /// Markdown, one column group (computed, paper, Δ) per ε_g.
    pub fn to_markdown(&self) -> String {
        self.layout().markdown()
    }

    /// CSV: bc, lambda1, lambda2, eps_g, computed, paper, deviation, within.
    pub fn to_csv(&self) -> String {
        self.layout().csv()
    }
}
