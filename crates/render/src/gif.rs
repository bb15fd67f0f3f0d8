//! Animated GIF output (image's `GifEncoder`: NeuQuant palette per frame, loops forever).

use mouthsync_files::OutputFile;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::{Arc, Mutex};

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbImage};

use crate::error::RenderError;
use crate::output::{check_frame_size, close_file, FrameSink, PendingFile, WriteSummary};

/// A writer the GIF encoder owns while the file stays reachable for flushing and
/// error checks after the encoder has written its trailer.
#[derive(Clone)]
struct Shared(Arc<Mutex<Option<BufWriter<OutputFile>>>>);

impl Write for Shared {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let mut guard = self
            .0
            .lock()
            .map_err(|_| std::io::Error::other("poisoned writer"))?;
        match guard.as_mut() {
            Some(w) => w.write(buf),
            None => Err(std::io::Error::other("writer closed")),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        let mut guard = self
            .0
            .lock()
            .map_err(|_| std::io::Error::other("poisoned writer"))?;
        match guard.as_mut() {
            Some(w) => w.flush(),
            None => Ok(()),
        }
    }
}

/// Streaming animated-GIF writer.
pub struct GifWriter {
    pending: PendingFile,
    file: Shared,
    encoder: Option<GifEncoder<Shared>>,
    fps: f64,
    size: Option<(u32, u32)>,
    frames: u64,
    finished: bool,
}

impl std::fmt::Debug for GifWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GifWriter")
            .field("path", &self.pending.final_path())
            .field("fps", &self.fps)
            .field("frames", &self.frames)
            .finish_non_exhaustive()
    }
}

impl GifWriter {
    /// Opens `path` for a GIF at `fps`. `speed` (1..=30, default 10) trades palette
    /// quality for encoding time.
    ///
    /// # Errors
    /// [`RenderError::InvalidConfig`] for a bad fps or speed; [`RenderError::Io`] /
    /// [`RenderError::BadOutputPath`] if the file cannot be created.
    pub fn create(path: &Path, fps: f64, speed: Option<i32>) -> Result<Self, RenderError> {
        if !(fps.is_finite() && (0.1..=100.0).contains(&fps)) {
            return Err(RenderError::InvalidConfig(format!(
                "GIF frame rate {fps} outside 0.1..=100"
            )));
        }
        let speed = speed.unwrap_or(10);
        if !(1..=30).contains(&speed) {
            return Err(RenderError::InvalidConfig(format!(
                "GIF speed {speed} outside 1..=30"
            )));
        }
        let (pending, file) = PendingFile::create(path)?;
        let shared = Shared(Arc::new(Mutex::new(Some(BufWriter::new(file)))));
        let mut encoder = GifEncoder::new_with_speed(shared.clone(), speed);
        encoder
            .set_repeat(Repeat::Infinite)
            .map_err(|e| RenderError::ImageEncode {
                path: path.to_path_buf(),
                message: e.to_string(),
            })?;
        Ok(Self {
            pending,
            file: shared,
            encoder: Some(encoder),
            fps,
            size: None,
            frames: 0,
            finished: false,
        })
    }

    /// Delay of frame `k` in centiseconds, so that the accumulated time stays exact.
    fn delay_cs(&self, k: u64) -> u32 {
        let at = |k: u64| (k as f64 * 100.0 / self.fps).round() as u64;
        (at(k + 1) - at(k)).max(1) as u32
    }

    /// Writes the trailer and renames the file into place.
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
        // Dropping the encoder writes the GIF trailer.
        drop(self.encoder.take());
        if self.frames == 0 {
            return Err(RenderError::NoFrames);
        }
        let path = self.pending.final_path().to_path_buf();
        let writer = self
            .file
            .0
            .lock()
            .map_err(|_| RenderError::io(&path, std::io::Error::other("poisoned writer")))?
            .take();
        let Some(writer) = writer else {
            return Err(RenderError::Finished);
        };
        let bytes = close_file(writer, &path)?;
        Ok(WriteSummary::without_audio(
            path,
            self.frames,
            self.fps,
            bytes,
        ))
    }
}

impl FrameSink for GifWriter {
    fn push(&mut self, frame: &RgbImage) -> Result<(), RenderError> {
        if self.finished {
            return Err(RenderError::Finished);
        }
        let size = check_frame_size(&mut self.size, frame)?;
        if size.0 == 0 || size.1 == 0 || size.0 > 65_535 || size.1 > 65_535 {
            return Err(RenderError::InvalidDimensions {
                width: size.0,
                height: size.1,
                reason: "GIF frames must be 1..=65535 pixels wide and high".into(),
            });
        }
        let delay = Delay::from_numer_denom_ms(self.delay_cs(self.frames) * 10, 1);
        let rgba = image::DynamicImage::ImageRgb8(frame.clone()).into_rgba8();
        let encoder = self.encoder.as_mut().ok_or(RenderError::Finished)?;
        encoder
            .encode_frame(Frame::from_parts(rgba, 0, 0, delay))
            .map_err(|e| RenderError::ImageEncode {
                path: self.pending.final_path().to_path_buf(),
                message: e.to_string(),
            })?;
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
