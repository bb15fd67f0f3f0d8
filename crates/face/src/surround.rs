//! Fitting the surround layer ([`mouthsync_render::assets::Surround`]): how a window of the
//! speaker's face around the mouth box changes with the mouth's first eigenlip coefficients.
//!
//! Per colour channel, every pixel of the window is regressed on that channel's first
//! coefficients of the mouth crop (ridge-regularised least squares over the frames of the
//! speaker's training videos, `f64` sums). The crop's own pixels come out as the eigenlips
//! themselves; the pixels around it are what the camera saw of the chin, cheeks and shading
//! for such a mouth.

use crate::eigenlip::EigenlipBasis;
use crate::{Error, Result};
use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use image::RgbImage;
use mouthsync_render::assets::Surround;
use mouthsync_render::FaceAssets;
use mouthsync_video::track::{crop, MouthTracker, MouthTrackerConfig};
use rayon::prelude::*;
use std::path::PathBuf;

/// Window of the surround, crop pixels: the mouth crop (64 × 40) with 16 pixels each side
/// and 12 above and below, reaching the chin and the cheeks.
pub const WINDOW: (u32, u32) = (96, 64);

/// Semi-axes of the surround's region, crop pixels: the whole mouth crop inside it.
pub const RADII: (f32, f32) = (44.0, 28.0);

/// Eigenlip coefficients per channel that drive it: as many as `study observe` and the
/// mouth's shape need (twelve do as well as thirty on the dev split, docs/results.md).
pub const PER_CHANNEL: usize = 12;

/// Ridge weight relative to the number of frames: a coefficient seldom far from zero
/// cannot take a large component.
const RIDGE: f64 = 1e-3;

/// A fingerprint of an eigenlip basis (FNV-1a over its sizes, means and components): the
/// surround fitted on one basis is driven only by that basis's coefficients.
#[must_use]
pub fn fingerprint(basis: &EigenlipBasis) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    eat(&basis.width.to_le_bytes());
    eat(&basis.height.to_le_bytes());
    eat(&(basis.n_components as u64).to_le_bytes());
    for c in 0..3 {
        for v in basis.mean[c].iter().chain(&basis.components[c]) {
            eat(&v.to_bits().to_le_bytes());
        }
    }
    h
}

/// The sums of the least-squares fit: per channel `XᵀX` and `XᵀY`, `X` a frame's
/// coefficients with a leading 1, `Y` the window's pixels (0..1).
#[derive(Debug, Clone)]
pub struct SurroundFit {
    size: (u32, u32),
    per_channel: usize,
    xtx: [Vec<f64>; 3],
    xty: [Vec<f64>; 3],
    frames: usize,
}

impl SurroundFit {
    /// An empty fit of a `size` window on `per_channel` coefficients.
    #[must_use]
    pub fn new(size: (u32, u32), per_channel: usize) -> Self {
        let d = per_channel + 1;
        let n = size.0 as usize * size.1 as usize;
        SurroundFit {
            size,
            per_channel,
            xtx: std::array::from_fn(|_| vec![0.0; d * d]),
            xty: std::array::from_fn(|_| vec![0.0; d * n]),
            frames: 0,
        }
    }

    /// Frames added.
    #[must_use]
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Adds one frame: the mouth's coefficients (`3 · per_channel`, channel-major) and the
    /// window around it.
    ///
    /// # Errors
    /// For coefficients or a window of other sizes.
    pub fn add(&mut self, coefficients: &[f32], window: &RgbImage) -> Result<()> {
        let k = self.per_channel;
        if coefficients.len() != 3 * k || window.dimensions() != self.size {
            return Err(Error::invalid(format!(
                "surround fit: {} coefficients and a {:?} window, {} and {:?} expected",
                coefficients.len(),
                window.dimensions(),
                3 * k,
                self.size
            )));
        }
        let d = k + 1;
        let n = self.size.0 as usize * self.size.1 as usize;
        for c in 0..3 {
            let mut x = vec![1.0f64; d];
            for j in 0..k {
                x[j + 1] = f64::from(coefficients[c * k + j]);
            }
            let xtx = &mut self.xtx[c];
            for i in 0..d {
                for j in 0..d {
                    xtx[i * d + j] += x[i] * x[j];
                }
            }
            let xty = &mut self.xty[c];
            for (p, px) in window.as_raw().chunks_exact(3).enumerate() {
                let y = f64::from(px[c]) / 255.0;
                for (i, xi) in x.iter().enumerate() {
                    xty[i * n + p] += xi * y;
                }
            }
        }
        self.frames += 1;
        Ok(())
    }

    /// Adds another fit's frames (of the same sizes).
    ///
    /// # Errors
    /// For fits of other sizes.
    pub fn merge(mut self, other: &SurroundFit) -> Result<Self> {
        if (self.size, self.per_channel) != (other.size, other.per_channel) {
            return Err(Error::invalid(
                "surround fit: merging fits of other sizes".into(),
            ));
        }
        for c in 0..3 {
            for (a, b) in self.xtx[c].iter_mut().zip(&other.xtx[c]) {
                *a += b;
            }
            for (a, b) in self.xty[c].iter_mut().zip(&other.xty[c]) {
                *a += b;
            }
        }
        self.frames += other.frames;
        Ok(self)
    }

    /// The per-channel components: row `c · per_channel + j` is how the window's channel `c`
    /// (0..1 units) changes per unit of coefficient `j` of that channel.
    ///
    /// # Errors
    /// With fewer frames than coefficients, or sums that are not positive definite.
    pub fn components(&self) -> Result<Vec<Vec<f32>>> {
        let (k, d) = (self.per_channel, self.per_channel + 1);
        let n = self.size.0 as usize * self.size.1 as usize;
        if self.frames <= d {
            return Err(Error::invalid(format!(
                "surround fit: {} frames for {d} unknowns per pixel",
                self.frames
            )));
        }
        let ridge = RIDGE * self.frames as f64;
        let mut out = Vec::with_capacity(3 * k);
        for c in 0..3 {
            let a = Mat::<f64>::from_fn(d, d, |i, j| {
                self.xtx[c][i * d + j] + if i == j && i > 0 { ridge } else { 0.0 }
            });
            let b = Mat::<f64>::from_fn(d, n, |i, p| self.xty[c][i * n + p]);
            let llt = a
                .as_ref()
                .llt(Side::Lower)
                .map_err(|_| Error::invalid("surround fit: singular sums".into()))?;
            let sol = llt.solve(b.as_ref());
            for j in 0..k {
                out.push((0..n).map(|p| sol[(j + 1, p)] as f32).collect());
            }
        }
        Ok(out)
    }
}

/// Fits the surround on `videos` of the speaker: every frame's mouth tracked by `tracker`,
/// its crop projected on `basis`, the [`WINDOW`] around the mouth box taken from the frame.
/// Videos are read in parallel, each decoded whole, then dropped.
///
/// # Errors
/// The first video that does not decode or track.
pub fn fit_on_videos(
    videos: &[PathBuf],
    tracker: &MouthTrackerConfig,
    basis: &EigenlipBasis,
) -> Result<SurroundFit> {
    let fits: Vec<SurroundFit> = videos
        .par_iter()
        .map(|path| -> Result<SurroundFit> {
            let video = mouthsync_video::decode_mp4(path)?;
            let track = MouthTracker::new(tracker.clone())?.track(&video.frames)?;
            let mut fit = SurroundFit::new(WINDOW, PER_CHANNEL);
            for ((frame, b), mouth) in video.frames.iter().zip(&track.boxes).zip(&track.crops) {
                let coefficients = basis.project(mouth, PER_CHANNEL)?;
                fit.add(&coefficients, &crop(frame, b, WINDOW.0, WINDOW.1))?;
            }
            Ok(fit)
        })
        .collect::<Result<_>>()?;
    fits.iter()
        .try_fold(SurroundFit::new(WINDOW, PER_CHANNEL), |acc, f| acc.merge(f))
}

/// The base's own mouth as the surround's coefficients, for each snippet of the base in
/// turn: the mean over the snippet's frames of their mouth crops (at the stored mouth boxes)
/// projected on `basis`. Each snippet is a recording of its own, its lips and the light on
/// them its own.
///
/// # Errors
/// If the base does not decode, or a snippet has no frame that does.
pub fn base_mouth(assets: &FaceAssets, basis: &EigenlipBasis) -> Result<Vec<f32>> {
    let frames = assets
        .decode_base_frames()
        .map_err(|e| Error::invalid(format!("face assets: {e}")))?;
    let (w, h) = (basis.width, basis.height);
    let k = 3 * PER_CHANNEL;
    let mut out = Vec::with_capacity(k * assets.base.segments.len());
    for &(start, end) in &assets.base.segments {
        let mut sum = vec![0f64; k];
        let mut n = 0usize;
        for f in start as usize..end as usize {
            let (Some(frame), Some(placement)) = (frames.get(f), assets.base.frames.get(f)) else {
                continue;
            };
            let Some(rgb) = frame.rect_to_rgb(0, 0, frame.width, frame.height) else {
                continue;
            };
            let p = basis.project(&crop(&rgb, &placement.mouth, w, h), PER_CHANNEL)?;
            for (s, v) in sum.iter_mut().zip(&p) {
                *s += f64::from(*v);
            }
            n += 1;
        }
        if n == 0 {
            return Err(Error::invalid(format!(
                "face assets: no frame of base snippet {start}..{end} decodes"
            )));
        }
        out.extend(sum.iter().map(|s| (s / n as f64) as f32));
    }
    Ok(out)
}

/// The surround of `assets` for the mouths of `basis`, fitted on `videos` of the speaker.
///
/// # Errors
/// As [`fit_on_videos`] and [`base_mouth`].
pub fn fit_surround(
    assets: &FaceAssets,
    videos: &[PathBuf],
    tracker: &MouthTrackerConfig,
    basis: &EigenlipBasis,
) -> Result<Surround> {
    let fit = fit_on_videos(videos, tracker, basis)?;
    let rest = base_mouth(assets, basis)?;
    Surround::new(WINDOW, RADII, fingerprint(basis), rest, &fit.components()?)
        .map_err(|e| Error::invalid(format!("surround: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use mouthsync_hmm::rng::SplitMix64;

    #[test]
    fn a_known_linear_face_is_recovered() {
        // A 6 × 4 window whose channels change with two coefficients each by known
        // components (and a mean), seen through 8-bit rounding.
        let (w, h, k) = (6u32, 4u32, 2usize);
        let n = (w * h) as usize;
        let truth: Vec<Vec<f32>> = (0..3 * k)
            .map(|r| {
                (0..n)
                    .map(|p| 0.005 * ((r + 1) as f32) * ((p % 5) as f32 - 2.0))
                    .collect()
            })
            .collect();
        let mut rng = SplitMix64::new(5);
        let mut fit = SurroundFit::new((w, h), k);
        for _ in 0..400 {
            // uniform in [−1, 1]: no pixel leaves 0..1, so none is clipped
            let coefficients: Vec<f32> = (0..3 * k)
                .map(|_| (2.0 * rng.uniform() - 1.0) as f32)
                .collect();
            let mut img = RgbImage::new(w, h);
            for (i, byte) in img.as_mut().iter_mut().enumerate() {
                let (p, c) = (i / 3, i % 3);
                let v: f32 = 0.5
                    + (0..k)
                        .map(|j| coefficients[c * k + j] * truth[c * k + j][p])
                        .sum::<f32>();
                *byte = (v * 255.0).round().clamp(0.0, 255.0) as u8;
            }
            fit.add(&coefficients, &img).unwrap();
        }
        let got = fit.components().unwrap();
        for (g, t) in got.iter().flatten().zip(truth.iter().flatten()) {
            assert!((g - t).abs() < 5e-4, "{g} against {t}");
        }
        // Coefficients or windows of other sizes are refused.
        assert!(fit.add(&[0.0; 5], &RgbImage::new(w, h)).is_err());
        assert!(fit.add(&[0.0; 6], &RgbImage::new(w, h + 1)).is_err());
    }

    #[test]
    fn too_few_frames_are_refused() {
        let fit = SurroundFit::new((2, 2), 3);
        assert!(fit.components().is_err());
    }
}
