//! Every floating-point value of a decoded file, looked at once: a file whose checksum holds
//! can still carry a NaN (written by a bug, or made to pass the CRC), and a NaN in a model or a
//! face changes every output silently. The value is walked by a [`serde::Serializer`] that
//! writes nothing and stops at the first NaN or infinity not allowed.

use serde::ser::{self, Serialize};

/// What a file may hold besides finite numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Allowed {
    /// Finite values only.
    Finite,
    /// Finite values and −∞ (log-probabilities of impossible events).
    NegInfinity,
}

/// Why a value was refused: the first bad number and how many numbers came before it.
#[derive(Debug, Clone, PartialEq)]
pub struct NotFinite {
    pub value: f64,
    pub index: u64,
}

impl std::fmt::Display for NotFinite {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "number {} of the file is {}", self.index, self.value)
    }
}

impl std::error::Error for NotFinite {}

/// The walk's own error: empty, so that every step returns in a register (a model holds
/// millions of numbers); what was refused is kept in the [`Walker`].
#[derive(Debug)]
struct Refused;

impl std::fmt::Display for Refused {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a number no file may hold")
    }
}

impl std::error::Error for Refused {}

impl ser::Error for Refused {
    fn custom<T: std::fmt::Display>(_: T) -> Self {
        Refused
    }
}

/// Checks every `f32` and `f64` in `value`.
///
/// ```
/// use mouthsync_files::finite::{check, Allowed};
/// assert!(check(&vec![1.0f32, -2.5], Allowed::Finite).is_ok());
/// let e = check(&(3u8, vec![0.0f64, f64::NAN]), Allowed::NegInfinity).unwrap_err();
/// assert_eq!(e.index, 1);
/// assert!(check(&[f64::NEG_INFINITY], Allowed::NegInfinity).is_ok());
/// assert!(check(&[f64::NEG_INFINITY], Allowed::Finite).is_err());
/// assert!(check(&[f64::INFINITY], Allowed::NegInfinity).is_err());
/// ```
///
/// # Errors
/// [`NotFinite`] naming the first value refused.
pub fn check<T: Serialize + ?Sized>(value: &T, allowed: Allowed) -> Result<(), NotFinite> {
    let mut walker = Walker {
        allowed,
        seen: 0,
        bad: f64::NAN,
    };
    value.serialize(&mut walker).map_err(|Refused| NotFinite {
        value: walker.bad,
        index: walker.seen,
    })
}

struct Walker {
    allowed: Allowed,
    seen: u64,
    bad: f64,
}

impl Walker {
    #[inline]
    fn number(&mut self, v: f64) -> R {
        if v.is_finite() || (self.allowed == Allowed::NegInfinity && v == f64::NEG_INFINITY) {
            self.seen += 1;
            return Ok(());
        }
        self.bad = v;
        Err(Refused)
    }
}

type R = Result<(), Refused>;

/// Serializer methods for values that hold no floating point.
macro_rules! ignored {
    ($($name:ident: $t:ty),*) => {
        $(fn $name(self, _: $t) -> R {
            Ok(())
        })*
    };
}

impl ser::Serializer for &mut Walker {
    type Ok = ();
    type Error = Refused;
    type SerializeSeq = Self;
    type SerializeTuple = Self;
    type SerializeTupleStruct = Self;
    type SerializeTupleVariant = Self;
    type SerializeMap = Self;
    type SerializeStruct = Self;
    type SerializeStructVariant = Self;

    #[inline]
    fn serialize_f32(self, v: f32) -> R {
        self.number(f64::from(v))
    }
    #[inline]
    fn serialize_f64(self, v: f64) -> R {
        self.number(v)
    }
    ignored!(
        serialize_bool: bool,
        serialize_i8: i8,
        serialize_i16: i16,
        serialize_i32: i32,
        serialize_i64: i64,
        serialize_u8: u8,
        serialize_u16: u16,
        serialize_u32: u32,
        serialize_u64: u64,
        serialize_char: char,
        serialize_str: &str,
        serialize_bytes: &[u8]
    );
    fn serialize_none(self) -> R {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_unit(self) -> R {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> R {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, v: &T) -> R {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        v: &T,
    ) -> R {
        v.serialize(self)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self, Refused> {
        Ok(self)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self, Refused> {
        Ok(self)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self, Refused> {
        Ok(self)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, Refused> {
        Ok(self)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self, Refused> {
        Ok(self)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Refused> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, Refused> {
        Ok(self)
    }
}

macro_rules! compound {
    ($trait:ident, $method:ident $(, $key:ident)?) => {
        impl ser::$trait for &mut Walker {
            type Ok = ();
            type Error = Refused;
            #[inline]
            fn $method<T: Serialize + ?Sized>(&mut self, $($key: &'static str,)? v: &T) -> R {
                $(let _ = $key;)?
                v.serialize(&mut **self)
            }
            fn end(self) -> R {
                Ok(())
            }
        }
    };
}

compound!(SerializeSeq, serialize_element);
compound!(SerializeTuple, serialize_element);
compound!(SerializeTupleStruct, serialize_field);
compound!(SerializeTupleVariant, serialize_field);
compound!(SerializeStruct, serialize_field, key);
compound!(SerializeStructVariant, serialize_field, key);

impl ser::SerializeMap for &mut Walker {
    type Ok = ();
    type Error = Refused;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> R {
        k.serialize(&mut **self)
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> R {
        v.serialize(&mut **self)
    }
    fn end(self) -> R {
        Ok(())
    }
}
