//! The crate's error type.

use std::path::PathBuf;

/// What can go wrong writing an output or reading a checksummed file.
#[derive(Debug, thiserror::Error)]
pub enum FilesError {
    /// A file or directory could not be created, written, renamed or read.
    #[error("{path}: {source}")]
    Io {
        /// The path as given (or `standard output`).
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The output path names something that cannot be written as a file.
    #[error("{path}: cannot write the output there: {reason}")]
    BadOutput {
        /// The path as given.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// Standard output is closed, so text meant for it would be lost.
    #[error("standard output is closed: nowhere to write the output (give -o FILE)")]
    StdoutClosed,
    /// A checksummed file is of another kind or version, truncated or damaged.
    #[error("{path}: {msg}")]
    BadFile {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        msg: String,
    },
}

impl FilesError {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        FilesError::Io {
            path: path.into(),
            source,
        }
    }

    /// Whether this is a write to a pipe whose reader has gone (the reader wanted no more).
    #[must_use]
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, FilesError::Io { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe)
    }
}
