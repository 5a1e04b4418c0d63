//! One renderer for every reproduced table: a table describes itself as a
//! [`Layout`] (key columns, column groups, which CSV fields) and this module
//! writes it as aligned Markdown or as CSV.

use super::cell::Cell;
use std::fmt::Write as _;

/// How the Markdown Δ column shows a cell's deviation.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Delta {
    /// computed − reference, signed, 4 decimals.
    Absolute,
    /// 100 × (computed − reference) / reference, signed, 3 decimals.
    RelativePercent,
}

/// One CSV field of a cell.
#[derive(Clone, Copy, Debug)]
pub(crate) enum CsvField {
    /// `computed`.
    Computed,
    /// `paper` (the table's value).
    Paper,
    /// `paper_text` (the text's value, where it differs).
    PaperText,
    /// `deviation` (from the text where given, else from the table).
    Deviation,
    /// `deviation_from_table`.
    DeviationFromTable,
    /// `within`.
    Within,
}

/// The CSV fields of a table compared with one value per cell (Tables 1
/// and 2): computed, paper, deviation, within.
pub(crate) const COMPARED_FIELDS: &[CsvField] = &[
    CsvField::Computed,
    CsvField::Paper,
    CsvField::Deviation,
    CsvField::Within,
];

impl CsvField {
    fn name(self) -> &'static str {
        match self {
            CsvField::Computed => "computed",
            CsvField::Paper => "paper",
            CsvField::PaperText => "paper_text",
            CsvField::Deviation => "deviation",
            CsvField::DeviationFromTable => "deviation_from_table",
            CsvField::Within => "within",
        }
    }

    fn value(self, c: &Cell) -> String {
        match self {
            CsvField::Computed => csv_opt(c.computed),
            CsvField::Paper => csv_opt(c.paper),
            CsvField::PaperText => csv_opt(c.paper_text),
            CsvField::Deviation => csv_opt(c.deviation),
            CsvField::DeviationFromTable => csv_opt(c.table_deviation.or(c.deviation)),
            CsvField::Within => c.within.to_string(),
        }
    }
}

/// One row of a [`Layout`].
pub(crate) struct LayoutRow<'a> {
    /// The key cells as Markdown shows them.
    pub markdown_keys: Vec<String>,
    /// The key cells as CSV writes them.
    pub csv_keys: Vec<String>,
    /// One cell per column group.
    pub cells: &'a [Cell],
}

impl<'a> LayoutRow<'a> {
    /// A row whose key cells read the same in Markdown and CSV.
    pub(crate) fn same_keys(keys: Vec<String>, cells: &'a [Cell]) -> Self {
        Self {
            markdown_keys: keys.clone(),
            csv_keys: keys,
            cells,
        }
    }
}

/// A comparison table: key columns, then one (computed, paper, Δ) group per
/// column value (ε_g, N_W, r1, …).
pub(crate) struct Layout<'a> {
    /// Markdown title (a level-3 heading).
    pub title: &'a str,
    /// Markdown headers of the key columns.
    pub markdown_keys: &'a [&'a str],
    /// CSV headers of the key columns.
    pub csv_keys: &'a [&'a str],
    /// CSV header of the group column.
    pub group_key: &'a str,
    /// Per group: (Markdown heading, CSV value).
    pub groups: Vec<(String, String)>,
    /// Decimals of the computed and paper values in Markdown.
    pub digits: usize,
    /// Header and content of the Markdown Δ column.
    pub delta: (&'a str, Delta),
    /// The CSV fields of each cell.
    pub csv_fields: &'a [CsvField],
    /// The rows.
    pub rows: Vec<LayoutRow<'a>>,
    /// Markdown text after the table (footnotes), may be empty.
    pub notes: String,
}

/// Per column value: its Markdown heading `{name}={value}` and its CSV
/// value, e.g. `("ε_g=0.5", "0.5")`.
pub(crate) fn groups<T: std::fmt::Display>(name: &str, values: &[T]) -> Vec<(String, String)> {
    values
        .iter()
        .map(|v| (format!("{name}={v}"), v.to_string()))
        .collect()
}

impl<'a> Layout<'a> {
    /// What Tables 1 and 2 share: one row per item whose key cells (the
    /// first part of `row`) read the same in Markdown and CSV, the
    /// [`COMPARED_FIELDS`], 3 decimals, an absolute Δ and no notes. The
    /// caller names its title, key headers and groups with struct update
    /// syntax (`Layout { title, …, ..Layout::compared(rows, row) }`); the
    /// empty ones here are never rendered.
    pub(crate) fn compared<R>(
        items: &'a [R],
        row: impl Fn(&'a R) -> (Vec<String>, &'a [Cell]),
    ) -> Self {
        Self {
            title: "",
            markdown_keys: &[],
            csv_keys: &[],
            group_key: "",
            groups: Vec::new(),
            digits: 3,
            delta: ("Δ", Delta::Absolute),
            csv_fields: COMPARED_FIELDS,
            rows: items
                .iter()
                .map(|item| {
                    let (keys, cells) = row(item);
                    LayoutRow::same_keys(keys, cells)
                })
                .collect(),
            notes: String::new(),
        }
    }
}

impl Layout<'_> {
    /// Aligned Markdown: title, header, rows, notes.
    pub fn markdown(&self) -> String {
        let mut s = format!("### {}\n\n|", self.title);
        for k in self.markdown_keys {
            let _ = write!(s, " {k} |");
        }
        for (g, _) in &self.groups {
            let _ = write!(s, " {g} | paper | {} |", self.delta.0);
        }
        s.push_str("\n|");
        s.push_str(&"---|".repeat(self.markdown_keys.len()));
        s.push_str(&"---:|---:|---:|".repeat(self.groups.len()));
        s.push('\n');
        let digits = self.digits;
        for r in &self.rows {
            s.push('|');
            for k in &r.markdown_keys {
                let _ = write!(s, " {k} |");
            }
            for c in r.cells {
                let paper = match c.paper_text {
                    Some(t) => format!("{}‡{t:.digits$}", fmt_opt(c.paper, digits)),
                    None => fmt_opt(c.paper, digits),
                };
                let delta = match self.delta.1 {
                    Delta::Absolute => fmt_dev(c.deviation, 4),
                    Delta::RelativePercent => c
                        .relative_deviation()
                        .map_or(String::new(), |d| format!("{:+.3}", 100.0 * d)),
                };
                let _ = write!(
                    s,
                    " {} | {paper} | {delta}{} |",
                    fmt_opt(c.computed, digits),
                    if c.within { "" } else { " ✗" }
                );
            }
            s.push('\n');
        }
        s.push_str(&self.notes);
        align_markdown(&s)
    }

    /// CSV: the key columns, the group column and the cell fields; one line
    /// per row and group.
    pub fn csv(&self) -> String {
        let mut header: Vec<&str> = self.csv_keys.to_vec();
        header.push(self.group_key);
        header.extend(self.csv_fields.iter().map(|f| f.name()));
        let mut s = header.join(",");
        s.push('\n');
        for r in &self.rows {
            for ((_, g), c) in self.groups.iter().zip(r.cells) {
                let mut line: Vec<String> = r.csv_keys.clone();
                line.push(g.clone());
                line.extend(self.csv_fields.iter().map(|f| f.value(c)));
                s.push_str(&line.join(","));
                s.push('\n');
            }
        }
        s
    }
}

/// `v` to `digits` decimals, "-" for none.
pub(crate) fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.digits$}"))
}

/// `v` signed to `digits` decimals, empty for none.
pub(crate) fn fmt_dev(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "".to_string(), |v| format!("{v:+.digits$}"))
}

/// `v` in full (shortest round-trip form), empty for none.
fn csv_opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, |v| format!("{v}"))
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
