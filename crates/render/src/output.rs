//! Shared pieces of the writers: the [`FrameSink`] trait, the summary, and
//! write-to-temporary-then-rename handling.

use std::fs::{self, File};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use image::RgbImage;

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

    /// Completes the output and moves it to its final path.
    ///
    /// # Errors
    /// [`RenderError::NoFrames`] if nothing was pushed (the temporary output is removed),
    /// encoder, mux or I/O errors, [`RenderError::Finished`] if called twice.
    fn finish(&mut self) -> Result<WriteSummary, RenderError>;

    /// Frames pushed so far.
    fn frames_pushed(&self) -> u64;
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// The temporary sibling name for `path`.
fn temp_sibling(path: &Path) -> Result<PathBuf, RenderError> {
    let name = path
        .file_name()
        .ok_or_else(|| RenderError::BadOutputPath {
            path: path.to_path_buf(),
            reason: "no file name".into(),
        })?
        .to_string_lossy()
        .into_owned();
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let temp = format!(".{name}.partial-{}-{n}", std::process::id());
    Ok(match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.join(temp),
        _ => PathBuf::from(temp),
    })
}

/// A file being written under a temporary name.
#[derive(Debug)]
pub(crate) struct PendingFile {
    final_path: PathBuf,
    temp_path: PathBuf,
    committed: bool,
}

impl PendingFile {
    /// Creates the temporary file for `path`.
    pub fn create(path: &Path) -> Result<(Self, File), RenderError> {
        if path.as_os_str().is_empty() {
            return Err(RenderError::BadOutputPath {
                path: path.to_path_buf(),
                reason: "empty path".into(),
            });
        }
        if path.is_dir() {
            return Err(RenderError::BadOutputPath {
                path: path.to_path_buf(),
                reason: "is a directory".into(),
            });
        }
        let temp_path = temp_sibling(path)?;
        let file = File::create(&temp_path).map_err(|e| RenderError::io(path, e))?;
        Ok((
            Self {
                final_path: path.to_path_buf(),
                temp_path,
                committed: false,
            },
            file,
        ))
    }

    pub fn final_path(&self) -> &Path {
        &self.final_path
    }

    /// Renames the temporary file to the final path.
    pub fn commit(&mut self) -> Result<(), RenderError> {
        fs::rename(&self.temp_path, &self.final_path)
            .map_err(|e| RenderError::io(&self.final_path, e))?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_file(&self.temp_path);
        }
    }
}

/// A directory being filled under a temporary name.
#[derive(Debug)]
pub(crate) struct PendingDir {
    final_path: PathBuf,
    temp_path: PathBuf,
    committed: bool,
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
        let temp_path = temp_sibling(path)?;
        fs::create_dir(&temp_path).map_err(|e| RenderError::io(path, e))?;
        Ok(Self {
            final_path: path.to_path_buf(),
            temp_path,
            committed: false,
        })
    }

    pub fn final_path(&self) -> &Path {
        &self.final_path
    }

    pub fn temp_path(&self) -> &Path {
        &self.temp_path
    }

    /// Moves the temporary directory into place (replacing an earlier sequence).
    pub fn commit(&mut self) -> Result<(), RenderError> {
        let fin = &self.final_path;
        if fin.exists() {
            // Only our own files are there (checked at creation); clear them.
            fs::remove_dir_all(fin).map_err(|e| RenderError::io(fin, e))?;
        }
        fs::rename(&self.temp_path, fin).map_err(|e| RenderError::io(fin, e))?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for PendingDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.temp_path);
        }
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

/// Flushes a buffered output file to disk and returns its size in bytes.
pub(crate) fn close_file(
    writer: std::io::BufWriter<File>,
    path: &Path,
) -> Result<u64, RenderError> {
    let file = writer
        .into_inner()
        .map_err(|e| RenderError::io(path, e.into_error()))?;
    file.sync_all().map_err(|e| RenderError::io(path, e))?;
    let bytes = file.metadata().map_err(|e| RenderError::io(path, e))?.len();
    Ok(bytes)
}
