//! The lab's error: its own failures (a corpus, a store, a request it cannot use), or the face's
//! and the lower crates' below it, kept with their source.

use std::path::PathBuf;

/// Errors of the reproduction (the study has its own, [`crate::study::StudyError`]).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A corpus, store or result file that is not what it should be.
    #[error("{path}: {msg}")]
    BadFile { path: PathBuf, msg: String },
    /// Line `line` of a text file (labels, cues, a manifest) does not parse.
    #[error("{path}: line {line}: {msg}")]
    Parse {
        path: PathBuf,
        line: usize,
        msg: String,
    },
    /// A value or request that cannot be used, said in the message.
    #[error("{0}")]
    Invalid(String),
    /// The face, the analysis or a crate below them.
    #[error(transparent)]
    Face(#[from] mouthsync_face::Error),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
    pub fn bad_file(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        Error::BadFile {
            path: path.into(),
            msg: msg.into(),
        }
    }
    /// A value or request that cannot be used, said in `msg`.
    pub fn invalid(msg: String) -> Self {
        Error::Invalid(msg)
    }
    /// Line `line` of `path` does not parse, as `msg` says.
    pub fn parse(path: impl Into<PathBuf>, line: usize, msg: impl Into<String>) -> Self {
        Error::Parse {
            path: path.into(),
            line,
            msg: msg.into(),
        }
    }
}

/// The crates below, through the face's error (which keeps each one's own).
macro_rules! through_face {
    ($($t:ty),*) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                Error::Face(e.into())
            }
        }
    )*};
}
through_face!(
    mouthsync_lipsync::Error,
    mouthsync_video::VideoError,
    mouthsync_data::DataError,
    mouthsync_files::FilesError,
    mouthsync_phonetics::PhoneticsError,
    mouthsync_models::ModelError,
    mouthsync_audio::AudioError,
    mouthsync_hmm::HmmError
);
