//! The error of the face and the lab: the lip-sync library's (files, audio, models, the
//! analysis), or a video's.

use std::path::PathBuf;

/// Errors of the face and the lab.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Lipsync(#[from] mouthsync_lipsync::Error),
    #[error(transparent)]
    Video(#[from] mouthsync_video::VideoError),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        mouthsync_lipsync::Error::io(path, source).into()
    }
    pub fn bad_file(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        mouthsync_lipsync::Error::bad_file(path, msg).into()
    }
    /// A value or request that cannot be used, said in `msg`.
    pub fn invalid(msg: String) -> Self {
        mouthsync_lipsync::Error::Invalid(msg).into()
    }
    /// Line `line` of `path` does not parse, as `msg` says.
    pub fn parse(path: impl Into<PathBuf>, line: usize, msg: impl Into<String>) -> Self {
        mouthsync_lipsync::Error::Parse {
            path: path.into(),
            line,
            msg: msg.into(),
        }
        .into()
    }
}

/// The lower crates' errors, through the lip-sync library's.
macro_rules! through_lipsync {
    ($($t:ty),*) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Self {
                mouthsync_lipsync::Error::from(e).into()
            }
        }
    )*};
}
through_lipsync!(
    mouthsync_data::DataError,
    mouthsync_files::FilesError,
    mouthsync_phonetics::PhoneticsError,
    mouthsync_models::ModelError,
    mouthsync_audio::AudioError,
    mouthsync_hmm::HmmError
);
