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
//!   `boundary.top.r` or `terms[0].k_star`.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, DeserializeOwned, IntoDeserializer, Visitor};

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

/// serde's `unknown field` message, for a borrowed list of known keys.
fn unknown_key(field: &str, expected: &[&str]) -> ParamError {
    let message = if expected.is_empty() {
        format!("unknown field `{field}`, there are no fields")
    } else {
        format!(
            "unknown field `{field}`, expected {}",
            one_of(expected.iter().copied())
        )
    };
    ParamError::at(field, message)
}

/// What is wrong with a model's parameters.
///
/// `key` is the parameter the error is about (`r`, `k_star`), or `None`
/// when it is about the table as a whole (conflicting alternatives). A
/// caller names it by its full path, e.g. `boundary.top.r`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The parameter's key, relative to its table.
    pub key: Option<String>,
    /// What is wrong, one line (e.g. `invalid type: string "half", expected
    /// f64` or `unknown field `rr`, expected one of `r`, `lambda``).
    pub message: String,
}

impl ParamError {
    /// An error about the table as a whole.
    pub fn table(message: impl Into<String>) -> Self {
        Self {
            key: None,
            message: message.into(),
        }
    }

    /// An error about parameter `key`.
    pub fn at(key: &str, message: impl Into<String>) -> Self {
        Self {
            key: Some(key.to_string()),
            message: message.into(),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(k) => write!(f, "{k}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ParamError {}

impl de::Error for ParamError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self::table(msg.to_string())
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        unknown_key(field, expected)
    }

    fn missing_field(field: &'static str) -> Self {
        Self::at(field, format!("missing field `{field}`"))
    }

    fn duplicate_field(field: &'static str) -> Self {
        Self::at(field, format!("duplicate field `{field}`"))
    }
}

/// serde's wording: "`a`", "`a` or `b`", "one of `a`, `b`, `c`".
fn one_of<'a>(names: impl Iterator<Item = &'a str>) -> String {
    let names: Vec<String> = names.map(|n| format!("`{n}`")).collect();
    match names.as_slice() {
        [one] => one.clone(),
        [a, b] => format!("{a} or {b}"),
        all => format!("one of {}", all.join(", ")),
    }
}

/// Any self-describing format (a TOML table, JSON object) can be read into
/// [`Params`]: numbers, strings, booleans, arrays and nested tables. An
/// unsigned integer beyond `i64` becomes a float.
impl<'de> de::Deserialize<'de> for Value {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Value;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number, string, boolean, array or table")
            }
            fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
                Ok(Value::Integer(v))
            }
            fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
                Ok(i64::try_from(v).map_or(Value::Float(v as f64), Value::Integer))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
                Ok(Value::Float(v))
            }
            fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
                Ok(Value::Bool(v))
            }
            fn visit_str<E>(self, v: &str) -> Result<Value, E> {
                Ok(Value::String(v.to_string()))
            }
            fn visit_string<E>(self, v: String) -> Result<Value, E> {
                Ok(Value::String(v))
            }
            fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
                let mut items = Vec::new();
                while let Some(v) = seq.next_element()? {
                    items.push(v);
                }
                Ok(Value::Array(items))
            }
            fn visit_map<A: de::MapAccess<'de>>(self, map: A) -> Result<Value, A::Error> {
                Params::visit(map).map(Value::Table)
            }
        }
        d.deserialize_any(V)
    }
}

impl Params {
    fn visit<'de, A: de::MapAccess<'de>>(mut map: A) -> Result<Params, A::Error> {
        let mut values = BTreeMap::new();
        while let Some((k, v)) = map.next_entry::<String, Value>()? {
            values.insert(k, v);
        }
        Ok(Params { values })
    }
}

/// Reads a table of a self-describing format, e.g.
/// `toml::from_str::<Params>("r = 0.5")`.
impl<'de> de::Deserialize<'de> for Params {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Params;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a table of parameters")
            }
            fn visit_map<A: de::MapAccess<'de>>(self, map: A) -> Result<Params, A::Error> {
                Params::visit(map)
            }
        }
        d.deserialize_map(V)
    }
}

/// The whole table: a map whose value errors get their key attached.
struct TableDeserializer<'a>(&'a Params);

struct TableAccess<'a> {
    iter: std::collections::btree_map::Iter<'a, String, Value>,
    current: Option<(&'a str, &'a Value)>,
}

impl<'de> de::MapAccess<'de> for TableAccess<'_> {
    type Error = ParamError;

    fn next_key_seed<K: de::DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, ParamError> {
        match self.iter.next() {
            None => Ok(None),
            Some((k, v)) => {
                self.current = Some((k.as_str(), v));
                let key: de::value::StrDeserializer<'_, ParamError> =
                    k.as_str().into_deserializer();
                seed.deserialize(key).map(Some)
            }
        }
    }

    fn next_value_seed<V: de::DeserializeSeed<'de>>(
        &mut self,
        seed: V,
    ) -> Result<V::Value, ParamError> {
        let (key, value) = self
            .current
            .take()
            .ok_or_else(|| ParamError::table("value without a key"))?;
        seed.deserialize(ValueDeserializer(value)).map_err(|mut e| {
            if e.key.is_none() {
                e.key = Some(key.to_string());
            }
            e
        })
    }
}

impl<'de> de::Deserializer<'de> for TableDeserializer<'_> {
    type Error = ParamError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, ParamError> {
        visitor.visit_map(TableAccess {
            iter: self.0.values.iter(),
            current: None,
        })
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map struct enum identifier ignored_any
    }
}

/// One value; errors inside it keep the key of the enclosing table entry.
struct ValueDeserializer<'a>(&'a Value);

impl<'de> de::Deserializer<'de> for ValueDeserializer<'_> {
    type Error = ParamError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, ParamError> {
        match self.0 {
            Value::Integer(i) => visitor.visit_i64(*i),
            Value::Float(f) => visitor.visit_f64(*f),
            Value::String(s) => visitor.visit_str(s),
            Value::Bool(b) => visitor.visit_bool(*b),
            Value::Array(items) => {
                let mut seq = de::value::SeqDeserializer::new(items.iter().map(ValueDeserializer));
                let out = visitor.visit_seq(&mut seq)?;
                seq.end()?;
                Ok(out)
            }
            Value::Table(t) => TableDeserializer(t).deserialize_any(visitor),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, ParamError> {
        // A given value is always `Some`; absence is the caller's `None`.
        visitor.visit_some(self)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf unit unit_struct newtype_struct seq tuple
        tuple_struct map struct enum identifier ignored_any
    }
}

impl<'de> IntoDeserializer<'de, ParamError> for ValueDeserializer<'_> {
    type Deserializer = Self;
    fn into_deserializer(self) -> Self {
        self
    }
}

/// Parameters a model takes in one of several forms, declared in its
/// registry entry: e.g. a torsion spring given by `r`, `lambda` or
/// `stiffness`, or a drift-flux model given by `c0` with `v_gj` or by a
/// `closure`.
///
/// The model's builder checks the combination (with a message that states
/// each form's range); the facade uses the declaration to keep a case
/// consistent: overriding a key of one form removes the keys of the other
/// forms from the same table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Alternatives {
    /// The forms; each is the set of keys given together.
    pub forms: &'static [&'static [&'static str]],
    /// Whether one form must be given (`false`: none is also valid).
    pub required: bool,
}

impl Alternatives {
    /// The form `key` belongs to, if any.
    pub fn form_of(&self, key: &str) -> Option<&'static [&'static str]> {
        self.forms.iter().copied().find(|f| f.contains(&key))
    }

    /// The keys of the other forms than `key`'s: the ones to drop when
    /// `key` is set. Empty if `key` is not in any form.
    pub fn rivals_of(&self, key: &str) -> Vec<&'static str> {
        match self.form_of(key) {
            None => Vec::new(),
            Some(own) => self
                .forms
                .iter()
                .flat_map(|f| f.iter().copied())
                .filter(|k| !own.contains(k))
                .collect(),
        }
    }
}

/// The keys to drop from a table when `key` is set, over all of a model's
/// [`Alternatives`].
pub fn rivals(alternatives: &[Alternatives], key: &str) -> Vec<&'static str> {
    alternatives.iter().flat_map(|a| a.rivals_of(key)).collect()
}

/// One segment of a [`FieldPath`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Segment {
    /// A table key.
    Key(String),
    /// An index into an array (`terms[0]`).
    Index(usize),
}

/// The full path of a key in a case file, e.g. `boundary.top.r` or
/// `terms[0].k_star`. Displays with non-bare keys quoted as TOML writes
/// them (`pipe."a b"`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FieldPath {
    segments: Vec<Segment>,
}

impl FieldPath {
    /// The root (displays as the empty string).
    pub fn root() -> Self {
        Self::default()
    }

    /// The path of one top-level key.
    pub fn of(key: &str) -> Self {
        Self::root().key(key)
    }

    /// This path followed by `key`.
    pub fn key(mut self, key: &str) -> Self {
        self.segments.push(Segment::Key(key.to_string()));
        self
    }

    /// This path followed by an array index.
    pub fn index(mut self, i: usize) -> Self {
        self.segments.push(Segment::Index(i));
        self
    }

    /// The segments, outermost first.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }
}

impl fmt::Display for FieldPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, seg) in self.segments.iter().enumerate() {
            match seg {
                Segment::Key(k) => {
                    if i > 0 {
                        f.write_str(".")?;
                    }
                    f.write_str(&key_segment(k))?;
                }
                Segment::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// A key segment as written in TOML: bare if possible, else quoted with
/// `"` and `\` escaped and control characters as `\uXXXX`.
pub fn key_segment(key: &str) -> String {
    if !key.is_empty()
        && key
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
    {
        return key.to_string();
    }
    let mut quoted = String::with_capacity(key.len() + 2);
    quoted.push('"');
    for c in key.chars() {
        match c {
            '"' => quoted.push_str("\\\""),
            '\\' => quoted.push_str("\\\\"),
            c if c.is_control() => quoted.push_str(&format!("\\u{:04X}", u32::from(c))),
            c => quoted.push(c),
        }
    }
    quoted.push('"');
    quoted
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
