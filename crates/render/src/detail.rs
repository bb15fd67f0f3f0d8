//! Fine mouth detail at the video's own resolution: the teeth and lip edges that the 64×40
//! crop grid, its eigenlip expansion and the resampling of the paste cannot carry.
//!
//! For each typical training mouth (the refinement's candidate set) a [`DetailBank`] keeps the
//! high-pass luma of the real frame around its mouth box, in source pixels: `Y − G_σ * Y`. The
//! compositor's frame, whose mouth is right in shape but soft, gets the chosen candidate's
//! high-pass added where the mouth is (a window that fades to zero at its border), at whole-pixel
//! offsets so the detail itself is never resampled.

use image::RgbImage;
use mouthsync_video::MouthBox;
use serde::{Deserialize, Serialize};

use crate::error::RenderError;
use crate::warp::to_byte;

/// High-pass luma patches of the candidate mouths, in source pixels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DetailBank {
    /// Patch width and height, source pixels.
    pub width: u32,
    /// Patch height.
    pub height: u32,
    /// Standard deviation of the Gaussian whose output was removed, source pixels.
    pub sigma: f32,
    /// Per candidate, `width × height` high-pass values, luma units, clamped to ±127.
    #[serde(with = "mouthsync_files::bytes::i8s")]
    pub patches: Vec<i8>,
}

impl DetailBank {
    /// An empty bank of `width × height` patches with the high-pass of `sigma`.
    #[must_use]
    pub fn new(width: u32, height: u32, sigma: f32) -> Self {
        DetailBank {
            width,
            height,
            sigma,
            patches: Vec::new(),
        }
    }

    /// Number of patches.
    #[must_use]
    pub fn len(&self) -> usize {
        self.patches
            .len()
            .checked_div((self.width * self.height) as usize)
            .unwrap_or(0)
    }

    /// Whether the bank holds no patch.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Appends the high-pass of `frame` around the centre of `mbox` (rounded to a pixel);
    /// parts outside the frame repeat its border.
    pub fn push(&mut self, frame: &RgbImage, mbox: &MouthBox) {
        let (w, h) = (self.width as i64, self.height as i64);
        let (x0, y0) = origin(mbox, self.width, self.height);
        let (fw, fh) = (i64::from(frame.width()), i64::from(frame.height()));
        let y: Vec<f32> = (0..h)
            .flat_map(|j| (0..w).map(move |i| (i, j)))
            .map(|(i, j)| {
                let px = frame.get_pixel(
                    (x0 + i).clamp(0, fw - 1) as u32,
                    (y0 + j).clamp(0, fh - 1) as u32,
                );
                luma(px.0)
            })
            .collect();
        let low = gaussian_blur(&y, self.width as usize, self.height as usize, self.sigma);
        self.patches.extend(
            y.iter()
                .zip(&low)
                .map(|(a, b)| (a - b).round().clamp(-127.0, 127.0) as i8),
        );
    }

    /// Adds `weight ×` patch `k` to `frame` around the centre of `mbox`, faded to zero over
    /// the outer quarter of the patch each way.
    ///
    /// # Errors
    /// [`RenderError::InvalidConfig`] for a patch index out of range.
    pub fn add(
        &self,
        frame: &mut RgbImage,
        k: usize,
        mbox: &MouthBox,
        weight: f32,
    ) -> Result<(), RenderError> {
        if k >= self.len() {
            return Err(RenderError::InvalidConfig(format!(
                "detail patch {k} of {}",
                self.len()
            )));
        }
        let (w, h) = (self.width as usize, self.height as usize);
        let patch = &self.patches[k * w * h..(k + 1) * w * h];
        let (x0, y0) = origin(mbox, self.width, self.height);
        let (fw, fh) = (i64::from(frame.width()), i64::from(frame.height()));
        let fade_x = fade(w);
        let fade_y = fade(h);
        // The patch's columns inside the frame, the same for every row.
        let i0 = (-x0).clamp(0, w as i64) as usize;
        let i1 = (fw - x0).clamp(0, w as i64) as usize;
        if i0 >= i1 {
            return Ok(());
        }
        let raw: &mut [u8] = frame;
        for j in 0..h {
            let fy = y0 + j as i64;
            if fy < 0 || fy >= fh {
                continue;
            }
            let start = 3 * (fy as usize * fw as usize + (x0 + i0 as i64) as usize);
            let row = &mut raw[start..start + 3 * (i1 - i0)];
            let cols = &patch[j * w + i0..j * w + i1];
            for ((px, &p), &fx) in row.chunks_exact_mut(3).zip(cols).zip(&fade_x[i0..i1]) {
                let d = weight * fx * fade_y[j] * f32::from(p);
                for c in px {
                    *c = to_byte(f32::from(*c) + d);
                }
            }
        }
        Ok(())
    }

    /// The frame rectangle (left, top, right, bottom; right and bottom exclusive) that
    /// [`DetailBank::add`] changes for mouth box `mbox`, before clipping to the frame.
    pub(crate) fn region(&self, mbox: &MouthBox) -> [i64; 4] {
        let (x0, y0) = origin(mbox, self.width, self.height);
        [
            x0,
            y0,
            x0 + i64::from(self.width),
            y0 + i64::from(self.height),
        ]
    }
}

/// Top-left source pixel of a `w × h` patch centred on the box.
fn origin(mbox: &MouthBox, w: u32, h: u32) -> (i64, i64) {
    (
        (mbox.cx - 0.5 * (w as f32 - 1.0)).round() as i64,
        (mbox.cy - 0.5 * (h as f32 - 1.0)).round() as i64,
    )
}

fn luma(p: [u8; 3]) -> f32 {
    0.299 * f32::from(p[0]) + 0.587 * f32::from(p[1]) + 0.114 * f32::from(p[2])
}

/// 1 over the middle half, a raised cosine to 0 over each outer quarter.
fn fade(n: usize) -> Vec<f32> {
    let q = (n as f32 / 4.0).max(1.0);
    (0..n)
        .map(|i| {
            let e = (i as f32 + 0.5).min(n as f32 - i as f32 - 0.5);
            if e >= q {
                1.0
            } else {
                0.5 - 0.5 * (std::f32::consts::PI * e / q).cos()
            }
        })
        .collect()
}

/// Separable Gaussian blur with edges repeated.
fn gaussian_blur(v: &[f32], w: usize, h: usize, sigma: f32) -> Vec<f32> {
    let r = (3.0 * sigma).ceil().max(1.0) as i64;
    let k: Vec<f32> = (-r..=r)
        .map(|d| (-(d * d) as f32 / (2.0 * sigma * sigma)).exp())
        .collect();
    let sum: f32 = k.iter().sum();
    let k: Vec<f32> = k.iter().map(|x| x / sum).collect();
    let pass = |src: &[f32], horizontal: bool| -> Vec<f32> {
        let mut out = vec![0.0; src.len()];
        for y in 0..h {
            for x in 0..w {
                let mut acc = 0.0;
                for (t, &kw) in k.iter().enumerate() {
                    let d = t as i64 - r;
                    let (xx, yy) = if horizontal {
                        ((x as i64 + d).clamp(0, w as i64 - 1) as usize, y)
                    } else {
                        (x, (y as i64 + d).clamp(0, h as i64 - 1) as usize)
                    };
                    acc += kw * src[yy * w + xx];
                }
                out[y * w + x] = acc;
            }
        }
        out
    };
    pass(&pass(v, true), false)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fine stripe pattern on a flat frame: its high-pass is kept, a flat frame has none,
    /// and adding it back to a blank frame at the same place restores the stripes in the
    /// patch's middle.
    #[test]
    fn high_pass_is_captured_and_restored_in_place() {
        let stripes = RgbImage::from_fn(80, 60, |x, _| {
            let v = if x % 2 == 0 { 150 } else { 110 };
            image::Rgb([v, v, v])
        });
        let b = MouthBox {
            cx: 40.0,
            cy: 30.0,
            scale: 1.0,
            angle: 0.0,
        };
        let mut bank = DetailBank::new(24, 16, 1.0);
        bank.push(&stripes, &b);
        bank.push(
            &RgbImage::from_pixel(80, 60, image::Rgb([120, 120, 120])),
            &b,
        );
        assert_eq!(bank.len(), 2);
        // Alternating ±20 around the local mean, away from the patch's left and right edges
        // (where the repeated border weakens it).
        for row in bank.patches[..24 * 16].chunks(24) {
            assert!(
                row[2..22].iter().all(|&v| v.unsigned_abs() >= 18),
                "{row:?}"
            );
            assert!(
                row[2..22].windows(2).all(|w| (w[0] > 0) != (w[1] > 0)),
                "{row:?}"
            );
        }
        assert!(bank.patches[24 * 16..].iter().all(|&v| v == 0));
        let mut flat = RgbImage::from_pixel(80, 60, image::Rgb([130, 130, 130]));
        bank.add(&mut flat, 0, &b, 1.0).unwrap();
        // Middle of the patch: the stripes' phase is back (even columns bright).
        let (cx, cy) = (40u32, 30u32);
        let even = flat.get_pixel(cx, cy).0[0] as i32;
        let odd = flat.get_pixel(cx + 1, cy).0[0] as i32;
        assert!(even - odd >= 30, "{even} {odd}");
        // Outside the patch nothing changed.
        assert_eq!(flat.get_pixel(5, 5).0, [130, 130, 130]);
        assert!(bank.add(&mut flat, 2, &b, 1.0).is_err());
    }

    /// A patch hanging over each edge of the frame changes the pixels inside by what the
    /// per-pixel formula says and leaves the rest; one wholly outside changes nothing.
    #[test]
    fn a_patch_over_the_frames_edges_is_clipped_to_it() {
        let texture = RgbImage::from_fn(80, 60, |x, y| {
            let v = (40 + (x * 37 + y * 11) % 150) as u8;
            image::Rgb([v, v / 2, 255 - v])
        });
        let mut bank = DetailBank::new(24, 16, 1.0);
        let centre = MouthBox {
            cx: 40.0,
            cy: 30.0,
            scale: 1.0,
            angle: 0.0,
        };
        bank.push(&texture, &centre);
        let base = RgbImage::from_pixel(30, 20, image::Rgb([100, 120, 140]));
        for (cx, cy) in [
            (2.0, 3.0),
            (28.0, 18.0),
            (15.0, 10.0),
            (-40.0, 10.0),
            (15.0, 90.0),
        ] {
            let b = MouthBox { cx, cy, ..centre };
            let mut got = base.clone();
            bank.add(&mut got, 0, &b, 0.7).unwrap();
            let (x0, y0) = origin(&b, 24, 16);
            let (fade_x, fade_y) = (fade(24), fade(16));
            for (x, y, px) in got.enumerate_pixels() {
                let (i, j) = (i64::from(x) - x0, i64::from(y) - y0);
                let want = if (0..24).contains(&i) && (0..16).contains(&j) {
                    let (i, j) = (i as usize, j as usize);
                    let d = 0.7 * fade_x[i] * fade_y[j] * f32::from(bank.patches[j * 24 + i]);
                    base.get_pixel(x, y).0.map(|c| to_byte(f32::from(c) + d))
                } else {
                    base.get_pixel(x, y).0
                };
                assert_eq!(px.0, want, "box at ({cx}, {cy}), pixel ({x}, {y})");
            }
        }
    }
}
