//! Initial shapes in their text form, as the command line's `--w0` and
//! `--v0` (and a Python string) give them: a number A (A sin(πx)), `zero`,
//! `sin:K` (sin(Kπx)), `mode:K` (the beam eigenfunction X̃_K of the case's
//! ends) or the path of a CSV file of (x/L, value) rows from x = 0 to
//! x = 1 (linear between samples; one header line and `#` comments are
//! allowed); and the canonical text of a shape, which parses back to it.

use std::path::Path;

use super::{InitialShape, ResponseError, Samples};
use crate::error::AnalysisError;

/// What a malformed text is told it must be.
const FORMS: &str = "a number, zero, sin:K, mode:K or a CSV file of (x, value)";

impl InitialShape {
    /// Parses the text form of an initial shape. `name` names the option
    /// in errors as the caller spells it (`w0`, or `--w0` on the command
    /// line). A text that is neither a number, `zero` nor `NAME:K` (when
    /// no such file exists) is read as a CSV file ([`read_samples`]).
    ///
    /// # Errors
    ///
    /// [`AnalysisError::Input`] naming `name`: a non-finite number, a
    /// malformed `sin:K` / `mode:K`, a file that cannot be read or whose
    /// rows are not samples covering [0, 1].
    pub fn parse(name: &str, text: &str) -> Result<InitialShape, AnalysisError> {
        if let Ok(a) = text.trim().parse::<f64>() {
            if !a.is_finite() {
                return Err(AnalysisError::Input(format!(
                    "{name} = {text}: must be a finite number"
                )));
            }
            return Ok(InitialShape::Sine { k: 1, amplitude: a });
        }
        let named = text.trim() == "zero" || (text.contains(':') && !Path::new(text).exists());
        if named {
            return InitialShape::from_name("shape", text).map_err(|e| match e {
                ResponseError::Invalid {
                    value, expected, ..
                } => AnalysisError::Input(format!(
                    "{name} = '{value}' is invalid: must be {expected}"
                )),
                e => AnalysisError::Input(e.to_string()),
            });
        }
        read_samples(name, Path::new(text)).map(InitialShape::Samples)
    }

    /// The text form of the shape ([`InitialShape::parse`] reads it back):
    /// `zero`, the amplitude A of A sin(πx), `sin:K`, `mode:K`; a shape
    /// with no text form (samples, a scaled sin:K or mode:K) gives its
    /// [`InitialShape::describe`].
    pub fn text(&self) -> String {
        match self {
            Self::Zero => "zero".into(),
            Self::Sine { k: 1, amplitude } => format!("{amplitude}"),
            Self::Sine { k, amplitude } if *amplitude == 1.0 => format!("sin:{k}"),
            Self::BeamMode { k, amplitude } if *amplitude == 1.0 => format!("mode:{k}"),
            _ => self.describe(),
        }
    }
}

/// Reads piecewise-linear samples of a shape from a CSV file of
/// `x,value` rows (x = position/L from exactly 0 to exactly 1, strictly
/// increasing; blank lines and `#` comments skipped, one header line
/// allowed before the data). `name` names the option in errors. The file
/// must be a regular file of at most 16 MiB
/// ([`crate::input_file::MAX_INPUT_FILE_BYTES`]; a FIFO, device or
/// directory is refused without being opened for a blocking read).
///
/// # Errors
///
/// [`AnalysisError::Input`] naming `name` and the file: unreadable, a row
/// that is not two numbers, or samples [`Samples::new`] refuses.
pub fn read_samples(name: &str, path: &Path) -> Result<Samples, AnalysisError> {
    let spec = path.display();
    let text = crate::input_file::read_text(path, "an initial-condition file").map_err(|e| {
        AnalysisError::Input(format!(
            "{name} = '{spec}': cannot read the file ({e}); must be {FORMS}"
        ))
    })?;
    let (mut x, mut v) = (Vec::new(), Vec::new());
    let mut header = false;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed = match cells.as_slice() {
            [a, b] => a.parse::<f64>().ok().zip(b.parse::<f64>().ok()),
            _ => None,
        };
        match parsed {
            Some((a, b)) => {
                x.push(a);
                v.push(b);
            }
            // One header line before the data.
            None if x.is_empty() && !header => header = true,
            None => {
                return Err(AnalysisError::Input(format!(
                    "{name}: {spec} line {}: expected two numbers 'x,value'",
                    i + 1
                )));
            }
        }
    }
    Samples::new(x, v).map_err(|e| AnalysisError::Input(format!("{name}: {spec}: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_forms_parse_and_print_back() {
        for text in ["zero", "0.5", "-1", "sin:3", "mode:2"] {
            let s = InitialShape::parse("w0", text).unwrap();
            assert_eq!(s.text(), text);
            assert_eq!(InitialShape::parse("w0", &s.text()).unwrap(), s);
        }
        assert_eq!(
            InitialShape::parse("v0", "2").unwrap(),
            InitialShape::Sine {
                k: 1,
                amplitude: 2.0
            }
        );
    }

    #[test]
    fn bad_texts_name_the_option() {
        let e = InitialShape::parse("v0", "inf").unwrap_err();
        assert_eq!(e.message(), "v0 = inf: must be a finite number");
        let e = InitialShape::parse("--w0", "sin:0").unwrap_err();
        assert!(e.message().starts_with("--w0 = 'sin:0' is invalid"), "{e}");
        let e = InitialShape::parse("w0", "/no/such/file.csv").unwrap_err();
        assert!(
            e.message()
                .starts_with("w0 = '/no/such/file.csv': cannot read")
        );
    }

    #[test]
    fn samples_are_read_from_a_file() {
        let dir = std::env::temp_dir().join(format!("pipedyn-text-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.csv");
        std::fs::write(&good, "x,w\n# a comment\n0,0\n0.5,1\n1,0\n").unwrap();
        let s = read_samples("w0", &good).unwrap();
        assert_eq!(s.x(), &[0.0, 0.5, 1.0]);
        let bad = dir.join("bad.csv");
        std::fs::write(&bad, "x,w\n0,0\n0.5,1\n").unwrap();
        let e = read_samples("w0", &bad).unwrap_err();
        assert!(e.message().contains("must cover [0, 1]"), "{e}");
        let rows = dir.join("rows.csv");
        std::fs::write(&rows, "0,0\nbad\n1,0\n").unwrap();
        let e = read_samples("w0", &rows).unwrap_err();
        assert!(e.message().contains("line 2: expected two numbers"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
