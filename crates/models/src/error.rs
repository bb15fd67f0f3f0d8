//! Errors of model training and inversion.

#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error(transparent)]
    Hmm(#[from] mouthsync_hmm::HmmError),
    #[error("no training data: {0}")]
    NoData(String),
    #[error("utterance {id}: {msg}")]
    BadUtterance { id: String, msg: String },
    #[error("{0}")]
    Invalid(String),
}

pub type Result<T, E = ModelError> = std::result::Result<T, E>;
