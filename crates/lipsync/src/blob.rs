//! Versioned, checksummed binary files (model files, the aligner, feature-store entries) and
//! atomic writes, with the library's error type.
//!
//! Layout: magic `MSYNC\0`, format version (u16 LE), kind tag (16 bytes, NUL-padded), payload
//! length (u64 LE), CRC-32 of the payload (u32 LE), then the postcard-encoded payload. A file from
//! another version, of another kind, truncated or damaged gives a clear error, never garbage.

use crate::error::{Error, Result};
use serde::{de::DeserializeOwned, Serialize};
use std::path::Path;

pub use mouthsync_files::blob::{version_in, version_of, FORMAT_VERSION};

/// Writes `bytes` to the output `path`: `-` is stdout, a character device or FIFO is written in
/// place, a symlink is followed to its target, and a regular file is written to a temporary
/// sibling then renamed, so an interrupted run never leaves a half-written file under the final
/// name. Missing parent directories are created. (`mouthsync_files::OutputFile`.)
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    Ok(mouthsync_files::write_output(path, bytes)?)
}

/// Writes the output `path` as `write` produces it (the rule of [`write_atomic`]), for outputs
/// that grow with the input and are written as they are made.
pub fn write_streamed(
    path: &Path,
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> Result<()> {
    Ok(mouthsync_files::write_output_with(path, write)?)
}

/// Serialises `value` with a header naming its `kind`.
pub fn encode<T: Serialize>(kind: &str, value: &T) -> Result<Vec<u8>> {
    Ok(mouthsync_files::blob::encode(kind, value)?)
}

/// Parses bytes written by [`encode`], checking magic, version, kind, length and checksum.
pub fn decode<T: DeserializeOwned + Serialize>(
    kind: &str,
    bytes: &[u8],
    origin: &Path,
) -> Result<T> {
    Ok(mouthsync_files::blob::decode(kind, bytes, origin)?)
}

/// [`decode`] of a file of format `expected` (an older version a reader still accepts).
pub fn decode_version<T: DeserializeOwned + Serialize>(
    kind: &str,
    expected: u16,
    bytes: &[u8],
    origin: &Path,
) -> Result<T> {
    Ok(mouthsync_files::blob::decode_version(
        kind, expected, bytes, origin,
    )?)
}

/// Writes a value to a file atomically.
pub fn save<T: Serialize>(path: &Path, kind: &str, value: &T) -> Result<()> {
    write_atomic(path, &encode(kind, value)?)
}

/// Reads a value written by [`save`].
pub fn load<T: DeserializeOwned + Serialize>(path: &Path, kind: &str) -> Result<T> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    decode(kind, &bytes, path)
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
        // full model reader, `mouthsync::model`, still takes versions 4 to 7).
        let bytes = encode("model", &vec![1.0f32]).unwrap();
        assert_eq!(u16::from_le_bytes([bytes[6], bytes[7]]), 8);
        assert_eq!(version_in(&bytes), Some(8));
        for v in [1u16, 2, 3, 4, 5, 6, 7] {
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
