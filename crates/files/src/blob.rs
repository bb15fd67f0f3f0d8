//! Versioned, checksummed binary files (feature-store entries, models, aligners, faces).
//!
//! Layout: magic `MSYNC\0`, format version (u16 LE), kind tag (16 bytes, NUL-padded), payload
//! length (u64 LE), CRC-32 of the payload (u32 LE), then the postcard-encoded payload. A file from
//! another version, of another kind, truncated or damaged gives a clear error, never garbage.

use crate::error::FilesError;
use serde::{de::DeserializeOwned, Serialize};
use std::path::Path;

const MAGIC: &[u8; 6] = b"MSYNC\0";
/// Bumped whenever any serialised structure changes shape (feature-store entries).
pub const FORMAT_VERSION: u16 = 1;
/// Kinds whose payload changed shape after [`FORMAT_VERSION`] 1, with their own version, so a
/// model-format change does not invalidate prepared feature stores. `model` 2: the AVAM's
/// visual stream became part of its structure (the conditional linear Gaussian stream); `model` 3: that
/// stream may carry a network as its shared mean; `model` 4: the speaker normalisation of the
/// audio front end (CMVN, VTLN) is part of the model; `model` 5: the trajectory statistics of
/// the liveliness post-filter and the candidates' fine detail; `model` 6: the mouth-opening
/// read-out fitted on the candidates; `model` 7: the candidates' eigenlip coefficients;
/// `model` 8: the analysis part first, the face's after it (`mouthsync_lipsync::model`).
/// `face` 2: the base face is a video texture (several snippets and the jumps between them);
/// `face` 3: the surround layer (how the face around the mouth moves with it).
const KIND_VERSIONS: &[(&str, u16)] = &[("model", 8), ("face", 3)];

/// The format version files of `kind` are written and read with.
#[must_use]
pub fn version_of(kind: &str) -> u16 {
    KIND_VERSIONS
        .iter()
        .find(|(k, _)| *k == kind)
        .map_or(FORMAT_VERSION, |&(_, v)| v)
}

/// Bytes before the payload.
pub const HEADER: usize = 6 + 2 + 16 + 8 + 4;

/// Whether `bytes` start like a file written by [`encode`].
#[must_use]
pub fn has_magic(bytes: &[u8]) -> bool {
    bytes.len() >= MAGIC.len() && &bytes[..MAGIC.len()] == MAGIC
}

/// Serialises `value` with a header naming its `kind`.
///
/// # Errors
/// [`FilesError::BadFile`] if the value cannot be serialised.
pub fn encode<T: Serialize>(kind: &str, value: &T) -> Result<Vec<u8>, FilesError> {
    let payload = postcard::to_stdvec(value).map_err(|e| FilesError::BadFile {
        path: kind.into(),
        msg: format!("cannot serialise: {e}"),
    })?;
    Ok(frame(kind, &payload))
}

/// The header for `payload` of `kind`, followed by the payload.
#[must_use]
pub fn frame(kind: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&version_of(kind).to_le_bytes());
    out.extend_from_slice(&kind_tag(kind));
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(payload).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

/// The format version in a file's header, if it has one.
#[must_use]
pub fn version_in(bytes: &[u8]) -> Option<u16> {
    (bytes.len() >= HEADER && has_magic(bytes)).then(|| u16::from_le_bytes([bytes[6], bytes[7]]))
}

/// Checks the header of bytes written by [`encode`] and returns the payload.
///
/// # Errors
/// [`FilesError::BadFile`] naming `origin` for bad magic, another kind or version, a length
/// that disagrees with the header, or a checksum mismatch.
pub fn payload<'a>(kind: &str, bytes: &'a [u8], origin: &Path) -> Result<&'a [u8], FilesError> {
    payload_of_version(kind, version_of(kind), bytes, origin)
}

/// [`payload`] of a file of format `expected` (an older version a reader still accepts).
///
/// # Errors
/// As [`payload`].
pub fn payload_of_version<'a>(
    kind: &str,
    expected: u16,
    bytes: &'a [u8],
    origin: &Path,
) -> Result<&'a [u8], FilesError> {
    let bad = |msg: String| FilesError::BadFile {
        path: origin.to_path_buf(),
        msg,
    };
    if bytes.len() < HEADER || !has_magic(bytes) {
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
    let mut len8 = [0u8; 8];
    len8.copy_from_slice(&bytes[24..32]);
    let len = u64::from_le_bytes(len8);
    let mut crc4 = [0u8; 4];
    crc4.copy_from_slice(&bytes[32..36]);
    let crc = u32::from_le_bytes(crc4);
    let payload = &bytes[HEADER..];
    if payload.len() as u64 != len {
        return Err(bad(format!(
            "truncated or padded: payload is {} bytes, header says {len}",
            payload.len()
        )));
    }
    if crc32fast::hash(payload) != crc {
        return Err(bad("checksum mismatch: the file is damaged".into()));
    }
    Ok(payload)
}

/// Parses bytes written by [`encode`], checking magic, version, kind, length and checksum.
///
/// # Errors
/// As [`payload`], and [`FilesError::BadFile`] if the payload does not decode.
pub fn decode<T: DeserializeOwned + Serialize>(
    kind: &str,
    bytes: &[u8],
    origin: &Path,
) -> Result<T, FilesError> {
    decode_version(kind, version_of(kind), bytes, origin)
}

/// [`decode`] of a file of format `expected` (an older version a reader still accepts).
///
/// # Errors
/// As [`decode`].
pub fn decode_version<T: DeserializeOwned + Serialize>(
    kind: &str,
    expected: u16,
    bytes: &[u8],
    origin: &Path,
) -> Result<T, FilesError> {
    let p = payload_of_version(kind, expected, bytes, origin)?;
    let value: T = postcard::from_bytes(p).map_err(|e| FilesError::BadFile {
        path: origin.to_path_buf(),
        msg: format!("cannot decode {kind}: {e}"),
    })?;
    // The checksum guards against damage, not against numbers no model can hold.
    crate::finite::check(&value, crate::finite::Allowed::NegInfinity).map_err(|e| {
        FilesError::BadFile {
            path: origin.to_path_buf(),
            msg: format!("{kind} holds a value no {kind} can have ({e}): the file is damaged"),
        }
    })?;
    Ok(value)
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

    #[derive(serde::Serialize, serde::Deserialize, Debug, PartialEq)]
    struct Model {
        name: String,
        weights: Vec<f32>,
        log_prior: Option<f64>,
    }

    #[test]
    fn a_file_whose_checksum_holds_but_whose_numbers_do_not_is_refused() {
        let origin = Path::new("m.model");
        let good = Model {
            name: "m".into(),
            weights: vec![0.5, -1.0],
            log_prior: Some(f64::NEG_INFINITY),
        };
        let bytes = encode("model", &good).unwrap();
        assert_eq!(decode::<Model>("model", &bytes, origin).unwrap(), good);
        for bad in [f32::NAN, f32::INFINITY] {
            let m = Model {
                weights: vec![0.5, bad],
                ..good.clone_shallow()
            };
            // encode computes a true checksum: only the value check can refuse it.
            let bytes = encode("model", &m).unwrap();
            let e = decode::<Model>("model", &bytes, origin)
                .unwrap_err()
                .to_string();
            assert!(e.contains("m.model") && e.contains("number 1"), "{e}");
        }
    }

    impl Model {
        fn clone_shallow(&self) -> Model {
            Model {
                name: self.name.clone(),
                weights: self.weights.clone(),
                log_prior: self.log_prior,
            }
        }
    }
}
