//! The crate's error type.

/// Everything that can go wrong while loading a model or running it.
///
/// A frame without a face is not an error: [`crate::FaceMesh::detect`] answers `None` and
/// the landmarks carry a low confidence.
#[derive(Debug, thiserror::Error)]
pub enum FaceMeshError {
    /// The model bytes are not a TFLite flatbuffer this reader understands (truncated,
    /// an offset out of range, a missing table).
    #[error("not a readable TFLite model: {0}")]
    BadModel(String),
    /// The model uses an operator (or an option of one) the interpreter does not run.
    #[error("TFLite operator not supported: {0}")]
    Unsupported(String),
    /// The model's declared shapes disagree with what its operators compute.
    #[error("shape mismatch in the model: {0}")]
    Shape(String),
    /// An image with no pixels.
    #[error("empty image ({width}x{height})")]
    EmptyImage {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// Reading a model file from a path failed.
    #[error("cannot read model {path}: {source}")]
    Io {
        /// The file.
        path: std::path::PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, FaceMeshError>;
