//! MP4 output: H.264 video (OpenH264) + AAC-LC speech (FDK AAC) in an MP4 with fast start
//! (`moov` before `mdat`, so browsers start playing at once).
//!
//! Frames are encoded as they are pushed and their samples go to disk at once (see
//! `container`): memory holds the sample tables only (24 bytes a sample), never raw frames
//! or the compressed stream.
//!
//! With a soundtrack the video is made exactly as long as the audio: the number of
//! frames is fixed at `round(audio_secs * fps)` (see [`VideoWriter::target_frames`]);
//! frames pushed beyond it are dropped and, at [`VideoWriter::finish`], missing ones are
//! filled by repeating the last frame.

use std::path::{Path, PathBuf};

use image::RgbImage;
use mouthsync_files::OutputFile;

use crate::aac::{AacStream, StreamedSoundtrack};
use crate::compositor::Composite;
use crate::container::Container;
use crate::error::RenderError;
use crate::h264::{check_dimensions, H264Encoder, H264Settings};
use crate::output::{FrameSink, WriteSummary};
use crate::yuv::I420;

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

impl VideoConfig {
    /// The default settings at `fps`, keeping the camera's grain in the still parts of the
    /// picture or not ([`H264Settings::background_detection`] off or on).
    #[must_use]
    pub fn with_camera_grain(fps: f64, grain: bool) -> Self {
        Self {
            fps,
            h264: H264Settings {
                background_detection: !grain,
                ..H264Settings::default()
            },
            ..Self::default()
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

/// The fewest frames an MP4 gets: the container times the last frame by the gap before it, so a
/// single frame would last one tick and the file's duration would be 0 (players show
/// nothing). Two frames give the shortest speech a playable video of one frame interval past
/// its end at most.
const MIN_FRAMES: u64 = 2;

/// Streaming MP4 writer: push RGB frames one by one, then [`VideoWriter::finish`].
pub struct VideoWriter {
    path: PathBuf,
    muxer: Option<Container>,
    encoder: H264Encoder,
    audio: Option<AacStream>,
    fps: f64,
    target: Option<u64>,
    written: u64,
    pushed: u64,
    dropped: u64,
    /// Whether a frame was written: the encoder's picture then holds the last one, which
    /// the padding repeats.
    has_picture: bool,
    finished: bool,
}

impl std::fmt::Debug for VideoWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VideoWriter")
            .field("path", &self.path)
            .field("fps", &self.fps)
            .field("target", &self.target)
            .field("written", &self.written)
            .finish_non_exhaustive()
    }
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
        let file = OutputFile::create(path)?;
        let muxer = Container::new(
            file,
            path,
            width,
            height,
            audio.as_ref().map(AacStream::rate),
        )?;
        Ok(Self {
            path: path.to_path_buf(),
            muxer: Some(muxer),
            encoder,
            audio,
            fps: config.fps,
            target,
            written: 0,
            pushed: 0,
            dropped: 0,
            has_picture: false,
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

    /// Encodes the encoder's picture as the next frame and muxes it.
    fn write_picture(&mut self) -> Result<(), RenderError> {
        let encoded = self.encoder.encode_picture()?;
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
            muxer.write_video(pts, &encoded.data, encoded.keyframe || self.written == 0)?;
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
                Some(unit) => muxer.write_audio(pts, unit)?,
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
        if !self.has_picture {
            return Err(RenderError::NoFrames);
        }
        let mut padded = 0;
        let target = self.target.unwrap_or(0).max(MIN_FRAMES);
        while self.written < target {
            self.write_picture()?;
            padded += 1;
        }
        self.write_audio_until(f64::INFINITY)?;
        let muxer = self.muxer.take().ok_or(RenderError::Finished)?;
        let bytes = muxer.finish()?;
        Ok(WriteSummary {
            path: self.path.clone(),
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

    /// What both ways of pushing share: the checks and counts, then, unless the frame is
    /// dropped (the soundtrack's length is reached), `fill` writes it into the encoder's
    /// picture and it is encoded.
    fn push_with(
        &mut self,
        size: (u32, u32),
        fill: impl FnOnce(&mut I420),
    ) -> Result<(), RenderError> {
        if self.finished {
            return Err(RenderError::Finished);
        }
        let expected = self.encoder.dimensions();
        if size != expected {
            return Err(RenderError::FrameSize {
                expected,
                got: size,
            });
        }
        self.pushed += 1;
        if self.target.is_some_and(|t| self.written >= t) {
            self.dropped += 1;
            return Ok(());
        }
        fill(self.encoder.picture_mut());
        self.write_picture()?;
        self.has_picture = true;
        Ok(())
    }
}

impl FrameSink for VideoWriter {
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        self.push_with(frame.dimensions(), |picture| picture.fill_from_rgb(frame))
    }

    /// The composite goes into the encoder's I420 picture directly: its base frame as
    /// decoded, its rectangle converted, no RGB frame made.
    fn push_composite(&mut self, frame: &Composite<'_>) -> Result<(), RenderError> {
        self.push_with(frame.dimensions(), |picture| frame.write_i420(picture))
    }

    fn finish(&mut self) -> Result<WriteSummary, RenderError> {
        self.finish_inner()
    }

    fn frames_pushed(&self) -> u64 {
        self.pushed
    }
}
