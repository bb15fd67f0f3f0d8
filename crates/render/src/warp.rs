//! Resampling between crop space and source (frame) pixels.

use image::{Rgb32FImage, RgbImage};
use mouthsync_video::MouthBox;

/// Samples `patch` — a crop-space image placed in the frame by `placement` (crop pixel
/// `(u, v)` sits at `placement.crop_to_source(u, v, ..)`) — bilinearly at the source
/// pixels `(x0 + i, y0 + j)`, `0 ≤ i < w`, `0 ≤ j < h`. Outside the patch its border
/// pixels are repeated.
#[must_use]
pub fn patch_to_source_grid(
    patch: &Rgb32FImage,
    placement: &MouthBox,
    x0: i64,
    y0: i64,
    w: u32,
    h: u32,
) -> Rgb32FImage {
    let (pw, ph) = patch.dimensions();
    let mut out = Rgb32FImage::new(w, h);
    if pw == 0 || ph == 0 {
        return out;
    }
    let raw = patch.as_raw();
    let (pwu, phu) = (pw as usize, ph as usize);
    let (maxu, maxv) = ((pw - 1) as f32, (ph - 1) as f32);
    let data: &mut [f32] = &mut out;
    // The grid's columns and rows scaled once each, not at every pixel.
    let to_crop = placement.source_to_crop_parts(pw, ph);
    let dxs: Vec<f32> = (0..w as i64)
        .map(|i| to_crop.scaled_x((x0 + i) as f32))
        .collect();
    for j in 0..h as usize {
        let dy = to_crop.scaled_y((y0 + j as i64) as f32);
        for (i, &dx) in dxs.iter().enumerate() {
            let (u, v) = to_crop.crop_of(dx, dy);
            let (u, v) = (u.clamp(0.0, maxu), v.clamp(0.0, maxv));
            let (u0, v0) = (u as usize, v as usize);
            let (u1, v1) = ((u0 + 1).min(pwu - 1), (v0 + 1).min(phu - 1));
            let (fu, fv) = (u - u0 as f32, v - v0 as f32);
            let px = |uu: usize, vv: usize| {
                let o = 3 * (vv * pwu + uu);
                &raw[o..o + 3]
            };
            let (p00, p10, p01, p11) = (px(u0, v0), px(u1, v0), px(u0, v1), px(u1, v1));
            let o = 3 * (j * w as usize + i);
            for (c, out) in data[o..o + 3].iter_mut().enumerate() {
                let top = p00[c] + fu * (p10[c] - p00[c]);
                let bot = p01[c] + fu * (p11[c] - p01[c]);
                *out = top + fv * (bot - top);
            }
        }
    }
    out
}

/// `a·(1−t) + b·t` per pixel (same sizes; otherwise `a` is returned).
#[must_use]
pub fn blend(a: &Rgb32FImage, b: &Rgb32FImage, t: f32) -> Rgb32FImage {
    if a.dimensions() != b.dimensions() {
        return a.clone();
    }
    let data = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&x, &y)| x + t * (y - x))
        .collect();
    Rgb32FImage::from_raw(a.width(), a.height(), data).unwrap_or_else(|| a.clone())
}

/// Float image from 8-bit RGB bytes (`width * height * 3` of them; zeros otherwise).
#[must_use]
pub fn rgb_bytes_to_f32(width: u32, height: u32, rgb: &[u8]) -> Rgb32FImage {
    if rgb.len() != width as usize * height as usize * 3 {
        return Rgb32FImage::new(width, height);
    }
    let data = rgb.iter().map(|&v| f32::from(v)).collect();
    Rgb32FImage::from_raw(width, height, data).unwrap_or_else(|| Rgb32FImage::new(width, height))
}

/// `v.round().clamp(0.0, 255.0) as u8` (NaN to 0) without the call to libm's `roundf` that
/// baseline x86-64 makes of `round`: on the clamped value the truncating conversion and one
/// comparison round half away from zero exactly.
#[inline]
#[must_use]
pub fn to_byte(v: f32) -> u8 {
    // Exact in f64 too: `v − t` is exact in either width for the clamped value.
    to_byte_f64(f64::from(v))
}

/// [`to_byte`] for a double.
#[inline]
#[must_use]
pub fn to_byte_f64(v: f64) -> u8 {
    let v = v.clamp(0.0, 255.0);
    let t = v as u8;
    t + u8::from(v - f64::from(t) >= 0.5)
}

/// Rounds a float image to 8 bits.
#[must_use]
pub fn to_u8(img: &Rgb32FImage) -> RgbImage {
    let data = img.as_raw().iter().map(|&v| to_byte(v)).collect();
    RgbImage::from_raw(img.width(), img.height(), data)
        .unwrap_or_else(|| RgbImage::new(img.width(), img.height()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn to_byte_is_round_then_clamp() {
        let mut values = vec![
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            -0.5,
            -0.49,
            0.49999997,
        ];
        for k in -4..(256 * 8 + 8) {
            let v = k as f32 / 8.0;
            values.extend([v, v.next_up(), v.next_down()]);
        }
        for v in values {
            assert_eq!(to_byte(v), v.round().clamp(0.0, 255.0) as u8, "{v}");
            let d = f64::from(v);
            assert_eq!(to_byte_f64(d), d.round().clamp(0.0, 255.0) as u8, "{d}");
            let d = d + 1e-12;
            assert_eq!(to_byte_f64(d), d.round().clamp(0.0, 255.0) as u8, "{d}");
        }
    }

    #[test]
    fn identity_placement_reproduces_the_patch() {
        let patch = Rgb32FImage::from_fn(8, 6, |x, y| image::Rgb([x as f32, y as f32, 7.0]));
        // Crop pixel (u, v) at source (10 + u, 20 + v).
        let b = MouthBox {
            cx: 10.0 + 3.5,
            cy: 20.0 + 2.5,
            scale: 1.0,
            angle: 0.0,
        };
        let out = patch_to_source_grid(&patch, &b, 10, 20, 8, 6);
        for (a, b) in out.pixels().zip(patch.pixels()) {
            for c in 0..3 {
                assert!((a.0[c] - b.0[c]).abs() < 1e-4);
            }
        }
        // Half-pixel shift interpolates.
        let b2 = MouthBox { cx: 13.0, ..b };
        let out = patch_to_source_grid(&patch, &b2, 10, 20, 8, 6);
        assert!((out.get_pixel(3, 0).0[0] - 3.5).abs() < 1e-4);
    }
}
