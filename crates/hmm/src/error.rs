//! Typed errors of the crate.
//!
//! Every public entry point validates its input and returns one of these
//! instead of panicking: malformed shapes, non-finite numbers (reported with
//! the frame index so a corrupt feature file can be located), graphs whose
//! end cannot be reached, and empty training data.

/// Errors of GMM / HMM construction, inference, training and alignment.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HmmError {
    /// Two sizes that must agree do not (feature dimension, vector length, ...).
    #[error("dimension mismatch in {what}: expected {expected}, got {got}")]
    DimensionMismatch {
        /// What was being checked.
        what: &'static str,
        /// Size required.
        expected: usize,
        /// Size found.
        got: usize,
    },
    /// No path through the graph explains the observations: at `frame` no
    /// state survived (time constraints, impossible emissions, beam), or, when
    /// `frame == n_frames`, no surviving state can exit at the last frame.
    #[error("no path through the state graph: nothing survives at frame {frame} of {n_frames}")]
    NoPath {
        /// First frame at which the search died (`n_frames` = end unreachable).
        frame: usize,
        /// Number of frames of the utterance.
        n_frames: usize,
    },
    /// Nothing to work on (zero frames, no utterances, no segments, ...).
    #[error("empty data: {0}")]
    EmptyData(&'static str),
    /// A NaN or infinite value where a finite number is required.
    #[error("non-finite value in {what} at frame {frame}, index {index}")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// Frame (or row / component) index.
        frame: usize,
        /// Dimension (or column) index within the frame.
        index: usize,
    },
    /// An id refers past the end of a table (state, emitter, phone, ...).
    #[error("index out of range in {what}: {index} >= {len}")]
    IndexOutOfRange {
        /// Which table.
        what: &'static str,
        /// Offending index.
        index: usize,
        /// Size of the table.
        len: usize,
    },
    /// A parameter outside its domain (negative variance, zero weights, ...).
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
    /// A word segment of an utterance is malformed.
    #[error("invalid segment {segment}: {reason}")]
    InvalidSegment {
        /// Segment index within the utterance.
        segment: usize,
        /// Human readable reason.
        reason: String,
    },
    /// An error that happened while processing one utterance of a corpus.
    #[error("utterance {utterance}: {source}")]
    Utterance {
        /// Utterance index within the corpus slice.
        utterance: usize,
        /// Underlying error.
        #[source]
        source: Box<HmmError>,
    },
}

impl HmmError {
    /// Wraps `self` with the index of the utterance it happened in.
    pub fn in_utterance(self, utterance: usize) -> Self {
        HmmError::Utterance {
            utterance,
            source: Box::new(self),
        }
    }

    /// True for [`HmmError::NoPath`], also when wrapped in
    /// [`HmmError::Utterance`].
    pub fn is_no_path(&self) -> bool {
        match self {
            HmmError::NoPath { .. } => true,
            HmmError::Utterance { source, .. } => source.is_no_path(),
            _ => false,
        }
    }
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, HmmError>;
