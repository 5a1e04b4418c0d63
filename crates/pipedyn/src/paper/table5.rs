//! Table 5: Γ_l of the stability events for ε_g = 0.5, r1, r2 ∈ {0.01,
//! 0.3, 0.5, 0.7, 0.99}, N_W = 10, Γ_l ≤ 15, with the entries the paper's
//! text contradicts (`fixtures/table5_errata.csv`).

use super::cell::{Cell, failures, worst};
use super::fixtures::{Fixture, TABLE5_CSV, TABLE5_ERRATA_CSV};
use super::labels::{EventLabel, StabilityEvent, find_label, label_events};
use super::model::paper_model;
use super::render::{CsvField, Delta, Layout, LayoutRow, fmt_dev, fmt_opt, groups};
use super::{PAPER_MODES, PaperError, TABLE5_EPS_G, TABLE5_GAMMA_MAX, tolerance};
use pipedyn_eigen::RotationalSpring;
use pipedyn_stability::{EventOptions, StabilityAnalyzer};
use rayon::prelude::*;
use serde::Serialize;
use std::fmt::Write as _;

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

/// One entry of `fixtures/table5_errata.csv`.
struct Erratum {
    r2: f64,
    event: Option<EventLabel>,
    r1: f64,
    table_value: Option<f64>,
    table_text: String,
    text_value: f64,
    matched: bool,
}

fn errata() -> Result<Vec<Erratum>, PaperError> {
    let csv = Fixture::parse("table5_errata.csv", TABLE5_ERRATA_CSV)?;
    let (r2, event, r1, table, text) = (
        csv.column("r2")?,
        csv.column("event")?,
        csv.column("r1")?,
        csv.column("table_value")?,
        csv.column("text_value")?,
    );
    csv.records()
        .iter()
        .map(|e| {
            Ok(Erratum {
                r2: csv.number(e, r2)?,
                event: EventLabel::parse(csv.text(e, event)),
                r1: csv.number(e, r1)?,
                table_value: csv.optional_number(e, table)?,
                table_text: csv.text(e, table).to_string(),
                text_value: csv.number(e, text)?,
                matched: false,
            })
        })
        .collect()
}

impl Table5 {
    /// Computes the table (the 25 pairs in parallel).
    pub fn compute() -> Result<Self, PaperError> {
        let csv = Fixture::parse("table5.csv", TABLE5_CSV)?;
        let mut errata = errata()?;
        let columns = csv.prefixed::<f64>("r1_")?;
        let r1: Vec<f64> = columns.iter().map(|&(_, a)| a).collect();
        let (r2_col, event_col) = (csv.column("r2")?, csv.column("event")?);
        let mut r2s: Vec<f64> = Vec::new();
        for row in csv.records() {
            let r2 = csv.number(row, r2_col)?;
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
        let mut rows = Vec::with_capacity(csv.records().len());
        for row in csv.records() {
            let r2 = csv.number(row, r2_col)?;
            let name = csv.text(row, event_col);
            let event = EventLabel::parse(name)
                .ok_or_else(|| csv.error(format!("unknown event {name}")))?;
            let compared_with = table5_mapping(event, r2);
            let mut cells = Vec::with_capacity(r1.len());
            for &(col, a) in &columns {
                let k = pairs
                    .iter()
                    .position(|&(x, y)| x == a && y == r2)
                    .expect("pairs cover the rows");
                let computed = find_label(&events[k], compared_with);
                let paper = csv.optional_number(row, col)?;
                let mut cell = Cell::absolute(computed, paper, tolerance::TABLE5);
                for e in &mut errata {
                    if e.r2 == r2 && e.event == Some(event) && e.r1 == a {
                        if e.table_value != paper {
                            return Err(PaperError::Fixture {
                                file: "table5_errata.csv",
                                message: format!(
                                    "table value {} does not match table5.csv",
                                    e.table_text
                                ),
                            });
                        }
                        cell = cell.with_text_value(e.text_value, tolerance::TABLE5);
                        e.matched = true;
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
        if let Some(e) = errata.iter().find(|e| !e.matched) {
            return Err(PaperError::Fixture {
                file: "table5_errata.csv",
                message: format!(
                    "row r2 = {}, r1 = {} matches no entry of Table 5",
                    e.r2, e.r1
                ),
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

    fn layout(&self) -> Layout<'_> {
        let mut notes = String::from(
            "\n† the paper lists V_34 under V_23 for r2 ≥ 0.3 (docs/model.md §8); compared with the computed V_34.\n\
             ‡ the paper's table says the first value, its text the second (fixtures/table5_errata.csv); Δ is against the text.\n",
        );
        for (r2, event, r1, c) in self.text_comparisons() {
            let _ = writeln!(
                notes,
                "‡ r2 = {r2}, {event}, r1 = {r1}: computed {}, Δ from the table {}, from the text {}.",
                fmt_opt(c.computed, 4),
                fmt_dev(c.table_deviation, 4),
                fmt_dev(c.deviation, 4)
            );
        }
        Layout {
            title: "Table 5: Γ_l at stability events (ε_g = 0.5, N_W = 10, Γ_l ≤ 15), tolerance ±0.015",
            markdown_keys: &["r2", "event"],
            csv_keys: &["r2", "event", "compared_with"],
            group_key: "r1",
            groups: groups("r1", &self.r1),
            digits: 2,
            delta: ("Δ", Delta::Absolute),
            csv_fields: &[
                CsvField::Computed,
                CsvField::Paper,
                CsvField::PaperText,
                CsvField::Deviation,
                CsvField::DeviationFromTable,
                CsvField::Within,
            ],
            rows: self
                .rows
                .iter()
                .map(|r| {
                    let mark = if r.compared_with != r.event {
                        "†"
                    } else {
                        ""
                    };
                    LayoutRow {
                        markdown_keys: vec![r.r2.to_string(), format!("{}{mark}", r.event)],
                        csv_keys: vec![
                            r.r2.to_string(),
                            r.event.to_string(),
                            r.compared_with.to_string(),
                        ],
                        cells: &r.cells,
                    }
                })
                .collect(),
            notes,
        }
    }

    /// Markdown, one column group (computed, paper, Δ) per r1.
    pub fn to_markdown(&self) -> String {
        self.layout().markdown()
    }

    /// CSV: r2, event, compared_with, r1, computed, paper, paper_text,
    /// deviation (from paper_text where given, else from paper),
    /// deviation_from_table, within.
    pub fn to_csv(&self) -> String {
        self.layout().csv()
    }
}
