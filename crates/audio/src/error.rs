//! The crate's single error type.
//!
//! Every failure on bad input is reported as an [`AudioError`]; nothing in this crate panics on
//! data it is given. Errors that arise while reading a file carry the file's path, so a message
//! such as `corpus/x.flac: truncated or corrupt audio stream (...)` tells the user *which* file is
//! bad. Errors that arise later, on samples in memory (too short, NaN, bad sample rate), carry an
//! optional path that [`AudioError::with_path`] fills in when the samples came from a file (as in
//! [`load_16k`](crate::load_16k)).

use std::path::{Path, PathBuf};

/// Everything that can go wrong while decoding, resampling or analysing audio.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AudioError {
    /// The file does not exist.
    #[error("{}: file not found", .path.display())]
    NotFound {
        /// The file asked for.
        path: PathBuf,
    },

    /// The file exists but could not be read (permissions, a directory, an I/O failure).
    #[error("{}: cannot read: {source}", .path.display())]
    Io {
        /// The file being read.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },

    /// The file has zero bytes.
    #[error("{}: file is empty (0 bytes)", .path.display())]
    EmptyFile {
        /// The empty file.
        path: PathBuf,
    },

    /// The bytes are not a container/codec this crate can decode (not audio at all, a text file
    /// renamed `.wav`, an unsupported codec, no audio track, ...).
    #[error("{}: not audio or unsupported format: {reason}", .path.display())]
    Unsupported {
        /// The offending file.
        path: PathBuf,
        /// What the decoder said.
        reason: String,
    },

    /// The format was recognised but the stream is damaged: it ends before its declared length,
    /// a frame fails its CRC/MD5, or a packet cannot be decoded.
    #[error("{}: truncated or corrupt audio stream: {reason}", .path.display())]
    Corrupt {
        /// The offending file.
        path: PathBuf,
        /// What was wrong.
        reason: String,
    },

    /// The audio decoded to zero samples.
    #[error("{}audio has zero length (no samples)", at(.path))]
    ZeroLength {
        /// The file the samples came from, when known.
        path: Option<PathBuf>,
    },

    /// The signal is shorter than one analysis window, so not a single feature frame exists.
    #[error(
        "{}audio too short: {samples} samples at {sample_rate} Hz, need at least {needed} \
         for one analysis window",
        at(.path)
    )]
    TooShort {
        /// The file the samples came from, when known.
        path: Option<PathBuf>,
        /// Number of samples given.
        samples: usize,
        /// Minimum number of samples (one window).
        needed: usize,
        /// Sample rate of the samples.
        sample_rate: u32,
    },

    /// A sample is NaN or infinite (possible in float WAV files or in caller-built buffers).
    #[error("{}non-finite sample value ({value}) at index {index}", at(.path))]
    NonFinite {
        /// The file the samples came from, when known.
        path: Option<PathBuf>,
        /// Index (in mono samples) of the first bad sample.
        index: usize,
        /// The bad value.
        value: f32,
    },

    /// The sample rate is 0, below [`MIN_SAMPLE_RATE`](crate::MIN_SAMPLE_RATE) or above
    /// [`MAX_SAMPLE_RATE`](crate::MAX_SAMPLE_RATE).
    #[error(
        "{}unsupported sample rate {rate} Hz (supported: {} to {} Hz)",
        at(.path),
        crate::MIN_SAMPLE_RATE,
        crate::MAX_SAMPLE_RATE
    )]
    UnsupportedSampleRate {
        /// The file the samples came from, when known.
        path: Option<PathBuf>,
        /// The rejected rate.
        rate: u32,
    },

    /// The samples are at a different rate from the one the analysis was configured for.
    #[error("{}sample rate is {actual} Hz but the analysis expects {expected} Hz", at(.path))]
    SampleRateMismatch {
        /// The file the samples came from, when known.
        path: Option<PathBuf>,
        /// Rate the configuration expects.
        expected: u32,
        /// Rate of the samples.
        actual: u32,
    },

    /// The resampler could not be built or failed.
    #[error("{}resampling failed: {reason}", at(.path))]
    Resample {
        /// The file the samples came from, when known.
        path: Option<PathBuf>,
        /// What the resampler said.
        reason: String,
    },

    /// An [`MfccConfig`](crate::MfccConfig) is inconsistent (e.g. more cepstra than channels).
    #[error("invalid MFCC configuration: {0}")]
    InvalidConfig(String),

    /// Features passed to a function have the wrong dimension.
    #[error("feature dimension mismatch: expected {expected}, got {actual}")]
    DimensionMismatch {
        /// Expected number of columns.
        expected: usize,
        /// Number of columns given.
        actual: usize,
    },
}

/// `"path: "` or nothing, for messages of errors whose path is optional.
fn at(path: &Option<PathBuf>) -> String {
    match path {
        Some(p) => format!("{}: ", p.display()),
        None => String::new(),
    }
}

impl AudioError {
    /// Attach `path` to an error that was raised on in-memory samples and has no path yet.
    /// Errors that already name a file are returned unchanged.
    #[must_use]
    pub fn with_path(mut self, file: &Path) -> Self {
        match &mut self {
            AudioError::ZeroLength { path }
            | AudioError::TooShort { path, .. }
            | AudioError::NonFinite { path, .. }
            | AudioError::UnsupportedSampleRate { path, .. }
            | AudioError::SampleRateMismatch { path, .. }
            | AudioError::Resample { path, .. }
                if path.is_none() =>
            {
                *path = Some(file.to_path_buf());
            }
            _ => {}
        }
        self
    }

    /// The file the error is about, if known.
    pub fn path(&self) -> Option<&Path> {
        match self {
            AudioError::NotFound { path }
            | AudioError::Io { path, .. }
            | AudioError::EmptyFile { path }
            | AudioError::Unsupported { path, .. }
            | AudioError::Corrupt { path, .. } => Some(path),
            AudioError::ZeroLength { path }
            | AudioError::TooShort { path, .. }
            | AudioError::NonFinite { path, .. }
            | AudioError::UnsupportedSampleRate { path, .. }
            | AudioError::SampleRateMismatch { path, .. }
            | AudioError::Resample { path, .. } => path.as_deref(),
            AudioError::InvalidConfig(_) | AudioError::DimensionMismatch { .. } => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_path_fills_only_missing_paths() {
        let e = AudioError::TooShort {
            path: None,
            samples: 10,
            needed: 400,
            sample_rate: 16_000,
        };
        assert_eq!(e.path(), None);
        assert!(e.to_string().starts_with("audio too short"), "{e}");
        let e = e.with_path(Path::new("a.wav"));
        assert_eq!(e.path(), Some(Path::new("a.wav")));
        assert!(e.to_string().starts_with("a.wav: audio too short"), "{e}");
        let e = e.with_path(Path::new("b.wav"));
        assert_eq!(e.path(), Some(Path::new("a.wav")));

        let e = AudioError::EmptyFile {
            path: PathBuf::from("c.wav"),
        }
        .with_path(Path::new("d.wav"));
        assert_eq!(e.to_string(), "c.wav: file is empty (0 bytes)");
    }
}
