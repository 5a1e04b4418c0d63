//! A first instability's fields as reports serialize them
//! ([`OnsetFields`]): the serde form of [`Instability`] itself, without
//! `gamma_l` (each report names it `gamma_l_cr`), so that a field added to
//! `Instability` reaches every report without an edit here. `kind`,
//! `order` and `omega` are always present, `null` where a point has no
//! onset. ω = re + i·im (Im ω < 0 is growth).
//!
//! The fields are copied by a small forwarding [`Serializer`] that accepts
//! one struct and writes its fields into the enclosing map; it never builds
//! a JSON value.

use serde::Serialize;
use serde::ser::{self, Impossible, SerializeMap, SerializeStruct, Serializer};

use crate::stability::Instability;

/// The field of [`Instability`] that reports leave out (they call it
/// `gamma_l_cr`).
const LEFT_OUT: &str = "gamma_l";

/// A first instability's fields, `kind`, `order`, `omega` (null without an
/// onset), `mode`, `coupled_with` and any other field of [`Instability`],
/// but not `gamma_l`. Serialized on its own as one object; inside a
/// report's object with [`OnsetFields::write`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnsetFields<'a> {
    /// The onset, `None` for a point without one (stable, or failed).
    pub onset: Option<&'a Instability>,
    /// Keys the enclosing object already has; they are not written again
    /// (the enclosing object's values win).
    pub taken: &'a [&'a str],
}

impl<'a> OnsetFields<'a> {
    /// The fields every onset has, `null` without one.
    pub const ALWAYS: [&'static str; 3] = ["kind", "order", "omega"];

    /// The fields of `onset` (none taken).
    pub fn of(onset: Option<&'a Instability>) -> Self {
        Self { onset, taken: &[] }
    }

    /// Writes the fields into `map`, an object being serialized, skipping
    /// the keys in [`OnsetFields::taken`].
    ///
    /// # Errors
    ///
    /// The map serializer's own errors.
    pub fn write<M: SerializeMap>(&self, map: &mut M) -> Result<(), M::Error> {
        let mut written: Vec<&'static str> = Vec::new();
        if let Some(i) = self.onset {
            i.serialize(Forward {
                map: &mut *map,
                taken: self.taken,
                written: &mut written,
            })?;
        }
        for key in Self::ALWAYS {
            if !written.contains(&key) && !self.taken.contains(&key) {
                map.serialize_entry(key, &None::<()>)?;
            }
        }
        Ok(())
    }
}

impl Serialize for OnsetFields<'_> {
    /// `{ kind, order, omega, mode, coupled_with, … }`; `kind`, `order` and
    /// `omega` null without an onset.
    fn serialize<S: ser::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(None)?;
        self.write(&mut map)?;
        map.end()
    }
}

/// Writes the fields of one struct into `map` (all but `gamma_l` and the
/// taken keys), recording which it wrote.
struct Forward<'m, M> {
    map: &'m mut M,
    taken: &'m [&'m str],
    written: &'m mut Vec<&'static str>,
}

impl<M: SerializeMap> SerializeStruct for Forward<'_, M> {
    type Ok = ();
    type Error = M::Error;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), M::Error> {
        if key == LEFT_OUT || self.taken.contains(&key) || self.written.contains(&key) {
            return Ok(());
        }
        self.written.push(key);
        self.map.serialize_entry(key, value)
    }

    fn end(self) -> Result<(), M::Error> {
        Ok(())
    }
}

fn not_a_struct<E: ser::Error>() -> E {
    E::custom("onset fields: an instability serializes as a struct")
}

impl<M: SerializeMap> Serializer for Forward<'_, M> {
    type Ok = ();
    type Error = M::Error;
    type SerializeSeq = Impossible<(), M::Error>;
    type SerializeTuple = Impossible<(), M::Error>;
    type SerializeTupleStruct = Impossible<(), M::Error>;
    type SerializeTupleVariant = Impossible<(), M::Error>;
    type SerializeMap = Impossible<(), M::Error>;
    type SerializeStruct = Self;
    type SerializeStructVariant = Impossible<(), M::Error>;

    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, M::Error> {
        Ok(self)
    }

    fn serialize_bool(self, _: bool) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_i8(self, _: i8) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_i16(self, _: i16) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_i32(self, _: i32) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_i64(self, _: i64) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_u8(self, _: u8) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_u16(self, _: u16) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_u32(self, _: u32) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_u64(self, _: u64) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_f32(self, _: f32) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_f64(self, _: f64) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_char(self, _: char) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_str(self, _: &str) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_none(self) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_unit(self) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: &T,
    ) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), M::Error> {
        Err(not_a_struct())
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, M::Error> {
        Err(not_a_struct())
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, M::Error> {
        Err(not_a_struct())
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, M::Error> {
        Err(not_a_struct())
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, M::Error> {
        Err(not_a_struct())
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, M::Error> {
        Err(not_a_struct())
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, M::Error> {
        Err(not_a_struct())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stability::{ComplexFrequency, InstabilityKind};

    fn onset() -> Instability {
        Instability {
            gamma_l: 6.5,
            kind: InstabilityKind::Flutter,
            order: 2,
            omega: ComplexFrequency { re: 3.0, im: -0.0 },
            mode: 2,
            coupled_with: Some(3),
        }
    }

    #[test]
    fn every_field_but_gamma_l_and_nulls_without_an_onset() {
        let i = onset();
        let v = serde_json::to_value(OnsetFields::of(Some(&i))).unwrap();
        let mut whole = serde_json::to_value(i).unwrap();
        whole.as_object_mut().unwrap().remove("gamma_l");
        assert_eq!(v, whole);
        let none = serde_json::to_value(OnsetFields::of(None)).unwrap();
        assert_eq!(
            none,
            serde_json::json!({ "kind": null, "order": null, "omega": null })
        );
        let taken = OnsetFields {
            onset: Some(&i),
            taken: &["mode", "kind"],
        };
        let v = serde_json::to_value(taken).unwrap();
        assert!(v.get("mode").is_none() && v.get("kind").is_none());
        assert_eq!(v["order"], 2);
    }
}
