//! [`Samples`]: the case variants of a study — column keys (any case key,
//! as for `--set`) and rows of values — read from columns, rows or CSV,
//! and checked against a base case before any work ([`Samples::variants`]).

use std::fmt;

use pipedyn_eigen::EigenError;
use pipedyn_flow::FlowError;
use serde::{Serialize, Serializer};

use crate::case::{Case, CaseError};
use crate::error::AnalysisError;
use crate::map::override_text;

/// Most samples one study takes.
pub const MAX_SAMPLES: usize = 1_000_000;

/// One value of a sample: a number (`fluid.eps_g`, `boundary.top.r`,
/// `solver.modes`) or a string (`fluid.slip = "zivi"`). Serialized as a
/// JSON number or string.
#[derive(Clone, Debug, PartialEq)]
pub enum SampleValue {
    /// A number, passed to the case as its shortest decimal
    /// ([`override_text`]: integers without a decimal point).
    Number(f64),
    /// Any other value, passed to the case as written: parsed as a TOML
    /// value, else taken as a string, exactly as `--set KEY=VALUE`.
    Text(String),
}

impl SampleValue {
    /// A value read from text (a CSV cell): a number if the trimmed text
    /// parses as a finite or non-finite `f64`, else the trimmed text.
    pub fn parse(text: &str) -> SampleValue {
        let t = text.trim();
        match t.parse::<f64>() {
            Ok(v) => SampleValue::Number(v),
            Err(_) => SampleValue::Text(t.to_string()),
        }
    }

    /// The override text given to [`Case::with_overrides`].
    pub fn override_text(&self) -> String {
        match self {
            SampleValue::Number(v) => override_text(*v),
            SampleValue::Text(s) => s.clone(),
        }
    }

    /// The number, if this is one.
    pub fn as_number(&self) -> Option<f64> {
        match self {
            SampleValue::Number(v) => Some(*v),
            SampleValue::Text(_) => None,
        }
    }
}

impl From<f64> for SampleValue {
    fn from(v: f64) -> Self {
        SampleValue::Number(v)
    }
}

impl From<&str> for SampleValue {
    fn from(s: &str) -> Self {
        SampleValue::Text(s.to_string())
    }
}

impl From<String> for SampleValue {
    fn from(s: String) -> Self {
        SampleValue::Text(s)
    }
}

impl fmt::Display for SampleValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.override_text())
    }
}

impl Serialize for SampleValue {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            SampleValue::Number(v) => s.serialize_f64(*v),
            SampleValue::Text(t) => s.serialize_str(t),
        }
    }
}

/// Why the samples are bad input: the row (0-based; shown 1-based, the
/// first row after a CSV header being row 1) and column where known, and
/// what is wrong, with the valid range where the case states one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SampleError {
    /// 0-based row, `None` for the samples as a whole (no rows, a bad
    /// header).
    pub row: Option<usize>,
    /// The column's key, where one is at fault.
    pub column: Option<String>,
    /// One line.
    pub message: String,
}

impl SampleError {
    fn whole(message: impl Into<String>) -> Self {
        Self {
            row: None,
            column: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for SampleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.row, &self.column) {
            (Some(r), Some(c)) => write!(f, "row {}, column `{c}`: {}", r + 1, self.message),
            (Some(r), None) => write!(f, "row {}: {}", r + 1, self.message),
            (None, Some(c)) => write!(f, "column `{c}`: {}", self.message),
            (None, None) => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for SampleError {}

impl From<SampleError> for AnalysisError {
    fn from(e: SampleError) -> Self {
        AnalysisError::Input(e.to_string())
    }
}

/// The samples of a study: `keys` (case keys, one per column) and rows of
/// values, one value per key. Built checked: at least one key and one row,
/// keys non-empty and distinct, every row as long as `keys`, at most
/// [`MAX_SAMPLES`] rows. Serialized as `{"keys": [...], "rows": [[...]]}`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Samples {
    keys: Vec<String>,
    rows: Vec<Vec<SampleValue>>,
}

impl Samples {
    /// Samples from keys and rows.
    ///
    /// # Errors
    ///
    /// No keys, an empty or repeated key, no rows, more than
    /// [`MAX_SAMPLES`] rows, or a row whose length differs from the keys'
    /// (named by its row).
    pub fn new(keys: Vec<String>, rows: Vec<Vec<SampleValue>>) -> Result<Samples, SampleError> {
        let keys: Vec<String> = keys.into_iter().map(|k| k.trim().to_string()).collect();
        if keys.is_empty() {
            return Err(SampleError::whole("no columns: give at least one case key"));
        }
        for (i, k) in keys.iter().enumerate() {
            if k.is_empty() {
                return Err(SampleError::whole(format!(
                    "column {} has an empty key; every column names a case key, e.g. fluid.eps_g",
                    i + 1
                )));
            }
            if keys[..i].contains(k) {
                return Err(SampleError {
                    row: None,
                    column: Some(k.clone()),
                    message: "the key appears twice".into(),
                });
            }
        }
        if rows.is_empty() {
            return Err(SampleError::whole(
                "no samples: give at least one row of values",
            ));
        }
        if rows.len() > MAX_SAMPLES {
            return Err(SampleError::whole(format!(
                "{} samples; at most {MAX_SAMPLES} are allowed",
                rows.len()
            )));
        }
        for (r, row) in rows.iter().enumerate() {
            if row.len() != keys.len() {
                return Err(SampleError {
                    row: Some(r),
                    column: None,
                    message: ragged(row.len(), &keys),
                });
            }
        }
        Ok(Samples { keys, rows })
    }

    /// Samples from columns, each a key and its values (all of one
    /// length): the form of `case.study({key: array, …})`.
    ///
    /// # Errors
    ///
    /// As [`Samples::new`]; a column of another length than the first is
    /// named.
    pub fn from_columns(columns: Vec<(String, Vec<SampleValue>)>) -> Result<Samples, SampleError> {
        let n = columns.first().map_or(0, |c| c.1.len());
        for (key, values) in &columns {
            if values.len() != n {
                return Err(SampleError {
                    row: None,
                    column: Some(key.trim().to_string()),
                    message: format!(
                        "{} values, where the first column has {n}; every column needs one value per sample",
                        values.len()
                    ),
                });
            }
        }
        let keys = columns.iter().map(|c| c.0.clone()).collect();
        let rows = (0..n)
            .map(|r| columns.iter().map(|c| c.1[r].clone()).collect())
            .collect();
        Samples::new(keys, rows)
    }

    /// Samples from CSV text: a header of case keys, then one row per
    /// sample; each cell a number or a bare (or quoted) string
    /// ([`SampleValue::parse`]). Blank lines are skipped; an empty cell is
    /// an error.
    ///
    /// # Errors
    ///
    /// Malformed CSV, an empty file, a header without rows, a ragged row
    /// or an empty cell (named by row and column), or as [`Samples::new`].
    pub fn from_csv(text: &str) -> Result<Samples, SampleError> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let header = reader
            .headers()
            .map_err(|e| SampleError::whole(format!("malformed CSV header: {e}")))?
            .clone();
        if header.is_empty() || header.iter().all(str::is_empty) {
            return Err(SampleError::whole(
                "the file is empty: expected a header of case keys (e.g. fluid.eps_g,boundary.top.r) and one row per sample",
            ));
        }
        let keys: Vec<String> = header.iter().map(str::to_string).collect();
        let mut rows = Vec::new();
        for (r, record) in reader.records().enumerate() {
            let record = record.map_err(|e| SampleError {
                row: Some(r),
                column: None,
                message: format!("malformed CSV: {e}"),
            })?;
            if record.len() != keys.len() {
                return Err(SampleError {
                    row: Some(r),
                    column: None,
                    message: ragged(record.len(), &keys),
                });
            }
            let mut row = Vec::with_capacity(keys.len());
            for (cell, key) in record.iter().zip(&keys) {
                if cell.is_empty() {
                    return Err(SampleError {
                        row: Some(r),
                        column: Some(key.clone()),
                        message: "the value is empty".into(),
                    });
                }
                row.push(SampleValue::parse(cell));
            }
            rows.push(row);
            if rows.len() > MAX_SAMPLES {
                break;
            }
        }
        Samples::new(keys, rows)
    }

    /// The column keys.
    pub fn keys(&self) -> &[String] {
        &self.keys
    }

    /// The rows, one value per key each.
    pub fn rows(&self) -> &[Vec<SampleValue>] {
        &self.rows
    }

    /// Number of samples (rows).
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Always false: samples have at least one row.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The overrides of row `r` (key, text), as [`Case::with_overrides`]
    /// takes them.
    pub fn overrides(&self, r: usize) -> Vec<(String, String)> {
        self.keys
            .iter()
            .zip(&self.rows[r])
            .map(|(k, v)| (k.clone(), v.override_text()))
            .collect()
    }

    /// Checks the keys against `base` (two keys for one parameter, e.g.
    /// `boundary.top.r` and `boundary.top.lambda`, are an error).
    ///
    /// # Errors
    ///
    /// The second of two conflicting columns.
    pub fn check_keys(&self, base: &Case) -> Result<(), SampleError> {
        for (j, b) in self.keys.iter().enumerate() {
            if let Some(a) = self.keys[..j]
                .iter()
                .find(|a| base.overrides_conflict(a, b))
            {
                return Err(SampleError {
                    row: None,
                    column: Some(b.clone()),
                    message: format!(
                        "sets the same parameter as column `{a}` (one would overwrite the other)"
                    ),
                });
            }
        }
        Ok(())
    }

    /// The case of row `r`: `base` with the row's overrides.
    ///
    /// # Errors
    ///
    /// What the case rejects.
    pub fn variant(&self, base: &Case, r: usize) -> Result<Case, CaseError> {
        base.with_overrides(&self.overrides(r))
    }

    /// Why row `r`, which `base` rejects as a whole, is bad input: the
    /// first of its values that `base` rejects on its own (an unknown key,
    /// a value of the wrong type or out of range), with the key's valid
    /// range where the case states one. `None` if every value is valid on
    /// its own (the combination is rejected: a failed sample, not bad
    /// input).
    pub fn bad_value(&self, base: &Case, r: usize) -> Option<SampleError> {
        self.keys.iter().zip(&self.rows[r]).find_map(|(key, v)| {
            let e = base.with_override(key, &v.override_text()).err()?;
            let mut message = e.to_string();
            if matches!(v, SampleValue::Text(_))
                && let Some(range) = valid_range(base, key)
            {
                message = format!("{message}; {key} must be {range}");
            }
            Some(SampleError {
                row: Some(r),
                column: Some(key.clone()),
                message,
            })
        })
    }
}

/// The message of a row with `n` values for `keys`.
fn ragged(n: usize, keys: &[String]) -> String {
    format!(
        "{n} value{} for {} columns ({}); every row needs one value per column",
        if n == 1 { "" } else { "s" },
        keys.len(),
        keys.join(", ")
    )
}

/// The valid range `base` states for the numeric key `key` (what a NaN
/// there is refused with), e.g. `a finite number in [0, 1]`.
fn valid_range(base: &Case, key: &str) -> Option<String> {
    let expected = match base.with_override(key, "nan").err()? {
        CaseError::OutOfRange { expected, .. } => expected,
        CaseError::Flow(FlowError::OutOfRange { expected, .. })
        | CaseError::Eigen(EigenError::OutOfRange { expected, .. }) => expected.to_string(),
        _ => return None,
    };
    Some(
        expected
            .strip_prefix("must be ")
            .unwrap_or(&expected)
            .to_string(),
    )
}
