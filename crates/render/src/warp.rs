//! Resampling between crop space and source (frame) pixels.

use image::{Rgb32FImage, RgbImage};
use mouthsync_video::MouthBox;

/// Samples `patch` — a crop-space image placed in the frame by `placement` (crop pixel
/// `(u, v)` sits at `placement.crop_to_source(u, v, ..)`) — bilinearly at the source
/// pixels `(x0 + i, y0 + j)`, `0 ≤ i < w`, `0 ≤ j < h`. Outside the patch its border
/// pixels are repeated.
///
/// Eight pixels at a time with AVX2 where the CPU has it: the same operations lane by lane
/// (no fused multiply-add), so the same floats.
#[must_use]
pub fn patch_to_source_grid(
    patch: &Rgb32FImage,
    placement: &MouthBox,
    x0: i64,
    y0: i64,
    w: u32,
    h: u32,
) -> Rgb32FImage {
    #[cfg(target_arch = "x86_64")]
    let wide = mouthsync_hmm::simd::avx2();
    #[cfg(not(target_arch = "x86_64"))]
    let wide = false;
    sample_grid(patch, placement, (x0, y0, w, h), wide)
}

/// [`patch_to_source_grid`], with the AVX2 rows only if `wide` (which the caller has checked
/// the CPU for).
fn sample_grid(
    patch: &Rgb32FImage,
    placement: &MouthBox,
    (x0, y0, w, h): (i64, i64, u32, u32),
    wide: bool,
) -> Rgb32FImage {
    let (pw, ph) = patch.dimensions();
    let mut out = Rgb32FImage::new(w, h);
    if pw == 0 || ph == 0 || w == 0 {
        return out;
    }
    let px = patch.as_raw().as_chunks::<3>().0;
    let size = (pw as usize, ph as usize);
    let rows = out.as_chunks_mut::<3>().0.chunks_exact_mut(w as usize);
    // The grid's columns and rows scaled once each, not at every pixel.
    let to_crop = placement.source_to_crop_parts(pw, ph);
    let dxs: Vec<f32> = (0..w as i64)
        .map(|i| to_crop.scaled_x((x0 + i) as f32))
        .collect();
    for (j, row) in rows.enumerate() {
        let dy = to_crop.scaled_y((y0 + j as i64) as f32);
        let done = if wide {
            rows8(px, size, &to_crop, &dxs, dy, row)
        } else {
            0
        };
        for (o, &dx) in row[done..].iter_mut().zip(&dxs[done..]) {
            *o = bilinear(px, size, to_crop.crop_of(dx, dy));
        }
    }
    out
}

/// The patch `px` (`size` = width, height, both ≥ 1) sampled bilinearly at crop point `(u, v)`,
/// clamped to the patch.
#[inline]
fn bilinear(px: &[[f32; 3]], (pw, ph): (usize, usize), (u, v): (f32, f32)) -> [f32; 3] {
    let (u, v) = (u.clamp(0.0, (pw - 1) as f32), v.clamp(0.0, (ph - 1) as f32));
    let (u0, v0) = (u as usize, v as usize);
    let (u1, v1) = ((u0 + 1).min(pw - 1), (v0 + 1).min(ph - 1));
    let (fu, fv) = (u - u0 as f32, v - v0 as f32);
    let (p00, p10) = (px[v0 * pw + u0], px[v0 * pw + u1]);
    let (p01, p11) = (px[v1 * pw + u0], px[v1 * pw + u1]);
    std::array::from_fn(|c| {
        let top = p00[c] + fu * (p10[c] - p00[c]);
        let bot = p01[c] + fu * (p11[c] - p01[c]);
        top + fv * (bot - top)
    })
}

/// Samples the leading multiple of eight pixels of one grid row with AVX2 and says how many
/// (fewer where a crop coordinate is not a number: the rest is the caller's); only called where
/// the CPU has AVX2.
fn rows8(
    px: &[[f32; 3]],
    size: (usize, usize),
    to_crop: &mouthsync_video::track::SourceToCrop,
    dxs: &[f32],
    dy: f32,
    out: &mut [[f32; 3]],
) -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: callers pass `wide` only when `mouthsync_hmm::simd::avx2()` said so.
        unsafe { simd::rows8_avx2(px, size, to_crop, dxs, dy, out) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = (px, size, to_crop, dxs, dy, out);
        0
    }
}

/// [`bilinear`] for eight pixels in eight lanes: the crop point, its clamp (`max` then `min`
/// with the operands in the order that keeps a −0, as `f32::clamp` does), the corners' indices
/// and each corner channel's gather, then the same three interpolations.
#[cfg(target_arch = "x86_64")]
mod simd {
    use mouthsync_video::track::SourceToCrop;
    use std::arch::x86_64::{
        _mm256_add_epi32, _mm256_add_ps, _mm256_cmp_ps, _mm256_cvtepi32_ps, _mm256_cvttps_epi32,
        _mm256_i32gather_ps, _mm256_loadu_ps, _mm256_max_ps, _mm256_min_epi32, _mm256_min_ps,
        _mm256_movemask_ps, _mm256_mul_ps, _mm256_mullo_epi32, _mm256_set1_epi32, _mm256_set1_ps,
        _mm256_setzero_ps, _mm256_storeu_ps, _mm256_sub_ps, _CMP_UNORD_Q,
    };

    /// See [`super::rows8`].
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn rows8_avx2(
        px: &[[f32; 3]],
        (pw, ph): (usize, usize),
        m: &SourceToCrop,
        dxs: &[f32],
        dy: f32,
        out: &mut [[f32; 3]],
    ) -> usize {
        // Float indices into the patch must fit the gathers' 32-bit lanes.
        if pw * ph > px.len() || 3 * px.len() > i32::MAX as usize {
            return 0;
        }
        let cos = _mm256_set1_ps(m.cos);
        let (neg_sin, zero) = (_mm256_set1_ps(-m.sin), _mm256_setzero_ps());
        // `crop_of`'s `s · dy` and `c · dy`: the same products at every pixel of the row.
        let (sin_dy, cos_dy) = (_mm256_set1_ps(m.sin * dy), _mm256_set1_ps(m.cos * dy));
        let (half_w, half_h) = (_mm256_set1_ps(m.half_w), _mm256_set1_ps(m.half_h));
        let (max_u, max_v) = (
            _mm256_set1_ps((pw - 1) as f32),
            _mm256_set1_ps((ph - 1) as f32),
        );
        let (last_u, last_v) = (
            _mm256_set1_epi32((pw - 1) as i32),
            _mm256_set1_epi32((ph - 1) as i32),
        );
        let (one, three, row) = (
            _mm256_set1_epi32(1),
            _mm256_set1_epi32(3),
            _mm256_set1_epi32(3 * pw as i32),
        );
        let floats = px.as_ptr().cast::<f32>();
        let n = dxs.len().min(out.len()) / 8;
        for k in 0..n {
            // SAFETY: `8 k + 8 ≤ dxs.len()`.
            let dx = unsafe { _mm256_loadu_ps(dxs.as_ptr().add(8 * k)) };
            let u = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(cos, dx), sin_dy), half_w);
            let v = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(neg_sin, dx), cos_dy), half_h);
            if _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_UNORD_Q>(u, v)) != 0 {
                return 8 * k;
            }
            let u = _mm256_min_ps(max_u, _mm256_max_ps(zero, u));
            let v = _mm256_min_ps(max_v, _mm256_max_ps(zero, v));
            let (u0, v0) = (_mm256_cvttps_epi32(u), _mm256_cvttps_epi32(v));
            let u1 = _mm256_min_epi32(_mm256_add_epi32(u0, one), last_u);
            let v1 = _mm256_min_epi32(_mm256_add_epi32(v0, one), last_v);
            let fu = _mm256_sub_ps(u, _mm256_cvtepi32_ps(u0));
            let fv = _mm256_sub_ps(v, _mm256_cvtepi32_ps(v0));
            let (c0, c1) = (_mm256_mullo_epi32(u0, three), _mm256_mullo_epi32(u1, three));
            let (r0, r1) = (_mm256_mullo_epi32(v0, row), _mm256_mullo_epi32(v1, row));
            let corners = [
                _mm256_add_epi32(r0, c0),
                _mm256_add_epi32(r0, c1),
                _mm256_add_epi32(r1, c0),
                _mm256_add_epi32(r1, c1),
            ];
            let mut planes = [[0f32; 8]; 3];
            for (c, plane) in planes.iter_mut().enumerate() {
                // SAFETY: every index is `3 (v · pw + u) ≤ 3 (pw · ph − 1)` with `u < pw`,
                // `v < ph` (clamped), so `index + c < 3 px.len()`, all within `i32`.
                let [p00, p10, p01, p11] =
                    corners.map(|i| unsafe { _mm256_i32gather_ps::<4>(floats.add(c), i) });
                let top = _mm256_add_ps(p00, _mm256_mul_ps(fu, _mm256_sub_ps(p10, p00)));
                let bot = _mm256_add_ps(p01, _mm256_mul_ps(fu, _mm256_sub_ps(p11, p01)));
                let value = _mm256_add_ps(top, _mm256_mul_ps(fv, _mm256_sub_ps(bot, top)));
                // SAFETY: `plane` holds eight floats.
                unsafe { _mm256_storeu_ps(plane.as_mut_ptr(), value) };
            }
            for (i, o) in out[8 * k..8 * k + 8].iter_mut().enumerate() {
                *o = [planes[0][i], planes[1][i], planes[2][i]];
            }
        }
        8 * n
    }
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

    /// The AVX2 rows give the scalar path's floats bit for bit: rotated and scaled placements
    /// reaching beyond the patch on every side (the clamps), grids of widths that are not
    /// multiples of eight, one-pixel patches, and a placement whose crop points are not numbers.
    #[test]
    fn wide_rows_give_the_scalar_floats() {
        #[cfg(target_arch = "x86_64")]
        if !mouthsync_hmm::simd::avx2() {
            eprintln!("no AVX2: nothing to compare");
            return;
        }
        let mut state = 0x5eed_u64;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut compared = 0;
        for round in 0..300 {
            let (pw, ph) = if round % 50 == 0 {
                (1, 1)
            } else {
                (3 + round % 40, 2 + round % 31)
            };
            let patch = Rgb32FImage::from_fn(pw, ph, |x, y| {
                image::Rgb([
                    x as f32 * 3.7,
                    y as f32 * 1.3 + 0.25,
                    ((x * 7 + y * 11) % 13) as f32,
                ])
            });
            let b = MouthBox {
                cx: 40.0 * next() - 5.0,
                cy: 40.0 * next() - 5.0,
                scale: if round == 7 {
                    f32::NAN
                } else {
                    0.3 + 2.0 * next()
                },
                angle: next() - 0.5,
            };
            let grid = (
                next() as i64 * 30 - 10,
                next() as i64 * 30 - 10,
                1 + round % 29,
                1 + round % 17,
            );
            let (wide, plain) = (
                sample_grid(&patch, &b, grid, true),
                sample_grid(&patch, &b, grid, false),
            );
            let bits =
                |img: &Rgb32FImage| img.as_raw().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&wide), bits(&plain), "round {round}");
            compared += wide.len();
        }
        assert!(compared > 100_000, "{compared} floats compared");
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
