//! The shape of a serde type as its derive declares it, read without a sample value: a probing
//! `Deserializer` records the names the derive hands to `deserialize_enum` (variants in index
//! order) and `deserialize_struct` (fields in encoding order), and, choosing variant 0, 1, ...
//! in turn, how each variant is shaped. `wire_doc.rs` compares these with docs/WIRE.md.

use std::cell::RefCell;

use serde::de::value::{Error, U32Deserializer};
use serde::de::{
    self, DeserializeSeed, Deserializer, EnumAccess, IntoDeserializer, VariantAccess, Visitor,
};
use serde::forward_to_deserialize_any;

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Shape {
    Unit,
    Newtype,
    Tuple(usize),
    Struct(Vec<String>),
}

#[derive(Default)]
struct Seen {
    variants: Vec<&'static str>,
    fields: Vec<&'static str>,
    shape: Option<Shape>,
}

struct Probe<'a> {
    seen: &'a RefCell<Seen>,
    pick: u32,
}

fn stop() -> Error {
    de::Error::custom("probe")
}

impl<'de> Deserializer<'de> for Probe<'_> {
    type Error = Error;

    fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Error> {
        Err(stop())
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        self.seen.borrow_mut().variants = variants.to_vec();
        visitor.visit_enum(self)
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        _: V,
    ) -> Result<V::Value, Error> {
        self.seen.borrow_mut().fields = fields.to_vec();
        Err(stop())
    }

    forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map identifier
        ignored_any
    }
}

impl<'de, 'a> EnumAccess<'de> for Probe<'a> {
    type Error = Error;
    type Variant = Probe<'a>;

    fn variant_seed<S: DeserializeSeed<'de>>(self, seed: S) -> Result<(S::Value, Self), Error> {
        let d: U32Deserializer<Error> = self.pick.into_deserializer();
        let v = seed.deserialize(d)?;
        Ok((v, self))
    }
}

impl<'de> VariantAccess<'de> for Probe<'_> {
    type Error = Error;

    fn unit_variant(self) -> Result<(), Error> {
        self.seen.borrow_mut().shape = Some(Shape::Unit);
        Ok(())
    }

    fn newtype_variant_seed<S: DeserializeSeed<'de>>(self, _: S) -> Result<S::Value, Error> {
        self.seen.borrow_mut().shape = Some(Shape::Newtype);
        Err(stop())
    }

    fn tuple_variant<V: Visitor<'de>>(self, len: usize, _: V) -> Result<V::Value, Error> {
        self.seen.borrow_mut().shape = Some(Shape::Tuple(len));
        Err(stop())
    }

    fn struct_variant<V: Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        _: V,
    ) -> Result<V::Value, Error> {
        self.seen.borrow_mut().shape = Some(Shape::Struct(
            fields.iter().map(|f| f.to_string()).collect(),
        ));
        Err(stop())
    }
}

/// The variants of enum `T` in index order, each with its shape.
pub fn variants<T: for<'de> de::Deserialize<'de>>() -> Vec<(String, Shape)> {
    let seen = RefCell::new(Seen::default());
    let _ = T::deserialize(Probe {
        seen: &seen,
        pick: 0,
    });
    let names = seen.borrow().variants.clone();
    assert!(
        !names.is_empty(),
        "{} is no enum",
        std::any::type_name::<T>()
    );
    (0..names.len())
        .map(|i| {
            let seen = RefCell::new(Seen::default());
            let _ = T::deserialize(Probe {
                seen: &seen,
                pick: i as u32,
            });
            let shape = seen.borrow_mut().shape.take().expect("variant shape seen");
            (names[i].to_string(), shape)
        })
        .collect()
}

/// The fields of struct `T` in encoding order.
pub fn fields<T: for<'de> de::Deserialize<'de>>() -> Vec<String> {
    let seen = RefCell::new(Seen::default());
    let _ = T::deserialize(Probe {
        seen: &seen,
        pick: 0,
    });
    let f = seen
        .borrow()
        .fields
        .iter()
        .map(|f| f.to_string())
        .collect::<Vec<_>>();
    assert!(!f.is_empty(), "{} is no struct", std::any::type_name::<T>());
    f
}
