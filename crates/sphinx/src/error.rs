//! Errors of the Sphinx model reader and the decoders.

/// What can go wrong reading a Sphinx model or decoding with it.
#[derive(Debug, thiserror::Error)]
pub enum SphinxError {
    /// A model file is not what its format says.
    #[error("Sphinx model file `{file}`: {msg}")]
    Format { file: &'static str, msg: String },
    /// The files of a model disagree (counts, dimensions).
    #[error("Sphinx model: {0}")]
    Inconsistent(String),
    /// A phone name the model does not have.
    #[error("unknown phone `{0}`")]
    UnknownPhone(String),
    /// A decoding request that cannot be met (nothing to decode, no path through the graph).
    #[error("{0}")]
    Decode(String),
}

pub type Result<T, E = SphinxError> = std::result::Result<T, E>;
