//! The head frame: landmarks expressed relative to the head (origin on the nose, x along the
//! eye line, one unit a face width), so that a mouth shape measured on one face can be put on
//! another of any size, place and roll.

use mouthsync_facemesh::mesh::EYE_OUTER;
use mouthsync_facemesh::mouth::{CHEEKS, FACE_WIDTH_PER_CHEEKS, RIGID};
use serde::{Deserialize, Serialize};

/// A point in the image, pixels (x right, y down).
pub type Point = [f32; 2];

/// The similarity between a face's head frame and the image.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct HeadFrame {
    /// The mean of the rigid nose landmarks, pixels.
    pub origin: Point,
    /// The eye line's angle, radians (y down: clockwise on screen).
    pub roll: f32,
    /// The face width (cheek to cheek, in the colour tracker's units), pixels.
    pub width: f32,
}

impl HeadFrame {
    /// The head frame of a face's 468 landmarks, `None` for fewer points or a degenerate face.
    #[must_use]
    pub fn of(points: &[Point]) -> Option<Self> {
        if points.len() < mouthsync_facemesh::N_LANDMARKS {
            return None;
        }
        let n = RIGID.len() as f32;
        let origin = [
            RIGID.iter().map(|&i| points[i][0]).sum::<f32>() / n,
            RIGID.iter().map(|&i| points[i][1]).sum::<f32>() / n,
        ];
        let (a, b) = (points[EYE_OUTER[0]], points[EYE_OUTER[1]]);
        let roll = (b[1] - a[1]).atan2(b[0] - a[0]);
        let (c, d) = (points[CHEEKS[0]], points[CHEEKS[1]]);
        let width = FACE_WIDTH_PER_CHEEKS * (d[0] - c[0]).hypot(d[1] - c[1]);
        (width.is_finite() && width > 1.0 && roll.is_finite()).then_some(HeadFrame {
            origin,
            roll,
            width,
        })
    }

    /// An image point in head units.
    #[must_use]
    pub fn to_head(&self, p: Point) -> Point {
        let (s, c) = self.roll.sin_cos();
        let (dx, dy) = (p[0] - self.origin[0], p[1] - self.origin[1]);
        [
            (c * dx + s * dy) / self.width,
            (-s * dx + c * dy) / self.width,
        ]
    }

    /// A displacement in head units as an image displacement, pixels.
    #[must_use]
    pub fn vector_to_image(&self, d: Point) -> Point {
        let (s, c) = self.roll.sin_cos();
        [
            self.width * (c * d[0] - s * d[1]),
            self.width * (s * d[0] + c * d[1]),
        ]
    }

    /// A point in head units as an image point.
    #[must_use]
    pub fn to_image(&self, q: Point) -> Point {
        let v = self.vector_to_image(q);
        [self.origin[0] + v[0], self.origin[1] + v[1]]
    }
}

/// A head's pose relative to the frame it was enrolled on: moved by `dx, dy` (face widths, in
/// the head's axes), turned by `droll` and scaled by `1 + dscale` about the head's origin; and how
/// closed its eyes are.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct Pose {
    /// Translation along the head's x axis, face widths.
    pub dx: f32,
    /// Translation along the head's y axis, face widths.
    pub dy: f32,
    /// Extra roll, radians.
    pub droll: f32,
    /// Relative scale (0 for 1: a default pose is the identity).
    pub dscale: f32,
    /// How closed the eyes are, 0 (as enrolled) to 1 (shut).
    pub blink: f32,
}

impl Pose {
    /// Where the image point `p` of a face with head frame `head` goes in this pose.
    #[must_use]
    pub fn apply(&self, head: &HeadFrame, p: Point) -> Point {
        let q = head.to_head(p);
        let (s, c) = self.droll.sin_cos();
        let k = 1.0 + self.dscale;
        head.to_image([
            k * (c * q[0] - s * q[1]) + self.dx,
            k * (s * q[0] + c * q[1]) + self.dy,
        ])
    }
}

/// Whether `p` lies inside the closed polygon `poly` (even-odd rule).
#[must_use]
pub fn inside(poly: &[Point], p: Point) -> bool {
    let mut inside = false;
    let mut j = poly.len().wrapping_sub(1);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if p[0] < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

/// The distance from `p` to the nearest edge of the closed polygon `poly`.
#[must_use]
pub fn edge_distance(poly: &[Point], p: Point) -> f32 {
    let mut best = f32::INFINITY;
    let mut j = poly.len().wrapping_sub(1);
    for i in 0..poly.len() {
        let (a, b) = (poly[j], poly[i]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let len2 = ex * ex + ey * ey;
        let t = if len2 > 0.0 {
            (((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (qx, qy) = (a[0] + t * ex - p[0], a[1] + t * ey - p[1]);
        best = best.min(qx.hypot(qy));
        j = i;
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_units_round_trip_and_a_pose_of_zero_is_the_identity() {
        let head = HeadFrame {
            origin: [100.0, 80.0],
            roll: 0.2,
            width: 90.0,
        };
        let p = [130.0, 140.0];
        let q = head.to_image(head.to_head(p));
        assert!((q[0] - p[0]).abs() < 1e-3 && (q[1] - p[1]).abs() < 1e-3);
        let r = Pose::default().apply(&head, p);
        assert!((r[0] - p[0]).abs() < 1e-3 && (r[1] - p[1]).abs() < 1e-3);
        // A displacement straight down the head (y) is turned by the roll.
        let d = head.vector_to_image([0.0, 0.1]);
        assert!(
            (d[0] + 9.0 * 0.2f32.sin()).abs() < 1e-3 && (d[1] - 9.0 * 0.2f32.cos()).abs() < 1e-3
        );
    }

    #[test]
    fn polygon_tests() {
        let sq = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]];
        assert!(inside(&sq, [5.0, 5.0]));
        assert!(!inside(&sq, [11.0, 5.0]));
        assert!((edge_distance(&sq, [5.0, 3.0]) - 3.0).abs() < 1e-6);
    }
}
