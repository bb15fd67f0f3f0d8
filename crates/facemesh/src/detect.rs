//! BlazeFace (short range): the image letterboxed to 128×128, the network's 896 anchor
//! regressions decoded, and the best face kept after MediaPipe's weighted suppression.
//!
//! The constants are those of MediaPipe's `face_detection_short_range` graph
//! (`SsdAnchorsCalculator` and `TensorsToDetectionsCalculator` options).

use image::RgbImage;
use serde::{Deserialize, Serialize};

use crate::image_ops::{sample_bilinear, Affine};

/// The detector's input size.
pub(crate) const DET_SIZE: usize = 128;
/// Raw score clipping before the sigmoid (MediaPipe's `score_clipping_thresh`).
const SCORE_CLIP: f32 = 100.0;
/// Weighted suppression merges detections overlapping the best by more than this IoU.
const NMS_IOU: f32 = 0.3;

/// A detected face, in source pixels.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct FaceBox {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width.
    pub w: f32,
    /// Height.
    pub h: f32,
    /// Detection confidence in [0, 1].
    pub score: f32,
    /// Six keypoints: the eye on the image's left (the subject's right eye), the other eye,
    /// nose tip, mouth centre, the ear tragion on the image's left, the other.
    pub keypoints: [[f32; 2]; 6],
}

impl FaceBox {
    /// Centre of the box.
    #[must_use]
    pub fn center(&self) -> [f32; 2] {
        [self.x + 0.5 * self.w, self.y + 0.5 * self.h]
    }
}

/// Anchor centres in the unit square, in the network's output order: 16×16 cells × 2
/// anchors (stride 8), then 8×8 cells × 6 (the three stride-16 layers merged).
pub(crate) fn anchors() -> Vec<[f32; 2]> {
    let mut a = Vec::with_capacity(896);
    for (cells, per) in [(16usize, 2usize), (8, 6)] {
        for y in 0..cells {
            for x in 0..cells {
                let c = [
                    (x as f32 + 0.5) / cells as f32,
                    (y as f32 + 0.5) / cells as f32,
                ];
                a.extend(std::iter::repeat_n(c, per));
            }
        }
    }
    a
}

/// The letterbox: the image scaled to fit 128×128 with its aspect kept, centred.
pub(crate) fn letterbox(w: u32, h: u32) -> Affine {
    let s = DET_SIZE as f32 / w.max(h) as f32;
    let ox = 0.5 * (DET_SIZE as f32 - w as f32 * s);
    let oy = 0.5 * (DET_SIZE as f32 - h as f32 * s);
    // Tensor pixel (u, v) centre ↔ source (x, y): u + 0.5 = s (x + 0.5) + ox.
    Affine {
        a: 1.0 / s,
        b: 0.0,
        c: 0.0,
        d: 1.0 / s,
        tx: (0.5 - ox) / s - 0.5,
        ty: (0.5 - oy) / s - 0.5,
    }
}

/// The detector's input tensor: RGB in [-1, 1], zero (grey) outside the image.
pub(crate) fn detector_input(img: &RgbImage, map: &Affine) -> Vec<f32> {
    let mut t = Vec::with_capacity(DET_SIZE * DET_SIZE * 3);
    for v in 0..DET_SIZE {
        for u in 0..DET_SIZE {
            let (x, y) = map.apply(u as f32, v as f32);
            let px = sample_bilinear(img, x, y).unwrap_or([127.5; 3]);
            t.extend(px.iter().map(|&c| c / 127.5 - 1.0));
        }
    }
    t
}

/// A decoded candidate in tensor pixels (0..128).
#[derive(Clone, Copy, Debug)]
struct Candidate {
    score: f32,
    /// x0, y0, x1, y1.
    rect: [f32; 4],
    keypoints: [[f32; 2]; 6],
}

fn iou(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    let iw = (a[2].min(b[2]) - a[0].max(b[0])).max(0.0);
    let ih = (a[3].min(b[3]) - a[1].max(b[1])).max(0.0);
    let inter = iw * ih;
    let union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter;
    if union > 0.0 {
        inter / union
    } else {
        0.0
    }
}

/// Decodes the network's outputs (`regressors`: 896 × 16, `scores`: 896 logits) into the
/// best face at or above `min_score`, in source pixels through `map`.
pub(crate) fn decode(
    regressors: &[f32],
    scores: &[f32],
    min_score: f32,
    map: &Affine,
) -> Option<FaceBox> {
    let anchors = anchors();
    if regressors.len() != anchors.len() * 16 || scores.len() != anchors.len() {
        return None;
    }
    let size = DET_SIZE as f32;
    let mut cands: Vec<Candidate> = anchors
        .iter()
        .zip(regressors.chunks_exact(16))
        .zip(scores)
        .filter_map(|((a, r), &logit)| {
            let score = 1.0 / (1.0 + (-logit.clamp(-SCORE_CLIP, SCORE_CLIP)).exp());
            if score < min_score || !r.iter().all(|v| v.is_finite()) {
                return None;
            }
            // Offsets are in tensor pixels relative to the anchor centre.
            let (cx, cy) = (a[0] * size + r[0], a[1] * size + r[1]);
            let (w, h) = (r[2], r[3]);
            let mut keypoints = [[0f32; 2]; 6];
            for (k, kp) in keypoints.iter_mut().enumerate() {
                *kp = [a[0] * size + r[4 + 2 * k], a[1] * size + r[5 + 2 * k]];
            }
            Some(Candidate {
                score,
                rect: [cx - 0.5 * w, cy - 0.5 * h, cx + 0.5 * w, cy + 0.5 * h],
                keypoints,
            })
        })
        .collect();
    cands.sort_by(|a, b| b.score.total_cmp(&a.score));
    let best = *cands.first()?;
    // MediaPipe's weighted suppression for the top cluster: the detections overlapping the
    // best are averaged by score (their score stays the best's); steadier than the best alone.
    let (mut wsum, mut rect, mut kps) = (0f32, [0f32; 4], [[0f32; 2]; 6]);
    for c in cands.iter().filter(|c| iou(&c.rect, &best.rect) > NMS_IOU) {
        wsum += c.score;
        for (r, v) in rect.iter_mut().zip(c.rect) {
            *r += c.score * v;
        }
        for (k, v) in kps.iter_mut().zip(c.keypoints) {
            k[0] += c.score * v[0];
            k[1] += c.score * v[1];
        }
    }
    let to_src = |u: f32, v: f32| map.apply(u - 0.5, v - 0.5);
    let (x0, y0) = to_src(rect[0] / wsum, rect[1] / wsum);
    let (x1, y1) = to_src(rect[2] / wsum, rect[3] / wsum);
    let mut keypoints = [[0f32; 2]; 6];
    for (out, k) in keypoints.iter_mut().zip(kps) {
        let (x, y) = to_src(k[0] / wsum, k[1] / wsum);
        *out = [x, y];
    }
    Some(FaceBox {
        x: x0,
        y: y0,
        w: x1 - x0,
        h: y1 - y0,
        score: best.score,
        keypoints,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn anchors_are_mediapipes_896() {
        let a = anchors();
        assert_eq!(a.len(), 896);
        assert_eq!(a[0], [0.5 / 16.0, 0.5 / 16.0]);
        assert_eq!(a[1], a[0]);
        assert_eq!(a[512], [0.5 / 8.0, 0.5 / 8.0]);
        assert_eq!(a[895], [7.5 / 8.0, 7.5 / 8.0]);
    }

    #[test]
    fn letterbox_maps_the_frame_into_the_square() {
        // 360×288: scaled by 128/360, 12.8 rows of padding above and below.
        let m = letterbox(360, 288);
        let (x, y) = m.apply(-0.5, 12.8 - 0.5);
        assert!((x + 0.5).abs() < 1e-3 && (y + 0.5).abs() < 1e-3, "{x} {y}");
        let (x, y) = m.apply(127.5, 128.0 - 12.8 - 0.5);
        assert!(
            (x - 359.5).abs() < 1e-3 && (y - 287.5).abs() < 1e-3,
            "{x} {y}"
        );
    }

    #[test]
    fn suppression_averages_the_overlapping_cluster() {
        let mut reg = vec![0f32; 896 * 16];
        let mut scores = vec![-10f32; 896];
        // Two overlapping detections at anchor 0 and 1 (same centre), one far away.
        for (i, (w, logit)) in [(20.0, 3.0), (24.0, 3.0)].into_iter().enumerate() {
            reg[i * 16 + 2] = w;
            reg[i * 16 + 3] = w;
            scores[i] = logit;
        }
        reg[895 * 16 + 2] = 10.0;
        reg[895 * 16 + 3] = 10.0;
        scores[895] = 1.0;
        let id = Affine::identity();
        let f = decode(&reg, &scores, 0.5, &id).unwrap();
        assert!((f.w - 22.0).abs() < 1e-3, "{}", f.w);
        assert!((f.score - 1.0 / (1.0 + (-3f32).exp())).abs() < 1e-6);
        assert!(decode(&reg, &scores, 0.99, &id).is_none());
        assert!(decode(&reg[..16], &scores, 0.5, &id).is_none());
    }
}
