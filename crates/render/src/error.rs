//! The crate's error type.

use std::path::PathBuf;

/// Everything that can go wrong while compositing or writing a video.
///
/// No function of this crate panics on bad input; every failure (an unwritable path, an
/// encoder that refuses its input, a corrupt asset file, an empty frame list) comes back
/// as one of these.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// A file or directory could not be created, written, renamed or read.
    #[error("I/O error on {path}: {source}")]
    Io {
        /// The path involved.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The output path cannot be used (e.g. it names an existing directory where a
    /// file is wanted, or a non-empty directory of foreign files).
    #[error("unusable output path {path}: {reason}")]
    BadOutputPath {
        /// The path.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// Standard output (`-`) is closed.
    #[error(transparent)]
    Output(mouthsync_files::FilesError),
    /// `finish()` was called without any frame having been pushed.
    #[error("no frames were written")]
    NoFrames,
    /// A pushed frame does not have the size of the first one / of the configuration.
    #[error("frame size {got:?} does not match the stream's {expected:?}")]
    FrameSize {
        /// Size the stream was opened with.
        expected: (u32, u32),
        /// Size of the offending frame.
        got: (u32, u32),
    },
    /// Dimensions the encoder cannot take (zero, odd for 4:2:0, too large).
    #[error("invalid video dimensions {width}x{height}: {reason}")]
    InvalidDimensions {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
        /// Why.
        reason: String,
    },
    /// A configuration value is out of range (frame rate, bitrate, ...).
    #[error("invalid configuration: {0}")]
    InvalidConfig(String),
    /// The audio given for the soundtrack is unusable (empty, non-finite, bad rate).
    #[error("invalid audio: {0}")]
    InvalidAudio(String),
    /// The H.264 encoder or decoder failed.
    #[error("H.264 codec error: {0}")]
    VideoCodec(String),
    /// The AAC encoder failed.
    #[error("AAC encoder error: {0}")]
    AudioCodec(String),
    /// The MP4 muxer rejected a sample or failed to finalise.
    #[error("MP4 mux error: {0}")]
    Mux(String),
    /// Encoding a PNG or GIF failed.
    #[error("image encoding error on {path}: {message}")]
    ImageEncode {
        /// The file being written.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
    /// The writer was already finished.
    #[error("the writer is already finished")]
    Finished,
    /// A Poisson mask is unusable (empty, touching the grid border, wrong size).
    #[error("invalid mask: {0}")]
    InvalidMask(String),
    /// The sparse solver failed (should not happen for a valid mask).
    #[error("Poisson solver error: {0}")]
    Solver(String),
    /// A paste region falls (partly) outside the destination image.
    #[error("region at ({x}, {y}) of size {width}x{height} is outside the {dst_width}x{dst_height} image")]
    OutOfBounds {
        /// Left edge of the region.
        x: i64,
        /// Top edge of the region.
        y: i64,
        /// Region width.
        width: u32,
        /// Region height.
        height: u32,
        /// Destination width.
        dst_width: u32,
        /// Destination height.
        dst_height: u32,
    },
    /// Face assets are corrupt, of another version, or internally inconsistent.
    #[error("invalid face assets: {0}")]
    Assets(String),
    /// Building the assets failed: no usable clip / blink / jaw frames were found.
    #[error("cannot build face assets: {0}")]
    BuildAssets(String),
    /// Reading or tracking a training video failed.
    #[error(transparent)]
    Video(#[from] mouthsync_video::VideoError),
    /// Reading or resampling audio failed.
    #[error(transparent)]
    Audio(#[from] mouthsync_audio::AudioError),
}

impl RenderError {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }
}

impl From<mouthsync_files::FilesError> for RenderError {
    fn from(e: mouthsync_files::FilesError) -> Self {
        use mouthsync_files::FilesError as F;
        match e {
            F::Io { path, source } => RenderError::Io { path, source },
            F::BadOutput { path, reason } => RenderError::BadOutputPath { path, reason },
            F::BadFile { path, msg } => RenderError::Assets(format!("{}: {msg}", path.display())),
            other => RenderError::Output(other),
        }
    }
}
