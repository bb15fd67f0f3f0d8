//! # mouthsync-enrol
//!
//! Any face as the talking face (issue 32): `mouthsync enrol IMAGE|VIDEO -o FACE` makes a face
//! file ([`EnrolledFace`]) from one still portrait or a short video, and `animate --face FACE`
//! drives it with any speech through a [`Renderer`].
//!
//! * [`face`]: enrolment. The face mesh (`mouthsync-facemesh`) on the still, or tracked through
//!   the video: the landmarks with the mouth at rest, the frame they are on, for a video the
//!   head's pose and blinks in every frame and the inside of the open mouth.
//! * [`lipmap`]: the model's visual parameters (GRID s1's eigenlips) to landmark displacements,
//!   a linear map fitted once on s1's video and bundled.
//! * [`render`]: the displacements put on the face, scaled to its width, and the base frame
//!   warped triangle by triangle over the mesh ([`topology`]), the mouth's opening filled, at the
//!   input's own resolution.
//!
//! Bad input (no face, an unreadable image, a file that is not a face file) is an
//! [`EnrolError`], never a panic.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod error;
pub mod face;
pub mod geometry;
pub mod lipmap;
pub mod render;
#[allow(missing_docs)]
pub mod topology;

pub use error::{EnrolError, Result};
pub use face::{enrol_image, enrol_video, enrol_video_file, EnrolledFace, FACE_KIND};
pub use lipmap::LipMap;
pub use render::Renderer;

/// Reads a still portrait (PNG, JPEG or anything the `image` crate decodes) as RGB.
///
/// # Errors
/// [`EnrolError::Image`] naming the file when it cannot be read or decoded.
pub fn read_image(path: &std::path::Path) -> Result<image::RgbImage> {
    let img = image::ImageReader::open(path)
        .map_err(|e| EnrolError::Image {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?
        .with_guessed_format()
        .map_err(|e| EnrolError::Image {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?
        .decode()
        .map_err(|e| EnrolError::Image {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
    Ok(img.to_rgb8())
}
