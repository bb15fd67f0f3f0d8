//! PNG sequence output (`DIR/frame_00000.png`, ...), e.g. for a `--frames DIR` option.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ImageEncoder, RgbImage};

use crate::error::RenderError;
use crate::output::{check_frame_size, FrameSink, PendingDir, WriteSummary};

/// File name of frame `k` in a sequence.
#[must_use]
pub fn frame_file_name(k: u64) -> String {
    format!("frame_{k:05}.png")
}

/// Whether `name` is a frame file of a sequence (the only files allowed in an existing
/// output directory, which is then replaced).
fn is_frame_file(name: &str) -> bool {
    name.strip_prefix("frame_")
        .and_then(|s| s.strip_suffix(".png"))
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
}

/// Writes each pushed frame as a PNG into a directory.
///
/// The frames go to a temporary sibling directory which replaces `dir` on
/// [`FrameSink::finish`]. `dir` may already exist if it is empty or holds only an
/// earlier sequence's `frame_NNNNN.png` files.
#[derive(Debug)]
pub struct PngSequenceWriter {
    pending: PendingDir,
    fps: f64,
    size: Option<(u32, u32)>,
    frames: u64,
    bytes: u64,
    finished: bool,
}

impl PngSequenceWriter {
    /// Prepares writing a sequence into `dir` (`fps` only enters the summary).
    ///
    /// # Errors
    /// [`RenderError::BadOutputPath`] if `dir` is a file or holds foreign files;
    /// [`RenderError::Io`] if the temporary directory cannot be created.
    pub fn create(dir: &Path, fps: f64) -> Result<Self, RenderError> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(RenderError::InvalidConfig(format!("frame rate {fps}")));
        }
        Ok(Self {
            pending: PendingDir::create(dir, is_frame_file)?,
            fps,
            size: None,
            frames: 0,
            bytes: 0,
            finished: false,
        })
    }

    /// Moves the sequence into place.
    ///
    /// # Errors
    /// See [`FrameSink::finish`].
    pub fn finish(mut self) -> Result<WriteSummary, RenderError> {
        self.finish_inner()
    }

    fn finish_inner(&mut self) -> Result<WriteSummary, RenderError> {
        if self.finished {
            return Err(RenderError::Finished);
        }
        self.finished = true;
        if self.frames == 0 {
            return Err(RenderError::NoFrames);
        }
        self.pending.commit()?;
        Ok(WriteSummary::without_audio(
            self.pending.final_path().to_path_buf(),
            self.frames,
            self.fps,
            self.bytes,
        ))
    }
}

impl FrameSink for PngSequenceWriter {
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        if self.finished {
            return Err(RenderError::Finished);
        }
        check_frame_size(&mut self.size, frame)?;
        let path = self.pending.temp_path().join(frame_file_name(self.frames));
        let file = File::create(&path).map_err(|e| RenderError::io(&path, e))?;
        let mut w = BufWriter::new(file);
        PngEncoder::new_with_quality(&mut w, CompressionType::Fast, FilterType::Adaptive)
            .write_image(
                frame.as_raw(),
                frame.width(),
                frame.height(),
                image::ExtendedColorType::Rgb8,
            )
            .map_err(|e| RenderError::ImageEncode {
                path: path.clone(),
                message: e.to_string(),
            })?;
        w.flush().map_err(|e| RenderError::io(&path, e))?;
        let file = w
            .into_inner()
            .map_err(|e| RenderError::io(&path, e.into_error()))?;
        self.bytes += file
            .metadata()
            .map_err(|e| RenderError::io(&path, e))?
            .len();
        self.frames += 1;
        Ok(())
    }

    fn finish(&mut self) -> Result<WriteSummary, RenderError> {
        self.finish_inner()
    }

    fn frames_pushed(&self) -> u64 {
        self.frames
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_names() {
        assert_eq!(frame_file_name(7), "frame_00007.png");
        assert!(is_frame_file("frame_00007.png"));
        assert!(is_frame_file("frame_123456.png"));
        assert!(!is_frame_file("frame_.png"));
        assert!(!is_frame_file("notes.txt"));
    }
}
