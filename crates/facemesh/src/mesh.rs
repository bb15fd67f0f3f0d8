//! The face mesh's crop (a rotated square around the face) and its 468 landmarks.

use serde::{Deserialize, Serialize};

use crate::detect::FaceBox;
use crate::image_ops::Affine;

/// The landmark model's input size.
pub(crate) const MESH_SIZE: usize = 192;
/// Number of landmarks of the mesh.
pub const N_LANDMARKS: usize = 468;
/// MediaPipe's enlargement of the face box into the mesh's crop.
const ROI_SCALE: f32 = 1.5;

/// The eye-corner landmarks that set the crop's rotation (MediaPipe's
/// `face_landmark_landmarks_to_roi`: 33 is the outer corner of the eye on the image's left,
/// 263 of the other).
pub const EYE_OUTER: [usize; 2] = [33, 263];

/// The mesh's landmarks of one face.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct Landmarks {
    /// 468 points: x, y in source pixels, z (depth, same scale as x; negative towards the
    /// camera, relative to the face's centre).
    pub points: Vec<[f32; 3]>,
    /// The model's face-presence probability for this crop, in [0, 1].
    pub confidence: f32,
}

impl Landmarks {
    /// Point `i` in the image plane (`None` past the mesh's 468).
    #[must_use]
    pub fn xy(&self, i: usize) -> Option<[f32; 2]> {
        self.points.get(i).map(|p| [p[0], p[1]])
    }

    /// The roll of the face: angle of the line between the outer eye corners, radians
    /// (image coordinates, y down: positive is clockwise on screen).
    #[must_use]
    pub fn roll(&self) -> f32 {
        match (self.xy(EYE_OUTER[0]), self.xy(EYE_OUTER[1])) {
            (Some(a), Some(b)) => (b[1] - a[1]).atan2(b[0] - a[0]),
            _ => 0.0,
        }
    }
}

/// The region the mesh model looks at: a square of side `size` source pixels centred at
/// `(cx, cy)`, its axes rotated by `angle` (radians, y down).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Roi {
    /// Centre, source pixels.
    pub cx: f32,
    /// Centre, source pixels.
    pub cy: f32,
    /// Side, source pixels.
    pub size: f32,
    /// Rotation, radians.
    pub angle: f32,
}

impl Roi {
    /// MediaPipe's crop from a detection: the box centre, rotated by the line between the
    /// eyes, the long side enlarged 1.5×.
    #[must_use]
    pub fn from_detection(f: &FaceBox) -> Self {
        let [c0, c1] = f.center();
        let [l, r] = [f.keypoints[0], f.keypoints[1]];
        Roi {
            cx: c0,
            cy: c1,
            size: ROI_SCALE * f.w.max(f.h),
            angle: (r[1] - l[1]).atan2(r[0] - l[0]),
        }
    }

    /// MediaPipe's crop from the previous frame's landmarks: their bounding box's centre
    /// and long side × 1.5, rotated by the line between the outer eye corners.
    #[must_use]
    pub fn from_landmarks(lm: &Landmarks) -> Option<Self> {
        let (mut x0, mut y0, mut x1, mut y1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
        for p in &lm.points {
            x0 = x0.min(p[0]);
            x1 = x1.max(p[0]);
            y0 = y0.min(p[1]);
            y1 = y1.max(p[1]);
        }
        let size = ROI_SCALE * (x1 - x0).max(y1 - y0);
        (size.is_finite() && size > 1.0).then(|| Roi {
            cx: 0.5 * (x0 + x1),
            cy: 0.5 * (y0 + y1),
            size,
            angle: lm.roll(),
        })
    }

    /// Tensor pixel (u, v) of the 192×192 crop → source pixel.
    pub(crate) fn to_source(self) -> Affine {
        let k = self.size / MESH_SIZE as f32;
        let (s, c) = self.angle.sin_cos();
        let h = 0.5 * MESH_SIZE as f32 - 0.5;
        // x = cx + k (c (u − h) − s (v − h)), likewise y.
        Affine {
            a: k * c,
            b: -k * s,
            c: k * s,
            d: k * c,
            tx: self.cx - k * (c * h - s * h),
            ty: self.cy - k * (s * h + c * h),
        }
    }
}

/// The model's raw output (1404 values: x, y, z per landmark in crop pixels 0..192) mapped
/// into the source through `roi`.
pub(crate) fn project(raw: &[f32], roi: &Roi) -> Option<Vec<[f32; 3]>> {
    if raw.len() != 3 * N_LANDMARKS || !raw.iter().all(|v| v.is_finite()) {
        return None;
    }
    let m = roi.to_source();
    let k = roi.size / MESH_SIZE as f32;
    Some(
        raw.chunks_exact(3)
            .map(|p| {
                // Output coordinates are continuous (0 = the crop's left edge).
                let (x, y) = m.apply(p[0] - 0.5, p[1] - 0.5);
                [x, y, p[2] * k]
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roi_maps_the_crop_centre_and_axes() {
        let roi = Roi {
            cx: 100.0,
            cy: 50.0,
            size: 96.0,
            angle: std::f32::consts::FRAC_PI_2,
        };
        let m = roi.to_source();
        let (x, y) = m.apply(95.5, 95.5);
        assert!((x - 100.0).abs() < 1e-4 && (y - 50.0).abs() < 1e-4);
        // Rotated a quarter turn: the crop's +u axis points down the source (+y), half a
        // source pixel per crop pixel.
        let (x, y) = m.apply(97.5, 95.5);
        assert!(
            (x - 100.0).abs() < 1e-4 && (y - 51.0).abs() < 1e-4,
            "{x} {y}"
        );
    }

    #[test]
    fn roi_from_landmarks_is_their_box_enlarged() {
        let mut points = vec![[10.0, 20.0, 0.0]; N_LANDMARKS];
        points[0] = [30.0, 60.0, 0.0];
        points[EYE_OUTER[0]] = [12.0, 30.0, 0.0];
        points[EYE_OUTER[1]] = [28.0, 30.0, 0.0];
        let lm = Landmarks {
            points,
            confidence: 1.0,
        };
        let r = Roi::from_landmarks(&lm).unwrap();
        assert_eq!((r.cx, r.cy, r.size, r.angle), (20.0, 40.0, 60.0, 0.0));
        assert!(project(&[0.0; 5], &r).is_none());
        assert!(project(&[f32::NAN; 3 * N_LANDMARKS], &r).is_none());
    }
}
