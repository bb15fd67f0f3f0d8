//! Versioned, checksummed binary files (feature-store entries and model files) and atomic writes.
//!
//! Layout: magic `MSYNC\0`, format version (u16 LE), kind tag (16 bytes, NUL-padded), payload
//! length (u64 LE), CRC-32 of the payload (u32 LE), then the postcard-encoded payload. A file from
//! another version, of another kind, truncated or damaged gives a clear error, never garbage.

use crate::error::{Error, Result};
use serde::{de::DeserializeOwned, Serialize};
use std::io::Write;
use std::path::Path;

const MAGIC: &[u8; 6] = b"MSYNC\0";
/// Bumped whenever any serialised structure changes shape (feature-store entries).
pub const FORMAT_VERSION: u16 = 1;
/// Kinds whose payload changed shape after [`FORMAT_VERSION`] 1, with their own version, so a
/// model-format change does not invalidate prepared feature stores. `model` 2: the AVAM's
/// visual stream became part of its structure (the CLG stream of issue 3); `model` 3: that
/// stream may carry a network as its shared mean; `model` 4: the speaker normalisation of the
/// audio front end (CMVN, VTLN) is part of the model; `model` 5: the trajectory statistics of
/// the liveliness post-filter.
const KIND_VERSIONS: &[(&str, u16)] = &[("model", 5)];

/// The format version files of `kind` are written and read with.
pub fn version_of(kind: &str) -> u16 {
    KIND_VERSIONS
        .iter()
        .find(|(k, _)| *k == kind)
        .map_or(FORMAT_VERSION, |&(_, v)| v)
}
const HEADER: usize = 6 + 2 + 16 + 8 + 4;

/// Writes `bytes` to `path` atomically: a temporary file beside it, then a rename, so an
/// interrupted run never leaves a half-written file under the final name.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty());
    if let Some(dir) = dir {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let name = path
        .file_name()
        .ok_or_else(|| Error::Invalid(format!("{}: not a file path", path.display())))?;
    let tmp = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let res = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = res {
        let _ = std::fs::remove_file(&tmp);
        return Err(Error::io(path, e));
    }
    Ok(())
}

/// Serialises `value` with a header naming its `kind`.
pub fn encode<T: Serialize>(kind: &str, value: &T) -> Result<Vec<u8>> {
    let payload = postcard::to_stdvec(value)
        .map_err(|e| Error::Invalid(format!("cannot serialise {kind}: {e}")))?;
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&version_of(kind).to_le_bytes());
    out.extend_from_slice(&kind_tag(kind));
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// The format version in a file's header, if it has one.
pub fn version_in(bytes: &[u8]) -> Option<u16> {
    (bytes.len() >= HEADER && &bytes[..6] == MAGIC)
        .then(|| u16::from_le_bytes([bytes[6], bytes[7]]))
}

/// Parses bytes written by [`encode`], checking magic, version, kind, length and checksum.
pub fn decode<T: DeserializeOwned>(kind: &str, bytes: &[u8], origin: &Path) -> Result<T> {
    decode_version(kind, version_of(kind), bytes, origin)
}

/// [`decode`] of a file of format `expected` (an older version a reader still accepts).
pub fn decode_version<T: DeserializeOwned>(
    kind: &str,
    expected: u16,
    bytes: &[u8],
    origin: &Path,
) -> Result<T> {
    let bad = |msg: String| Error::bad_file(origin, msg);
    if bytes.len() < HEADER || &bytes[..6] != MAGIC {
        return Err(bad("not a mouthsync file (bad magic or too short)".into()));
    }
    // The kind first: a file of another kind is reported as such whatever its version.
    let tag = &bytes[8..24];
    if tag != kind_tag(kind) {
        let found = String::from_utf8_lossy(tag)
            .trim_end_matches('\0')
            .to_string();
        return Err(bad(format!("is a `{found}` file, expected `{kind}`")));
    }
    let version = u16::from_le_bytes([bytes[6], bytes[7]]);
    if version != expected {
        return Err(bad(format!(
            "written by format version {version}, this mouthsync reads version {expected} for \
             `{kind}` files: re-create it with this version"
        )));
    }
    let len = u64::from_le_bytes(bytes[24..32].try_into().expect("8 bytes")) as usize;
    let crc = u32::from_le_bytes(bytes[32..36].try_into().expect("4 bytes"));
    let payload = &bytes[HEADER..];
    if payload.len() != len {
        return Err(bad(format!(
            "truncated or padded: payload is {} bytes, header says {len}",
            payload.len()
        )));
    }
    if crc32fast::hash(payload) != crc {
        return Err(bad("checksum mismatch: the file is damaged".into()));
    }
    postcard::from_bytes(payload).map_err(|e| bad(format!("cannot decode {kind}: {e}")))
}

/// Writes a value to a file atomically.
pub fn save<T: Serialize>(path: &Path, kind: &str, value: &T) -> Result<()> {
    write_atomic(path, &encode(kind, value)?)
}

/// Reads a value written by [`save`].
pub fn load<T: DeserializeOwned>(path: &Path, kind: &str) -> Result<T> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    decode(kind, &bytes, path)
}

fn kind_tag(kind: &str) -> [u8; 16] {
    let mut t = [0u8; 16];
    for (d, s) in t.iter_mut().zip(kind.bytes()) {
        *d = s;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_detects_damage() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.bin");
        let v: Vec<f32> = (0..100).map(|i| i as f32 * 0.5).collect();
        save(&p, "test", &v).unwrap();
        let back: Vec<f32> = load(&p, "test").unwrap();
        assert_eq!(back, v);
        // wrong kind
        let e = load::<Vec<f32>>(&p, "model").unwrap_err().to_string();
        assert!(e.contains("expected `model`"), "{e}");
        // damaged byte
        let mut bytes = std::fs::read(&p).unwrap();
        let n = bytes.len();
        bytes[n - 3] ^= 0xff;
        let e = decode::<Vec<f32>>("test", &bytes, &p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("checksum"), "{e}");
        // truncated
        let e = decode::<Vec<f32>>("test", &bytes[..n - 10], &p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("truncated"), "{e}");
        // other version
        let mut bytes = std::fs::read(&p).unwrap();
        bytes[6] = 99;
        let e = decode::<Vec<f32>>("test", &bytes, &p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("version 99"), "{e}");
        // Model files of the previous format versions are refused with a clear message (the
        // model reader itself still takes version 4: `model::tests`).
        let bytes = encode("model", &vec![1.0f32]).unwrap();
        assert_eq!(u16::from_le_bytes([bytes[6], bytes[7]]), 5);
        assert_eq!(version_in(&bytes), Some(5));
        for v in [1u16, 2, 3, 4] {
            let mut old = bytes.clone();
            old[6..8].copy_from_slice(&v.to_le_bytes());
            let e = decode::<Vec<f32>>("model", &old, &p)
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("version {v}")) && e.contains("re-create"),
                "{e}"
            );
        }
        assert_eq!(decode::<Vec<f32>>("model", &bytes, &p).unwrap(), vec![1.0]);
        // no temp files left behind
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
