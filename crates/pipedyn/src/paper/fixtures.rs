//! The paper's transcribed tables, embedded at compile time from this
//! crate's own `fixtures/` (so the binary needs no files and the crate can
//! be published), and read by column name with the `csv` crate.
//!
//! The workspace's top-level `fixtures/` holds byte-identical copies (the
//! design card's location); `tests/fixture_copies.rs` of the root package
//! checks that they stay identical.

use super::PaperError;

/// `fixtures/table1.csv`.
pub const TABLE1_CSV: &str = include_str!("../../fixtures/table1.csv");
/// `fixtures/table2.csv`.
pub const TABLE2_CSV: &str = include_str!("../../fixtures/table2.csv");
/// `fixtures/table3.csv` (pipe and fluid parameters): the one source of the
/// paper's pipe. The default case `fixtures/fu2025.toml` repeats these
/// values for users to read and edit; a test checks that they agree.
pub const TABLE3_CSV: &str = include_str!("../../fixtures/table3.csv");
/// `fixtures/table5.csv`.
pub const TABLE5_CSV: &str = include_str!("../../fixtures/table5.csv");
/// `fixtures/table5_errata.csv`: Table 5 entries the paper's text contradicts.
pub const TABLE5_ERRATA_CSV: &str = include_str!("../../fixtures/table5_errata.csv");

/// A parsed fixture: the header and the data records (`#` comment lines and
/// blank lines dropped, fields trimmed), every record as long as the header.
pub(crate) struct Fixture {
    /// File name, for errors.
    pub file: &'static str,
    header: csv::StringRecord,
    records: Vec<csv::StringRecord>,
}

impl Fixture {
    /// Parses `src`, the text of fixture `file`.
    pub fn parse(file: &'static str, src: &str) -> Result<Self, PaperError> {
        let error = |e: csv::Error| PaperError::Fixture {
            file,
            message: e.to_string(),
        };
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(src.as_bytes());
        let header = reader.headers().map_err(error)?.clone();
        if header.is_empty() {
            return Err(PaperError::Fixture {
                file,
                message: "no header".into(),
            });
        }
        let records = reader
            .records()
            .collect::<Result<Vec<_>, _>>()
            .map_err(error)?;
        Ok(Self {
            file,
            header,
            records,
        })
    }

    /// The data records.
    pub fn records(&self) -> &[csv::StringRecord] {
        &self.records
    }

    /// Index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize, PaperError> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| self.error(format!("no column {name}")))
    }

    /// The columns whose names start with `prefix`, in file order: (index,
    /// the rest of the name parsed as a number).
    pub fn prefixed<T: std::str::FromStr>(
        &self,
        prefix: &str,
    ) -> Result<Vec<(usize, T)>, PaperError> {
        self.header
            .iter()
            .enumerate()
            .filter_map(|(k, h)| h.strip_prefix(prefix).map(|v| (k, v)))
            .map(|(k, v)| {
                v.parse()
                    .map(|x| (k, x))
                    .map_err(|_| self.error(format!("bad column {prefix}{v}")))
            })
            .collect()
    }

    /// Field `k` of `record`.
    pub fn text<'r>(&self, record: &'r csv::StringRecord, k: usize) -> &'r str {
        // Records have the header's length (the reader is not flexible).
        &record[k]
    }

    /// Field `k` of `record` as a number.
    pub fn number(&self, record: &csv::StringRecord, k: usize) -> Result<f64, PaperError> {
        self.parse_number(self.text(record, k))
    }

    /// Field `k` of `record` as a number, `None` for the paper's "-".
    pub fn optional_number(
        &self,
        record: &csv::StringRecord,
        k: usize,
    ) -> Result<Option<f64>, PaperError> {
        match self.text(record, k) {
            "-" => Ok(None),
            s => self.parse_number(s).map(Some),
        }
    }

    /// `s` as a number, or an error naming this fixture.
    pub fn parse_number(&self, s: &str) -> Result<f64, PaperError> {
        s.parse()
            .map_err(|_| self.error(format!("`{s}` is not a number")))
    }

    /// An error about this fixture.
    pub fn error(&self, message: String) -> PaperError {
        PaperError::Fixture {
            file: self.file,
            message,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_by_header_skipping_comments_and_refuses_ragged_rows() {
        let f = Fixture::parse("t.csv", "# note\nb, a\n\n1, 2\n# mid\n3,-\n").unwrap();
        let a = f.column("a").unwrap();
        assert_eq!(a, 1);
        assert_eq!(f.records().len(), 2);
        assert_eq!(f.number(&f.records()[0], a).unwrap(), 2.0);
        assert_eq!(f.optional_number(&f.records()[1], a).unwrap(), None);
        assert!(f.column("c").is_err());
        assert!(Fixture::parse("t.csv", "a,b\n1\n").is_err());
        assert!(
            Fixture::parse("t.csv", "a\nx\n")
                .unwrap()
                .number(&csv::StringRecord::from(vec!["x"]), 0)
                .is_err()
        );
    }

    #[test]
    fn every_fixture_parses() {
        for (file, src) in [
            ("table1.csv", TABLE1_CSV),
            ("table2.csv", TABLE2_CSV),
            ("table3.csv", TABLE3_CSV),
            ("table5.csv", TABLE5_CSV),
            ("table5_errata.csv", TABLE5_ERRATA_CSV),
        ] {
            let f = Fixture::parse(file, src).unwrap();
            assert!(!f.records().is_empty(), "{file}");
        }
    }
}
