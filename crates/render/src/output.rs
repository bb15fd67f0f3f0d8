//! Shared pieces of the writers: the [`FrameSink`] trait, the summary, and the output
//! files and directories (written through `mouthsync_files`).

use std::fs;
use std::path::{Path, PathBuf};

use mouthsync_files::{OutputFile, TempDir};

use image::RgbImage;

use crate::compositor::Composite;
use crate::error::RenderError;

/// What a finished writer produced.
#[derive(Clone, Debug, PartialEq)]
pub struct WriteSummary {
    /// The final path (file, or directory for PNG sequences).
    pub path: PathBuf,
    /// Frames in the output.
    pub frames: u64,
    /// Duration of the video, seconds (`frames / fps`).
    pub duration_secs: f64,
    /// Duration of the soundtrack, seconds, if there is one.
    pub audio_secs: Option<f64>,
    /// Bytes written (sum over files for a PNG sequence).
    pub bytes: u64,
    /// Frames repeated at the end to reach the soundtrack's length.
    pub padded: u64,
    /// Frames pushed beyond the soundtrack's length and dropped.
    pub dropped: u64,
}

impl WriteSummary {
    /// The summary of an output without a soundtrack: `frames` at `fps`, `bytes` written,
    /// nothing padded or dropped.
    pub(crate) fn without_audio(path: PathBuf, frames: u64, fps: f64, bytes: u64) -> Self {
        Self {
            path,
            frames,
            duration_secs: frames as f64 / fps,
            audio_secs: None,
            bytes,
            padded: 0,
            dropped: 0,
        }
    }
}

/// Something frames can be pushed into, one at a time: [`crate::VideoWriter`] (MP4),
/// [`crate::GifWriter`], [`crate::PngSequenceWriter`].
///
/// Output goes to a temporary name next to the destination and is renamed into place by
/// [`FrameSink::finish`]; dropping an unfinished sink deletes the temporary output, so a
/// failure never leaves a half-written file under the final name.
pub trait FrameSink: Send {
    /// Adds the next frame.
    ///
    /// # Errors
    /// [`RenderError::FrameSize`] if it differs in size from the first frame, encoder
    /// or I/O errors, [`RenderError::Finished`] after `finish`.
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError>;

    /// Adds the next frame as a [`Compositor`](crate::Compositor) made it. Sinks that
    /// encode YUV take it as it is; the others get its RGB frame.
    ///
    /// # Errors
    /// As [`FrameSink::push`].
    fn push_composite(&mut self, frame: &Composite<'_>) -> Result<(), RenderError> {
        self.push(&frame.to_rgb())
    }

    /// Completes the output and moves it to its final path.
    ///
    /// # Errors
    /// [`RenderError::NoFrames`] if nothing was pushed (the temporary output is removed),
    /// encoder, mux or I/O errors, [`RenderError::Finished`] if called twice.
    fn finish(&mut self) -> Result<WriteSummary, RenderError>;

    /// Frames pushed so far.
    fn frames_pushed(&self) -> u64;
}

/// A [`FrameSink`] that keeps the frames in memory (for measuring rendered video without an
/// encoder round trip; `animate --frames` writes the same frames).
#[derive(Debug, Default)]
pub struct FrameBuffer {
    /// Frame rate the summary's duration is computed at.
    pub fps: f64,
    /// The frames pushed so far.
    pub frames: Vec<RgbImage>,
}

impl FrameBuffer {
    /// An empty buffer for video at `fps`.
    #[must_use]
    pub fn new(fps: f64) -> Self {
        FrameBuffer {
            fps,
            frames: Vec::new(),
        }
    }
}

impl FrameSink for FrameBuffer {
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        self.frames.push(frame.clone());
        Ok(())
    }

    fn finish(&mut self) -> Result<WriteSummary, RenderError> {
        Ok(WriteSummary::without_audio(
            PathBuf::new(),
            self.frames.len() as u64,
            self.fps.max(f64::MIN_POSITIVE),
            0,
        ))
    }

    fn frames_pushed(&self) -> u64 {
        self.frames.len() as u64
    }
}

/// An output file being written: a temporary sibling renamed into place by
/// [`PendingFile::commit`], or stdout, a device or a FIFO written in place (the rules of
/// `mouthsync_files::OutputFile`, shared with every verb). Dropped uncommitted, the temporary
/// is removed.
pub(crate) struct PendingFile {
    final_path: PathBuf,
}

impl PendingFile {
    /// Opens the output `path`.
    pub fn create(path: &Path) -> Result<(Self, OutputFile), RenderError> {
        let file = OutputFile::create(path)?;
        Ok((
            Self {
                final_path: path.to_path_buf(),
            },
            file,
        ))
    }

    pub fn final_path(&self) -> &Path {
        &self.final_path
    }
}

/// A directory being filled under a temporary name.
#[derive(Debug)]
pub(crate) struct PendingDir {
    final_path: PathBuf,
    temp: TempDir,
}

impl PendingDir {
    /// Creates the temporary directory for `path`. `path` may exist only as a directory
    /// holding nothing but files that `is_ours` accepts (they are replaced on commit).
    pub fn create(path: &Path, is_ours: fn(&str) -> bool) -> Result<Self, RenderError> {
        if path.as_os_str().is_empty() {
            return Err(RenderError::BadOutputPath {
                path: path.to_path_buf(),
                reason: "empty path".into(),
            });
        }
        if path.exists() {
            if !path.is_dir() {
                return Err(RenderError::BadOutputPath {
                    path: path.to_path_buf(),
                    reason: "exists and is not a directory".into(),
                });
            }
            for entry in fs::read_dir(path).map_err(|e| RenderError::io(path, e))? {
                let entry = entry.map_err(|e| RenderError::io(path, e))?;
                let name = entry.file_name().to_string_lossy().into_owned();
                if !is_ours(&name) {
                    return Err(RenderError::BadOutputPath {
                        path: path.to_path_buf(),
                        reason: format!("directory holds a foreign file {name:?}"),
                    });
                }
            }
        }
        Ok(Self {
            final_path: path.to_path_buf(),
            temp: TempDir::create(path)?,
        })
    }

    pub fn final_path(&self) -> &Path {
        &self.final_path
    }

    pub fn temp_path(&self) -> &Path {
        self.temp.path()
    }

    /// Moves the temporary directory into place (replacing an earlier sequence, whose
    /// files were checked to be ours at creation).
    pub fn commit(&mut self) -> Result<(), RenderError> {
        Ok(self.temp.commit()?)
    }
}

/// The first frame fixes the size; a later frame of another size is an error.
pub(crate) fn check_frame_size(
    size: &mut Option<(u32, u32)>,
    frame: &RgbImage,
) -> Result<(u32, u32), RenderError> {
    let expected = *size.get_or_insert(frame.dimensions());
    if frame.dimensions() != expected {
        return Err(RenderError::FrameSize {
            expected,
            got: frame.dimensions(),
        });
    }
    Ok(expected)
}

/// Flushes a buffered output, moves it into place and returns its size in bytes.
pub(crate) fn close_file(
    writer: std::io::BufWriter<OutputFile>,
    path: &Path,
) -> Result<u64, RenderError> {
    let file = writer
        .into_inner()
        .map_err(|e| RenderError::io(path, e.into_error()))?;
    Ok(file.finish()?)
}
