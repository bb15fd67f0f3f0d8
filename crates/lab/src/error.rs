//! The lab's error: a request or value it cannot use, or the face's (files, corpora, the
//! analysis and the crates below), kept with its source.

use std::path::PathBuf;

/// Errors of the reproduction (the study has its own, [`crate::study::StudyError`]).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A value or request that cannot be used, said in the message.
    #[error("{0}")]
    Invalid(String),
    /// A file, the face, the analysis or a crate below them.
    #[error(transparent)]
    Face(#[from] mouthsync_face::Error),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        mouthsync_face::Error::io(path, source).into()
    }
    pub fn bad_file(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        mouthsync_face::Error::bad_file(path, msg).into()
    }
    /// A value or request that cannot be used, said in `msg`.
    pub fn invalid(msg: String) -> Self {
        Error::Invalid(msg)
    }
    /// Line `line` of `path` does not parse, as `msg` says.
    pub fn parse(path: impl Into<PathBuf>, line: usize, msg: impl Into<String>) -> Self {
        mouthsync_face::Error::parse(path, line, msg).into()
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
