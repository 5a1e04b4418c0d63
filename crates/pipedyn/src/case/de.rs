//! A serde deserializer over a parsed TOML value that knows the full path
//! of the value it reads, so the schema structs ([`super::schema`]) can
//! derive `Deserialize` and still fail with a [`CaseError`] naming the
//! full dotted key (`pipe.eii`, `solver.gamma_max`).
//!
//! Only what the schema asks for is tracked: structs (tables of the fixed
//! schema, with unknown and missing keys), numbers, strings and options.
//! Anything else (a model's parameter table as
//! [`pipedyn_params::Params`], a raw [`toml::Value`] whose checks are the
//! builder's) is handed to toml's own deserializer; its errors are keyed by
//! the path of that value.

use serde::de::{self, DeserializeSeed, IntoDeserializer, MapAccess, Visitor};

use super::*;

/// Deserializes a schema type from the whole document, with keyed errors.
pub(super) fn from_table<T: de::DeserializeOwned>(raw: &Table) -> Result<T, CaseError> {
    from_value(&Value::Table(raw.clone()), FieldPath::root())
}

/// Deserializes a schema type from the value at `path`, with keyed errors.
pub(super) fn from_value<T: de::DeserializeOwned>(
    value: &Value,
    path: FieldPath,
) -> Result<T, CaseError> {
    T::deserialize(PathDeserializer { value, path }).map_err(DeError::into_case_error)
}

/// A value and the full path it sits at.
struct PathDeserializer<'a> {
    value: &'a Value,
    path: FieldPath,
}

/// The error while deserializing: a finished [`CaseError`], or one of
/// serde's field errors still waiting for the path of its table.
#[derive(Debug)]
pub(super) enum DeError {
    /// Keyed already.
    Case(CaseError),
    /// `unknown_field` of a derived struct, before its table adds the path.
    Unknown(String),
    /// `missing_field` of a derived struct, before its table adds the path.
    Missing(&'static str),
    /// Any other message of a `Deserialize` impl (none in the schema).
    Custom(String),
}

impl DeError {
    fn into_case_error(self) -> CaseError {
        match self {
            DeError::Case(e) => e,
            DeError::Unknown(key) => CaseError::UnknownKey { key },
            DeError::Missing(key) => CaseError::MissingKey { key: key.into() },
            DeError::Custom(message) => CaseError::Parse {
                message: one_line(&message),
            },
        }
    }

    /// The error of an entry or table at `path`.
    fn at(self, path: &FieldPath) -> DeError {
        match self {
            DeError::Case(e) => DeError::Case(e),
            DeError::Unknown(key) => DeError::Case(CaseError::UnknownKey {
                key: path.clone().key(&key).to_string(),
            }),
            DeError::Missing(key) => DeError::Case(CaseError::MissingKey {
                key: path.clone().key(key).to_string(),
            }),
            DeError::Custom(message) => DeError::Case(CaseError::Invalid {
                key: path.to_string(),
                message: one_line(&message),
            }),
        }
    }
}

impl std::fmt::Display for DeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DeError::Case(e) => e.fmt(f),
            DeError::Unknown(k) => write!(f, "unknown key `{k}`"),
            DeError::Missing(k) => write!(f, "missing key `{k}`"),
            DeError::Custom(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for DeError {}

impl de::Error for DeError {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        DeError::Custom(msg.to_string())
    }

    fn unknown_field(field: &str, _expected: &'static [&'static str]) -> Self {
        DeError::Unknown(field.to_string())
    }

    fn missing_field(field: &'static str) -> Self {
        DeError::Missing(field)
    }
}

impl PathDeserializer<'_> {
    fn type_error(&self, expected: &str) -> DeError {
        DeError::Case(type_error_at(&self.path, expected, self.value))
    }

    /// toml's own deserializer, for values the schema does not walk.
    fn by_toml<'de, V: Visitor<'de>>(
        &self,
        f: impl FnOnce(Value, V) -> Result<V::Value, toml::de::Error>,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        f(self.value.clone(), visitor).map_err(|e| {
            DeError::Case(CaseError::Invalid {
                key: self.path.to_string(),
                message: one_line(e.message()),
            })
        })
    }
}

impl<'de> de::Deserializer<'de> for PathDeserializer<'_> {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.by_toml(|v, vis| de::Deserializer::deserialize_any(v, vis), visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        if !self.value.is_table() {
            return Err(self.type_error("a table"));
        }
        self.by_toml(|v, vis| de::Deserializer::deserialize_map(v, vis), visitor)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        let Value::Table(table) = self.value else {
            return Err(self.type_error("a table"));
        };
        // A table's unknown keys come before any error inside it (a typo
        // is the likelier cause of a missing key next to it).
        if let Some(key) = table.keys().find(|k| !fields.contains(&k.as_str())) {
            return Err(DeError::Unknown(key.clone()).at(&self.path));
        }
        visitor
            .visit_map(Entries {
                iter: table.iter(),
                current: None,
                path: &self.path,
            })
            .map_err(|e| e.at(&self.path))
    }

    fn deserialize_f64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.value {
            Value::Float(f) => visitor.visit_f64(*f),
            Value::Integer(i) => visitor.visit_f64(*i as f64),
            _ => Err(self.type_error("a number")),
        }
    }

    fn deserialize_str<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.value {
            Value::String(s) => visitor.visit_str(s),
            _ => Err(self.type_error("a string")),
        }
    }

    fn deserialize_string<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        // A given value is always `Some`; absence is the struct's `None`.
        visitor.visit_some(self)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 char
        bytes byte_buf unit unit_struct newtype_struct seq tuple
        tuple_struct enum identifier ignored_any
    }
}

/// The entries of one schema table; each value is read at its own path.
struct Entries<'a> {
    iter: toml::map::Iter<'a, String, Value>,
    current: Option<(&'a String, &'a Value)>,
    path: &'a FieldPath,
}

impl<'de> MapAccess<'de> for Entries<'_> {
    type Error = DeError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, DeError> {
        let Some((key, value)) = self.iter.next() else {
            return Ok(None);
        };
        self.current = Some((key, value));
        let name: de::value::StrDeserializer<'_, DeError> = key.as_str().into_deserializer();
        seed.deserialize(name).map(Some)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, DeError> {
        let (key, value) = self
            .current
            .take()
            .ok_or_else(|| DeError::Custom("a value without a key".into()))?;
        let path = self.path.clone().key(key);
        seed.deserialize(PathDeserializer {
            value,
            path: path.clone(),
        })
        .map_err(|e| match e {
            // A value's own message (not a field error of a nested table,
            // which its table has keyed already) is about this entry.
            DeError::Custom(_) => e.at(&path),
            other => other,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Outer {
        #[allow(dead_code)]
        inner: Inner,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Inner {
        #[allow(dead_code)]
        x: f64,
        #[allow(dead_code)]
        name: Option<String>,
    }

    fn read(src: &str) -> Result<Outer, String> {
        let table: Table = src.parse().unwrap();
        from_value(&Value::Table(table), FieldPath::of("a")).map_err(|e| e.to_string())
    }

    /// Every error names the full dotted key below the starting path.
    #[test]
    fn errors_name_the_full_path() {
        assert!(read("[inner]\nx = 1").is_ok(), "an integer is a number");
        assert_eq!(
            read("[inner]\nx = 1\nxx = 2").unwrap_err(),
            "unknown key `a.inner.xx`"
        );
        assert_eq!(
            read("[inner]\nname = \"n\"").unwrap_err(),
            "missing key `a.inner.x`"
        );
        assert_eq!(
            read("[inner]\nx = \"s\"").unwrap_err(),
            "a.inner.x: must be a number, found a string \"s\""
        );
        assert_eq!(
            read("[inner]\nx = 1\nname = 2").unwrap_err(),
            "a.inner.name: must be a string, found an integer 2"
        );
        assert_eq!(
            read("inner = [1, 2]").unwrap_err(),
            "a.inner: must be a table, found an array of length 2"
        );
    }
}
