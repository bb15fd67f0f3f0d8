//! Decoding audio files (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A, NIST SPHERE) to mono `f32`
//! samples.
//!
//! Decoding uses [symphonia] 0.6 (NIST SPHERE, which it does not know, is read by
//! [`sphere`](crate::sphere)). Whatever the file holds (8/16/24/32-bit integer or float PCM,
//! any number of channels, any sample rate), the result is one mono channel with full scale
//! `1.0`: integer PCM is divided by `2^(bits-1)` (so a 16-bit sample `s` becomes exactly
//! `s / 32768`, which the MFCC front end multiplies back to HTK's 16-bit integer units), and
//! channels are downmixed by averaging them.
//!
//! MP4/M4A tracks are presented as their edit list (or iTunes' `iTunSMPB` tag) says: the
//! encoder's priming samples are dropped and its end padding cut, so the audio starts where the
//! recording did.
//!
//! Strictness: a stream that ends before its declared length, fails a CRC/MD5 check or holds an
//! undecodable packet is an error ([`AudioError::Corrupt`]), not silently shortened audio. For
//! lossy codecs (MP3, Vorbis, AAC), whose streams often carry an isolated damaged frame, up to 5%
//! of packets may fail to decode and are skipped; more than that is an error.

use std::io::Read;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

use symphonia::core::codecs::audio::well_known::{
    CODEC_ID_FLAC, CODEC_ID_MP3, CODEC_ID_PCM_MULAW, CODEC_ID_PCM_S32LE,
};
use symphonia::core::codecs::audio::{AudioCodecId, AudioDecoderOptions};
use symphonia::core::errors::Error as SymError;
use symphonia::core::formats::probe::Hint;
use symphonia::core::formats::{FormatOptions, TrackType};
use symphonia::core::io::{MediaSource, MediaSourceStream, MediaSourceStreamOptions};
use symphonia::core::meta::MetadataOptions;

use crate::error::AudioError;
use crate::mp4edit::{mp4_trim, Mp4Trim};
use crate::sphere;

/// Lowest sample rate accepted anywhere in this crate (Hz). Below this, speech is not
/// intelligible and a rate this low almost always means a corrupt header.
pub const MIN_SAMPLE_RATE: u32 = 4000;
/// Highest sample rate accepted anywhere in this crate (Hz).
pub const MAX_SAMPLE_RATE: u32 = 768_000;

/// Fraction of packets of a lossy stream that may fail to decode before the stream is rejected.
const MAX_BAD_PACKET_FRACTION: f64 = 0.05;

/// A peak above this is not a lossy decoder's overshoot but a float file beyond full scale
/// (scaled down with a warning; between 1 and this, scaled down without one).
const LOUD_PEAK_WARNING: f32 = 1.1;

/// Fraction of a lossy stream's declared length that may be missing (encoder delay and padding)
/// before the file is reported as ending early.
const LOSSY_SHORTFALL: f64 = 0.02;

/// Mono audio in memory.
#[derive(Debug, Clone, PartialEq)]
pub struct Audio {
    /// Mono samples, full scale = 1.0 (a 16-bit sample `s` is stored as `s / 32768`).
    pub samples: Vec<f32>,
    /// Samples per second.
    pub sample_rate: u32,
    /// What the decoder noticed and worked around, for the user to hear about (a file that
    /// ends early, samples beyond full scale that were scaled down).
    pub warnings: Vec<String>,
}

impl Audio {
    /// Wrap samples at a rate.
    pub fn new(samples: Vec<f32>, sample_rate: u32) -> Self {
        Self {
            samples,
            sample_rate,
            warnings: Vec::new(),
        }
    }

    /// Duration in seconds (0 for a zero sample rate).
    pub fn duration_secs(&self) -> f64 {
        if self.sample_rate == 0 {
            0.0
        } else {
            self.samples.len() as f64 / f64::from(self.sample_rate)
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// Check that the sample rate is supported and all samples are finite.
    pub fn validate(&self) -> Result<(), AudioError> {
        check_sample_rate(self.sample_rate)?;
        check_finite(&self.samples)
    }
}

/// Error unless `rate` is within [`MIN_SAMPLE_RATE`]..=[`MAX_SAMPLE_RATE`].
pub(crate) fn check_sample_rate(rate: u32) -> Result<(), AudioError> {
    if (MIN_SAMPLE_RATE..=MAX_SAMPLE_RATE).contains(&rate) {
        Ok(())
    } else {
        Err(AudioError::UnsupportedSampleRate { path: None, rate })
    }
}

/// Error naming the first NaN or infinite sample, if any.
pub(crate) fn check_finite(samples: &[f32]) -> Result<(), AudioError> {
    match samples.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(index) => Err(AudioError::NonFinite {
            path: None,
            index,
            value: samples[index],
        }),
    }
}

/// Decode an audio file to mono at its own sample rate.
///
/// The container is detected from the content (the extension is only a hint), so a FLAC file
/// named `.wav` still decodes, and a text file named `.wav` is rejected with
/// [`AudioError::Unsupported`].
///
/// # Errors
/// [`AudioError::NotFound`], [`AudioError::Io`], [`AudioError::EmptyFile`],
/// [`AudioError::Unsupported`], [`AudioError::Corrupt`], [`AudioError::ZeroLength`],
/// [`AudioError::NonFinite`] (float files holding NaN/inf) and
/// [`AudioError::UnsupportedSampleRate`], all naming `path`.
pub fn decode_file(path: &Path) -> Result<Audio, AudioError> {
    let source = open_input(path)?;
    let ext = path.extension().and_then(|e| e.to_str());
    decode_source(source, path, ext)
}

/// Decode an audio file, downmix it and resample it to `rate` Hz as it is decoded: only the
/// output is held, never the file's own rate (a 20-minute 44.1 kHz file would need 210 MB
/// at its rate, and more for the resampler's copy). The samples are those of
/// [`resample`](crate::resample()) of [`decode_file`], except that a float file beyond full
/// scale is scaled down after resampling rather than before (the same up to rounding).
///
/// # Errors
/// As [`decode_file`], and [`AudioError::Resample`].
pub fn decode_file_at(path: &Path, rate: u32) -> Result<Audio, AudioError> {
    let mut sink = ResamplingSink::new(rate).map_err(|e| e.with_path(path))?;
    let mut audio = decode_file_into(path, &mut sink)?;
    let (samples, warning) = sink.finish().map_err(|e| e.with_path(path))?;
    audio.samples = samples;
    audio.sample_rate = rate;
    audio
        .warnings
        .extend(warning.map(|w| format!("{}: {w}", path.display())));
    Ok(audio)
}

/// Decode an audio file into `sink`, packet by packet, so that nothing of the file need be
/// held: the [`Audio`] returned has the file's rate and the decoder's warnings but no samples
/// (the sink has them), and scaling a float file beyond full scale is the sink's to do.
///
/// # Errors
/// As [`decode_file`], and whatever the sink returns.
pub fn decode_file_into(path: &Path, sink: &mut dyn MonoSink) -> Result<Audio, AudioError> {
    let source = open_input(path)?;
    let ext = path.extension().and_then(|e| e.to_str());
    decode_source_into(source, path, ext, sink)
}

/// Opens an input file, refusing directories and empty files. A regular file is read as it
/// is decoded; a pipe, FIFO or device (`<(…)`, `/dev/stdin`) has no length and cannot seek,
/// so it is read to its end first.
fn open_input(path: &Path) -> Result<Box<dyn MediaSource>, AudioError> {
    let mut file = std::fs::File::open(path).map_err(|e| io_error(path, e))?;
    let meta = file.metadata().map_err(|e| io_error(path, e))?;
    if meta.is_dir() {
        return Err(AudioError::Io {
            path: path.to_path_buf(),
            source: std::io::Error::other("is a directory"),
        });
    }
    let empty = || AudioError::EmptyFile {
        path: path.to_path_buf(),
    };
    if meta.is_file() {
        if meta.len() == 0 {
            return Err(empty());
        }
        return Ok(Box::new(file));
    }
    let mut bytes = Vec::new();
    file.read_to_end(&mut bytes)
        .map_err(|e| io_error(path, e))?;
    if bytes.is_empty() {
        return Err(empty());
    }
    Ok(Box::new(std::io::Cursor::new(bytes)))
}

/// Where the decoder puts the mono samples (the average of the channels), packet by packet.
pub trait MonoSink {
    /// The stream's rate, once, before the first samples.
    fn start(&mut self, rate: u32, declared_frames: Option<u64>) -> Result<(), AudioError>;
    /// The next mono samples.
    fn push(&mut self, mono: &[f32]) -> Result<(), AudioError>;
    /// Samples pushed so far.
    fn len(&self) -> usize;
    /// True before the first sample.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// How many samples to reserve for a header's declared length: never trust a header for a
/// huge allocation.
fn trusted_reserve(declared_frames: Option<u64>) -> usize {
    declared_frames.unwrap_or(0).min(1 << 24) as usize
}

/// Keeps the samples at the file's rate.
struct KeepSink(Vec<f32>);

impl MonoSink for KeepSink {
    fn start(&mut self, _rate: u32, declared_frames: Option<u64>) -> Result<(), AudioError> {
        self.0.reserve(trusted_reserve(declared_frames));
        Ok(())
    }
    fn push(&mut self, mono: &[f32]) -> Result<(), AudioError> {
        self.0.extend_from_slice(mono);
        Ok(())
    }
    fn len(&self) -> usize {
        self.0.len()
    }
}

/// Resamples the samples to `rate` as they come, noting their peak: only the output is held.
#[derive(Debug)]
pub struct ResamplingSink {
    rate: u32,
    resampler: Option<crate::resample::ChunkedResampler>,
    out: Vec<f32>,
    seen: usize,
    peak: f32,
    /// Whether the whole output will be held (then room for the declared length is reserved).
    holds_all: bool,
}

impl ResamplingSink {
    /// A sink whose output is at `rate` Hz.
    ///
    /// # Errors
    /// [`AudioError::UnsupportedSampleRate`].
    pub fn new(rate: u32) -> Result<Self, AudioError> {
        check_sample_rate(rate)?;
        Ok(Self {
            rate,
            resampler: None,
            out: Vec::new(),
            seen: 0,
            peak: 0.0,
            holds_all: true,
        })
    }

    /// A sink whose output is taken as it comes ([`ResamplingSink::drain`]): nothing is
    /// reserved for the whole.
    ///
    /// # Errors
    /// [`AudioError::UnsupportedSampleRate`].
    pub fn draining(rate: u32) -> Result<Self, AudioError> {
        Ok(Self {
            holds_all: false,
            ..Self::new(rate)?
        })
    }

    /// The resampled samples made so far and not yet drained (unscaled).
    pub fn drain(&mut self) -> std::vec::Drain<'_, f32> {
        self.out.drain(..)
    }

    /// The resampled samples not yet drained, unscaled, and the peak of all the input: the
    /// caller scales by [`full_scale_gain`] and warns by [`full_scale_warning`].
    ///
    /// # Errors
    /// [`AudioError::Resample`].
    pub fn finish_unscaled(mut self) -> Result<(Vec<f32>, f32), AudioError> {
        if let Some(r) = self.resampler.take() {
            r.finish(&mut self.out)?;
        }
        Ok((self.out, self.peak))
    }

    /// The largest magnitude of the samples pushed so far (before resampling).
    #[must_use]
    pub fn peak(&self) -> f32 {
        self.peak
    }

    /// The resampled samples, scaled down if the input went beyond full scale, and the
    /// warning to give for that.
    ///
    /// # Errors
    /// [`AudioError::Resample`].
    pub fn finish(mut self) -> Result<(Vec<f32>, Option<String>), AudioError> {
        if let Some(r) = self.resampler.take() {
            r.finish(&mut self.out)?;
        }
        let warning = scale_to_full(&mut self.out, self.peak);
        Ok((self.out, warning))
    }
}

/// The gain that brings a file whose samples reach `peak` within full scale (1 when it is).
#[must_use]
pub fn full_scale_gain(peak: f32) -> f32 {
    if peak > 1.0 {
        1.0 / peak
    } else {
        1.0
    }
}

impl MonoSink for ResamplingSink {
    fn start(&mut self, rate: u32, declared_frames: Option<u64>) -> Result<(), AudioError> {
        if self.holds_all {
            self.out.reserve(crate::resample::resampled_len(
                trusted_reserve(declared_frames),
                rate,
                self.rate,
            ));
        }
        self.resampler = Some(crate::resample::ChunkedResampler::new(rate, self.rate)?);
        Ok(())
    }
    fn push(&mut self, mono: &[f32]) -> Result<(), AudioError> {
        if let Some(i) = mono.iter().position(|x| !x.is_finite()) {
            return Err(AudioError::NonFinite {
                path: None,
                index: self.seen + i,
                value: mono[i],
            });
        }
        self.seen += mono.len();
        self.peak = mono.iter().fold(self.peak, |m, &x| m.max(x.abs()));
        match self.resampler.as_mut() {
            Some(r) => r.push(mono, &mut self.out),
            None => Err(AudioError::Resample {
                path: None,
                reason: "samples before the stream's rate is known".into(),
            }),
        }
    }
    fn len(&self) -> usize {
        self.seen
    }
}

/// Decode a complete audio file held in memory (e.g. read from stdin).
///
/// `name` is used in error messages (e.g. `"<stdin>"`); `ext_hint` is an optional file
/// extension (`"wav"`, `"flac"`, ...) that helps, but is not needed for, format detection.
pub fn decode_bytes(
    bytes: Vec<u8>,
    name: &str,
    ext_hint: Option<&str>,
) -> Result<Audio, AudioError> {
    let path = PathBuf::from(name);
    if bytes.is_empty() {
        return Err(AudioError::EmptyFile { path });
    }
    decode_source(Box::new(std::io::Cursor::new(bytes)), &path, ext_hint)
}

/// Read `reader` to its end and decode it like [`decode_bytes`]. Suitable for stdin.
pub fn decode_reader<R: Read>(
    mut reader: R,
    name: &str,
    ext_hint: Option<&str>,
) -> Result<Audio, AudioError> {
    let mut bytes = Vec::new();
    reader
        .read_to_end(&mut bytes)
        .map_err(|e| io_error(Path::new(name), e))?;
    decode_bytes(bytes, name, ext_hint)
}

fn io_error(path: &Path, e: std::io::Error) -> AudioError {
    if e.kind() == std::io::ErrorKind::NotFound {
        AudioError::NotFound {
            path: path.to_path_buf(),
        }
    } else {
        AudioError::Io {
            path: path.to_path_buf(),
            source: e,
        }
    }
}

fn corrupt(path: &Path, reason: impl Into<String>) -> AudioError {
    AudioError::Corrupt {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn unsupported(path: &Path, reason: impl Into<String>) -> AudioError {
    AudioError::Unsupported {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

/// Map a symphonia error met while reading the stream.
fn stream_error(path: &Path, e: SymError) -> AudioError {
    match e {
        SymError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            corrupt(path, "unexpected end of file (truncated)")
        }
        SymError::IoError(io) => AudioError::Io {
            path: path.to_path_buf(),
            source: io,
        },
        SymError::DecodeError(msg) => corrupt(path, msg),
        SymError::Unsupported(msg) => unsupported(path, msg),
        SymError::LimitError(msg) => corrupt(path, format!("limit exceeded: {msg}")),
        SymError::ResetRequired => unsupported(path, "chained streams are not supported"),
        other => corrupt(path, other.to_string()),
    }
}

/// Is the codec lossless (PCM or FLAC), so that any shortfall or decode error is corruption?
fn is_lossless(codec: AudioCodecId) -> bool {
    codec == CODEC_ID_FLAC || (CODEC_ID_PCM_S32LE..=CODEC_ID_PCM_MULAW).contains(&codec)
}

fn decode_source(
    source: Box<dyn MediaSource>,
    path: &Path,
    ext: Option<&str>,
) -> Result<Audio, AudioError> {
    let mut sink = KeepSink(Vec::new());
    let mut audio = decode_source_into(source, path, ext, &mut sink)?;
    audio.samples = sink.0;
    check_finite(&audio.samples).map_err(|e| e.with_path(path))?;
    let peak = audio.samples.iter().fold(0.0f32, |m, &x| m.max(x.abs()));
    if let Some(w) = scale_to_full(&mut audio.samples, peak) {
        audio.warnings.push(format!("{}: {w}", path.display()));
    }
    Ok(audio)
}

/// Decodes into `sink`; the [`Audio`] returned has the rate and warnings but no samples (the
/// sink has them), and peak scaling is left to the caller.
fn decode_source_into(
    source: Box<dyn MediaSource>,
    path: &Path,
    ext: Option<&str>,
    sink: &mut dyn MonoSink,
) -> Result<Audio, AudioError> {
    let mut source = source;
    if starts_with_sphere(&mut source) {
        return decode_sphere_into(source, path, sink).map_err(|e| e.with_path(path));
    }
    // symphonia is written not to panic, but it parses untrusted bytes; a panic in it must not
    // take the caller down, so it is turned into an error.
    match catch_unwind(AssertUnwindSafe(|| decode_inner(source, path, ext, sink))) {
        Ok(result) => result.map_err(|e| e.with_path(path)),
        Err(_) => Err(corrupt(path, "decoder failed on malformed data")),
    }
}

fn decode_inner(
    mut source: Box<dyn MediaSource>,
    path: &Path,
    ext: Option<&str>,
    sink: &mut dyn MonoSink,
) -> Result<Audio, AudioError> {
    let mp3_layout = mp3_tags(&mut source);
    let trim = mp4_edit(&mut source);
    let mut trimmed;
    let sink: &mut dyn MonoSink = match trim {
        Some(trim) => {
            trimmed = TrimSink {
                inner: sink,
                trim,
                skip: 0,
                keep: None,
            };
            &mut trimmed
        }
        None => sink,
    };
    let mss = MediaSourceStream::new(source, MediaSourceStreamOptions::default());
    let mut hint = Hint::new();
    if let Some(ext) = ext {
        hint.with_extension(ext);
    }

    let mut format = symphonia::default::get_probe()
        .probe(
            &hint,
            mss,
            FormatOptions::default(),
            MetadataOptions::default(),
        )
        .map_err(|e| match e {
            // While probing, a short read means the file stops before its structure is
            // complete: inside the header, or (Ogg, whose reader checks the last page up
            // front) inside a page of the body.
            SymError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => corrupt(
                path,
                "file is truncated: it ends in the middle of its header or of a page of its \
                 stream (an incomplete copy or download?)",
            ),
            SymError::Unsupported(msg) => unsupported(
                path,
                format!("no WAV, FLAC, MP3, Ogg, MP4 or NIST SPHERE stream recognised ({msg})"),
            ),
            other => stream_error(path, other),
        })?;

    let track = format
        .default_track(TrackType::Audio)
        .or_else(|| {
            format
                .tracks()
                .iter()
                .find(|t| t.codec_params.as_ref().and_then(|p| p.audio()).is_some())
        })
        .ok_or_else(|| unsupported(path, "no audio track"))?;
    let params = track
        .codec_params
        .as_ref()
        .and_then(|p| p.audio())
        .ok_or_else(|| unsupported(path, "no audio codec parameters"))?
        .clone();
    let track_id = track.id;
    let declared_frames = track.num_frames;
    let lossless = is_lossless(params.codec);

    if let Some(rate) = params.sample_rate {
        check_sample_rate(rate)?;
    }

    let mut opts = AudioDecoderOptions::default();
    opts.verify = true;
    let mut decoder = symphonia::default::get_codecs()
        .make_audio_decoder(&params, &opts)
        .map_err(|e| match e {
            SymError::Unsupported(msg) => unsupported(path, format!("codec: {msg}")),
            other => stream_error(path, other),
        })?;

    let mut mono: Vec<f32> = Vec::new();
    let mut planes: Vec<Vec<f32>> = Vec::new();
    let mut rate: Option<u32> = None;
    let mut decoded_frames: u64 = 0;
    let mut packets: u64 = 0;
    let mut bad_packets: u64 = 0;
    let mut first_bad: Option<String> = None;
    let mut cut_short = false;

    loop {
        let packet = match format.next_packet() {
            Ok(Some(packet)) => packet,
            Ok(None) => break,
            Err(SymError::IoError(io)) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
                if declared_frames.is_some() {
                    return Err(corrupt(
                        path,
                        "file ends before its declared length (truncated)",
                    ));
                }
                // Unknown length (e.g. streamed WAV): the end of the file is the end of audio,
                // unless it cuts a compressed packet in two.
                if !lossless {
                    cut_short = true;
                }
                break;
            }
            Err(e) => return Err(stream_error(path, e)),
        };
        if packet.track_id != track_id {
            continue;
        }
        packets += 1;
        let buf = match decoder.decode(&packet) {
            Ok(buf) => buf,
            Err(e @ (SymError::DecodeError(_) | SymError::IoError(_))) if !lossless => {
                bad_packets += 1;
                first_bad.get_or_insert_with(|| e.to_string());
                continue;
            }
            Err(e) => return Err(stream_error(path, e)),
        };
        let frames = buf.frames();
        let channels = buf.num_planes();
        if frames == 0 || channels == 0 {
            continue;
        }
        let buf_rate = buf.spec().rate();
        match rate {
            None => {
                check_sample_rate(buf_rate)?;
                rate = Some(buf_rate);
                sink.start(buf_rate, declared_frames)?;
            }
            Some(r) if r != buf_rate => {
                return Err(unsupported(
                    path,
                    format!("sample rate changes mid-stream ({r} Hz to {buf_rate} Hz)"),
                ));
            }
            Some(_) => {}
        }
        buf.copy_to_vecs_planar::<f32>(&mut planes);
        mono.clear();
        downmix_append(&planes[..channels.min(planes.len())], frames, &mut mono);
        sink.push(&mono)?;
        decoded_frames += frames as u64;
    }

    if bad_packets > 0 {
        let fraction = bad_packets as f64 / packets.max(1) as f64;
        if fraction > MAX_BAD_PACKET_FRACTION || decoded_frames == 0 {
            return Err(corrupt(
                path,
                format!(
                    "{bad_packets} of {packets} packets failed to decode ({})",
                    first_bad.unwrap_or_default()
                ),
            ));
        }
    }
    let partial_mp3 = params.codec == CODEC_ID_MP3
        && mp3_layout.is_some_and(|l| l.ends_in_partial_frame(&mut format.into_inner()));
    if decoder.finalize().verify_ok == Some(false) {
        return Err(corrupt(
            path,
            "checksum (MD5) of decoded audio does not match",
        ));
    }
    if lossless {
        if let Some(declared) = declared_frames {
            if decoded_frames < declared {
                return Err(corrupt(
                    path,
                    format!("decoded {decoded_frames} of {declared} declared frames (truncated)"),
                ));
            }
        }
    }

    let sample_rate = match rate.or(params.sample_rate) {
        Some(r) => r,
        None => return Err(unsupported(path, "sample rate unknown")),
    };
    if sink.is_empty() {
        // An empty recording says so (its container declares no frames); anything else that
        // yields nothing is audio this decoder could not read, not silence.
        if declared_frames == Some(0) {
            return Err(AudioError::ZeroLength {
                path: Some(path.to_path_buf()),
            });
        }
        return Err(corrupt(path, "no audio samples could be decoded from it"));
    }
    let mut warnings = Vec::new();
    let secs = |frames: u64| frames as f64 / f64::from(sample_rate);
    let short_of_declared = declared_frames
        .filter(|&d| (decoded_frames as f64) < d as f64 * (1.0 - LOSSY_SHORTFALL))
        .filter(|_| !lossless);
    if let Some(declared) = short_of_declared {
        warnings.push(format!(
            "{}: the file ends early: decoded {:.2} s of the {:.2} s its header declares \
             (truncated?)",
            path.display(),
            secs(decoded_frames),
            secs(declared)
        ));
    } else if cut_short || partial_mp3 {
        warnings.push(format!(
            "{}: the file ends in the middle of a packet after {:.2} s: it is probably \
             truncated, the rest of the recording is missing",
            path.display(),
            secs(decoded_frames)
        ));
    }
    Ok(Audio {
        samples: Vec::new(),
        sample_rate,
        warnings,
    })
}

/// Whether a seekable source starts with the NIST SPHERE magic (its position restored).
fn starts_with_sphere(source: &mut Box<dyn MediaSource>) -> bool {
    use std::io::{Seek, SeekFrom};
    if !source.is_seekable() {
        return false;
    }
    let mut head = [0u8; 8];
    let mut got = 0;
    while got < head.len() {
        match source.read(&mut head[got..]) {
            Ok(0) => break,
            Ok(n) => got += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(_) => break,
        }
    }
    source.seek(SeekFrom::Start(0)).is_ok() && got == head.len() && sphere::is_sphere(&head)
}

/// Decodes a NIST SPHERE stream into `sink`, a block at a time.
fn decode_sphere_into(
    mut source: Box<dyn MediaSource>,
    path: &Path,
    sink: &mut dyn MonoSink,
) -> Result<Audio, AudioError> {
    let read_full = |s: &mut Box<dyn MediaSource>, buf: &mut [u8]| -> Result<usize, AudioError> {
        let mut got = 0;
        while got < buf.len() {
            match s.read(&mut buf[got..]) {
                Ok(0) => break,
                Ok(n) => got += n,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(io_error(path, e)),
            }
        }
        Ok(got)
    };
    let mut header = vec![0u8; 16];
    let n = read_full(&mut source, &mut header)?;
    header.truncate(n);
    let size = sphere::header_size(&header, path)?;
    header.resize(size, 0);
    let n = read_full(&mut source, &mut header[16..])?;
    header.truncate(16 + n);
    let h = sphere::parse_header(&header, path)?;
    sink.start(h.sample_rate, h.sample_count)?;
    let mut left = h.data_len();
    let fb = h.frame_bytes();
    let mut buf = vec![0u8; fb * 8192];
    let mut mono = Vec::new();
    let mut frames: u64 = 0;
    loop {
        let want = left.map_or(buf.len(), |l| (l as usize).min(buf.len()));
        if want == 0 {
            break;
        }
        let got = read_full(&mut source, &mut buf[..want])?;
        mono.clear();
        let used = h.mix_to_mono(&buf[..got], &mut mono);
        frames += (used / fb) as u64;
        if !mono.is_empty() {
            sink.push(&mono)?;
        }
        if let Some(l) = &mut left {
            *l -= got as u64;
        }
        if got < want {
            break;
        }
    }
    if let Some(declared) = h.sample_count {
        if frames < declared {
            return Err(corrupt(
                path,
                format!("decoded {frames} of {declared} declared frames (truncated)"),
            ));
        }
    }
    if sink.is_empty() {
        return Err(AudioError::ZeroLength {
            path: Some(path.to_path_buf()),
        });
    }
    Ok(Audio {
        samples: Vec::new(),
        sample_rate: h.sample_rate,
        warnings: Vec::new(),
    })
}

/// The edit (priming and length) of a seekable MP4 source, restoring its position.
fn mp4_edit(source: &mut Box<dyn MediaSource>) -> Option<Mp4Trim> {
    use std::io::{Seek, SeekFrom};
    if !source.is_seekable() {
        return None;
    }
    let trim = mp4_trim(source);
    source.seek(SeekFrom::Start(0)).ok()?;
    trim
}

/// Presents only the part of the decoded track its MP4 edit list keeps.
struct TrimSink<'a> {
    inner: &'a mut dyn MonoSink,
    trim: Mp4Trim,
    /// Samples still to drop.
    skip: u64,
    /// Samples still to keep (`None`: all).
    keep: Option<u64>,
}

impl MonoSink for TrimSink<'_> {
    fn start(&mut self, rate: u32, declared_frames: Option<u64>) -> Result<(), AudioError> {
        (self.skip, self.keep) = self.trim.samples(rate);
        let declared = declared_frames.map(|d| {
            let d = d.saturating_sub(self.skip);
            self.keep.map_or(d, |k| d.min(k))
        });
        self.inner.start(rate, declared)
    }
    fn push(&mut self, mono: &[f32]) -> Result<(), AudioError> {
        let drop = (self.skip as usize).min(mono.len());
        self.skip -= drop as u64;
        let rest = &mono[drop..];
        let n = self
            .keep
            .map_or(rest.len(), |k| (k as usize).min(rest.len()));
        if let Some(k) = &mut self.keep {
            *k -= n as u64;
        }
        if n == 0 {
            return Ok(());
        }
        self.inner.push(&rest[..n])
    }
    fn len(&self) -> usize {
        self.inner.len()
    }
}

/// Where the MP3 frames of a file can lie: after an ID3v2 tag, before an ID3v1 tag.
#[derive(Clone, Copy, Debug)]
struct Mp3Layout {
    len: u64,
    head_tag: u64,
    tail_tag: u64,
}

impl Mp3Layout {
    /// Whether the file's last MPEG audio frame is cut off: the frames are walked header by
    /// header from the end of the ID3v2 tag (an encoder's Xing/Info frame counted like any
    /// other), and the last one whose header is sound declares more bytes than the file has
    /// left before its ID3v1 tag. Symphonia drops such a fragment without an error. Bytes
    /// that are not a frame header end the walk (another tag, padding): not a cut frame.
    fn ends_in_partial_frame(&self, stream: &mut MediaSourceStream) -> bool {
        use std::io::{Read, Seek, SeekFrom};
        let end = self.len.saturating_sub(self.tail_tag);
        if stream.seek(SeekFrom::Start(self.head_tag)).is_err() {
            return false;
        }
        // One read through the frames, each skipped by reading (no seek a frame).
        let mut pos = self.head_tag;
        let mut header = [0u8; 4];
        while pos + 4 <= end {
            if stream.read_exact(&mut header).is_err() {
                return false;
            }
            let Some(len) = mpeg_frame_len(header) else {
                return false;
            };
            if pos + len > end {
                return true;
            }
            let skip = len.saturating_sub(4);
            match std::io::copy(&mut stream.by_ref().take(skip), &mut std::io::sink()) {
                Ok(n) if n == skip => pos += len,
                _ => return false,
            }
        }
        // Under a header's 4 bytes left: a cut frame if they begin a sync word.
        let mut tail = [0u8; 4];
        let n = (end - pos) as usize;
        n > 0
            && stream.read_exact(&mut tail[..n]).is_ok()
            && tail[0] == 0xFF
            && (n < 2 || tail[1] & 0xE0 == 0xE0)
    }
}

/// The length in bytes of the MPEG audio frame whose 4-byte header this is, `None` if it is
/// not a valid header (ISO 11172-3 / 13818-3: sync, version, layer, bitrate, rate, padding).
fn mpeg_frame_len(h: [u8; 4]) -> Option<u64> {
    if h[0] != 0xFF || h[1] & 0xE0 != 0xE0 {
        return None;
    }
    let version = (h[1] >> 3) & 3; // 3: MPEG-1, 2: MPEG-2, 0: MPEG-2.5
    let layer = (h[1] >> 1) & 3; // 1: III, 2: II, 3: I
    let bitrate_index = usize::from(h[2] >> 4);
    let rate_index = usize::from((h[2] >> 2) & 3);
    let padding = u64::from((h[2] >> 1) & 1);
    if version == 1 || layer == 0 || bitrate_index == 0 || bitrate_index == 15 || rate_index == 3 {
        return None;
    }
    const KBPS_V1: [[u64; 15]; 3] = [
        [
            0, 32, 64, 96, 128, 160, 192, 224, 256, 288, 320, 352, 384, 416, 448,
        ],
        [
            0, 32, 48, 56, 64, 80, 96, 112, 128, 160, 192, 224, 256, 320, 384,
        ],
        [
            0, 32, 40, 48, 56, 64, 80, 96, 112, 128, 160, 192, 224, 256, 320,
        ],
    ];
    const KBPS_V2: [[u64; 15]; 2] = [
        [
            0, 32, 48, 56, 64, 80, 96, 112, 128, 144, 160, 176, 192, 224, 256,
        ],
        [0, 8, 16, 24, 32, 40, 48, 56, 64, 80, 96, 112, 128, 144, 160],
    ];
    const RATES: [u64; 3] = [44_100, 48_000, 32_000];
    let mpeg1 = version == 3;
    let rate = RATES[rate_index]
        >> if mpeg1 {
            0
        } else if version == 2 {
            1
        } else {
            2
        };
    // Layer index 0 = I, 1 = II, 2 = III.
    let l = usize::from(3 - layer);
    let kbps = if mpeg1 {
        KBPS_V1[l][bitrate_index]
    } else {
        KBPS_V2[usize::from(l != 0)][bitrate_index]
    };
    let bps = kbps * 1000;
    Some(match l {
        0 => (12 * bps / rate + padding) * 4,
        2 if !mpeg1 => 72 * bps / rate + padding,
        _ => 144 * bps / rate + padding,
    })
}

/// The tag sizes of a seekable source, and its length, restoring its position; `None` if the
/// source cannot seek.
fn mp3_tags(source: &mut Box<dyn MediaSource>) -> Option<Mp3Layout> {
    use std::io::{Seek, SeekFrom};
    if !source.is_seekable() {
        return None;
    }
    let len = source.byte_len()?;
    let mut head = [0u8; 10];
    let read_at = |s: &mut Box<dyn MediaSource>, at: u64, buf: &mut [u8]| -> Option<()> {
        s.seek(SeekFrom::Start(at)).ok()?;
        s.read_exact(buf).ok()
    };
    let head_tag = if read_at(source, 0, &mut head).is_some() && &head[..3] == b"ID3" {
        let size = head[6..10]
            .iter()
            .fold(0u64, |a, &b| (a << 7) | u64::from(b & 0x7F));
        10 + size + if head[5] & 0x10 != 0 { 10 } else { 0 }
    } else {
        0
    };
    let mut tag = [0u8; 3];
    let tail_tag = if len >= 128 && read_at(source, len - 128, &mut tag).is_some() && &tag == b"TAG"
    {
        128
    } else {
        0
    };
    source.seek(SeekFrom::Start(0)).ok()?;
    Some(Mp3Layout {
        len,
        head_tag,
        tail_tag,
    })
}

/// Scales samples whose decoded peak `peak` exceeds full scale (float files may hold any
/// value) down by `1/peak`: the models and the AAC soundtrack expect ±1, and clipping would
/// distort both. Returns a warning when the peak is beyond a lossy decoder's overshoot.
fn scale_to_full(samples: &mut [f32], peak: f32) -> Option<String> {
    if peak <= 1.0 {
        return None;
    }
    let g = full_scale_gain(peak);
    for x in samples.iter_mut() {
        *x *= g;
    }
    full_scale_warning(peak)
}

/// What to tell the user of input whose samples reach `peak` (scaled down by
/// [`full_scale_gain`]): nothing up to a little beyond full scale.
#[must_use]
pub fn full_scale_warning(peak: f32) -> Option<String> {
    (peak > LOUD_PEAK_WARNING).then(|| {
        format!(
            "samples reach ±{peak:.3}, beyond full scale (±1): scaled down by {:.1} dB",
            20.0 * f64::from(peak).log10()
        )
    })
}

/// Append the average of the channels of `planes` (each at least `frames` long) to `out`.
fn downmix_append(planes: &[Vec<f32>], frames: usize, out: &mut Vec<f32>) {
    match planes {
        [] => {}
        [mono] => out.extend_from_slice(&mono[..frames.min(mono.len())]),
        _ => {
            let n = planes.iter().map(Vec::len).fold(frames, usize::min);
            let scale = 1.0 / planes.len() as f64;
            out.extend((0..n).map(|i| {
                let sum: f64 = planes.iter().map(|p| f64::from(p[i])).sum();
                (sum * scale) as f32
            }));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::mpeg_frame_len;

    #[test]
    fn mpeg_frame_lengths_follow_the_standard() {
        // MPEG-1 Layer III, 128 kb/s, 44.1 kHz: 417 bytes, 418 with the padding bit.
        assert_eq!(mpeg_frame_len([0xFF, 0xFB, 0x90, 0x00]), Some(417));
        assert_eq!(mpeg_frame_len([0xFF, 0xFB, 0x92, 0x00]), Some(418));
        // MPEG-1 Layer III, 64 kb/s, 48 kHz: 192.
        assert_eq!(mpeg_frame_len([0xFF, 0xFB, 0x54, 0x00]), Some(192));
        // MPEG-2 Layer III, 64 kb/s, 22.05 kHz: 72 · 64000 / 22050 = 208.
        assert_eq!(mpeg_frame_len([0xFF, 0xF3, 0x80, 0x00]), Some(208));
        // MPEG-2.5 Layer III, 32 kb/s, 8 kHz: 72 · 32000 / 8000 = 288.
        assert_eq!(mpeg_frame_len([0xFF, 0xE3, 0x48, 0x00]), Some(288));
        // MPEG-1 Layer II, 192 kb/s, 48 kHz: 576.
        assert_eq!(mpeg_frame_len([0xFF, 0xFD, 0xA4, 0x00]), Some(576));
        // Not headers: no sync, the reserved version, a free or bad bitrate, a bad rate.
        assert_eq!(mpeg_frame_len([0xFE, 0xFB, 0x90, 0x00]), None);
        assert_eq!(mpeg_frame_len([0xFF, 0xEB, 0x90, 0x00]), None);
        assert_eq!(mpeg_frame_len([0xFF, 0xFB, 0x00, 0x00]), None);
        assert_eq!(mpeg_frame_len([0xFF, 0xFB, 0xF0, 0x00]), None);
        assert_eq!(mpeg_frame_len([0xFF, 0xFB, 0x9C, 0x00]), None);
    }
}
