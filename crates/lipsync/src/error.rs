//! The lip-sync library's error type: every failure names the file (or item) and the problem.

use std::path::PathBuf;

/// Errors of the lip-sync library. The crates below have their own typed errors, wrapped here.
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
    /// Samples that are NaN or infinite (a float WAV or a caller's buffer).
    #[error("audio contains NaN or infinite samples")]
    NonFiniteAudio,
    /// Dialog text with no word to align (none given is no constraint).
    #[error("the dialog text has no words")]
    EmptyDialog,
    /// Dialog text given to an analyser built without a lexicon and aligner for it.
    #[error("dialog text needs a forced aligner and a lexicon")]
    NoDialogTools,
    /// A model that cannot drive lip sync (the articulators come from an AVAM).
    #[error("lip-sync cues and tracks need an AVAM model (articulator posteriors); this model is {kind}")]
    NotAnAvam { kind: &'static str },
    /// The speaker-independent phone recogniser failed (`what`: which step).
    #[error("{what}: {source}")]
    Recogniser {
        what: &'static str,
        #[source]
        source: mouthsync_sphinx::SphinxError,
    },
    /// The AVAM's inversion of a recording failed.
    #[error("inversion: {0}")]
    Inversion(#[source] mouthsync_models::ModelError),
    /// A model the library reads or runs is inconsistent.
    #[error(transparent)]
    Model(mouthsync_models::ModelError),
    /// An argument or setting out of its range (the message says which and why).
    #[error("{0}")]
    Invalid(String),
    #[error(transparent)]
    Output(mouthsync_files::FilesError),
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// A recogniser failure at step `what`.
    pub fn recogniser(what: &'static str) -> impl FnOnce(mouthsync_sphinx::SphinxError) -> Self {
        move |source| Error::Recogniser { what, source }
    }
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

impl From<mouthsync_models::ModelError> for Error {
    fn from(e: mouthsync_models::ModelError) -> Self {
        match e {
            mouthsync_models::ModelError::Hmm(h) => Error::Hmm(h),
            other => Error::Model(other),
        }
    }
}
