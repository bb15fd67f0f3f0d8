//! A clip: the mesh followed from frame to frame the way MediaPipe's face-mesh graph does
//! it, then smoothed over time.
//!
//! The detector runs on the first frame and whenever the face is lost; otherwise the crop
//! comes from the previous frame's (unsmoothed) landmarks ([`Roi::from_landmarks`]), which
//! is both cheaper (no detector: it is 4 of the 9–10 ms a detected frame costs) and steadier
//! than detecting again.
//! A frame whose face-presence confidence falls below [`TrackConfig::min_confidence`] is
//! tried once more from a fresh detection before it is called lost. Afterwards every run
//! of consecutive found frames is smoothed with a small Gaussian over time (offline: the
//! clip is whole, so the filter can be symmetric and lag-free, unlike MediaPipe's live
//! one-euro filter).

use image::RgbImage;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::mesh::{Landmarks, Roi};
use crate::FaceMesh;

/// Tunables of [`FaceMesh::track_with`].
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct TrackConfig {
    /// Below this face-presence probability a frame's face is lost (default 0.5,
    /// MediaPipe's `min_tracking_confidence`).
    pub min_confidence: f32,
    /// Gaussian σ of the temporal smoothing of the landmarks, frames (default 0.8; 0 turns
    /// it off). At 25 fps this leaves a mouth opening of 3 frames at ~80 % of its height
    /// while it halves the landmarks' frame-to-frame jitter.
    pub smooth_sigma: f32,
}

impl Default for TrackConfig {
    fn default() -> Self {
        TrackConfig {
            min_confidence: 0.5,
            smooth_sigma: 0.8,
        }
    }
}

/// One frame of a tracked clip.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct FaceFrame {
    /// The smoothed landmarks, `None` when the face was lost in this frame.
    pub landmarks: Option<Landmarks>,
    /// This frame's face-presence probability (the best of the crops tried; 0 when no crop
    /// was tried because nothing was detected).
    pub confidence: f32,
    /// No face was found in this frame.
    pub lost: bool,
    /// The crop came from the detector (first frame, or after a loss) rather than from the
    /// previous frame's landmarks.
    pub detected: bool,
}

impl FaceMesh {
    /// [`Self::track_with`] with the default [`TrackConfig`].
    ///
    /// # Errors
    /// As [`Self::track_with`].
    pub fn track(&self, frames: &[RgbImage]) -> Result<Vec<FaceFrame>> {
        self.track_with(frames, &TrackConfig::default())
    }

    /// Follows the face through `frames`; one [`FaceFrame`] per frame. An empty slice
    /// gives an empty track.
    ///
    /// # Errors
    /// [`crate::FaceMeshError::EmptyImage`] for a frame with no pixels; a frame without a face is
    /// not an error but a lost frame.
    pub fn track_with(&self, frames: &[RgbImage], cfg: &TrackConfig) -> Result<Vec<FaceFrame>> {
        let mut out = Vec::with_capacity(frames.len());
        let mut prev: Option<Landmarks> = None;
        for frame in frames {
            let mut confidence = 0f32;
            let mut found = None;
            if let Some(roi) = prev.as_ref().and_then(Roi::from_landmarks) {
                let lm = self.landmarks_in(frame, &roi)?;
                confidence = lm.confidence;
                if lm.confidence >= cfg.min_confidence {
                    found = Some(lm);
                }
            }
            let mut detected = false;
            if found.is_none() {
                if let Some(face) = self.detect(frame)? {
                    detected = true;
                    let lm = self.landmarks(frame, &face)?;
                    confidence = confidence.max(lm.confidence);
                    if lm.confidence >= cfg.min_confidence {
                        found = Some(lm);
                    }
                }
            }
            prev.clone_from(&found);
            out.push(FaceFrame {
                lost: found.is_none(),
                landmarks: found,
                confidence,
                detected,
            });
        }
        smooth_runs(&mut out, cfg.smooth_sigma);
        Ok(out)
    }
}

/// Gaussian weights `w[k] ∝ exp(−k²/2σ²)` for `k = 0..=⌈2.5σ⌉`; a σ that is not a positive
/// number gives no smoothing, and the reach is capped (a window longer than any clip would
/// only cost memory).
pub(crate) fn gaussian(sigma: f32) -> Vec<f32> {
    if !(sigma.is_finite() && sigma > 0.0) {
        return vec![1.0];
    }
    let radius = (2.5 * sigma).ceil().min(4096.0) as usize;
    (0..=radius)
        .map(|k| (-0.5 * (k as f32 / sigma).powi(2)).exp())
        .collect()
}

/// Smooths the series `get(0..n)` with `weights`, the window cut to the same reach on both
/// sides near the ends (so a steady drift passes unchanged and an end does not lag).
pub(crate) fn smooth_series(n: usize, weights: &[f32], get: impl Fn(usize) -> f32) -> Vec<f32> {
    (0..n)
        .map(|i| {
            let reach = (weights.len() - 1).min(i).min(n - 1 - i);
            let mut acc = weights[0] * get(i);
            let mut total = weights[0];
            for (k, w) in weights.iter().enumerate().take(reach + 1).skip(1) {
                acc += w * (get(i - k) + get(i + k));
                total += 2.0 * w;
            }
            acc / total
        })
        .collect()
}

/// Smooths every coordinate of every landmark over each run of found frames.
fn smooth_runs(track: &mut [FaceFrame], sigma: f32) {
    if sigma <= 0.0 {
        return;
    }
    let weights = gaussian(sigma);
    let mut start = 0;
    while start < track.len() {
        if track[start].landmarks.is_none() {
            start += 1;
            continue;
        }
        let end = (start..track.len())
            .find(|&i| track[i].landmarks.is_none())
            .unwrap_or(track.len());
        let run: Vec<Vec<[f32; 3]>> = track[start..end]
            .iter()
            .filter_map(|f| f.landmarks.as_ref().map(|l| l.points.clone()))
            .collect();
        let n_points = run[0].len();
        for p in 0..n_points {
            for axis in 0..3 {
                let s = smooth_series(run.len(), &weights, |t| run[t][p][axis]);
                for (f, v) in track[start..end].iter_mut().zip(s) {
                    if let Some(lm) = f.landmarks.as_mut() {
                        lm.points[p][axis] = v;
                    }
                }
            }
        }
        start = end;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoothing_keeps_a_drift_and_damps_alternation() {
        let w = gaussian(0.8);
        let drift = smooth_series(10, &w, |i| 2.0 * i as f32 + 1.0);
        for (i, v) in drift.iter().enumerate() {
            assert!((v - (2.0 * i as f32 + 1.0)).abs() < 1e-4);
        }
        let zigzag = smooth_series(20, &w, |i| if i % 2 == 0 { 1.0 } else { -1.0 });
        assert!(zigzag[3..17].iter().all(|v| v.abs() < 0.5));
        // Nonsense σ: no smoothing, no huge window.
        for bad in [f32::NAN, -1.0, f32::INFINITY] {
            assert_eq!(gaussian(bad), [1.0]);
        }
        assert_eq!(gaussian(1e30).len(), 4097);
    }

    #[test]
    fn runs_are_smoothed_separately() {
        let frame = |x: Option<f32>| FaceFrame {
            landmarks: x.map(|x| Landmarks {
                points: vec![[x, 0.0, 0.0]],
                confidence: 1.0,
            }),
            confidence: 1.0,
            lost: x.is_none(),
            detected: false,
        };
        let mut t = vec![
            frame(Some(0.0)),
            frame(Some(10.0)),
            frame(Some(0.0)),
            frame(None),
            frame(Some(100.0)),
        ];
        smooth_runs(&mut t, 1.0);
        let x = |i: usize| t[i].landmarks.as_ref().unwrap().points[0][0];
        assert!(x(1) < 10.0 && x(1) > 2.0);
        // The last run (one frame) is not pulled towards the first.
        assert_eq!(x(4), 100.0);
        assert!(t[3].landmarks.is_none());
    }
}
