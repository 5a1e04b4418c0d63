//! A first instability (`pipedyn::stability::Instability`) in JSON and CSV,
//! for `map` and `compare-slip`.
//!
//! The fields are the facade's [`OnsetFields`] (the struct's own serde
//! form, never listed by hand): a field added to `Instability` reaches
//! every JSON object and CSV row without an edit here. `gamma_l` is left
//! out (each output names it `gamma_l_cr`); a nested object (ω's
//! `{re, im}`) becomes one CSV column per entry (`omega_re`, `omega_im`).
//! ω = re + i·im, Im ω < 0 is growth.

use pipedyn::map::OnsetFields;
use pipedyn::stability::Instability;
use serde_json::{Map, Value};

use super::format::{csv_field, csv_num};

/// The CSV columns that always come first, in this order.
const FIRST_COLUMNS: [&str; 4] = ["kind", "order", "omega_re", "omega_im"];

/// The fields of `onset` as JSON (without `gamma_l`); `kind`, `order` and
/// `omega` are `null` without one ([`OnsetFields`]).
pub fn onset_json(onset: Option<&Instability>) -> Map<String, Value> {
    let mut object = Value::Object(Map::new());
    // Through `common`'s re-export, which every command imports from.
    super::add_onset(&mut object, onset);
    match object {
        Value::Object(m) => m,
        _ => Map::new(),
    }
}

/// Adds the fields of `onset` to a JSON object (keys it already has win).
pub fn add_onset(object: &mut Value, onset: Option<&Instability>) {
    // A map always serializes to an object.
    if let (Some(obj), Ok(Value::Object(fields))) = (
        object.as_object_mut(),
        serde_json::to_value(OnsetFields::of(onset)),
    ) {
        for (k, v) in fields {
            obj.entry(k).or_insert(v);
        }
    }
}

fn fields(i: &Instability) -> Map<String, Value> {
    onset_json(Some(i))
}

/// The CSV cells of one onset: flattened fields, `omega` → `omega_re`,
/// `omega_im`.
fn flat(i: &Instability) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (k, v) in fields(i) {
        match v {
            Value::Object(inner) => {
                out.extend(
                    inner
                        .into_iter()
                        .map(|(k2, v2)| (format!("{k}_{k2}"), cell(&v2))),
                );
            }
            other => out.push((k, cell(&other))),
        }
    }
    out
}

fn cell(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) if n.is_f64() => csv_num(n.as_f64()),
        Value::Number(n) => n.to_string(),
        Value::String(s) => csv_field(s),
        other => csv_field(&other.to_string()),
    }
}

/// The CSV columns of a set of onsets: kind, order, ω's re and im, then
/// any other field of the struct (alphabetical).
#[derive(Clone, Debug, PartialEq)]
pub struct OnsetColumns(Vec<String>);

impl OnsetColumns {
    /// The columns the given onsets need.
    pub fn of<'a>(onsets: impl IntoIterator<Item = &'a Instability>) -> Self {
        let mut cols: Vec<String> = FIRST_COLUMNS.iter().map(|s| s.to_string()).collect();
        for i in onsets {
            for (k, _) in flat(i) {
                if !cols.contains(&k) {
                    cols.push(k);
                }
            }
        }
        Self(cols)
    }

    /// The header cells, comma-separated (no line break).
    pub fn header(&self) -> String {
        self.0
            .iter()
            .map(|c| csv_field(c))
            .collect::<Vec<_>>()
            .join(",")
    }

    /// The cells of one onset (empty cells without one), comma-separated.
    pub fn row(&self, onset: Option<&Instability>) -> String {
        let cells = onset.map(flat).unwrap_or_default();
        self.0
            .iter()
            .map(|c| {
                cells
                    .iter()
                    .find(|(k, _)| k == c)
                    .map_or_else(String::new, |(_, v)| v.clone())
            })
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// `D` for divergence, `F` for flutter, then the mode that goes unstable
/// (its branch from Γ_l = 0, never the order, a rank): `F m2`.
pub fn short(i: &Instability) -> String {
    let letter = match i.kind {
        pipedyn::stability::InstabilityKind::Divergence => 'D',
        pipedyn::stability::InstabilityKind::Flutter => 'F',
    };
    format!("{letter} m{}", i.mode)
}

#[cfg(test)]
mod tests {
    use super::*;
    use pipedyn::Case;
    use pipedyn::stability::{InstabilityKind, first_instability};

    /// A computed flutter onset (a hanging cantilever conveying air, the
    /// case of Païdoussis 1970 that `tests/map_instability.rs` checks), so
    /// that the test holds whatever fields `Instability` has.
    fn flutter() -> Instability {
        let case = Case::from_toml_str(
            "dimensionless = { beta = 2.3e-4, gamma = 61.1 }\n\
             [boundary.top]\nmodel = \"clamped\"\n\
             [boundary.bottom]\nmodel = \"free\"\n\
             [solver]\nmodes = 6\n",
        )
        .unwrap();
        first_instability(&case.model().unwrap(), 10.0)
            .unwrap()
            .unwrap()
    }

    #[test]
    fn json_and_csv_carry_every_field_but_gamma() {
        let f = flutter();
        assert_eq!(f.kind, InstabilityKind::Flutter);
        let j = onset_json(Some(&f));
        assert_eq!(j["kind"], "flutter");
        assert_eq!(j["order"], f.order);
        assert_eq!(j["omega"]["re"], f.omega.re);
        assert_eq!(j["omega"]["im"], f.omega.im);
        assert!(!j.contains_key("gamma_l"));
        let none = onset_json(None);
        assert!(OnsetFields::ALWAYS.iter().all(|k| none[*k].is_null()));
        let cols = OnsetColumns::of([&f]);
        let header = cols.header();
        assert!(
            header.starts_with("kind,order,omega_re,omega_im"),
            "{header}"
        );
        // The struct's own numbers in the first columns.
        let row = cols.row(Some(&f));
        let cells: Vec<&str> = row.split(',').collect();
        assert_eq!(cells[0], "flutter");
        assert_eq!(cells[1], f.order.to_string());
        assert_eq!(cells[2].parse::<f64>().unwrap(), f.omega.re);
        assert_eq!(cells[3].parse::<f64>().unwrap(), f.omega.im);
        assert_eq!(cols.row(None), ",".repeat(cols.0.len() - 1));
        assert_eq!(short(&f), format!("F m{}", f.mode));
    }
}
