//! MP4 output: H.264 video (OpenH264) + AAC-LC speech (FDK AAC), muxed with `muxide`
//! (fast start: `moov` before `mdat`, so browsers start playing at once).
//!
//! Frames are encoded as they are pushed, so memory holds the compressed stream only
//! (≈110 kB per second of video at the default bitrate; `muxide` keeps the samples until
//! it writes the file), never raw frames.
//!
//! With a soundtrack the video is made exactly as long as the audio: the number of
//! frames is fixed at `round(audio_secs * fps)` (see [`VideoWriter::target_frames`]);
//! frames pushed beyond it are dropped and, at [`VideoWriter::finish`], missing ones are
//! filled by repeating the last frame.

use mouthsync_files::OutputFile;
use std::io::{BufWriter, Write};
use std::path::Path;

use image::RgbImage;
use muxide::api::{AacProfile, AudioCodec, Muxer, MuxerBuilder, VideoCodec};

use crate::aac::{AacStream, StreamedSoundtrack};
use crate::error::RenderError;
use crate::h264::{check_dimensions, H264Encoder, H264Settings};
use crate::output::{close_file, FrameSink, PendingFile, WriteSummary};

/// Settings of a [`VideoWriter`].
#[derive(Clone, Debug, PartialEq)]
pub struct VideoConfig {
    /// Frames per second (default 25, GRID's rate).
    pub fps: f64,
    /// H.264 settings.
    pub h264: H264Settings,
    /// AAC bitrate, bits per second (default: [`crate::aac::default_bitrate`], 88 kbit/s
    /// at 44.1 kHz).
    pub audio_bitrate: Option<u32>,
}

impl Default for VideoConfig {
    fn default() -> Self {
        Self {
            fps: 25.0,
            h264: H264Settings::default(),
            audio_bitrate: None,
        }
    }
}

/// A mono soundtrack.
#[derive(Clone, Copy, Debug)]
pub struct Soundtrack<'a> {
    /// Samples in `[-1, 1]`.
    pub samples: &'a [f32],
    /// Samples per second (any rate from 4 kHz; resampled if AAC does not support it).
    pub sample_rate: u32,
}

/// The fewest frames an MP4 gets: the muxer times the last frame by the gap before it, so a
/// single frame would last one tick and the file's duration would be 0 (players show
/// nothing). Two frames give the shortest speech a playable video of one frame interval past
/// its end at most.
const MIN_FRAMES: u64 = 2;

/// Streaming MP4 writer: push RGB frames one by one, then [`VideoWriter::finish`].
pub struct VideoWriter {
    pending: PendingFile,
    muxer: Option<Muxer<MovieDuration<BufWriter<OutputFile>>>>,
    encoder: H264Encoder,
    audio: Option<AacStream>,
    fps: f64,
    target: Option<u64>,
    written: u64,
    pushed: u64,
    dropped: u64,
    last: Option<RgbImage>,
    finished: bool,
}

impl std::fmt::Debug for VideoWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VideoWriter")
            .field("path", &self.pending.final_path())
            .field("fps", &self.fps)
            .field("target", &self.target)
            .field("written", &self.written)
            .finish_non_exhaustive()
    }
}

fn mux_err(e: impl std::fmt::Display) -> RenderError {
    RenderError::Mux(e.to_string())
}

impl VideoWriter {
    /// Opens `path` (written as a temporary sibling until `finish`) for
    /// `width x height` frames, with an optional soundtrack.
    ///
    /// # Errors
    /// [`RenderError::InvalidDimensions`] / [`RenderError::InvalidConfig`] for unusable
    /// settings, [`RenderError::InvalidAudio`] for an empty or broken soundtrack,
    /// [`RenderError::Io`] / [`RenderError::BadOutputPath`] if the file cannot be
    /// created, codec errors if an encoder cannot be initialised.
    pub fn create(
        path: &Path,
        width: u32,
        height: u32,
        config: &VideoConfig,
        audio: Option<Soundtrack<'_>>,
    ) -> Result<Self, RenderError> {
        check_dimensions(width, height)?;
        let audio = audio
            .map(|a| AacStream::new(a.samples, a.sample_rate, config.audio_bitrate))
            .transpose()?;
        Self::with_audio(path, width, height, config, audio)
    }

    /// [`VideoWriter::create`] with a soundtrack read piece by piece as the frames are
    /// written, so that its samples are never all in memory.
    ///
    /// # Errors
    /// As [`VideoWriter::create`]; a chunk that fails or holds non-finite samples fails the
    /// push that needed it.
    pub fn create_streamed(
        path: &Path,
        width: u32,
        height: u32,
        config: &VideoConfig,
        audio: StreamedSoundtrack,
    ) -> Result<Self, RenderError> {
        check_dimensions(width, height)?;
        let audio = AacStream::streamed(audio, config.audio_bitrate)?;
        Self::with_audio(path, width, height, config, Some(audio))
    }

    fn with_audio(
        path: &Path,
        width: u32,
        height: u32,
        config: &VideoConfig,
        audio: Option<AacStream>,
    ) -> Result<Self, RenderError> {
        let encoder = H264Encoder::new(width, height, config.fps, &config.h264)?;
        let target = audio
            .as_ref()
            .map(|a| ((a.input_secs() * config.fps).round() as u64).max(MIN_FRAMES));
        let (pending, file) = PendingFile::create(path)?;
        let out = MovieDuration::new(BufWriter::with_capacity(1 << 16, file));
        let mut builder = MuxerBuilder::new(out)
            .video(VideoCodec::H264, width, height, config.fps)
            .with_fast_start(true);
        if let Some(a) = &audio {
            builder = builder.audio(AudioCodec::Aac(AacProfile::Lc), a.rate(), 1);
        }
        let muxer = builder.build().map_err(mux_err)?;
        Ok(Self {
            pending,
            muxer: Some(muxer),
            encoder,
            audio,
            fps: config.fps,
            target,
            written: 0,
            pushed: 0,
            dropped: 0,
            last: None,
            finished: false,
        })
    }

    /// With a soundtrack: the number of frames the video will have (the audio's length
    /// at the frame rate). `None` without audio (then every pushed frame is kept).
    #[must_use]
    pub fn target_frames(&self) -> Option<u64> {
        self.target
    }

    /// Frame size.
    #[must_use]
    pub fn dimensions(&self) -> (u32, u32) {
        self.encoder.dimensions()
    }

    fn write_frame(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        let encoded = self.encoder.encode(frame)?;
        let muxer = self.muxer.as_mut().ok_or(RenderError::Finished)?;
        let pts = self.written as f64 / self.fps;
        if encoded.data.is_empty() {
            // A skipped picture: the previous one simply lasts longer. (The encoder is
            // configured not to skip; only the very first frame cannot be missing.)
            if self.written == 0 {
                return Err(RenderError::VideoCodec(
                    "first frame produced no data".into(),
                ));
            }
        } else {
            muxer
                .write_video(pts, &encoded.data, encoded.keyframe || self.written == 0)
                .map_err(mux_err)?;
        }
        self.written += 1;
        // Interleave the audio up to the end of this frame.
        let until = self.written as f64 / self.fps;
        self.write_audio_until(until)
    }

    fn write_audio_until(&mut self, until: f64) -> Result<(), RenderError> {
        let (Some(audio), Some(muxer)) = (self.audio.as_mut(), self.muxer.as_mut()) else {
            return Ok(());
        };
        while audio.next_pts() < until {
            let pts = audio.next_pts();
            match audio.next_unit()? {
                Some(unit) => muxer.write_audio(pts, unit).map_err(mux_err)?,
                None => break,
            }
        }
        Ok(())
    }

    fn finish_inner(&mut self) -> Result<WriteSummary, RenderError> {
        if self.finished {
            return Err(RenderError::Finished);
        }
        self.finished = true;
        let Some(last) = self.last.take() else {
            return Err(RenderError::NoFrames);
        };
        let mut padded = 0;
        let target = self.target.unwrap_or(0).max(MIN_FRAMES);
        while self.written < target {
            self.write_frame(&last)?;
            padded += 1;
        }
        self.write_audio_until(f64::INFINITY)?;
        let mut muxer = self.muxer.take().ok_or(RenderError::Finished)?;
        muxer.finish_in_place_with_stats().map_err(mux_err)?;
        let path = self.pending.final_path().to_path_buf();
        let mut writer = muxer
            .into_writer()
            .finish()
            .map_err(|e| RenderError::io(&path, e))?;
        writer.flush().map_err(|e| RenderError::io(&path, e))?;
        let bytes = close_file(writer, &path)?;
        Ok(WriteSummary {
            path,
            frames: self.written,
            duration_secs: self.written as f64 / self.fps,
            audio_secs: self.audio.as_ref().map(AacStream::track_secs),
            bytes,
            padded,
            dropped: self.dropped,
        })
    }

    /// Pads to the soundtrack's length, writes the container and renames it into place.
    ///
    /// # Errors
    /// See [`FrameSink::finish`].
    pub fn finish(mut self) -> Result<WriteSummary, RenderError> {
        self.finish_inner()
    }
}

/// Passes the muxer's bytes through, except that the top-level `moov` box is held until it is
/// complete and its `mvhd` duration raised to its longest track's (`muxide` gives the movie
/// the video track's duration, and the AAC track, in whole 1024-sample units, can run up to
/// one unit and half a frame past it: players then cut the end of the speech, and the
/// duration they show is short).
struct MovieDuration<W> {
    inner: W,
    /// The next box header, while it is being read.
    header: Vec<u8>,
    /// Bytes of the current box not yet passed on (`u64::MAX`: to the end).
    remaining: u64,
    /// The `moov` box being held, when inside it.
    moov: Option<Vec<u8>>,
}

impl<W: Write> MovieDuration<W> {
    fn new(inner: W) -> Self {
        Self {
            inner,
            header: Vec::with_capacity(16),
            remaining: 0,
            moov: None,
        }
    }

    /// The writer, once every box it was given is complete.
    fn finish(self) -> std::io::Result<W> {
        if self.moov.is_some() || !self.header.is_empty() {
            return Err(std::io::Error::other("MP4 ends inside a box"));
        }
        Ok(self.inner)
    }

    /// Starts the box whose header is in `self.header`, unless more header bytes are needed
    /// (a 64-bit size).
    fn start_box(&mut self) -> std::io::Result<()> {
        let h = &self.header;
        let size32 = u32::from_be_bytes([h[0], h[1], h[2], h[3]]);
        let (len, size) = match size32 {
            1 if h.len() < 16 => return Ok(()),
            1 => (
                16,
                u64::from_be_bytes([h[8], h[9], h[10], h[11], h[12], h[13], h[14], h[15]]),
            ),
            0 => (8, u64::MAX),
            s => (8, u64::from(s)),
        };
        if size < len {
            return Err(std::io::Error::other("MP4 box smaller than its header"));
        }
        self.remaining = if size == u64::MAX { size } else { size - len };
        let header = std::mem::take(&mut self.header);
        if &header[4..8] == b"moov" && size != u64::MAX {
            let mut moov = header;
            moov.reserve(self.remaining as usize);
            self.moov = Some(moov);
        } else {
            self.inner.write_all(&header)?;
        }
        if self.remaining == 0 {
            self.end_box()?;
        }
        Ok(())
    }

    fn end_box(&mut self) -> std::io::Result<()> {
        if let Some(mut moov) = self.moov.take() {
            raise_movie_duration(&mut moov[8..]);
            self.inner.write_all(&moov)?;
        }
        Ok(())
    }
}

impl<W: Write> Write for MovieDuration<W> {
    fn write(&mut self, mut data: &[u8]) -> std::io::Result<usize> {
        let given = data.len();
        while !data.is_empty() {
            if self.remaining == 0 {
                let want = if self.header.len() < 8 { 8 } else { 16 };
                let n = (want - self.header.len()).min(data.len());
                self.header.extend_from_slice(&data[..n]);
                data = &data[n..];
                if self.header.len() >= 8 {
                    self.start_box()?;
                }
                continue;
            }
            let n = usize::try_from(self.remaining)
                .unwrap_or(usize::MAX)
                .min(data.len());
            match &mut self.moov {
                Some(m) => m.extend_from_slice(&data[..n]),
                None => self.inner.write_all(&data[..n])?,
            }
            data = &data[n..];
            if self.remaining != u64::MAX {
                self.remaining -= n as u64;
                if self.remaining == 0 {
                    self.end_box()?;
                }
            }
        }
        Ok(given)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// The boxes directly inside `data`, as (type, payload start, payload end).
fn child_boxes(data: &[u8]) -> Vec<([u8; 4], usize, usize)> {
    let mut out = Vec::new();
    let mut at = 0usize;
    while at + 8 <= data.len() {
        let size =
            u32::from_be_bytes([data[at], data[at + 1], data[at + 2], data[at + 3]]) as usize;
        if size < 8 || at + size > data.len() {
            break;
        }
        let kind = [data[at + 4], data[at + 5], data[at + 6], data[at + 7]];
        out.push((kind, at + 8, at + size));
        at += size;
    }
    out
}

/// A full box's duration field: its offset and width, for version 0 or 1, given the offsets
/// of the two versions.
fn duration_field(payload: &[u8], v0: usize, v1: usize) -> Option<(usize, usize)> {
    let (at, width) = match payload.first()? {
        0 => (v0, 4),
        1 => (v1, 8),
        _ => return None,
    };
    (payload.len() >= at + width).then_some((at, width))
}

fn read_be(b: &[u8]) -> u64 {
    b.iter().fold(0u64, |x, &y| (x << 8) | u64::from(y))
}

/// Sets the `mvhd` duration of a `moov` payload to at least its longest `tkhd` duration (both
/// are in the movie's timescale).
fn raise_movie_duration(moov: &mut [u8]) {
    let kids = child_boxes(moov);
    let longest = kids
        .iter()
        .filter(|(k, _, _)| k == b"trak")
        .filter_map(|&(_, s, e)| {
            let trak = &moov[s..e];
            let (_, ts, te) = *child_boxes(trak).iter().find(|(k, _, _)| k == b"tkhd")?;
            let tkhd = &trak[ts..te];
            let (at, w) = duration_field(tkhd, 20, 28)?;
            Some(read_be(&tkhd[at..at + w]))
        })
        .max();
    let Some(longest) = longest else { return };
    let Some(&(_, s, e)) = kids.iter().find(|(k, _, _)| k == b"mvhd") else {
        return;
    };
    let mvhd = &mut moov[s..e];
    let Some((at, w)) = duration_field(mvhd, 16, 24) else {
        return;
    };
    if read_be(&mvhd[at..at + w]) < longest {
        if w == 4 {
            if let Ok(v) = u32::try_from(longest) {
                mvhd[at..at + 4].copy_from_slice(&v.to_be_bytes());
            }
        } else {
            mvhd[at..at + 8].copy_from_slice(&longest.to_be_bytes());
        }
    }
}

impl FrameSink for VideoWriter {
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        if self.finished {
            return Err(RenderError::Finished);
        }
        let expected = self.encoder.dimensions();
        if frame.dimensions() != expected {
            return Err(RenderError::FrameSize {
                expected,
                got: frame.dimensions(),
            });
        }
        self.pushed += 1;
        if self.target.is_some_and(|t| self.written >= t) {
            self.dropped += 1;
            return Ok(());
        }
        self.write_frame(frame)?;
        match &mut self.last {
            Some(l) => l.clone_from(frame),
            None => self.last = Some(frame.clone()),
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<WriteSummary, RenderError> {
        self.finish_inner()
    }

    fn frames_pushed(&self) -> u64 {
        self.pushed
    }
}
