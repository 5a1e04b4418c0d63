//! Table 2: Re ω of the first four orders at Γ_l = 4 against the
//! truncation order N_W.

use super::cell::{Cell, failures, worst};
use super::fixtures::{Fixture, TABLE2_CSV};
use super::model::{boundary_rows, paper_model};
use super::render::{Delta, Layout, groups};
use super::{PaperError, TABLE2_GAMMA_L, tolerance};
use pipedyn_stability::StabilityAnalyzer;
use rayon::prelude::*;
use serde::Serialize;

/// Table 2: Re ω of the first four orders at Γ_l = 4 against N_W.
#[derive(Clone, Debug, Serialize)]
pub struct Table2 {
    /// The truncation orders N_W of the columns (serialized as `modes`).
    #[serde(rename = "modes")]
    pub n_w: Vec<usize>,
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
        let csv = Fixture::parse("table2.csv", TABLE2_CSV)?;
        let columns = csv.prefixed::<usize>("nw")?;
        let n_w: Vec<usize> = columns.iter().map(|&(_, n)| n).collect();
        let (order_col, bc_col, eps_col) = (
            csv.column("order")?,
            csv.column("bc")?,
            csv.column("eps_g")?,
        );
        // Each (bc, ε_g, N_W) needs one solve; all four orders come from it.
        let mut keys: Vec<(String, f64)> = Vec::new();
        for r in csv.records() {
            let key = (csv.text(r, bc_col).to_string(), csv.number(r, eps_col)?);
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
        let jobs: Vec<(usize, usize)> = (0..keys.len())
            .flat_map(|k| (0..n_w.len()).map(move |m| (k, m)))
            .collect();
        let spectra: Vec<Result<Vec<f64>, PaperError>> = jobs
            .par_iter()
            .map(|&(k, m)| {
                let (bc, eps) = &keys[k];
                let b = bcs
                    .iter()
                    .find(|b| &b.bc == bc)
                    .ok_or_else(|| csv.error(format!("boundary row {bc} is not in Table 1")))?;
                let model = paper_model(b.top.as_ref(), b.bottom.as_ref(), n_w[m], *eps)?;
                let mut an = StabilityAnalyzer::new(&model);
                Ok(an
                    .orders(TABLE2_GAMMA_L)?
                    .iter()
                    .map(|o| o.omega.re)
                    .collect())
            })
            .collect();
        let spectra = spectra.into_iter().collect::<Result<Vec<_>, _>>()?;
        let mut rows = Vec::with_capacity(csv.records().len());
        for r in csv.records() {
            let order_text = csv.text(r, order_col);
            let order: usize = order_text
                .parse()
                .map_err(|_| csv.error(format!("bad order {order_text}")))?;
            let bc = csv.text(r, bc_col);
            let eps_g = csv.number(r, eps_col)?;
            let k = keys
                .iter()
                .position(|(b, e)| b == bc && *e == eps_g)
                .expect("keys were collected from these rows");
            let mut cells = Vec::with_capacity(n_w.len());
            for (m, &(col, _)) in columns.iter().enumerate() {
                let paper = csv.number(r, col)?;
                let computed = spectra[k * n_w.len() + m]
                    .get(order - 1)
                    .copied()
                    .unwrap_or(f64::NAN);
                cells.push(Cell::relative(computed, paper, tolerance::TABLE2));
            }
            rows.push(Table2Row {
                order,
                bc: bc.to_string(),
                eps_g,
                cells,
            });
        }
        Ok(Self { n_w, rows })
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

    fn layout(&self) -> Layout<'_> {
        Layout {
            title: "Table 2: Re ω of the first four orders at Γ_l = 4, tolerance 0.05 %",
            markdown_keys: &["order", "BC", "ε_g"],
            csv_keys: &["order", "bc", "eps_g"],
            group_key: "n_w",
            groups: groups("N_W", &self.n_w),
            delta: ("Δ%", Delta::RelativePercent),
            ..Layout::compared(&self.rows, |r| {
                let keys = vec![r.order.to_string(), r.bc.clone(), r.eps_g.to_string()];
                (keys, &r.cells)
            })
        }
    }

    /// Markdown, one column group (computed, paper, Δ%) per N_W.
    pub fn to_markdown(&self) -> String {
        self.layout().markdown()
    }

    /// CSV: order, bc, eps_g, n_w, computed, paper, deviation, within.
    pub fn to_csv(&self) -> String {
        self.layout().csv()
    }
}
