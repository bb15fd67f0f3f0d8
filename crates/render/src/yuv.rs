//! RGB ⇄ I420 (BT.601, limited "studio" range — the matrix `mouthsync-video`'s decoder
//! assumes, and the one signalled in the SPS of the streams written here): the encoder's
//! RGB → I420, and the way back with [`mouthsync_video::yuv`]'s nearest-chroma conversion,
//! sixteen pixels at a time with AVX2 where the CPU has it.

use image::RgbImage;
use mouthsync_video::yuv::{nearest_to_rgb_with, to_rgb, ChromaFilter, Planes};

/// An I420 picture (planar Y, U, V; chroma subsampled 2x2), tightly packed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct I420 {
    /// Luma width (even).
    pub width: usize,
    /// Luma height (even).
    pub height: usize,
    /// `width * height` luma samples.
    pub y: Vec<u8>,
    /// `width/2 * height/2` Cb samples.
    pub u: Vec<u8>,
    /// `width/2 * height/2` Cr samples.
    pub v: Vec<u8>,
}

impl I420 {
    /// A black picture of the given (even) size.
    #[must_use]
    pub fn new(width: usize, height: usize) -> Self {
        let c = (width / 2) * (height / 2);
        Self {
            width,
            height,
            y: vec![16; width * height],
            u: vec![128; c],
            v: vec![128; c],
        }
    }

    /// A copy of a decoded picture (its planes without the strides' padding; odd sizes are
    /// cut to even ones).
    #[must_use]
    pub fn from_source(src: &impl openh264::formats::YUVSource) -> Self {
        let (w, h) = src.dimensions();
        let (w, h) = (w & !1, h & !1);
        let (sy, su, sv) = src.strides();
        let (cw, ch) = (w / 2, h / 2);
        Self {
            width: w,
            height: h,
            y: packed_plane(src.y(), sy, w, h),
            u: packed_plane(src.u(), su, cw, ch),
            v: packed_plane(src.v(), sv, cw, ch),
        }
    }

    /// Converts `img` (even dimensions) into `self`, resizing if needed.
    ///
    /// Luma per pixel; chroma from the 2x2 block mean of the RGB values (fixed point). Each row
    /// pair is first split into planar R, G and B, so that the arithmetic runs over plain
    /// arrays the compiler vectorises; the integer formulas are [`luma_of`] and
    /// [`chroma_of`], exactly.
    pub fn fill_from_rgb(&mut self, img: &RgbImage) {
        #[cfg(target_arch = "x86_64")]
        if mouthsync_hmm::simd::avx2() {
            // SAFETY: the CPU has AVX2 (checked above).
            return unsafe { self.fill_from_rgb_avx2(img) };
        }
        self.fill_from_rgb_body(img);
    }

    /// [`I420::fill_from_rgb`] compiled for AVX2: the same integer arithmetic, eight 32-bit
    /// products an instruction (baseline x86-64 has no 32-bit vector multiply).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn fill_from_rgb_avx2(&mut self, img: &RgbImage) {
        self.fill_from_rgb_body(img);
    }

    #[inline(always)]
    fn fill_from_rgb_body(&mut self, img: &RgbImage) {
        let (w, h) = (img.width() as usize, img.height() as usize);
        if (self.width, self.height) != (w, h) {
            *self = Self::new(w, h);
        }
        let raw = img.as_raw();
        let cw = w / 2;
        // Planar R, G, B of the two rows of a chroma row.
        let mut planes = vec![0u8; 6 * w];
        // The 2x2 block sums of R, G and B along a chroma row.
        let mut sums = vec![0i32; 3 * cw];
        for cy in 0..h / 2 {
            let (p0, p1) = planes.split_at_mut(3 * w);
            for (rgb, plane) in [(2 * cy, p0), (2 * cy + 1, p1)] {
                let src = &raw[rgb * 3 * w..(rgb + 1) * 3 * w];
                let (r, gb) = plane.split_at_mut(w);
                let (g, b) = gb.split_at_mut(w);
                split_rgb(src, r, g, b);
                let out = &mut self.y[rgb * w..(rgb + 1) * w];
                for (((o, &r), &g), &b) in out.iter_mut().zip(&*r).zip(&*g).zip(&*b) {
                    *o = luma_of(r, g, b);
                }
            }
            let (p0, p1) = planes.split_at(3 * w);
            let (r0, g0, b0) = (&p0[..w], &p0[w..2 * w], &p0[2 * w..]);
            let (r1, g1, b1) = (&p1[..w], &p1[w..2 * w], &p1[2 * w..]);
            let u = &mut self.u[cy * cw..(cy + 1) * cw];
            let v = &mut self.v[cy * cw..(cy + 1) * cw];
            let block = |a: &[u8], b: &[u8], out: &mut [i32]| {
                for ((o, a), b) in out.iter_mut().zip(a.chunks_exact(2)).zip(b.chunks_exact(2)) {
                    *o = i32::from(a[0]) + i32::from(a[1]) + i32::from(b[0]) + i32::from(b[1]);
                }
            };
            let (rs, rest) = sums.split_at_mut(cw);
            let (gs, bs) = rest.split_at_mut(cw);
            block(r0, r1, rs);
            block(g0, g1, gs);
            block(b0, b1, bs);
            for ((((u, v), &r), &g), &b) in
                u.iter_mut().zip(v.iter_mut()).zip(&*rs).zip(&*gs).zip(&*bs)
            {
                (*u, *v) = chroma_of(r, g, b);
            }
        }
    }

    /// The planes of the whole picture.
    #[must_use]
    pub fn planes(&self) -> Planes<'_> {
        Planes {
            width: self.width,
            height: self.height,
            y: &self.y,
            u: &self.u,
            v: &self.v,
            y_stride: self.width,
            u_stride: self.width / 2,
            v_stride: self.width / 2,
        }
    }

    /// The RGB pixels of the rectangle at `(x0, y0)` (even: on the chroma grid) of size
    /// `w × h`: what [`yuv_to_rgb`] of the whole picture has there, pixel for pixel. `None` if
    /// the rectangle is empty, not on the chroma grid or not inside the picture.
    #[must_use]
    pub fn rect_to_rgb(&self, x0: usize, y0: usize, w: usize, h: usize) -> Option<RgbImage> {
        if w == 0
            || h == 0
            || !x0.is_multiple_of(2)
            || !y0.is_multiple_of(2)
            || x0 + w > self.width
            || y0 + h > self.height
        {
            return None;
        }
        let c0 = (y0 / 2) * (self.width / 2) + x0 / 2;
        yuv_to_rgb(&Planes {
            width: w,
            height: h,
            y: self.y.get(y0 * self.width + x0..)?,
            u: self.u.get(c0..)?,
            v: self.v.get(c0..)?,
            ..self.planes()
        })
    }

    /// Replaces the rectangle at `(x0, y0)` (even) with `img` (even size), converted as
    /// [`I420::fill_from_rgb`] converts a whole picture. Returns false (and changes nothing)
    /// if it is not on the chroma grid or not inside the picture.
    pub fn put_rgb(&mut self, x0: usize, y0: usize, img: &RgbImage) -> bool {
        let (w, h) = (img.width() as usize, img.height() as usize);
        if ![x0, y0, w, h].iter().all(|v| v.is_multiple_of(2)) {
            return false;
        }
        if x0 + w > self.width || y0 + h > self.height {
            return false;
        }
        let mut part = I420::new(w, h);
        part.fill_from_rgb(img);
        let (cw, pcw, pch) = (self.width / 2, w / 2, h / 2);
        let c0 = (y0 / 2) * cw + x0 / 2;
        copy_plane(
            &mut self.y[y0 * self.width + x0..],
            self.width,
            &part.y,
            w,
            w,
            h,
        );
        copy_plane(&mut self.u[c0..], cw, &part.u, pcw, pcw, pch);
        copy_plane(&mut self.v[c0..], cw, &part.v, pcw, pcw, pch);
        true
    }
}

/// The `w × h` samples of `src` (rows `src_stride` apart, starting at the first sample) without
/// the padding between rows (each byte written once, not zeroed first).
fn packed_plane(src: &[u8], src_stride: usize, w: usize, h: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(w * h);
    for r in 0..h {
        out.extend_from_slice(&src[r * src_stride..r * src_stride + w]);
    }
    out
}

/// Copies `w × h` samples from `src` (rows `src_stride` apart) to `dst` (rows `dst_stride`
/// apart), both slices starting at the first sample.
fn copy_plane(
    dst: &mut [u8],
    dst_stride: usize,
    src: &[u8],
    src_stride: usize,
    w: usize,
    h: usize,
) {
    for r in 0..h {
        dst[r * dst_stride..r * dst_stride + w]
            .copy_from_slice(&src[r * src_stride..r * src_stride + w]);
    }
}

/// Splits packed RGB pixels into planes (`r`, `g`, `b` as long as `src` has pixels).
fn split_rgb(src: &[u8], r: &mut [u8], g: &mut [u8], b: &mut [u8]) {
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if mouthsync_hmm::simd::ssse3() {
        // SAFETY: the CPU has SSSE3 (checked above); `split16_ssse3` reads and writes only
        // within the slices it is given.
        done = unsafe { simd::split16_ssse3(src, r, g, b) };
    }
    for (((px, r), g), b) in src[3 * done..]
        .chunks_exact(3)
        .zip(&mut r[done..])
        .zip(&mut g[done..])
        .zip(&mut b[done..])
    {
        (*r, *g, *b) = (px[0], px[1], px[2]);
    }
}

/// BT.601 limited-range luma of one pixel: `Y = 16 + (65.481 R + 128.553 G + 24.966 B) / 255`
/// in 16.16 fixed point.
#[inline(always)]
fn luma_of(r: u8, g: u8, b: u8) -> u8 {
    const YR: i32 = 16_829;
    const YG: i32 = 33_039;
    const YB: i32 = 6_416;
    let (r, g, b) = (i32::from(r), i32::from(g), i32::from(b));
    ((YR * r + YG * g + YB * b + (16 << 16) + (1 << 15)) >> 16) as u8
}

/// BT.601 limited-range chroma of a 2x2 block from the sums of its four pixels' channels:
/// `Cb = 128 + (-37.797 R - 74.203 G + 112 B) / 255`,
/// `Cr = 128 + (112 R - 93.786 G - 18.214 B) / 255` (the sums are 4x: a shift of 18).
#[inline(always)]
fn chroma_of(r: i32, g: i32, b: i32) -> (u8, u8) {
    const UR: i32 = -9_714;
    const UG: i32 = -19_070;
    const UB: i32 = 28_784;
    const VR: i32 = 28_784;
    const VG: i32 = -24_103;
    const VB: i32 = -4_681;
    let u = (UR * r + UG * g + UB * b + (128 << 18) + (1 << 17)) >> 18;
    let v = (VR * r + VG * g + VB * b + (128 << 18) + (1 << 17)) >> 18;
    (u.clamp(0, 255) as u8, v.clamp(0, 255) as u8)
}

impl openh264::formats::YUVSource for I420 {
    fn dimensions(&self) -> (usize, usize) {
        (self.width, self.height)
    }
    fn strides(&self) -> (usize, usize, usize) {
        (self.width, self.width / 2, self.width / 2)
    }
    fn y(&self) -> &[u8] {
        &self.y
    }
    fn u(&self) -> &[u8] {
        &self.u
    }
    fn v(&self) -> &[u8] {
        &self.v
    }
}

/// Converts the leading multiple of sixteen pixels of one row with AVX2 and says how many; only
/// called where the CPU has AVX2 (`yuv_to_rgb`'s check).
fn rows16(yr: &[u8], ur: &[u8], vr: &[u8], out: &mut [u8]) -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        // SAFETY: callers pass `wide` only when `mouthsync_hmm::simd::avx2()` said so.
        unsafe { simd::rows16_avx2(yr, ur, vr, out) }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = (yr, ur, vr, out);
        0
    }
}

/// The conversion sixteen pixels (eight chroma pairs) at a time: the same integer arithmetic in
/// eight 32-bit lanes, the clamp done by the saturating packs (every sum lies in −277…534, within
/// 16 bits), and the planar result interleaved to RGB with byte shuffles.
#[cfg(target_arch = "x86_64")]
mod simd {
    use mouthsync_video::yuv::{K_BU, K_GU, K_GV, K_RV, K_Y};
    use std::arch::x86_64::{
        __m128i, __m256i, _mm256_add_epi32, _mm256_castsi256_si128, _mm256_cvtepu16_epi32,
        _mm256_cvtepu8_epi32, _mm256_mullo_epi32, _mm256_packs_epi32, _mm256_packus_epi16,
        _mm256_permute4x64_epi64, _mm256_set1_epi32, _mm256_srai_epi32, _mm256_sub_epi32,
        _mm256_unpackhi_epi32, _mm256_unpacklo_epi32, _mm_and_si128, _mm_loadl_epi64,
        _mm_loadu_si128, _mm_or_si128, _mm_set1_epi16, _mm_shuffle_epi8, _mm_srli_epi16,
        _mm_storeu_si128,
    };

    /// The byte masks between 16 packed RGB pixels (48 bytes, byte `n` is channel `n % 3` of
    /// pixel `n / 3`) and their three planes, for `_mm_shuffle_epi8` (`0x80` gives zero):
    /// `gather`, indexed `[channel][input block]`, picks from each 16-byte block of the packed
    /// bytes the channel's sixteen; otherwise, indexed `[output block][channel]`, it places the
    /// channel's sixteen into each block of the packed output.
    const fn interleave_masks(gather: bool) -> [[[u8; 16]; 3]; 3] {
        let mut m = [[[0x80u8; 16]; 3]; 3];
        let mut n = 0;
        while n < 48 {
            let (block, at, channel, pixel) = (n / 16, n % 16, n % 3, n / 3);
            if gather {
                m[channel][block][pixel] = at as u8;
            } else {
                m[block][channel][at] = pixel as u8;
            }
            n += 1;
        }
        m
    }

    /// For output block `k` (bytes `16k..16k+16` of the 48) and channel `c`: which byte of that
    /// channel's sixteen goes where.
    const SHUFFLES: [[[u8; 16]; 3]; 3] = interleave_masks(false);

    /// For channel `c` and input block `k` (bytes `16k..16k+16` of 48 packed bytes): which byte
    /// of the block goes to each of the channel's sixteen.
    const GATHERS: [[[u8; 16]; 3]; 3] = interleave_masks(true);

    /// Splits packed RGB into planes sixteen pixels at a time (byte shuffles); returns how many
    /// pixels it split (a multiple of sixteen), the rest is the caller's.
    #[target_feature(enable = "ssse3")]
    pub(super) unsafe fn split16_ssse3(
        src: &[u8],
        r: &mut [u8],
        g: &mut [u8],
        b: &mut [u8],
    ) -> usize {
        let n = (src.len() / 48)
            .min(r.len() / 16)
            .min(g.len() / 16)
            .min(b.len() / 16);
        for i in 0..n {
            // SAFETY: `48 i + 48 ≤ src.len()` and `16 i + 16 ≤` each plane's length (`n`).
            let block = |k: usize| unsafe {
                _mm_loadu_si128(src.as_ptr().add(48 * i + 16 * k).cast::<__m128i>())
            };
            let (b0, b1, b2) = (block(0), block(1), block(2));
            for (c, plane) in [&mut *r, &mut *g, &mut *b].into_iter().enumerate() {
                // SAFETY: the masks are 16 bytes each.
                let mask =
                    |k: usize| unsafe { _mm_loadu_si128(GATHERS[c][k].as_ptr().cast::<__m128i>()) };
                let v = _mm_or_si128(
                    _mm_or_si128(_mm_shuffle_epi8(b0, mask(0)), _mm_shuffle_epi8(b1, mask(1))),
                    _mm_shuffle_epi8(b2, mask(2)),
                );
                // SAFETY: see above.
                unsafe { _mm_storeu_si128(plane.as_mut_ptr().add(16 * i).cast::<__m128i>(), v) };
            }
        }
        16 * n
    }

    /// `(y − 16) · K_Y + 2¹⁵` per lane.
    #[target_feature(enable = "avx2")]
    fn luma(y: __m256i) -> __m256i {
        _mm256_add_epi32(
            _mm256_mullo_epi32(
                _mm256_sub_epi32(y, _mm256_set1_epi32(16)),
                _mm256_set1_epi32(K_Y),
            ),
            _mm256_set1_epi32(1 << 15),
        )
    }

    /// One channel of sixteen pixels in order, clamped to bytes, from the even and odd pixels'
    /// luma terms and the pairs' chroma term.
    #[target_feature(enable = "avx2")]
    fn channel(even: __m256i, odd: __m256i, chroma: __m256i) -> __m128i {
        let e = _mm256_srai_epi32::<16>(_mm256_add_epi32(even, chroma));
        let o = _mm256_srai_epi32::<16>(_mm256_add_epi32(odd, chroma));
        // e0 o0 e1 o1 | e4 o4 e5 o5 and e2 o2 e3 o3 | e6 o6 e7 o7: packed, pixels 0–7 | 8–15.
        let words = _mm256_packs_epi32(_mm256_unpacklo_epi32(e, o), _mm256_unpackhi_epi32(e, o));
        let bytes = _mm256_packus_epi16(words, words);
        _mm256_castsi256_si128(_mm256_permute4x64_epi64::<0b1000>(bytes))
    }

    /// See [`super::rows16`].
    ///
    /// # Safety
    /// The CPU must have AVX2.
    #[target_feature(enable = "avx2")]
    pub(super) unsafe fn rows16_avx2(yr: &[u8], ur: &[u8], vr: &[u8], out: &mut [u8]) -> usize {
        let n = (yr.len() / 16)
            .min(ur.len() / 8)
            .min(vr.len() / 8)
            .min(out.len() / 48);
        // SAFETY (every `unsafe` below): unaligned loads of 16 or 8 bytes from slices of at
        // least that length, unaligned stores of 16 bytes into 16-byte slices.
        let shuffles =
            SHUFFLES.map(|block| block.map(|m| unsafe { _mm_loadu_si128(m.as_ptr().cast()) }));
        let half = _mm256_set1_epi32(128);
        for c in 0..n {
            let (ys, us, vs) = (&yr[16 * c..][..16], &ur[8 * c..][..8], &vr[8 * c..][..8]);
            let y16 = unsafe { _mm_loadu_si128(ys.as_ptr().cast()) };
            let u8s = unsafe { _mm_loadl_epi64(us.as_ptr().cast()) };
            let v8s = unsafe { _mm_loadl_epi64(vs.as_ptr().cast()) };
            let u = _mm256_sub_epi32(_mm256_cvtepu8_epi32(u8s), half);
            let v = _mm256_sub_epi32(_mm256_cvtepu8_epi32(v8s), half);
            let even = luma(_mm256_cvtepu16_epi32(_mm_and_si128(
                y16,
                _mm_set1_epi16(0xff),
            )));
            let odd = luma(_mm256_cvtepu16_epi32(_mm_srli_epi16::<8>(y16)));
            let cr = _mm256_mullo_epi32(v, _mm256_set1_epi32(K_RV));
            let cg = _mm256_add_epi32(
                _mm256_mullo_epi32(u, _mm256_set1_epi32(-K_GU)),
                _mm256_mullo_epi32(v, _mm256_set1_epi32(-K_GV)),
            );
            let cb = _mm256_mullo_epi32(u, _mm256_set1_epi32(K_BU));
            let rgb = [
                channel(even, odd, cr),
                channel(even, odd, cg),
                channel(even, odd, cb),
            ];
            for (block, masks) in out[48 * c..][..48].chunks_exact_mut(16).zip(&shuffles) {
                let mixed = _mm_or_si128(
                    _mm_or_si128(
                        _mm_shuffle_epi8(rgb[0], masks[0]),
                        _mm_shuffle_epi8(rgb[1], masks[1]),
                    ),
                    _mm_shuffle_epi8(rgb[2], masks[2]),
                );
                unsafe { _mm_storeu_si128(block.as_mut_ptr().cast(), mixed) };
            }
        }
        16 * n
    }
}

/// Converts a picture to RGB: [`ChromaFilter::Nearest`], the inverse of
/// [`I420::fill_from_rgb`]'s block means.
///
/// Used for the base clip, decoded once when a compositor is built, and the rectangle each
/// frame repaints.
pub(crate) fn yuv_to_rgb(planes: &Planes<'_>) -> Option<RgbImage> {
    #[cfg(target_arch = "x86_64")]
    let wide = mouthsync_hmm::simd::avx2();
    #[cfg(not(target_arch = "x86_64"))]
    let wide = false;
    yuv_to_rgb_with(planes, wide)
}

/// [`yuv_to_rgb`], sixteen pixels at a time with AVX2 if `wide` (the CPU must have it), the rest
/// of each row (or all of it) with the scalar conversion.
fn yuv_to_rgb_with(planes: &Planes<'_>, wide: bool) -> Option<RgbImage> {
    if wide {
        nearest_to_rgb_with(planes, rows16)
    } else {
        to_rgb(planes, ChromaFilter::Nearest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rectangle's RGB is the whole picture's there; writing RGB into a rectangle changes
    /// that rectangle only, as converting the whole picture would; off-grid or outside
    /// rectangles are refused.
    #[test]
    fn rectangles_convert_as_the_whole_picture() {
        let (w, h) = (38usize, 30usize);
        let rgb = RgbImage::from_fn(w as u32, h as u32, |x, y| {
            let v = (x * 37 + y * 91) as u8;
            image::Rgb([v, v.wrapping_mul(3), (x * y) as u8])
        });
        let mut p = I420::new(w, h);
        p.fill_from_rgb(&rgb);
        let whole = yuv_to_rgb(&p.planes()).unwrap();
        let part = p.rect_to_rgb(6, 4, 17, 11).unwrap();
        for (x, y, px) in part.enumerate_pixels() {
            assert_eq!(px, whole.get_pixel(x + 6, y + 4));
        }
        assert!(p.rect_to_rgb(5, 4, 4, 4).is_none());
        assert!(p.rect_to_rgb(30, 4, 10, 4).is_none());
        // Paint a rectangle: the result is the conversion of the painted RGB picture inside
        // it and the old picture outside.
        let patch = RgbImage::from_fn(12, 8, |x, y| {
            image::Rgb([200, (x * 20) as u8, (y * 30) as u8])
        });
        let mut painted = rgb.clone();
        image::imageops::replace(&mut painted, &patch, 10, 6);
        let mut want = I420::new(w, h);
        want.fill_from_rgb(&painted);
        let mut got = p.clone();
        assert!(got.put_rgb(10, 6, &patch));
        assert_eq!(got, want);
        assert!(!got.put_rgb(11, 6, &patch));
        assert!(!got.put_rgb(30, 6, &patch));
        assert_eq!(got, want);
    }

    /// The conversion pixel by pixel, as the matrix is written: what [`yuv_to_rgb`] must equal.
    fn yuv_to_rgb_reference(p: &I420) -> RgbImage {
        RgbImage::from_fn(p.width as u32, p.height as u32, |x, y| {
            let (x, y) = (x as usize, y as usize);
            let c = (y / 2) * (p.width / 2) + x / 2;
            let (u, v) = (i32::from(p.u[c]) - 128, i32::from(p.v[c]) - 128);
            let yy = (i32::from(p.y[y * p.width + x]) - 16) * 76_309 + (1 << 15);
            let ch = |t: i32| ((yy + t) >> 16).clamp(0, 255) as u8;
            image::Rgb([
                ch(104_597 * v),
                ch(-25_675 * u - 53_279 * v),
                ch(132_201 * u),
            ])
        })
    }

    /// Every luma value with every chroma pair (the clamping at both ends included) converts as
    /// the per-pixel formula does.
    #[test]
    fn conversion_matches_the_per_pixel_formula() {
        // One row pair per (u, v) combination, luma running over all 256 values along it.
        // 256: sixteen-pixel blocks only; 250: blocks and a tail of pairs; 10: pairs only.
        for w in [256usize, 250, 10] {
            let mut p = I420::new(w, 2);
            for (i, v) in p.y.iter_mut().enumerate() {
                *v = ((i + i / w * 128) % 256) as u8;
            }
            for u in (0..=255u8).step_by(15).chain([255]) {
                for v in (0..=255u8).step_by(15).chain([255]) {
                    p.u.fill(u);
                    p.v.fill(v);
                    // Neighbouring pairs with other chroma, so a mix-up between pairs shows.
                    p.u[1] = 255 - u;
                    p.v[2] = 255 - v;
                    let want = yuv_to_rgb_reference(&p);
                    assert_eq!(yuv_to_rgb(&p.planes()).unwrap(), want, "w {w} u {u} v {v}");
                    assert_eq!(
                        yuv_to_rgb_with(&p.planes(), false).unwrap(),
                        want,
                        "w {w} u {u} v {v}"
                    );
                }
            }
        }
    }

    #[test]
    fn rgb_to_i420_is_the_per_pixel_formula() {
        // The formula written out pixel by pixel, with the constants of BT.601 limited range.
        fn reference(img: &RgbImage) -> I420 {
            let (w, h) = (img.width() as usize, img.height() as usize);
            let mut p = I420::new(w, h);
            let px = |x: usize, y: usize| img.get_pixel(x as u32, y as u32).0.map(i32::from);
            for y in 0..h {
                for x in 0..w {
                    let [r, g, b] = px(x, y);
                    let l = (16_829 * r + 33_039 * g + 6_416 * b + (16 << 16) + (1 << 15)) >> 16;
                    p.y[y * w + x] = l as u8;
                }
            }
            for cy in 0..h / 2 {
                for cx in 0..w / 2 {
                    let mut s = [0i32; 3];
                    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let q = px(2 * cx + dx, 2 * cy + dy);
                        (0..3).for_each(|c| s[c] += q[c]);
                    }
                    let u =
                        (-9_714 * s[0] - 19_070 * s[1] + 28_784 * s[2] + (128 << 18) + (1 << 17))
                            >> 18;
                    let v =
                        (28_784 * s[0] - 24_103 * s[1] - 4_681 * s[2] + (128 << 18) + (1 << 17))
                            >> 18;
                    p.u[cy * (w / 2) + cx] = u.clamp(0, 255) as u8;
                    p.v[cy * (w / 2) + cx] = v.clamp(0, 255) as u8;
                }
            }
            p
        }
        let mut seed = 7u32;
        let mut next = move || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 24) as u8
        };
        let mut yuv = I420::new(0, 0);
        for (w, h) in [(2, 2), (6, 4), (34, 10), (360, 288)] {
            let img = RgbImage::from_fn(w, h, |_, _| image::Rgb([next(), next(), next()]));
            yuv.fill_from_rgb(&img);
            assert_eq!(yuv, reference(&img), "{w}x{h}");
            // The build without the run-time choice of instructions gives the same.
            let mut plain = I420::new(0, 0);
            plain.fill_from_rgb_body(&img);
            assert_eq!(plain, yuv, "{w}x{h}");
        }
        // The extremes of every channel, where the chroma clamp acts.
        for c in [
            [255, 0, 0],
            [0, 255, 0],
            [0, 0, 255],
            [255, 255, 0],
            [0, 255, 255],
        ] {
            let img = RgbImage::from_pixel(4, 2, image::Rgb(c));
            yuv.fill_from_rgb(&img);
            assert_eq!(yuv, reference(&img), "{c:?}");
        }
    }

    #[test]
    fn round_trip_is_close() {
        let img = RgbImage::from_fn(16, 8, |x, y| {
            image::Rgb([(x * 15) as u8, (y * 30) as u8, (200 - x * 5) as u8])
        });
        // Flat 2x2 blocks so chroma subsampling loses nothing.
        let img = RgbImage::from_fn(16, 8, |x, y| *img.get_pixel(x & !1, y & !1));
        let mut yuv = I420::new(0, 0);
        yuv.fill_from_rgb(&img);
        let back = yuv_to_rgb(&yuv.planes()).unwrap();
        for (a, b) in img.pixels().zip(back.pixels()) {
            for c in 0..3 {
                assert!(
                    (i32::from(a.0[c]) - i32::from(b.0[c])).abs() <= 3,
                    "{a:?} {b:?}"
                );
            }
        }
        // Primaries.
        let white = RgbImage::from_pixel(2, 2, image::Rgb([255, 255, 255]));
        yuv.fill_from_rgb(&white);
        assert_eq!((yuv.y[0], yuv.u[0], yuv.v[0]), (235, 128, 128));
        let black = RgbImage::from_pixel(2, 2, image::Rgb([0, 0, 0]));
        yuv.fill_from_rgb(&black);
        assert_eq!((yuv.y[0], yuv.u[0], yuv.v[0]), (16, 128, 128));
    }
}
