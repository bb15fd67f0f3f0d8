//! Byte buffers in serialised structures read as one slice instead of element by element.
//!
//! Postcard writes a `Vec<u8>` (or `Vec<i8>`) as its length then one byte per element, exactly
//! as it writes a byte string; serde's generic sequence visitor however reads it back one
//! element at a time (tens of instructions a byte, ≈ 1.5 MB in the bundled model). These
//! `#[serde(with = …)]` modules write the same bytes and read them as a byte string, so files
//! keep their format and version while decoding becomes a copy.

use serde::de::{SeqAccess, Visitor};
use serde::{Deserializer, Serializer};
use std::fmt;

/// Visits a byte string, or a sequence of bytes from formats that write one.
struct Bytes;

impl<'de> Visitor<'de> for Bytes {
    type Value = Vec<u8>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("bytes")
    }

    fn visit_bytes<E: serde::de::Error>(self, v: &[u8]) -> Result<Vec<u8>, E> {
        Ok(v.to_vec())
    }

    fn visit_byte_buf<E: serde::de::Error>(self, v: Vec<u8>) -> Result<Vec<u8>, E> {
        Ok(v)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<u8>, A::Error> {
        let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 20));
        while let Some(b) = seq.next_element::<u8>()? {
            out.push(b);
        }
        Ok(out)
    }
}

/// `Vec<u8>` as a byte string.
pub mod u8s {
    use super::{Bytes, Deserializer, Serializer};

    /// Writes `v` as a byte string.
    ///
    /// # Errors
    /// The serialiser's.
    pub fn serialize<S: Serializer>(v: &[u8], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_bytes(v)
    }

    /// Reads a byte string (or a sequence of bytes).
    ///
    /// # Errors
    /// The deserialiser's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<u8>, D::Error> {
        d.deserialize_bytes(Bytes)
    }
}

/// `Arc<Vec<u8>>` as a byte string: the same bytes on disk as [`u8s`], for a buffer a loaded
/// file shares with what is built from it instead of copying.
pub mod shared_u8s {
    use super::{Deserializer, Serializer};
    use std::sync::Arc;

    /// Writes `v` as a byte string.
    ///
    /// # Errors
    /// The serialiser's.
    pub fn serialize<S: Serializer>(v: &Arc<Vec<u8>>, s: S) -> Result<S::Ok, S::Error> {
        super::u8s::serialize(v, s)
    }

    /// Reads a byte string (or a sequence of bytes).
    ///
    /// # Errors
    /// The deserialiser's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Arc<Vec<u8>>, D::Error> {
        super::u8s::deserialize(d).map(Arc::new)
    }
}

/// `Vec<i8>` as a byte string (two's complement, as postcard writes an `i8`).
pub mod i8s {
    use super::{Bytes, Deserializer, Serializer};

    /// Writes `v` as a byte string.
    ///
    /// # Errors
    /// The serialiser's.
    pub fn serialize<S: Serializer>(v: &[i8], s: S) -> Result<S::Ok, S::Error> {
        let bytes: Vec<u8> = v.iter().map(|&x| x.to_le_bytes()[0]).collect();
        s.serialize_bytes(&bytes)
    }

    /// Reads a byte string (or a sequence of bytes).
    ///
    /// # Errors
    /// The deserialiser's.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<i8>, D::Error> {
        let bytes = d.deserialize_bytes(Bytes)?;
        Ok(bytes.into_iter().map(|b| i8::from_le_bytes([b])).collect())
    }
}

#[cfg(test)]
mod tests {
    use serde::{Deserialize, Serialize};

    #[derive(Serialize, Deserialize, PartialEq, Debug)]
    struct Plain {
        a: u32,
        b: Vec<u8>,
        c: Vec<i8>,
        d: f32,
    }

    #[derive(Serialize, Deserialize, PartialEq, Debug)]
    struct Fast {
        a: u32,
        #[serde(with = "crate::bytes::u8s")]
        b: Vec<u8>,
        #[serde(with = "crate::bytes::i8s")]
        c: Vec<i8>,
        d: f32,
    }

    /// The byte-string form is the element-by-element form on the wire, both ways: files
    /// written before read the same, and files written now are what was written before.
    #[test]
    fn byte_strings_match_sequences_on_the_wire() {
        let b: Vec<u8> = (0..=255).chain(0..300).map(|v| (v % 256) as u8).collect();
        let c: Vec<i8> = (-128..=127).collect();
        let plain = Plain {
            a: 7,
            b: b.clone(),
            c: c.clone(),
            d: 1.5,
        };
        let fast = Fast { a: 7, b, c, d: 1.5 };
        let wire = postcard::to_stdvec(&plain).unwrap();
        assert_eq!(postcard::to_stdvec(&fast).unwrap(), wire);
        assert_eq!(postcard::from_bytes::<Fast>(&wire).unwrap(), fast);
        let back: Plain = postcard::from_bytes(&postcard::to_stdvec(&fast).unwrap()).unwrap();
        assert_eq!(back, plain);
        // A truncated byte string is an error, not a short vector.
        assert!(postcard::from_bytes::<Fast>(&wire[..wire.len() - 10]).is_err());
        // The shared form is the same bytes on the wire.
        let shared = Shared {
            a: 7,
            b: std::sync::Arc::new(fast.b.clone()),
        };
        let wire = postcard::to_stdvec(&shared).unwrap();
        let plain_b: (u32, Vec<u8>) = postcard::from_bytes(&wire).unwrap();
        assert_eq!(plain_b, (7, fast.b.clone()));
        assert_eq!(postcard::from_bytes::<Shared>(&wire).unwrap(), shared);
    }

    #[derive(Serialize, Deserialize, PartialEq, Debug)]
    struct Shared {
        a: u32,
        #[serde(with = "crate::bytes::shared_u8s")]
        b: std::sync::Arc<Vec<u8>>,
    }
}
