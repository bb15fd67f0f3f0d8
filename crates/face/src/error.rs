//! The library's error type: every failure names the file (or item) and the problem.

use std::path::PathBuf;

/// Errors of the mouthsync library. Front-end crates have their own typed errors, wrapped here.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error(transparent)]
    Audio(#[from] mouthsync_audio::AudioError),
    #[error(transparent)]
    Video(#[from] mouthsync_video::VideoError),
    #[error(transparent)]
    Hmm(#[from] mouthsync_hmm::HmmError),
    #[error("{path}: line {line}: {msg}")]
    Parse {
        path: PathBuf,
        line: usize,
        msg: String,
    },
    #[error("{path}: {msg}")]
    BadFile { path: PathBuf, msg: String },
    #[error("word `{word}` is not in the lexicon")]
    UnknownWord { word: String },
    #[error("unknown phone `{0}`")]
    UnknownPhone(String),
    #[error("{0}")]
    Invalid(String),
    #[error(transparent)]
    Output(mouthsync_files::FilesError),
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
}

impl From<mouthsync_data::DataError> for Error {
    fn from(e: mouthsync_data::DataError) -> Self {
        use mouthsync_data::DataError as D;
        match e {
            D::Io { path, source } => Error::Io { path, source },
            D::BadFile { path, msg } => Error::BadFile { path, msg },
            D::Parse { path, line, msg } => Error::Parse { path, line, msg },
            shape @ D::Shape { .. } => Error::Invalid(shape.to_string()),
        }
    }
}

impl From<mouthsync_files::FilesError> for Error {
    fn from(e: mouthsync_files::FilesError) -> Self {
        use mouthsync_files::FilesError as F;
        match e {
            F::Io { path, source } => Error::Io { path, source },
            F::BadFile { path, msg } => Error::BadFile { path, msg },
            other => Error::Output(other),
        }
    }
}

impl From<mouthsync_phonetics::PhoneticsError> for Error {
    fn from(e: mouthsync_phonetics::PhoneticsError) -> Self {
        use mouthsync_phonetics::PhoneticsError as P;
        match e {
            P::Io { path, source } => Error::Io { path, source },
            P::Parse { path, line, msg } => Error::Parse { path, line, msg },
            P::UnknownWord(word) => Error::UnknownWord { word },
            P::UnknownPhone(p) => Error::UnknownPhone(p),
            P::Invalid(m) => Error::Invalid(m),
        }
    }
}

impl From<mouthsync_lipsync::Error> for Error {
    fn from(e: mouthsync_lipsync::Error) -> Self {
        use mouthsync_lipsync::Error as L;
        match e {
            L::Io { path, source } => Error::Io { path, source },
            L::Audio(a) => Error::Audio(a),
            L::Hmm(h) => Error::Hmm(h),
            L::Parse { path, line, msg } => Error::Parse { path, line, msg },
            L::BadFile { path, msg } => Error::BadFile { path, msg },
            L::UnknownWord { word } => Error::UnknownWord { word },
            L::UnknownPhone(p) => Error::UnknownPhone(p),
            L::Invalid(m) => Error::Invalid(m),
            L::Output(o) => Error::Output(o),
        }
    }
}

impl From<mouthsync_models::ModelError> for Error {
    fn from(e: mouthsync_models::ModelError) -> Self {
        mouthsync_lipsync::Error::from(e).into()
    }
}
