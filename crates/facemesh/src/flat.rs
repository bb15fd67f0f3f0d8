//! A minimal, bounds-checked FlatBuffers reader: just what reading a TFLite model needs
//! (tables, scalars, vectors of scalars and tables, strings, bytes).
//!
//! Written here rather than taken from the `flatbuffers` crate with TFLite's generated schema
//! (~15 k lines) because a model needs six tables and a handful of fields; every offset is
//! checked, so a truncated or hostile file is an error, never a panic.

use crate::error::{FaceMeshError, Result};

fn bad(what: &str) -> FaceMeshError {
    FaceMeshError::BadModel(what.to_string())
}

fn bytes<const N: usize>(buf: &[u8], pos: usize) -> Result<[u8; N]> {
    buf.get(pos..pos.checked_add(N).ok_or_else(|| bad("offset overflow"))?)
        .and_then(|s| s.try_into().ok())
        .ok_or_else(|| bad("offset past the end of the file"))
}

fn u32_at(buf: &[u8], pos: usize) -> Result<u32> {
    Ok(u32::from_le_bytes(bytes(buf, pos)?))
}

fn u16_at(buf: &[u8], pos: usize) -> Result<u16> {
    Ok(u16::from_le_bytes(bytes(buf, pos)?))
}

/// A table: a position in the buffer whose first word points (backwards) at its vtable.
#[derive(Clone, Copy)]
pub(crate) struct Table<'a> {
    buf: &'a [u8],
    pos: usize,
}

/// A vector: its elements start at `start`, `len` of them.
#[derive(Clone, Copy)]
pub(crate) struct Vector<'a> {
    buf: &'a [u8],
    start: usize,
    len: usize,
}

impl<'a> Table<'a> {
    /// The root table of a buffer (its first word is the root's offset).
    pub(crate) fn root(buf: &'a [u8]) -> Result<Self> {
        let off = u32_at(buf, 0)? as usize;
        let t = Table { buf, pos: off };
        t.vtable()?;
        Ok(t)
    }

    fn vtable(&self) -> Result<(usize, usize)> {
        let soff = i32::from_le_bytes(bytes(self.buf, self.pos)?);
        let vt = (self.pos as i64 - i64::from(soff))
            .try_into()
            .map_err(|_| bad("vtable before the start of the file"))?;
        let len = usize::from(u16_at(self.buf, vt)?);
        Ok((vt, len))
    }

    /// Absolute position of field `id`, `None` when absent (default value).
    fn field(&self, id: usize) -> Result<Option<usize>> {
        let (vt, len) = self.vtable()?;
        let slot = 4 + 2 * id;
        if slot + 2 > len {
            return Ok(None);
        }
        let off = usize::from(u16_at(self.buf, vt + slot)?);
        Ok((off != 0).then_some(self.pos + off))
    }

    pub(crate) fn u8(&self, id: usize, default: u8) -> Result<u8> {
        match self.field(id)? {
            Some(p) => Ok(bytes::<1>(self.buf, p)?[0]),
            None => Ok(default),
        }
    }

    pub(crate) fn i32(&self, id: usize, default: i32) -> Result<i32> {
        match self.field(id)? {
            Some(p) => Ok(i32::from_le_bytes(bytes(self.buf, p)?)),
            None => Ok(default),
        }
    }

    pub(crate) fn u32(&self, id: usize, default: u32) -> Result<u32> {
        match self.field(id)? {
            Some(p) => u32_at(self.buf, p),
            None => Ok(default),
        }
    }

    fn indirect(&self, id: usize) -> Result<Option<usize>> {
        match self.field(id)? {
            Some(p) => Ok(Some(p + u32_at(self.buf, p)? as usize)),
            None => Ok(None),
        }
    }

    /// A sub-table field.
    pub(crate) fn table(&self, id: usize) -> Result<Option<Table<'a>>> {
        let Some(pos) = self.indirect(id)? else {
            return Ok(None);
        };
        let t = Table { buf: self.buf, pos };
        t.vtable()?;
        Ok(Some(t))
    }

    /// A vector field; an absent vector is empty.
    pub(crate) fn vector(&self, id: usize, elem_size: usize) -> Result<Vector<'a>> {
        let Some(p) = self.indirect(id)? else {
            return Ok(Vector {
                buf: self.buf,
                start: 0,
                len: 0,
            });
        };
        let len = u32_at(self.buf, p)? as usize;
        let start = p + 4;
        let end = len
            .checked_mul(elem_size)
            .and_then(|n| n.checked_add(start))
            .ok_or_else(|| bad("vector length overflow"))?;
        if end > self.buf.len() {
            return Err(bad("vector past the end of the file"));
        }
        Ok(Vector {
            buf: self.buf,
            start,
            len,
        })
    }

    /// A vector of `i32`.
    pub(crate) fn i32s(&self, id: usize) -> Result<Vec<i32>> {
        let v = self.vector(id, 4)?;
        (0..v.len)
            .map(|i| Ok(i32::from_le_bytes(bytes(v.buf, v.start + 4 * i)?)))
            .collect()
    }

    /// A vector of bytes (also strings).
    pub(crate) fn bytes(&self, id: usize) -> Result<&'a [u8]> {
        let v = self.vector(id, 1)?;
        Ok(&v.buf[v.start..v.start + v.len])
    }

    /// A vector of tables.
    pub(crate) fn tables(&self, id: usize) -> Result<Vec<Table<'a>>> {
        let v = self.vector(id, 4)?;
        (0..v.len)
            .map(|i| {
                let e = v.start + 4 * i;
                let t = Table {
                    buf: v.buf,
                    pos: e + u32_at(v.buf, e)? as usize,
                };
                t.vtable()?;
                Ok(t)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn truncated_and_garbage_buffers_are_errors() {
        assert!(Table::root(&[]).is_err());
        assert!(Table::root(&[0xff, 0xff, 0xff, 0x7f]).is_err());
        // A root offset pointing at a word whose vtable offset leads before the file.
        assert!(Table::root(&[4, 0, 0, 0, 100, 0, 0, 0]).is_err());
    }

    #[test]
    fn reads_a_hand_built_table() {
        // vtable at 4: [vt len 8, table len 8, field0 at +4]; table at 12: soffset 8 → 4,
        // field0 = 0x2a.
        let buf = [
            12, 0, 0, 0, // root offset
            8, 0, 8, 0, 4, 0, 0, 0, // vtable (8 bytes) + padding to 12
            8, 0, 0, 0, // soffset: 12 - 8 = 4
            42, 0, 0, 0, // field 0
        ];
        let t = Table::root(&buf).unwrap();
        assert_eq!(t.i32(0, 7).unwrap(), 42);
        // Field 1 is past the vtable: its default.
        assert_eq!(t.i32(1, 7).unwrap(), 7);
        assert!(t.i32s(1).unwrap().is_empty());
    }
}
