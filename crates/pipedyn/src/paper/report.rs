//! The typed reproduction: [`reproduce_report`] takes [`ReproduceOptions`]
//! (which tables, whether to compute the figures) and returns a
//! [`ReproduceReport`], whose serde form is the `pipedyn reproduce --json`
//! object (without the command line's `files`): `table1`, `table2`,
//! `table5` (null where not requested), `failures`, `within_tolerance` and
//! `tolerance`. [`parse_tables`] reads a table selection (`1`, `2`, `5` or
//! `all`).

use serde::Serialize;

use super::figure_data::{FIGURE_COUNT, FigureData};
use super::{Reproduction, TableId, reproduce, tolerance};
use crate::error::AnalysisError;
use crate::run::Monitor;

/// The options of [`reproduce_report`].
#[derive(Clone, Debug, PartialEq)]
pub struct ReproduceOptions {
    /// Which tables (default: all); repeats are ignored, the order is
    /// always 1, 2, 5. Must not be empty.
    pub tables: Vec<TableId>,
    /// Also compute the data of the paper's figures (default: false; costs
    /// far more than the tables).
    pub figures: bool,
}

impl Default for ReproduceOptions {
    /// Every table, no figures.
    fn default() -> Self {
        Self {
            tables: TableId::ALL.to_vec(),
            figures: false,
        }
    }
}

/// The tolerances of the comparison with the paper.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tolerances {
    /// Table 1, absolute (Γ_l,cr).
    pub table1_abs: f64,
    /// Table 2, relative (Re ω).
    pub table2_rel: f64,
    /// Table 5, absolute (Γ_l of the events).
    pub table5_abs: f64,
}

impl Default for Tolerances {
    /// [`tolerance::TABLE1`], [`tolerance::TABLE2`], [`tolerance::TABLE5`].
    fn default() -> Self {
        Self {
            table1_abs: tolerance::TABLE1,
            table2_rel: tolerance::TABLE2,
            table5_abs: tolerance::TABLE5,
        }
    }
}

/// The paper's tables reproduced and compared, and optionally the data of
/// its figures.
#[derive(Clone, Debug, Serialize)]
pub struct ReproduceReport {
    /// The requested tables (serialized as `table1`, `table2`, `table5`,
    /// null where not requested).
    #[serde(flatten)]
    pub tables: Reproduction,
    /// Entries outside tolerance, over all requested tables.
    pub failures: usize,
    /// True if every entry is within tolerance.
    pub within_tolerance: bool,
    /// The tolerances compared with.
    pub tolerance: Tolerances,
    /// The requested tables, in the order 1, 2, 5.
    #[serde(skip)]
    pub requested: Vec<TableId>,
    /// The figures' data, with [`ReproduceOptions::figures`].
    #[serde(skip)]
    pub figures: Option<FigureData>,
}

/// Parses a table selection: `1`, `2`, `5` or `all` (surrounding blanks
/// ignored); `None` for anything else.
pub fn parse_tables(s: &str) -> Option<Vec<TableId>> {
    match s.trim() {
        "all" => Some(TableId::ALL.to_vec()),
        t => TableId::parse(t).map(|id| vec![id]),
    }
}

/// Reproduces the requested tables one at a time (telling `monitor`
/// after each: a stage of `"tables"`, then one of `"figures"`), and with
/// `options.figures` computes the figures; `monitor` stops it between
/// tables and at the next eigen solve.
///
/// # Errors
///
/// [`AnalysisError::Input`] if `options.tables` is empty;
/// [`AnalysisError::Compute`] if a table or a figure cannot be computed.
pub fn reproduce_report(
    options: &ReproduceOptions,
    monitor: &Monitor<'_>,
) -> Result<ReproduceReport, AnalysisError> {
    if options.tables.is_empty() {
        return Err(AnalysisError::Input(
            "tables is empty: must name at least one of 1, 2, 5".into(),
        ));
    }
    let requested: Vec<TableId> = TableId::ALL
        .into_iter()
        .filter(|id| options.tables.contains(id))
        .collect();
    monitor.start("tables", requested.len(), None, false);
    let mut tables = Reproduction::default();
    for (i, id) in requested.iter().enumerate() {
        monitor.check()?;
        let one = reproduce(&[*id]);
        monitor.check()?;
        let one = one.map_err(|e| AnalysisError::Compute(one_line(&e.to_string())))?;
        tables.table1 = tables.table1.or(one.table1);
        tables.table2 = tables.table2.or(one.table2);
        tables.table5 = tables.table5.or(one.table5);
        monitor.tick(i + 1, requested.len());
    }
    let figures = if options.figures {
        monitor.start("figures", FIGURE_COUNT, None, true);
        let done = std::sync::atomic::AtomicUsize::new(0);
        let data = FigureData::compute(&|| {
            let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            monitor.tick(d, FIGURE_COUNT);
        });
        monitor.check()?;
        Some(data?)
    } else {
        None
    };
    let failures = tables.failures();
    Ok(ReproduceReport {
        tables,
        failures,
        within_tolerance: failures == 0,
        tolerance: Tolerances::default(),
        requested,
        figures,
    })
}

/// A message of several lines as one: its non-blank lines, trimmed,
/// joined by `; `.
fn one_line(s: &str) -> String {
    s.split(['\n', '\r'])
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_tables_reads_one_or_all() {
        assert_eq!(parse_tables(" 5 "), Some(vec![TableId::Five]));
        assert_eq!(parse_tables("all"), Some(TableId::ALL.to_vec()));
        assert_eq!(parse_tables("3"), None);
    }

    #[test]
    fn empty_selection_is_bad_input() {
        let options = ReproduceOptions {
            tables: Vec::new(),
            figures: false,
        };
        assert!(
            reproduce_report(&options, &crate::run::Monitor::NONE)
                .unwrap_err()
                .is_input()
        );
    }
}
