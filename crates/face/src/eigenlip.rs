//! Eigenlips (paper §IV-A2): PCA of each RGB channel of normalised mouth images. The first
//! [`PARAMS_PER_CHANNEL`] coefficients of each channel are the 90 visual parameters; the rest of
//! the basis is kept for the fine-detail refinement of eqs. 12–13.

use crate::error::{Error, Result};
use faer::{Mat, Side};
use image::RgbImage;
use mouthsync_render::warp::to_byte;
use serde::{Deserialize, Serialize};

/// Coefficients per colour channel used as visual parameters (the paper's 30).
pub const PARAMS_PER_CHANNEL: usize = 30;
// The three channels' coefficients are the visual parameters every stream agrees on.
const _: () = assert!(3 * PARAMS_PER_CHANNEL == mouthsync_data::VISUAL_DIM);
/// Components summed side by side by [`EigenlipBasis::project_many`].
const LANES: usize = 8;

/// A PCA basis per colour channel over mouth images of one size.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct EigenlipBasis {
    pub width: u32,
    pub height: u32,
    /// Per channel: the mean image, `width*height` values in [0, 1].
    pub mean: [Vec<f32>; 3],
    /// Per channel: `n_components` unit-norm eigenimages, row-major (component × pixel).
    pub components: [Vec<f32>; 3],
    /// Per channel: variance along each component, decreasing.
    pub eigenvalues: [Vec<f64>; 3],
    /// Per channel: total variance of the training images (sum of all eigenvalues).
    pub total_variance: [f64; 3],
    pub n_components: usize,
}

impl EigenlipBasis {
    /// Fits the basis by PCA of the images' channels, keeping up to `max_components` per channel.
    /// Uses the Gram matrix (N×N) because there are fewer images than pixels.
    pub fn fit(images: &[RgbImage], max_components: usize) -> Result<Self> {
        let first = images
            .first()
            .ok_or_else(|| Error::invalid("eigenlips: no training images".into()))?;
        let (w, h) = first.dimensions();
        if images.iter().any(|im| im.dimensions() != (w, h)) {
            return Err(Error::invalid(
                "eigenlips: training images differ in size".into(),
            ));
        }
        let n = images.len();
        if n < 2 {
            return Err(Error::invalid("eigenlips: need at least 2 images".into()));
        }
        let p = (w * h) as usize;
        let k = max_components.min(n - 1).max(1);
        let mut mean: [Vec<f32>; 3] = Default::default();
        let mut components: [Vec<f32>; 3] = Default::default();
        let mut eigenvalues: [Vec<f64>; 3] = Default::default();
        let mut total_variance = [0.0; 3];
        for c in 0..3 {
            let mut mu = vec![0.0f64; p];
            for im in images {
                for (m, px) in mu.iter_mut().zip(im.pixels()) {
                    *m += px.0[c] as f64 / 255.0;
                }
            }
            mu.iter_mut().for_each(|m| *m /= n as f64);
            let x = Mat::<f64>::from_fn(n, p, |i, j| {
                images[i].as_raw()[j * 3 + c] as f64 / 255.0 - mu[j]
            });
            let gram = &x * x.transpose();
            let eig = gram.self_adjoint_eigen(Side::Lower).map_err(|e| {
                Error::invalid(format!("eigenlips: eigen-decomposition failed: {e:?}"))
            })?;
            let s = eig.S().column_vector();
            let u = eig.U();
            let total: f64 = (0..n).map(|i| s[i].max(0.0)).sum::<f64>() / (n - 1) as f64;
            let mut comps = vec![0.0f32; k * p];
            let mut vals = Vec::with_capacity(k);
            // Eigenvalues come in increasing order: walk from the largest.
            for (r, i) in (0..n).rev().take(k).enumerate() {
                let lam = s[i].max(0.0);
                vals.push(lam / (n - 1) as f64);
                let ui = u.col(i);
                let v = mouthsync_models::linalg::faer_op(|| x.transpose() * ui);
                let norm = (0..p).map(|j| v[j] * v[j]).sum::<f64>().sqrt();
                if norm > 1e-12 {
                    for j in 0..p {
                        comps[r * p + j] = (v[j] / norm) as f32;
                    }
                }
            }
            mean[c] = mu.iter().map(|&m| m as f32).collect();
            components[c] = comps;
            eigenvalues[c] = vals;
            total_variance[c] = total;
        }
        Ok(EigenlipBasis {
            width: w,
            height: h,
            mean,
            components,
            eigenvalues,
            total_variance,
            n_components: k,
        })
    }

    fn pixels(&self) -> usize {
        (self.width * self.height) as usize
    }

    /// Fraction of each channel's variance explained by the first `n` components.
    pub fn explained_variance(&self, n: usize) -> [f64; 3] {
        std::array::from_fn(|c| {
            let s: f64 = self.eigenvalues[c].iter().take(n).sum();
            if self.total_variance[c] > 0.0 {
                s / self.total_variance[c]
            } else {
                0.0
            }
        })
    }

    /// The first `n` PCA coefficients of each channel, concatenated R, G, B (3n values).
    pub fn project(&self, image: &RgbImage, n: usize) -> Result<Vec<f32>> {
        if image.dimensions() != (self.width, self.height) {
            return Err(Error::invalid(format!(
                "eigenlips: image is {:?}, basis is {}x{}",
                image.dimensions(),
                self.width,
                self.height
            )));
        }
        let n = n.min(self.n_components);
        let p = self.pixels();
        let raw = image.as_raw();
        let mut out = Vec::with_capacity(3 * n);
        // Each dot product is summed in pixel order from −0.0, as `Sum` does, but four of them
        // advance together so that their additions do not wait on one another.
        for c in 0..3 {
            let centred: Vec<f32> = (0..p)
                .map(|j| raw[j * 3 + c] as f32 / 255.0 - self.mean[c][j])
                .collect();
            let rows: Vec<&[f32]> = self.components[c][..n * p].chunks_exact(p).collect();
            for block in rows.chunks(4) {
                if let [r0, r1, r2, r3] = block {
                    let mut acc = [-0.0f32; 4];
                    for ((((x, a), b), cc), d) in centred.iter().zip(*r0).zip(*r1).zip(*r2).zip(*r3)
                    {
                        acc[0] += a * x;
                        acc[1] += b * x;
                        acc[2] += cc * x;
                        acc[3] += d * x;
                    }
                    out.extend_from_slice(&acc);
                } else {
                    for row in block {
                        out.push(row.iter().zip(&centred).map(|(a, b)| a * b).sum());
                    }
                }
            }
        }
        Ok(out)
    }

    /// [`Self::project`] of many images of the basis's size, each given as its RGB bytes: the
    /// same coefficients bit for bit (every dot product summed in pixel order from −0.0), made
    /// eight components at a time from a component-interleaved copy of the basis, so that one
    /// pass over an image's pixels feeds eight independent sums that vectorise.
    pub fn project_many<'a>(
        &self,
        images: impl IntoIterator<Item = &'a [u8]>,
        n: usize,
    ) -> Result<Vec<Vec<f32>>> {
        let n = n.min(self.n_components);
        let p = self.pixels();
        let blocks = n.div_ceil(LANES);
        // Per channel and block of eight components, pixel-major: lane `l` of pixel `j` is
        // component `LANES·b + l` at `j` (zero past the last component: those lanes are unused).
        let interleaved: [Vec<[f32; LANES]>; 3] = std::array::from_fn(|c| {
            let comps = &self.components[c];
            let mut t = vec![[0f32; LANES]; blocks * p];
            for (b, block) in t.chunks_exact_mut(p).enumerate() {
                for l in 0..LANES.min(n - LANES * b) {
                    let row = &comps[(LANES * b + l) * p..(LANES * b + l + 1) * p];
                    for (lanes, &v) in block.iter_mut().zip(row) {
                        lanes[l] = v;
                    }
                }
            }
            t
        });
        let mut centred = vec![0f32; p];
        let mut all = Vec::new();
        for raw in images {
            if raw.len() != 3 * p {
                return Err(Error::invalid(format!(
                    "eigenlips: image of {} bytes, basis is {}x{} RGB",
                    raw.len(),
                    self.width,
                    self.height
                )));
            }
            let mut out = Vec::with_capacity(3 * n);
            for (c, comps) in interleaved.iter().enumerate() {
                for ((x, px), m) in centred
                    .iter_mut()
                    .zip(raw.chunks_exact(3))
                    .zip(&self.mean[c])
                {
                    *x = px[c] as f32 / 255.0 - m;
                }
                for (b, block) in comps.chunks_exact(p).enumerate() {
                    let acc = dot_lanes_fastest(block, &centred);
                    out.extend_from_slice(&acc[..LANES.min(n - LANES * b)]);
                }
            }
            all.push(out);
        }
        Ok(all)
    }

    /// The 90 visual parameters of a mouth image.
    pub fn visual_params(&self, image: &RgbImage) -> Result<Vec<f32>> {
        self.project(image, PARAMS_PER_CHANNEL)
    }

    /// Channel `c` of the PCA expansion of `coeffs`, in 0..1 (missing coefficients count as
    /// zero): what [`Self::reconstruct`] rounds to bytes.
    pub fn expand_channel(&self, c: usize, coeffs: &[f32]) -> Vec<f32> {
        #[cfg(target_arch = "x86_64")]
        if mouthsync_hmm::simd::avx() {
            // SAFETY: the CPU has AVX, checked just above.
            return unsafe { expand_channel_avx(self, c, coeffs) };
        }
        expand_channel_body(self, c, coeffs)
    }

    /// PCA expansion: an image from per-channel coefficients (`coeffs[c]` may be shorter than
    /// the basis; missing coefficients count as zero).
    pub fn reconstruct(&self, coeffs: [&[f32]; 3]) -> RgbImage {
        let mut img = RgbImage::new(self.width, self.height);
        for (c, co) in coeffs.iter().enumerate() {
            let acc = self.expand_channel(c, co);
            for (j, v) in acc.iter().enumerate() {
                img.as_mut()[j * 3 + c] = to_byte(v * 255.0);
            }
        }
        img
    }

    /// Image from a 90-parameter vector (R, G, B blocks of 30).
    pub fn reconstruct_params(&self, params: &[f32]) -> RgbImage {
        let k = params.len() / 3;
        self.reconstruct([&params[..k], &params[k..2 * k], &params[2 * k..3 * k]])
    }
}

/// [`EigenlipBasis::expand_channel`] compiled for AVX: eight pixels a multiply and an add
/// (separate, so the sums round as the scalar ones do).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn expand_channel_avx(b: &EigenlipBasis, c: usize, coeffs: &[f32]) -> Vec<f32> {
    expand_channel_body(b, c, coeffs)
}

/// The mean plus each component times its coefficient.
#[inline(always)]
fn expand_channel_body(b: &EigenlipBasis, c: usize, coeffs: &[f32]) -> Vec<f32> {
    let p = b.pixels();
    let mut acc = b.mean[c].clone();
    for (r, &a) in coeffs.iter().enumerate().take(b.n_components) {
        let comp = &b.components[c][r * p..(r + 1) * p];
        acc.iter_mut().zip(comp).for_each(|(x, v)| *x += a * v);
    }
    acc
}

/// [`dot_lanes`] with the widest vectors the CPU has.
fn dot_lanes_fastest(block: &[[f32; LANES]], x: &[f32]) -> [f32; LANES] {
    #[cfg(target_arch = "x86_64")]
    if mouthsync_hmm::simd::avx() {
        // SAFETY: the CPU has AVX, checked just above.
        return unsafe { dot_lanes_avx(block, x) };
    }
    dot_lanes(block, x)
}

/// [`dot_lanes`] compiled for AVX: one eight-wide multiply and add per pixel.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn dot_lanes_avx(block: &[[f32; LANES]], x: &[f32]) -> [f32; LANES] {
    dot_lanes(block, x)
}

/// Lane `l`: the sum over pixels `j`, in order from −0.0, of `block[j][l] · x[j]` (a separate
/// multiply and add, as the scalar dot product rounds).
#[inline(always)]
fn dot_lanes(block: &[[f32; LANES]], x: &[f32]) -> [f32; LANES] {
    let mut acc = [-0.0f32; LANES];
    for (lanes, &x) in block.iter().zip(x) {
        for (a, &v) in acc.iter_mut().zip(lanes) {
            *a += v * x;
        }
    }
    acc
}

/// Linear interpolation of per-video-frame vectors (frame k at 40k ms) onto the 100 Hz audio
/// frame clock (frame t at 10t ms), holding the end values. `dim` values per frame.
pub fn upsample_25_to_100(video: &[f32], dim: usize, n_audio_frames: usize) -> Vec<f32> {
    let n_video = video.len().checked_div(dim).unwrap_or(0);
    let mut out = vec![0.0f32; n_audio_frames * dim];
    if n_video == 0 {
        return out;
    }
    for t in 0..n_audio_frames {
        let u = t as f64 / 4.0;
        let k0 = (u.floor() as usize).min(n_video - 1);
        let k1 = (k0 + 1).min(n_video - 1);
        let a = (u - k0 as f64).clamp(0.0, 1.0) as f32;
        let a = if k0 == k1 { 0.0 } else { a };
        for d in 0..dim {
            out[t * dim + d] = (1.0 - a) * video[k0 * dim + d] + a * video[k1 * dim + d];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn synthetic_images(n: usize) -> Vec<RgbImage> {
        // Images spanned by two known patterns per channel, plus a fixed mean.
        (0..n)
            .map(|i| {
                let a = ((i as f32) * 0.37).sin();
                let b = ((i as f32) * 0.91).cos() * 0.5;
                RgbImage::from_fn(16, 10, |x, y| {
                    let p1 = if x < 8 { 1.0 } else { -1.0 };
                    let p2 = if y < 5 { 1.0 } else { -1.0 };
                    let v = 0.5 + 0.2 * a * p1 + 0.2 * b * p2;
                    let v = (v * 255.0).round() as u8;
                    image::Rgb([v, v / 2 + 10, 255 - v])
                })
            })
            .collect()
    }

    #[test]
    fn two_patterns_explain_everything_and_reconstruct() {
        let imgs = synthetic_images(40);
        let basis = EigenlipBasis::fit(&imgs, 10).unwrap();
        let ev = basis.explained_variance(2);
        for (c, e) in ev.iter().enumerate() {
            assert!(*e > 0.995, "channel {c}: {e}");
        }
        assert!(basis.eigenvalues[0][0] >= basis.eigenvalues[0][1]);
        let coeffs = basis.project(&imgs[7], 2).unwrap();
        let rec = basis.reconstruct([&coeffs[0..2], &coeffs[2..4], &coeffs[4..6]]);
        let err: i32 = rec
            .as_raw()
            .iter()
            .zip(imgs[7].as_raw())
            .map(|(a, b)| (*a as i32 - *b as i32).abs())
            .max()
            .unwrap();
        assert!(err <= 2, "max reconstruction error {err}");
    }

    /// The batched projection gives `project`'s coefficients bit for bit, for component counts
    /// below, at and past a block of eight and past the basis, and refuses a wrong-sized image.
    #[test]
    fn batched_projection_is_bit_identical() {
        let imgs = synthetic_images(40);
        // Texture the images so that all ten components carry non-trivial coefficients.
        let imgs: Vec<RgbImage> = imgs
            .iter()
            .enumerate()
            .map(|(i, im)| {
                RgbImage::from_fn(16, 10, |x, y| {
                    let h = (x * 73 + y * 151 + i as u32 * 977).wrapping_mul(2_654_435_761) >> 27;
                    let p = im.get_pixel(x, y).0;
                    image::Rgb(p.map(|v| v.saturating_add(h as u8)))
                })
            })
            .collect();
        let basis = EigenlipBasis::fit(&imgs, 10).unwrap();
        assert_eq!(basis.n_components, 10);
        for n in [3, 8, 10, 30] {
            let many = basis
                .project_many(imgs.iter().map(|im| im.as_raw().as_slice()), n)
                .unwrap();
            assert_eq!(many.len(), imgs.len());
            for (im, got) in imgs.iter().zip(&many) {
                let want = basis.project(im, n).unwrap();
                assert_eq!(got.len(), want.len());
                for (a, b) in got.iter().zip(&want) {
                    assert_eq!(a.to_bits(), b.to_bits(), "n = {n}");
                }
            }
        }
        assert!(basis.project_many([&[0u8; 7][..]], 10).is_err());
        // The portable build of the kernel gives the same sums as the one dispatched to.
        let block: Vec<[f32; LANES]> = (0..97)
            .map(|j| std::array::from_fn(|l| ((j * 31 + l * 7) % 19) as f32 * 0.013 - 0.1))
            .collect();
        let x: Vec<f32> = (0..97).map(|j| (j % 23) as f32 * 0.041 - 0.4).collect();
        let fast = dot_lanes_fastest(&block, &x);
        let portable = dot_lanes(&block, &x);
        assert_eq!(fast.map(f32::to_bits), portable.map(f32::to_bits));
    }

    #[test]
    fn upsampling_interpolates_on_the_40ms_grid() {
        let v = vec![0.0, 10.0, 4.0, 40.0];
        let u = upsample_25_to_100(&v, 2, 10);
        assert_eq!(&u[0..2], &[0.0, 10.0]);
        assert_eq!(&u[2..4], &[1.0, 17.5]); // t=1 → a quarter of the way
        assert_eq!(&u[8..10], &[4.0, 40.0]); // t=4 → frame 1
        assert_eq!(&u[18..20], &[4.0, 40.0]); // held past the end
    }
}
