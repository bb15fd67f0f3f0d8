//! # mouthsync-facemesh
//!
//! A face tracker for any frontal face: MediaPipe's BlazeFace detector and its 468-point
//! face mesh (the TFLite files of the `mediapipe` 0.10.14 wheel, Apache-2.0, bundled under
//! `assets/mediapipe/`), run by a small interpreter of our own (the `tflite` module's docs
//! say why not tract: it has neither `DEQUANTIZE` nor `PRELU`), and tracked through a clip the way MediaPipe's own pipeline
//! does it.
//!
//! * [`FaceMesh::detect`]: the best face of a frame, a [`FaceBox`] with six keypoints.
//! * [`FaceMesh::landmarks`]: the 468 landmarks of the face in a box, in source pixels, and
//!   the model's face-presence confidence.
//! * [`FaceMesh::track`]: a clip: detection on the first frame and whenever the face is lost,
//!   otherwise a crop from the previous frame's landmarks (rotated by the eye line, 1.5× the
//!   landmarks' box), then a light temporal smoothing; per frame a [`FaceFrame`].
//! * [`mouth`]: the lip contours and a [`mouthsync_video::MouthBox`] framed as the
//!   colour tracker of `mouthsync-video` frames GRID's s1.
//!
//! Never panics on bad input: errors are [`FaceMeshError`]; a frame without a face is
//! `None` or a low confidence, not an error.
//!
//! ```no_run
//! use mouthsync_facemesh::{mouth, FaceMesh};
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let frames = mouthsync_video::decode_mp4(std::path::Path::new("clip.mp4"))?.frames;
//! let track = FaceMesh::load_bundled()?.track(&frames)?;
//! let lost = track.iter().filter(|f| f.lost).count();
//! let boxes = mouth::mouth_boxes(&track, &mouth::MouthFraming::default());
//! let crops: Vec<_> = frames
//!     .iter()
//!     .zip(boxes.iter().flatten())
//!     .map(|(f, b)| mouthsync_video::crop(f, b, 64, 40))
//!     .collect();
//! # Ok(())
//! # }
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod error;
mod flat;
mod tflite;

pub use error::{FaceMeshError, Result};
pub mod detect;
mod image_ops;
pub mod mesh;
pub mod mouth;
pub mod track;

pub use detect::FaceBox;
pub use mesh::{Landmarks, Roi, N_LANDMARKS};
pub use track::{FaceFrame, TrackConfig};

use std::path::Path;

use image::RgbImage;

use crate::detect::{decode, detector_input, letterbox};
use crate::image_ops::sample_clamped;
use crate::mesh::{project, MESH_SIZE};
use crate::tflite::Graph;

/// The bundled detector (`assets/mediapipe/face_detection_short_range.tflite`).
pub static DETECTOR_TFLITE: &[u8] =
    include_bytes!("../../../assets/mediapipe/face_detection_short_range.tflite");
/// The bundled face mesh (`assets/mediapipe/face_landmark.tflite`).
pub static MESH_TFLITE: &[u8] = include_bytes!("../../../assets/mediapipe/face_landmark.tflite");

/// The detector and the mesh model, loaded once (a few ms) and reused for every frame.
#[derive(Clone, Debug)]
pub struct FaceMesh {
    detector: Graph,
    mesh: Graph,
    /// Detections below this score are ignored (MediaPipe's default 0.5).
    pub min_detection_score: f32,
}

fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + (-x.clamp(-100.0, 100.0)).exp())
}

fn check_image(img: &RgbImage) -> Result<()> {
    let (width, height) = img.dimensions();
    if width == 0 || height == 0 {
        return Err(FaceMeshError::EmptyImage { width, height });
    }
    Ok(())
}

impl FaceMesh {
    /// The models compiled into the binary.
    ///
    /// # Errors
    /// Only if the bundled files were damaged at build time ([`FaceMeshError::BadModel`]).
    pub fn load_bundled() -> Result<Self> {
        Self::from_bytes(DETECTOR_TFLITE, MESH_TFLITE)
    }

    /// The models from two TFLite files' bytes (the same graphs as the bundled ones, or
    /// others with the same inputs and outputs).
    ///
    /// # Errors
    /// [`FaceMeshError::BadModel`], [`FaceMeshError::Unsupported`] or
    /// [`FaceMeshError::Shape`] for a file this interpreter cannot run or whose input and
    /// outputs are not the detector's (1×128×128×3 → 896×16, 896) and the mesh's
    /// (1×192×192×3 → 1404, 1).
    pub fn from_bytes(detector: &[u8], mesh: &[u8]) -> Result<Self> {
        let detector = Graph::from_bytes(detector)?;
        let mesh = Graph::from_bytes(mesh)?;
        if detector.input_shape() != [1, detect::DET_SIZE, detect::DET_SIZE, 3] {
            return Err(FaceMeshError::Shape(
                "the detector's input is not 1×128×128×3".into(),
            ));
        }
        if mesh.input_shape() != [1, MESH_SIZE, MESH_SIZE, 3] {
            return Err(FaceMeshError::Shape(
                "the mesh's input is not 1×192×192×3".into(),
            ));
        }
        Ok(FaceMesh {
            detector,
            mesh,
            min_detection_score: 0.5,
        })
    }

    /// The models from two files.
    ///
    /// # Errors
    /// [`FaceMeshError::Io`] when a file cannot be read; otherwise as [`Self::from_bytes`].
    pub fn from_paths(detector: &Path, mesh: &Path) -> Result<Self> {
        let read = |p: &Path| {
            std::fs::read(p).map_err(|source| FaceMeshError::Io {
                path: p.to_path_buf(),
                source,
            })
        };
        Self::from_bytes(&read(detector)?, &read(mesh)?)
    }

    /// The most confident face of `img`, or `None` when no face scores
    /// [`Self::min_detection_score`].
    ///
    /// # Errors
    /// [`FaceMeshError::EmptyImage`]; [`FaceMeshError::Shape`] if the detector's outputs are
    /// not 896 anchors (a foreign model given to [`Self::from_bytes`]).
    pub fn detect(&self, img: &RgbImage) -> Result<Option<FaceBox>> {
        check_image(img)?;
        let map = letterbox(img.width(), img.height());
        let out = self.detector.run(detector_input(img, &map))?;
        let [reg, scores] = &out[..] else {
            return Err(FaceMeshError::Shape(
                "the detector does not have two outputs".into(),
            ));
        };
        if reg.len() != 896 * 16 || scores.len() != 896 {
            return Err(FaceMeshError::Shape(
                "the detector's outputs are not 896 anchors".into(),
            ));
        }
        Ok(decode(reg, scores, self.min_detection_score, &map))
    }

    /// The landmarks of the face detected as `face`.
    ///
    /// # Errors
    /// As [`Self::landmarks_in`].
    pub fn landmarks(&self, img: &RgbImage, face: &FaceBox) -> Result<Landmarks> {
        self.landmarks_in(img, &Roi::from_detection(face))
    }

    /// The landmarks of the face in the crop `roi`. A crop with no face gives landmarks
    /// all the same (the model always answers) with a low [`Landmarks::confidence`].
    ///
    /// # Errors
    /// [`FaceMeshError::EmptyImage`]; [`FaceMeshError::Shape`] if the mesh's outputs are not
    /// 468 × 3 and one value.
    pub fn landmarks_in(&self, img: &RgbImage, roi: &Roi) -> Result<Landmarks> {
        check_image(img)?;
        let map = roi.to_source();
        let mut t = Vec::with_capacity(MESH_SIZE * MESH_SIZE * 3);
        for v in 0..MESH_SIZE {
            for u in 0..MESH_SIZE {
                let (x, y) = map.apply(u as f32, v as f32);
                t.extend(sample_clamped(img, x, y).iter().map(|&c| c / 255.0));
            }
        }
        let out = self.mesh.run(t)?;
        let bad = || FaceMeshError::Shape("the mesh's outputs are not 1404 and 1 values".into());
        let [raw, flag] = &out[..] else {
            return Err(bad());
        };
        let &[logit] = &flag[..] else {
            return Err(bad());
        };
        let points = project(raw, roi).ok_or_else(bad)?;
        // A non-finite logit (it never is on a real model) counts as no face.
        let confidence = if logit.is_finite() {
            sigmoid(logit)
        } else {
            0.0
        };
        Ok(Landmarks { points, confidence })
    }
}
