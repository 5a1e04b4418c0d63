//! One compared entry of a reproduced table: computed value, the paper's
//! value, the deviation and whether it is within tolerance.

use serde::Serialize;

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
    /// Compares `computed` with `paper` to the absolute tolerance `tol`; an
    /// entry absent from both is within, absent from one is not.
    pub(crate) fn absolute(computed: Option<f64>, paper: Option<f64>, tol: f64) -> Self {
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
    pub(crate) fn with_text_value(self, text: f64, tol: f64) -> Self {
        let reference = Self::absolute(self.computed, Some(text), tol);
        Self {
            deviation: reference.deviation,
            within: reference.within,
            paper_text: Some(text),
            table_deviation: self.deviation,
            ..self
        }
    }

    /// Compares `computed` with `paper` to the relative tolerance `tol`.
    pub(crate) fn relative(computed: f64, paper: f64, tol: f64) -> Self {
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

/// Entries outside tolerance.
pub(crate) fn failures<'a>(cells: impl Iterator<Item = &'a Cell>) -> usize {
    cells.filter(|c| !c.within).count()
}

/// Largest |f(cell)| over `cells` (0 if none has a value).
pub(crate) fn worst<'a>(
    cells: impl Iterator<Item = &'a Cell>,
    f: impl Fn(&Cell) -> Option<f64>,
) -> f64 {
    cells.filter_map(f).fold(0.0_f64, |m, d| m.max(d.abs()))
}
