//! Audio arriving on a pipe (live input): raw interleaved PCM, a WAV stream or a NIST SPHERE
//! stream (linear PCM), told apart by the first bytes, and compressed or container formats recognised and refused (they cannot be
//! decoded packet by packet as they arrive here, and read as PCM they would be noise).

use std::io::Read;
use std::path::PathBuf;

use crate::decode::check_sample_rate;
use crate::error::AudioError;
use crate::sphere;

/// The most interleaved channels a live input may have (a header declaring more is damaged,
/// or not audio).
pub const MAX_CHANNELS: u16 = sphere::MAX_CHANNELS;

/// How one sample is stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleFormat {
    /// 8-bit unsigned integer (WAV's 8-bit PCM).
    U8,
    /// 16-bit signed little-endian integer.
    I16,
    /// 16-bit signed big-endian integer (NIST SPHERE's `10` byte order).
    I16Be,
    /// 24-bit signed little-endian integer, packed in 3 bytes.
    I24,
    /// 32-bit signed little-endian integer.
    I32,
    /// 32-bit IEEE float, full scale ±1.
    F32,
    /// 64-bit IEEE float, full scale ±1.
    F64,
}

impl SampleFormat {
    /// Bytes per sample.
    pub fn bytes(self) -> usize {
        match self {
            SampleFormat::U8 => 1,
            SampleFormat::I16 | SampleFormat::I16Be => 2,
            SampleFormat::I24 => 3,
            SampleFormat::I32 | SampleFormat::F32 => 4,
            SampleFormat::F64 => 8,
        }
    }

    /// One sample, full scale 1 (integers divided by `2^(bits-1)`, as the file decoder does).
    fn read(self, b: &[u8]) -> f32 {
        match self {
            SampleFormat::U8 => (f32::from(b[0]) - 128.0) / 128.0,
            SampleFormat::I16 => f32::from(i16::from_le_bytes([b[0], b[1]])) / 32_768.0,
            SampleFormat::I16Be => f32::from(i16::from_be_bytes([b[0], b[1]])) / 32_768.0,
            SampleFormat::I24 => {
                (i32::from_le_bytes([0, b[0], b[1], b[2]]) >> 8) as f32 / 8_388_608.0
            }
            SampleFormat::I32 => {
                (f64::from(i32::from_le_bytes([b[0], b[1], b[2], b[3]])) / 2_147_483_648.0) as f32
            }
            SampleFormat::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
            SampleFormat::F64 => {
                f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]) as f32
            }
        }
    }
}

impl std::fmt::Display for SampleFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SampleFormat::U8 => "8-bit",
            SampleFormat::I16 => "16-bit",
            SampleFormat::I16Be => "16-bit big-endian",
            SampleFormat::I24 => "24-bit",
            SampleFormat::I32 => "32-bit integer",
            SampleFormat::F32 => "32-bit float",
            SampleFormat::F64 => "64-bit float",
        })
    }
}

/// The layout of interleaved PCM.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PcmLayout {
    /// Samples per second per channel.
    pub rate: u32,
    /// Interleaved channels.
    pub channels: u16,
    /// Sample storage.
    pub format: SampleFormat,
}

impl PcmLayout {
    /// Bytes per frame (one sample of every channel).
    pub fn frame_bytes(&self) -> usize {
        self.format.bytes() * usize::from(self.channels)
    }

    /// Appends the mono mix (mean of the channels) of the whole frames in `bytes` to `out`;
    /// returns the number of bytes used (the rest is an incomplete frame, for the next call).
    pub fn mix_to_mono(&self, bytes: &[u8], out: &mut Vec<f32>) -> usize {
        let fb = self.frame_bytes();
        if fb == 0 {
            return 0;
        }
        let whole = bytes.len() / fb * fb;
        let sb = self.format.bytes();
        let scale = 1.0 / f32::from(self.channels);
        out.extend(bytes[..whole].chunks_exact(fb).map(|frame| {
            frame
                .chunks_exact(sb)
                .map(|s| self.format.read(s))
                .sum::<f32>()
                * scale
        }));
        whole
    }
}

/// What is on the pipe, from its first bytes.
#[derive(Debug)]
pub struct LiveInput {
    /// The samples' layout: the WAV header's, or the raw layout given.
    pub layout: PcmLayout,
    /// True when a WAV header was read.
    pub wav: bool,
    /// True when a NIST SPHERE header was read.
    pub sphere: bool,
    /// Bytes of audio the WAV `data` chunk declares (`None`: until the input ends, as a
    /// streamed WAV whose writer could not know its length declares 0 or `0xFFFFFFFF`).
    pub data_len: Option<u64>,
    /// Sample bytes already read while recognising the input.
    pub pending: Vec<u8>,
}

fn unsupported(reason: String) -> AudioError {
    AudioError::Unsupported {
        path: PathBuf::from("<stdin>"),
        reason,
    }
}

fn corrupt(reason: String) -> AudioError {
    AudioError::Corrupt {
        path: PathBuf::from("<stdin>"),
        reason,
    }
}

/// The name of a compressed or container format whose signature `head` starts with.
pub fn container_name(head: &[u8]) -> Option<&'static str> {
    let at = |i: usize, sig: &[u8]| head.get(i..i + sig.len()) == Some(sig);
    if at(0, b"fLaC") {
        Some("FLAC")
    } else if at(0, b"OggS") {
        Some("Ogg (Vorbis/Opus/FLAC)")
    } else if at(0, b"ID3") || is_mp3_frame_header(head) {
        Some("MP3")
    } else if at(4, b"ftyp") || at(4, b"moov") || at(4, b"mdat") {
        Some("MP4/M4A")
    } else if at(0, b"FORM") && (at(8, b"AIFF") || at(8, b"AIFC")) {
        Some("AIFF")
    } else if at(0, b"caff") {
        Some("Core Audio (CAF)")
    } else if at(0, &[0x1A, 0x45, 0xDF, 0xA3]) {
        Some("Matroska/WebM")
    } else if at(0, b"#!AMR") {
        Some("AMR")
    } else if at(0, b".snd") {
        Some("Sun/NeXT AU")
    } else if at(0, b"RIFF") && head.len() >= 12 && !at(8, b"WAVE") {
        Some("RIFF (not WAVE)")
    } else if at(0, b"RF64") || at(0, b"BW64") {
        Some("RF64/BW64")
    } else if head.len() >= 2 && head[0] == 0xFF && head[1] & 0xF6 == 0xF0 {
        Some("AAC (ADTS)")
    } else {
        None
    }
}

/// A valid MPEG audio frame header (sync, a defined version, layer, bitrate and rate).
fn is_mp3_frame_header(h: &[u8]) -> bool {
    h.len() >= 3
        && h[0] == 0xFF
        && h[1] & 0xE0 == 0xE0
        && (h[1] >> 3) & 3 != 1
        && (h[1] >> 1) & 3 != 0
        && h[2] >> 4 != 0xF
        && h[2] >> 4 != 0
        && (h[2] >> 2) & 3 != 3
}

/// Reads up to `buf.len()` bytes, fewer only at the end of the input.
fn read_up_to(r: &mut dyn Read, buf: &mut [u8]) -> Result<usize, AudioError> {
    let mut got = 0;
    while got < buf.len() {
        match r.read(&mut buf[got..]) {
            Ok(0) => break,
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => {
                return Err(AudioError::Io {
                    path: PathBuf::from("<stdin>"),
                    source: e,
                })
            }
        }
    }
    Ok(got)
}

/// Recognises what `r` carries from its first bytes: a WAV stream (its header is read, up to
/// the start of the samples), raw PCM of layout `raw`, or a refused format.
///
/// # Errors
/// [`AudioError::EmptyFile`] for no input, [`AudioError::Unsupported`] naming a compressed or
/// container format (FLAC, MP3, Ogg, MP4, AIFF, …) or a WAV encoding not handled,
/// [`AudioError::Corrupt`] for a WAV header cut short,
/// [`AudioError::UnsupportedSampleRate`].
pub fn open_live(r: &mut dyn Read, raw: PcmLayout) -> Result<LiveInput, AudioError> {
    let mut head = [0u8; 12];
    let n = read_up_to(r, &mut head)?;
    if n == 0 {
        return Err(AudioError::EmptyFile {
            path: PathBuf::from("<stdin>"),
        });
    }
    let head = &head[..n];
    if let Some(name) = container_name(head) {
        return Err(unsupported(format!(
            "the input is {name}, which `stream` cannot decode as it arrives: it reads raw \
             PCM (--rate, --channels; 16-bit) or a WAV stream (8/16/24/32-bit integer or \
             32/64-bit float). Convert it first (e.g. `ffmpeg -i IN -f wav - | mouthsync \
             stream`), or give the file to `mouthsync tracks` or `mouthsync cues`"
        )));
    }
    if sphere::is_sphere(head) {
        return read_sphere_header(r, head);
    }
    if head.starts_with(b"RIFF") {
        if n < 12 {
            return Err(corrupt(
                "starts with RIFF but ends inside its WAV header: not a complete WAV stream".into(),
            ));
        }
        let (layout, data_len) = read_wav_chunks(r)?;
        return Ok(LiveInput {
            layout,
            wav: true,
            sphere: false,
            data_len,
            pending: Vec::new(),
        });
    }
    check_sample_rate(raw.rate).map_err(|e| e.with_path(std::path::Path::new("<stdin>")))?;
    if raw.channels == 0 || raw.channels > MAX_CHANNELS {
        return Err(AudioError::InvalidConfig(format!(
            "raw PCM needs 1 to {MAX_CHANNELS} channels (got {})",
            raw.channels
        )));
    }
    Ok(LiveInput {
        layout: raw,
        wav: false,
        sphere: false,
        data_len: None,
        pending: head.to_vec(),
    })
}

/// The rest of a NIST SPHERE header whose first bytes `head` are, read up to its samples.
fn read_sphere_header(r: &mut dyn Read, head: &[u8]) -> Result<LiveInput, AudioError> {
    let path = std::path::Path::new("<stdin>");
    let mut bytes = head.to_vec();
    bytes.resize(16, 0);
    let got = read_up_to(r, &mut bytes[head.len()..])?;
    bytes.truncate(head.len() + got);
    let size = sphere::header_size(&bytes, path)?;
    let have = bytes.len();
    bytes.resize(size, 0);
    let got = read_up_to(r, &mut bytes[have..])?;
    bytes.truncate(have + got);
    let h = sphere::parse_header(&bytes, path)?;
    let format = match (h.sample_bytes, h.byte_order) {
        (2, sphere::ByteOrder::Little) => SampleFormat::I16,
        (2, sphere::ByteOrder::Big) => SampleFormat::I16Be,
        (3, sphere::ByteOrder::Little) => SampleFormat::I24,
        (4, sphere::ByteOrder::Little) => SampleFormat::I32,
        (b, o) => {
            return Err(unsupported(format!(
                "NIST SPHERE samples of {b} byte(s), {o:?}-endian: `stream` reads SPHERE's \
                 16-bit PCM of either byte order and 24/32-bit little-endian PCM; give the \
                 file to `mouthsync cues` or `mouthsync tracks`"
            )))
        }
    };
    Ok(LiveInput {
        layout: PcmLayout {
            rate: h.sample_rate,
            channels: h.channels,
            format,
        },
        wav: false,
        sphere: true,
        data_len: h.data_len(),
        pending: Vec::new(),
    })
}

/// WAV's format codes.
const WAVE_FORMAT_PCM: u16 = 1;
const WAVE_FORMAT_IEEE_FLOAT: u16 = 3;
const WAVE_FORMAT_EXTENSIBLE: u16 = 0xFFFE;

/// The chunks after `RIFF size WAVE`, up to the start of `data`.
fn read_wav_chunks(r: &mut dyn Read) -> Result<(PcmLayout, Option<u64>), AudioError> {
    let mut layout: Option<PcmLayout> = None;
    let exact = |r: &mut dyn Read, buf: &mut [u8], what: &str| -> Result<(), AudioError> {
        if read_up_to(r, buf)? < buf.len() {
            Err(corrupt(format!(
                "ends inside its WAV header ({what}): not a complete WAV stream"
            )))
        } else {
            Ok(())
        }
    };
    loop {
        let mut ch = [0u8; 8];
        exact(r, &mut ch, "chunk header")?;
        let len = u32::from_le_bytes([ch[4], ch[5], ch[6], ch[7]]);
        match &ch[0..4] {
            b"fmt " => {
                if !(16..=1024).contains(&len) {
                    return Err(corrupt(format!(
                        "WAV fmt chunk of {len} bytes (a valid one has 16 to 40)"
                    )));
                }
                let mut f = vec![0u8; (len + (len & 1)) as usize];
                exact(r, &mut f, "fmt chunk")?;
                layout = Some(parse_fmt(&f)?);
            }
            b"data" => {
                let layout =
                    layout.ok_or_else(|| corrupt("WAV data before its fmt chunk".into()))?;
                let data_len = (len != 0 && len != u32::MAX).then_some(u64::from(len));
                return Ok((layout, data_len));
            }
            id => {
                // Skipped without buffering: a garbage length must not become an allocation.
                let want = u64::from(len) + u64::from(len & 1);
                let got = std::io::copy(&mut r.take(want), &mut std::io::sink()).map_err(|e| {
                    AudioError::Io {
                        path: PathBuf::from("<stdin>"),
                        source: e,
                    }
                })?;
                if got < want {
                    return Err(corrupt(format!(
                        "WAV chunk {:?} declares {want} bytes but the input ends after {got}: \
                         not a complete WAV stream",
                        String::from_utf8_lossy(id)
                    )));
                }
            }
        }
    }
}

fn parse_fmt(f: &[u8]) -> Result<PcmLayout, AudioError> {
    let mut code = u16::from_le_bytes([f[0], f[1]]);
    let channels = u16::from_le_bytes([f[2], f[3]]);
    let rate = u32::from_le_bytes([f[4], f[5], f[6], f[7]]);
    let bits = u16::from_le_bytes([f[14], f[15]]);
    if code == WAVE_FORMAT_EXTENSIBLE {
        // The sub-format GUID starts with the plain format code.
        if f.len() < 26 {
            return Err(corrupt(
                "WAV fmt chunk says WAVE_FORMAT_EXTENSIBLE but has no sub-format".into(),
            ));
        }
        code = u16::from_le_bytes([f[24], f[25]]);
    }
    let format = match (code, bits) {
        (WAVE_FORMAT_PCM, 8) => SampleFormat::U8,
        (WAVE_FORMAT_PCM, 16) => SampleFormat::I16,
        (WAVE_FORMAT_PCM, 24) => SampleFormat::I24,
        (WAVE_FORMAT_PCM, 32) => SampleFormat::I32,
        (WAVE_FORMAT_IEEE_FLOAT, 32) => SampleFormat::F32,
        (WAVE_FORMAT_IEEE_FLOAT, 64) => SampleFormat::F64,
        _ => {
            return Err(unsupported(format!(
                "WAV format code {code} with {bits} bits per sample: `stream` reads integer \
                 PCM of 8, 16, 24 or 32 bits and float of 32 or 64 bits"
            )))
        }
    };
    if channels == 0 || channels > MAX_CHANNELS {
        return Err(corrupt(format!(
            "WAV header declares {channels} channels (1 to {MAX_CHANNELS} read): a damaged \
             header, or not audio"
        )));
    }
    check_sample_rate(rate).map_err(|e| e.with_path(std::path::Path::new("<stdin>")))?;
    Ok(PcmLayout {
        rate,
        channels,
        format,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const RAW: PcmLayout = PcmLayout {
        rate: 16_000,
        channels: 1,
        format: SampleFormat::I16,
    };

    fn wav(code: u16, bits: u16, channels: u16, data: &[u8]) -> Vec<u8> {
        let mut v = b"RIFF\0\0\0\0WAVEfmt ".to_vec();
        v.extend(16u32.to_le_bytes());
        v.extend(code.to_le_bytes());
        v.extend(channels.to_le_bytes());
        v.extend(48_000u32.to_le_bytes());
        v.extend((48_000 * u32::from(bits / 8 * channels)).to_le_bytes());
        v.extend((bits / 8 * channels).to_le_bytes());
        v.extend(bits.to_le_bytes());
        v.extend(b"LIST");
        v.extend(3u32.to_le_bytes());
        v.extend(b"abc\0");
        v.extend(b"data");
        v.extend(u32::MAX.to_le_bytes());
        v.extend(data);
        v
    }

    #[test]
    fn wav_of_every_width_is_read_at_full_scale() {
        let cases: [(u16, u16, Vec<u8>, f32); 5] = [
            (1, 16, (-16_384i16).to_le_bytes().to_vec(), -0.5),
            (1, 24, vec![0x00, 0x00, 0x40], 0.5),
            (1, 32, (i32::MIN).to_le_bytes().to_vec(), -1.0),
            (3, 32, 0.25f32.to_le_bytes().to_vec(), 0.25),
            (3, 64, (-0.75f64).to_le_bytes().to_vec(), -0.75),
        ];
        for (code, bits, sample, want) in cases {
            let bytes = wav(code, bits, 1, &sample);
            let mut r = &bytes[..];
            let live = open_live(&mut r, RAW).unwrap();
            assert!(live.wav && live.data_len.is_none());
            assert_eq!(live.layout.rate, 48_000);
            let mut rest = live.pending.clone();
            r.read_to_end(&mut rest).unwrap();
            let mut mono = Vec::new();
            assert_eq!(live.layout.mix_to_mono(&rest, &mut mono), rest.len());
            assert_eq!(mono, vec![want], "{code}/{bits}");
        }
        // Stereo is mixed, an incomplete frame waits.
        let l = PcmLayout {
            rate: 16_000,
            channels: 2,
            format: SampleFormat::I24,
        };
        let mut mono = Vec::new();
        let used = l.mix_to_mono(&[0, 0, 0x40, 0, 0, 0xC0, 1, 2], &mut mono);
        assert_eq!((used, mono), (6, vec![0.0]));
    }

    #[test]
    fn sphere_streams_are_read_in_either_byte_order() {
        use crate::sphere::{sphere16, ByteOrder};
        for order in [ByteOrder::Little, ByteOrder::Big] {
            let bytes = sphere16(&[-16_384, 1, 32_767], 8_000, 1, order);
            let mut r = &bytes[..];
            let live = open_live(&mut r, RAW).unwrap();
            assert!(live.sphere && !live.wav && live.pending.is_empty());
            assert_eq!((live.layout.rate, live.layout.channels), (8_000, 1));
            assert_eq!(live.data_len, Some(6));
            // The header is not read as samples: what is left is the data.
            let mut rest = Vec::new();
            r.read_to_end(&mut rest).unwrap();
            let mut mono = Vec::new();
            assert_eq!(live.layout.mix_to_mono(&rest, &mut mono), 6);
            assert_eq!(
                mono,
                vec![-0.5, 1.0 / 32_768.0, 32_767.0 / 32_768.0],
                "{order:?}"
            );
        }
        // A compressed SPHERE file and one cut inside its header are refused by name.
        let mut b = sphere16(&[0; 4], 16_000, 1, ByteOrder::Little);
        let text = String::from_utf8_lossy(&b[..1024])
            .replacen("sample_coding -s3 pcm", "sample_coding -s7 shorten", 1)
            .into_bytes();
        b[..1024].copy_from_slice(&text[..1024]);
        let err = open_live(&mut &b[..], RAW).unwrap_err().to_string();
        assert!(err.contains("shorten"), "{err}");
        let err = open_live(&mut &b[..300], RAW).unwrap_err().to_string();
        assert!(err.contains("SPHERE") && err.contains("header"), "{err}");
    }

    #[test]
    fn absurd_channel_counts_and_cut_headers_are_refused() {
        let mut bytes = wav(1, 16, 1, &[0; 8]);
        bytes[22..24].copy_from_slice(&65_535u16.to_le_bytes());
        let err = open_live(&mut &bytes[..], RAW).unwrap_err();
        assert!(
            matches!(err, AudioError::Corrupt { .. }) && err.to_string().contains("65535"),
            "{err}"
        );
        let raw = PcmLayout {
            channels: 65_535,
            ..RAW
        };
        assert!(open_live(&mut &[0u8, 0, 0, 0][..], raw).is_err());
        // A WAV header cut anywhere before its data is a clear error, never raw PCM.
        let whole = wav(1, 16, 1, &[]);
        for cut in [4, 11, 12, 20, 30, 40, 47] {
            let err = open_live(&mut &whole[..cut], RAW).unwrap_err();
            assert!(err.to_string().contains("WAV"), "cut at {cut}: {err}");
        }
    }

    #[test]
    fn compressed_and_container_formats_are_named_and_refused() {
        let cases: [(&[u8], &str); 6] = [
            (b"fLaC\0\0\0\x22abcdefgh", "FLAC"),
            (b"ID3\x04\0\0\0\0\0\0\0\0", "MP3"),
            (&[0xFF, 0xFB, 0x90, 0x64, 0, 0, 0, 0, 0, 0, 0, 0], "MP3"),
            (b"OggS\0\x02\0\0\0\0\0\0", "Ogg"),
            (b"\0\0\0\x20ftypM4A \0\0", "MP4/M4A"),
            (b"FORM\0\0\0\0AIFF", "AIFF"),
        ];
        for (bytes, name) in cases {
            let err = open_live(&mut &bytes[..], RAW).unwrap_err().to_string();
            assert!(err.contains(name) && err.contains("ffmpeg"), "{err}");
        }
        // Raw PCM near silence (-1 and 0) is raw PCM, kept for the caller.
        let raw = [0xFFu8, 0xFF, 0, 0, 1, 0];
        let live = open_live(&mut &raw[..], RAW).unwrap();
        assert!(!live.wav && live.pending == raw);
        assert!(matches!(
            open_live(&mut &b""[..], RAW),
            Err(AudioError::EmptyFile { .. })
        ));
        // A WAV encoding not handled (A-law) is refused by name.
        let alaw = wav(6, 8, 1, &[0]);
        let err = open_live(&mut &alaw[..], RAW).unwrap_err().to_string();
        assert!(err.contains("format code 6"), "{err}");
    }
}
