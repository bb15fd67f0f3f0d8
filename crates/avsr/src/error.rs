//! The error type of the crate: every public function returns [`AvsrError`] instead of
//! panicking on bad input (missing or malformed files, shapes that disagree, bad parameters).

use std::path::PathBuf;

/// Errors of the AVSR experiment.
#[derive(Debug, thiserror::Error)]
pub enum AvsrError {
    /// A file or directory could not be read or written.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A text file (labels, align, lexicon, CSV dump, id list) is malformed.
    #[error("{}:{line}: {msg}", .path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number (0: the file as a whole).
        line: usize,
        /// What is wrong.
        msg: String,
    },
    /// A word of a transcription or of the grammar is not in the lexicon.
    #[error("word `{0}` is not in the lexicon")]
    UnknownWord(String),
    /// A phone name is not one of the project's phone set.
    #[error("unknown phone `{0}`")]
    UnknownPhone(String),
    /// Lengths that must agree do not (frames of audio, visual and labels, dimensions, ...).
    #[error("{what}: expected {expected}, got {got}")]
    Mismatch {
        /// What was compared.
        what: String,
        /// Required value.
        expected: usize,
        /// Found value.
        got: usize,
    },
    /// A parameter outside its domain (SNR not finite, empty SNR list, stream weight out of
    /// range, too few babble sources, ...).
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
    /// Nothing to work on.
    #[error("empty data: {0}")]
    EmptyData(String),
    /// The visual parameters of a system were requested but are not available.
    #[error("visual parameters of system {system} are missing: {reason}")]
    MissingVisual {
        /// System name.
        system: String,
        /// Why.
        reason: String,
    },
    /// An utterance failed (wraps the cause with the utterance id).
    #[error("utterance {id}: {source}")]
    Utterance {
        /// Utterance id.
        id: String,
        /// Cause.
        #[source]
        source: Box<AvsrError>,
    },
    /// Audio decoding / MFCC error.
    #[error(transparent)]
    Audio(#[from] mouthsync_audio::AudioError),
    /// HMM engine / training error.
    #[error(transparent)]
    Hmm(#[from] mouthsync_hmm::HmmError),
    /// Plotting failed.
    /// A [`crate::experiment::VisualEstimator`] failed on an utterance.
    #[error("{system} could not estimate the visual parameters: {reason}")]
    Estimation {
        /// Row label of the system.
        system: String,
        /// Why.
        reason: String,
    },

    #[error("plot: {0}")]
    Plot(String),
}

impl AvsrError {
    /// I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        AvsrError::Io {
            path: path.into(),
            source,
        }
    }

    /// Parse error in `path` at `line`.
    pub fn parse(path: impl Into<PathBuf>, line: usize, msg: impl Into<String>) -> Self {
        AvsrError::Parse {
            path: path.into(),
            line,
            msg: msg.into(),
        }
    }

    /// Wraps `self` with the id of the utterance it happened in.
    pub fn in_utterance(self, id: &str) -> Self {
        AvsrError::Utterance {
            id: id.to_string(),
            source: Box::new(self),
        }
    }
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, AvsrError>;

impl From<mouthsync_phonetics::PhoneticsError> for AvsrError {
    fn from(e: mouthsync_phonetics::PhoneticsError) -> Self {
        use mouthsync_phonetics::PhoneticsError as P;
        match e {
            P::Io { path, source } => AvsrError::Io { path, source },
            P::Parse { path, line, msg } => AvsrError::Parse { path, line, msg },
            P::UnknownWord(w) => AvsrError::UnknownWord(w),
            P::UnknownPhone(p) => AvsrError::UnknownPhone(p),
            P::Invalid(m) => AvsrError::InvalidParameter(m),
        }
    }
}

impl From<mouthsync_data::DataError> for AvsrError {
    fn from(e: mouthsync_data::DataError) -> Self {
        use mouthsync_data::DataError as D;
        match e {
            D::Io { path, source } => AvsrError::Io { path, source },
            D::Parse { path, line, msg } => AvsrError::Parse { path, line, msg },
            D::BadFile { path, msg } => AvsrError::Parse { path, line: 0, msg },
            shape @ D::Shape { .. } => AvsrError::InvalidParameter(shape.to_string()),
        }
    }
}
