//! # pipedyn-params: the parameters a plugin model is built from
//!
//! Boundary models (`pipedyn-eigen`), slip models (`pipedyn-flow`) and terms
//! of the equation (`pipedyn-transform`) are built by name from a table of
//! parameters, e.g. a case file's `[boundary.top]` without its `model` key.
//! This crate is that table, independent of any file format, so that a
//! plugin does not depend on the version of the TOML parser the facade
//! uses:
//!
//! - [`Params`]: name → [`Value`] (number, string, boolean, array, table),
//!   with typed getters ([`Params::number`], [`Params::string`], …), an
//!   unknown-key check ([`Params::check_known`]) and serde support
//!   ([`Params::parse`], for a `#[serde(deny_unknown_fields)]`
//!   struct);
//! - [`ParamError`]: what is wrong, with the parameter's key as data (never
//!   scraped from a message), so a caller can name it by its full path;
//! - [`Alternatives`]: parameters a model takes in one of several forms
//!   (a spring's `r`, `lambda` or `stiffness`), declared in the registry
//!   entry;
//! - [`FieldPath`]: a key's full path in a case file, e.g.
//!   `boundary.top.r` or `terms[0].k_star`;
//! - [`RangeError`]: the one range check of a model's numbers, for any
//!   error type with an out-of-range case, and [`key_prefix`], how a keyed
//!   parameter error puts its key before its message.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, DeserializeOwned, IntoDeserializer, Visitor};

mod alternatives;
mod deser;
mod error;
mod path;
mod range;

pub use alternatives::{Alternatives, rivals};
use deser::TableDeserializer;
use error::unknown_key;
pub use error::{ParamError, key_prefix};
pub use path::{FieldPath, Segment, key_segment};
pub use range::RangeError;

/// One parameter's value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// An integer (a number written without a decimal point).
    Integer(i64),
    /// A floating-point number (may be NaN or infinite; the model's range
    /// check rejects those).
    Float(f64),
    /// A string.
    String(String),
    /// A boolean.
    Bool(bool),
    /// An array of values.
    Array(Vec<Value>),
    /// A nested table.
    Table(Params),
}

impl Value {
    /// The value as a number: a float, or an integer converted to f64.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Float(f) => Some(*f),
            Value::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }

    /// How serde describes this value in `invalid type` messages.
    fn unexpected(&self) -> de::Unexpected<'_> {
        match self {
            Value::Integer(i) => de::Unexpected::Signed(*i),
            Value::Float(f) => de::Unexpected::Float(*f),
            Value::String(s) => de::Unexpected::Str(s),
            Value::Bool(b) => de::Unexpected::Bool(*b),
            Value::Array(_) => de::Unexpected::Seq,
            Value::Table(_) => de::Unexpected::Map,
        }
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Float(v)
    }
}
impl From<i64> for Value {
    fn from(v: i64) -> Self {
        Value::Integer(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Bool(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::String(v.to_string())
    }
}
impl From<String> for Value {
    fn from(v: String) -> Self {
        Value::String(v)
    }
}
impl<T: Into<Value>> From<Vec<T>> for Value {
    fn from(v: Vec<T>) -> Self {
        Value::Array(v.into_iter().map(Into::into).collect())
    }
}

/// A model's parameters: key → [`Value`], iterated in key order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Params {
    values: BTreeMap<String, Value>,
}

impl<K: Into<String>, V: Into<Value>> FromIterator<(K, V)> for Params {
    fn from_iter<I: IntoIterator<Item = (K, V)>>(iter: I) -> Self {
        Self {
            values: iter
                .into_iter()
                .map(|(k, v)| (k.into(), v.into()))
                .collect(),
        }
    }
}

impl Params {
    /// No parameters.
    pub fn new() -> Self {
        Self::default()
    }

    /// The same parameters with `key` set to `value` (builder style).
    pub fn with(mut self, key: &str, value: impl Into<Value>) -> Self {
        self.insert(key, value);
        self
    }

    /// Sets `key`, returning the previous value.
    pub fn insert(&mut self, key: &str, value: impl Into<Value>) -> Option<Value> {
        self.values.insert(key.to_string(), value.into())
    }

    /// Removes `key`, returning its value.
    pub fn remove(&mut self, key: &str) -> Option<Value> {
        self.values.remove(key)
    }

    /// The value of `key`, if given.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.values.get(key)
    }

    /// Whether `key` is given.
    pub fn contains(&self, key: &str) -> bool {
        self.values.contains_key(key)
    }

    /// The keys, sorted.
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        self.values.keys().map(String::as_str)
    }

    /// (key, value) pairs, sorted by key.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &Value)> {
        self.values.iter().map(|(k, v)| (k.as_str(), v))
    }

    /// Number of parameters.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Rejects any key not in `known`, naming it (the same message as
    /// serde's `deny_unknown_fields`).
    pub fn check_known(&self, known: &[&str]) -> Result<(), ParamError> {
        match self.keys().find(|k| !known.contains(k)) {
            Some(k) => Err(unknown_key(k, known)),
            None => Ok(()),
        }
    }

    /// The number `key` (a float, or an integer as f64), `None` if absent;
    /// another type is an error naming the key. Not range-checked.
    pub fn number(&self, key: &str) -> Result<Option<f64>, ParamError> {
        self.typed(key, "a number", Value::as_f64)
    }

    /// The string `key`, `None` if absent; another type is an error.
    pub fn string(&self, key: &str) -> Result<Option<&str>, ParamError> {
        self.typed(key, "a string", |v| match v {
            Value::String(s) => Some(s.as_str()),
            _ => None,
        })
    }

    /// The boolean `key`, `None` if absent; another type is an error.
    pub fn boolean(&self, key: &str) -> Result<Option<bool>, ParamError> {
        self.typed(key, "a boolean", |v| match v {
            Value::Bool(b) => Some(*b),
            _ => None,
        })
    }

    /// A required number: [`Params::number`], missing is an error.
    pub fn require_number(&self, key: &str) -> Result<f64, ParamError> {
        self.number(key)?
            .ok_or_else(|| ParamError::at(key, format!("missing field `{key}`")))
    }

    fn typed<'a, T>(
        &'a self,
        key: &str,
        expected: &str,
        get: impl Fn(&'a Value) -> Option<T>,
    ) -> Result<Option<T>, ParamError> {
        match self.get(key) {
            None => Ok(None),
            Some(v) => match get(v) {
                Some(t) => Ok(Some(t)),
                None => Err(ParamError {
                    key: Some(key.to_string()),
                    message: format!("invalid type: {}, expected {expected}", v.unexpected()),
                }),
            },
        }
    }

    /// Deserializes the parameters into `T`, e.g. a
    /// `#[derive(Deserialize)] #[serde(deny_unknown_fields)]` struct of
    /// `Option<f64>` fields. Errors carry the key they are about
    /// ([`ParamError::key`]).
    pub fn parse<T: DeserializeOwned>(&self) -> Result<T, ParamError> {
        T::deserialize(TableDeserializer(self))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Spring {
        r: Option<f64>,
        lambda: Option<f64>,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Rows {
        #[allow(dead_code)]
        rows: [[f64; 2]; 1],
    }

    #[test]
    fn deserializes_numbers_from_integers_and_floats() {
        let p = Params::new().with("r", 1_i64).with("lambda", 0.5);
        let s: Spring = p.parse().unwrap();
        assert_eq!(
            s,
            Spring {
                r: Some(1.0),
                lambda: Some(0.5)
            }
        );
    }

    #[test]
    fn errors_carry_the_key() {
        let e = Params::new().with("rr", 1.0).parse::<Spring>().unwrap_err();
        assert_eq!(e.key.as_deref(), Some("rr"));
        assert_eq!(e.message, "unknown field `rr`, expected `r` or `lambda`");
        let e = Params::new()
            .with("r", "half")
            .parse::<Spring>()
            .unwrap_err();
        assert_eq!(e.key.as_deref(), Some("r"));
        assert!(
            e.message.starts_with("invalid type: string \"half\""),
            "{e}"
        );
        let e = Params::new()
            .with("rows", vec![vec![1.0]])
            .parse::<Rows>()
            .unwrap_err();
        assert_eq!(e.key.as_deref(), Some("rows"));
        let e = Params::new().parse::<Rows>().unwrap_err();
        assert_eq!(e.to_string(), "rows: missing field `rows`");
    }

    #[test]
    fn typed_getters_and_unknown_keys() {
        let p = Params::new().with("k", 2_i64).with("name", "x");
        assert_eq!(p.number("k"), Ok(Some(2.0)));
        assert_eq!(p.number("absent"), Ok(None));
        assert_eq!(p.string("name"), Ok(Some("x")));
        let e = p.number("name").unwrap_err();
        assert_eq!(
            e.to_string(),
            "name: invalid type: string \"x\", expected a number"
        );
        assert!(p.check_known(&["k", "name"]).is_ok());
        let e = p.check_known(&["k"]).unwrap_err();
        assert_eq!(e.key.as_deref(), Some("name"));
        assert_eq!(p.require_number("z").unwrap_err().key.as_deref(), Some("z"));
    }

    #[test]
    fn alternatives_name_their_rivals() {
        const SPRING: Alternatives = Alternatives {
            forms: &[&["r"], &["lambda"], &["stiffness"]],
            required: true,
        };
        assert_eq!(SPRING.rivals_of("lambda"), ["r", "stiffness"]);
        assert!(SPRING.rivals_of("other").is_empty());
    }

    #[test]
    fn paths_display_like_toml_keys() {
        let p = FieldPath::of("terms").index(0).key("k_star");
        assert_eq!(p.to_string(), "terms[0].k_star");
        assert_eq!(FieldPath::of("pipe").key("a b").to_string(), "pipe.\"a b\"");
        assert_eq!(FieldPath::of("x").key("").to_string(), "x.\"\"");
    }
}
