//! NIST SPHERE (`NIST_1A`) audio: TIMIT's own format, which HTK and sox read.
//!
//! A SPHERE file is an ASCII header — `NIST_1A`, the header's size in bytes (usually 1024) on
//! the second line, then `name -type value` fields up to `end_head` — followed by the samples.
//! The fields read here: `sample_count` (frames), `sample_rate`, `channel_count`,
//! `sample_n_bytes`, `sample_byte_format` (`01` little-endian, `10` big-endian, `1` for one
//! byte, `0123`/`3210` for four) and `sample_coding` (`pcm`, the default; `ulaw`, `alaw` and
//! the `shorten`/`wavpack` compressions are refused by name, not decoded into noise).
//!
//! The file is recognised by its magic, whatever its name (TIMIT's SPHERE files are named
//! `.wav`). Samples are interleaved integers, read at full scale 1 as the other decoders do
//! (`s / 2^(bits-1)`); a file whose data stops before the declared `sample_count` is
//! [`AudioError::Corrupt`], as a truncated WAV is.

use crate::error::AudioError;
use std::path::{Path, PathBuf};

/// The first bytes of every SPHERE file.
pub const MAGIC: &[u8; 8] = b"NIST_1A\n";
/// The largest header accepted (bytes): real ones are 1024, rarely a few times that.
pub const MAX_HEADER: usize = 1 << 16;
/// The most interleaved channels accepted.
pub const MAX_CHANNELS: u16 = 64;

/// Whether `head` starts like a SPHERE file.
pub fn is_sphere(head: &[u8]) -> bool {
    head.starts_with(&MAGIC[..7]) && matches!(head.get(7), None | Some(b'\n' | b'\r'))
}

/// Byte order of multi-byte samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ByteOrder {
    /// Least significant byte first (`01`).
    Little,
    /// Most significant byte first (`10`).
    Big,
}

/// What a SPHERE header says of the samples after it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SphereHeader {
    /// Bytes of the header (the samples start here).
    pub header_size: usize,
    /// Frames (samples per channel) declared; `None` when the header does not say.
    pub sample_count: Option<u64>,
    /// Samples per second.
    pub sample_rate: u32,
    /// Interleaved channels.
    pub channels: u16,
    /// Bytes per sample (1 to 4).
    pub sample_bytes: usize,
    /// Byte order of the samples.
    pub byte_order: ByteOrder,
}

impl SphereHeader {
    /// Bytes per frame (one sample of every channel).
    pub fn frame_bytes(&self) -> usize {
        self.sample_bytes * usize::from(self.channels)
    }

    /// Bytes of sample data the header declares (`None` when it gives no count).
    pub fn data_len(&self) -> Option<u64> {
        self.sample_count
            .map(|n| n.saturating_mul(self.frame_bytes() as u64))
    }

    /// One sample at full scale 1.
    pub fn sample(&self, b: &[u8]) -> f32 {
        let n = self.sample_bytes;
        let mut v: i64 = 0;
        for i in 0..n {
            let byte = match self.byte_order {
                ByteOrder::Big => b[i],
                ByteOrder::Little => b[n - 1 - i],
            };
            v = (v << 8) | i64::from(byte);
        }
        // Sign-extend from n bytes.
        let bits = 8 * n as u32;
        let v = (v << (64 - bits)) >> (64 - bits);
        (v as f64 / (1u64 << (bits - 1)) as f64) as f32
    }

    /// Appends the mono mix (mean of the channels) of the whole frames in `bytes` to `out`;
    /// returns the bytes used.
    pub fn mix_to_mono(&self, bytes: &[u8], out: &mut Vec<f32>) -> usize {
        let fb = self.frame_bytes();
        let whole = bytes.len() / fb * fb;
        let sb = self.sample_bytes;
        if self.channels == 1 {
            out.extend(bytes[..whole].chunks_exact(sb).map(|s| self.sample(s)));
        } else {
            let scale = 1.0 / f64::from(self.channels);
            out.extend(bytes[..whole].chunks_exact(fb).map(|frame| {
                let sum: f64 = frame
                    .chunks_exact(sb)
                    .map(|s| f64::from(self.sample(s)))
                    .sum();
                (sum * scale) as f32
            }));
        }
        whole
    }
}

fn unsupported(path: &Path, reason: String) -> AudioError {
    AudioError::Unsupported {
        path: path.to_path_buf(),
        reason,
    }
}

fn corrupt(path: &Path, reason: String) -> AudioError {
    AudioError::Corrupt {
        path: path.to_path_buf(),
        reason,
    }
}

/// The header size a SPHERE file's first bytes declare (its second line), checked.
///
/// # Errors
/// [`AudioError::Corrupt`] when the first bytes are not `NIST_1A` and a size.
pub fn header_size(head: &[u8], path: &Path) -> Result<usize, AudioError> {
    let text = head.get(8..head.len().min(16)).unwrap_or_default();
    let line = text.split(|&b| b == b'\n').next().unwrap_or_default();
    let size = std::str::from_utf8(line)
        .ok()
        .and_then(|s| s.trim().parse::<usize>().ok());
    match size {
        Some(n) if (16..=MAX_HEADER).contains(&n) => Ok(n),
        Some(n) => Err(corrupt(
            path,
            format!("NIST SPHERE header declares {n} bytes (16 to {MAX_HEADER} expected)"),
        )),
        None if head.len() < 16 => Err(corrupt(
            path,
            "NIST SPHERE file ends inside its header".into(),
        )),
        None => Err(corrupt(
            path,
            "NIST SPHERE header has no size on its second line".into(),
        )),
    }
}

/// Parses a whole SPHERE header (`bytes` at least [`header_size`] long).
///
/// # Errors
/// [`AudioError::Corrupt`] for a malformed header, [`AudioError::Unsupported`] for a sample
/// coding other than linear PCM (u-law, a-law, shorten, wavpack …) or a layout not handled,
/// [`AudioError::UnsupportedSampleRate`].
pub fn parse_header(bytes: &[u8], path: &Path) -> Result<SphereHeader, AudioError> {
    let size = header_size(bytes, path)?;
    if bytes.len() < size {
        return Err(corrupt(
            path,
            format!(
                "NIST SPHERE file ends inside its {size}-byte header (after {} bytes)",
                bytes.len()
            ),
        ));
    }
    let text = String::from_utf8_lossy(&bytes[..size]);
    let mut ints: Vec<(String, i64)> = Vec::new();
    let mut strs: Vec<(String, String)> = Vec::new();
    let mut ended = false;
    for line in text.lines().skip(2) {
        let line = line.trim_end_matches('\r');
        if line.trim() == "end_head" {
            ended = true;
            break;
        }
        let mut parts = line.splitn(3, ' ');
        let (Some(name), Some(kind)) = (parts.next(), parts.next()) else {
            continue;
        };
        let value = parts.next().unwrap_or("");
        if kind == "-i" {
            let v = value.trim().parse::<i64>().map_err(|_| {
                corrupt(
                    path,
                    format!("NIST SPHERE field {name} is not an integer: {value:?}"),
                )
            })?;
            ints.push((name.to_string(), v));
        } else if let Some(n) = kind.strip_prefix("-s") {
            // A string of the given length (it may hold spaces).
            let n = n.parse::<usize>().unwrap_or(value.len());
            let v: String = value.chars().take(n).collect();
            strs.push((name.to_string(), v));
        }
    }
    if !ended {
        return Err(corrupt(
            path,
            format!("NIST SPHERE header has no end_head within its {size} bytes"),
        ));
    }
    let int = |k: &str| ints.iter().find(|(n, _)| n == k).map(|(_, v)| *v);
    let string = |k: &str| strs.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str());

    let coding = string("sample_coding").unwrap_or("pcm").trim();
    let lower = coding.to_ascii_lowercase();
    if lower != "pcm" && lower != "linear" {
        let what = if lower.contains("shorten") {
            "shorten-compressed"
        } else if lower.contains("wavpack") {
            "wavpack-compressed"
        } else if lower.contains("ulaw") || lower.contains("mu-law") {
            "u-law"
        } else if lower.contains("alaw") {
            "a-law"
        } else {
            "an unknown coding"
        };
        return Err(unsupported(
            path,
            format!(
                "NIST SPHERE sample_coding {coding:?} ({what}) is not supported: only linear \
                 PCM is read (decompress it first, e.g. `sph2pipe -f wav IN OUT.wav`)"
            ),
        ));
    }
    let channels = int("channel_count").unwrap_or(1);
    if !(1..=i64::from(MAX_CHANNELS)).contains(&channels) {
        return Err(unsupported(
            path,
            format!("NIST SPHERE header declares {channels} channels (1 to {MAX_CHANNELS} read)"),
        ));
    }
    let sample_bytes = int("sample_n_bytes").unwrap_or(2);
    if !(1..=4).contains(&sample_bytes) {
        return Err(unsupported(
            path,
            format!("NIST SPHERE sample_n_bytes {sample_bytes} (1 to 4 read)"),
        ));
    }
    let sample_bytes = sample_bytes as usize;
    let order = string("sample_byte_format").map(str::trim);
    let byte_order = match (order, sample_bytes) {
        (_, 1) => ByteOrder::Little,
        (Some("01"), 2) | (Some("0123"), 4) | (Some("012"), 3) => ByteOrder::Little,
        (Some("10"), 2) | (Some("3210"), 4) | (Some("210"), 3) => ByteOrder::Big,
        // HTK and sox assume the machine's order when the field is missing: little-endian.
        (None, _) => ByteOrder::Little,
        (Some(o), _) => {
            return Err(unsupported(
                path,
                format!(
                    "NIST SPHERE sample_byte_format {o:?} for {sample_bytes}-byte samples \
                     (shortpack or a mixed order) is not supported"
                ),
            ))
        }
    };
    let rate = int("sample_rate")
        .ok_or_else(|| unsupported(path, "NIST SPHERE header gives no sample_rate".into()))?;
    let sample_rate = u32::try_from(rate).unwrap_or(0);
    crate::decode::check_sample_rate(sample_rate).map_err(|e| e.with_path(path))?;
    let sample_count = match int("sample_count") {
        None => None,
        Some(n) if n >= 0 => Some(n as u64),
        Some(n) => {
            return Err(corrupt(
                path,
                format!("NIST SPHERE sample_count {n} is negative"),
            ))
        }
    };
    Ok(SphereHeader {
        header_size: size,
        sample_count,
        sample_rate,
        channels: channels as u16,
        sample_bytes,
        byte_order,
    })
}

/// Decodes a whole SPHERE file in memory to mono samples, at its own rate.
///
/// # Errors
/// As [`parse_header`]; [`AudioError::Corrupt`] when the data ends before the declared
/// `sample_count`; [`AudioError::ZeroLength`] for no samples.
pub fn decode(bytes: &[u8], path: &Path) -> Result<(SphereHeader, Vec<f32>), AudioError> {
    let h = parse_header(bytes, path)?;
    let data = &bytes[h.header_size..];
    let want = match h.data_len() {
        Some(n) if (data.len() as u64) < n => {
            let got = data.len() / h.frame_bytes();
            return Err(corrupt(
                path,
                format!(
                    "decoded {got} of {} declared frames (truncated)",
                    h.sample_count.unwrap_or(0)
                ),
            ));
        }
        Some(n) => n as usize,
        None => data.len(),
    };
    let mut out = Vec::with_capacity(want / h.frame_bytes());
    h.mix_to_mono(&data[..want], &mut out);
    if out.is_empty() {
        return Err(AudioError::ZeroLength {
            path: Some(PathBuf::from(path)),
        });
    }
    Ok((h, out))
}

/// A SPHERE file's bytes of 16-bit PCM (`samples` interleaved, full scale 1), for tests and
/// tools.
pub fn sphere16(samples: &[i16], rate: u32, channels: u16, order: ByteOrder) -> Vec<u8> {
    let frames = samples.len() / usize::from(channels.max(1));
    let fields = format!(
        "NIST_1A\n   1024\nchannel_count -i {channels}\nsample_count -i {frames}\n\
         sample_rate -i {rate}\nsample_n_bytes -i 2\nsample_byte_format -s2 {}\n\
         sample_coding -s3 pcm\nsample_sig_bits -i 16\nend_head\n",
        if order == ByteOrder::Little {
            "01"
        } else {
            "10"
        }
    );
    let mut b = fields.into_bytes();
    b.resize(1024, b' ');
    for &s in samples {
        b.extend(match order {
            ByteOrder::Little => s.to_le_bytes(),
            ByteOrder::Big => s.to_be_bytes(),
        });
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    const KNOWN: [i16; 6] = [0, 1, -1, 16_384, -32_768, 32_767];

    #[test]
    fn both_byte_orders_give_the_known_samples() {
        for order in [ByteOrder::Little, ByteOrder::Big] {
            let bytes = sphere16(&KNOWN, 16_000, 1, order);
            let (h, s) = decode(&bytes, Path::new("t.sph")).unwrap();
            assert_eq!(h.byte_order, order);
            assert_eq!(
                (h.sample_rate, h.channels, h.sample_count),
                (16_000, 1, Some(6))
            );
            let want: Vec<f32> = KNOWN.iter().map(|&x| f32::from(x) / 32_768.0).collect();
            assert_eq!(s, want, "{order:?}");
        }
        // Stereo is mixed to mono.
        let bytes = sphere16(&[100, 300, -2, -4], 8_000, 2, ByteOrder::Big);
        let (_, s) = decode(&bytes, Path::new("t.sph")).unwrap();
        assert_eq!(s, vec![200.0 / 32_768.0, -3.0 / 32_768.0]);
    }

    #[test]
    fn compressed_codings_truncation_and_bad_headers_are_refused() {
        let p = Path::new("t.sph");
        let good = sphere16(&KNOWN, 16_000, 1, ByteOrder::Little);
        let with = |from: &str, to: &str| {
            let text = String::from_utf8_lossy(&good[..1024]).replacen(from, to, 1);
            let mut b = text.into_bytes();
            b.truncate(1024);
            b.resize(1024, b' ');
            b.extend_from_slice(&good[1024..]);
            b
        };
        for coding in [
            "sample_coding -s26 pcm,embedded-shorten-v2.00",
            "sample_coding -s4 ulaw",
            "sample_coding -s4 alaw",
            "sample_coding -s5 weird",
        ] {
            let b = with("sample_coding -s3 pcm", coding);
            let e = decode(&b, p).unwrap_err();
            assert!(
                matches!(e, AudioError::Unsupported { .. }) && e.to_string().contains("coding"),
                "{e}"
            );
        }
        // Data cut short of the declared count.
        let e = decode(&good[..good.len() - 3], p).unwrap_err();
        assert!(
            matches!(e, AudioError::Corrupt { .. }) && e.to_string().contains("4 of 6"),
            "{e}"
        );
        // A header cut short, no end_head, 65535 channels, no rate.
        let e = decode(&good[..500], p).unwrap_err();
        assert!(e.to_string().contains("inside its 1024-byte header"), "{e}");
        let e = decode(&with("end_head", "end_hex"), p).unwrap_err();
        assert!(e.to_string().contains("end_head"), "{e}");
        let e = decode(&with("channel_count -i 1", "channel_count -i 65535"), p).unwrap_err();
        assert!(e.to_string().contains("65535 channels"), "{e}");
        let e = decode(&with("sample_rate -i 16000", "sample_rote -i 16000"), p).unwrap_err();
        assert!(e.to_string().contains("sample_rate"), "{e}");
        let e = decode(&with("sample_rate -i 16000", "sample_rate -i 10"), p).unwrap_err();
        assert!(matches!(e, AudioError::UnsupportedSampleRate { .. }), "{e}");
        assert!(is_sphere(b"NIST_1A\n   1024\n") && !is_sphere(b"RIFF1234WAVE"));
    }
}
