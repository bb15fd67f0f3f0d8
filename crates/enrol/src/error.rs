//! The crate's error type.

use std::path::PathBuf;

/// Everything enrolment and rendering can refuse.
#[derive(Debug, thiserror::Error)]
pub enum EnrolError {
    /// The image or video has no face the detector finds (or the mesh is not confident of).
    #[error("{0}: no face found (a frontal face, eyes and mouth visible, is needed)")]
    NoFace(String),
    /// A face too small to animate.
    #[error("{what}: the face is {width:.0} px wide; at least {min} px are needed")]
    FaceTooSmall {
        /// The input.
        what: String,
        /// Its face width, pixels.
        width: f32,
        /// The least accepted.
        min: f32,
    },
    /// An image that cannot be read or decoded.
    #[error("cannot read image {path}: {reason}")]
    Image {
        /// The file.
        path: PathBuf,
        /// The decoder's message.
        reason: String,
    },
    /// A face file (or lip map) that is not one, is damaged, or is inconsistent.
    #[error("{0}")]
    File(#[from] mouthsync_files::FilesError),
    /// A face file whose contents disagree with themselves.
    #[error("{path}: not a usable face file: {reason}")]
    BadFace {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// Parameters of the wrong length or not finite.
    #[error("visual parameters: {0}")]
    Params(String),
    /// The face mesh failed.
    #[error("face mesh: {0}")]
    Mesh(#[from] mouthsync_facemesh::FaceMeshError),
    /// Decoding a video failed.
    #[error("{0}")]
    Video(#[from] mouthsync_video::VideoError),
    /// The encoder thread stopped without an error of its own.
    #[error("render: {0}")]
    Stopped(String),
    /// Writing the video failed.
    #[error("render: {0}")]
    Render(#[from] mouthsync_render::RenderError),
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, EnrolError>;
