//! RGB ⇄ I420 (BT.601, limited "studio" range — the matrix `mouthsync-video`'s decoder
//! assumes, and the one signalled in the SPS of the streams written here).

use image::RgbImage;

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

    /// Converts `img` (even dimensions) into `self`, resizing if needed.
    ///
    /// Luma per pixel; chroma from the 2x2 block mean of the RGB values (fixed point).
    pub fn fill_from_rgb(&mut self, img: &RgbImage) {
        let (w, h) = (img.width() as usize, img.height() as usize);
        if (self.width, self.height) != (w, h) {
            *self = Self::new(w, h);
        }
        let raw = img.as_raw();
        let cw = w / 2;
        // Y = 16 + (65.481 R + 128.553 G + 24.966 B) / 255, 16.16 fixed point.
        const YR: i32 = 16_829;
        const YG: i32 = 33_039;
        const YB: i32 = 6_416;
        for (row, out) in raw.chunks_exact(3 * w).zip(self.y.chunks_exact_mut(w)) {
            for (px, o) in row.chunks_exact(3).zip(out.iter_mut()) {
                let (r, g, b) = (i32::from(px[0]), i32::from(px[1]), i32::from(px[2]));
                *o = ((YR * r + YG * g + YB * b + (16 << 16) + (1 << 15)) >> 16) as u8;
            }
        }
        // Cb = 128 + (-37.797 R - 74.203 G + 112 B)/255, Cr = 128 + (112 R - 93.786 G - 18.214 B)/255.
        const UR: i32 = -9_714;
        const UG: i32 = -19_070;
        const UB: i32 = 28_784;
        const VR: i32 = 28_784;
        const VG: i32 = -24_103;
        const VB: i32 = -4_681;
        for cy in 0..h / 2 {
            let r0 = &raw[(2 * cy) * 3 * w..(2 * cy + 1) * 3 * w];
            let r1 = &raw[(2 * cy + 1) * 3 * w..(2 * cy + 2) * 3 * w];
            for cx in 0..cw {
                let k = 6 * cx;
                let sum = |c: usize| {
                    i32::from(r0[k + c])
                        + i32::from(r0[k + 3 + c])
                        + i32::from(r1[k + c])
                        + i32::from(r1[k + 3 + c])
                };
                let (r, g, b) = (sum(0), sum(1), sum(2));
                // Sums are 4x: shift by 18 instead of 16.
                let u = (UR * r + UG * g + UB * b + (128 << 18) + (1 << 17)) >> 18;
                let v = (VR * r + VG * g + VB * b + (128 << 18) + (1 << 17)) >> 18;
                self.u[cy * cw + cx] = u.clamp(0, 255) as u8;
                self.v[cy * cw + cx] = v.clamp(0, 255) as u8;
            }
        }
    }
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

/// `(Y − 16) · 1.164` in 16.16 fixed point with the rounding half added, per luma value.
const LUMA_TERM: [i32; 256] = {
    let mut t = [0i32; 256];
    let mut y = 0;
    while y < 256 {
        t[y] = (y as i32 - 16) * 76_309 + (1 << 15);
        y += 1;
    }
    t
};

/// Where 0 sits in [`CLAMP`]: luma and chroma terms of 8-bit samples sum to −277…534 after the
/// shift, so every index lies inside the table and the mask in the lookup never changes one.
const CLAMP_OFFSET: i32 = 384;

/// `clamp(i − CLAMP_OFFSET, 0, 255)`.
const CLAMP: [u8; 1024] = {
    let mut t = [0u8; 1024];
    let mut i = 0;
    while i < 1024 {
        let v = i as i32 - CLAMP_OFFSET;
        t[i] = if v < 0 {
            0
        } else if v > 255 {
            255
        } else {
            v as u8
        };
        i += 1;
    }
    t
};

/// Converts a decoded picture back to RGB (BT.601 limited range, nearest chroma).
///
/// Used for the bundled base clip, which is decoded once when a compositor is built.
pub(crate) fn yuv_to_rgb(src: &impl openh264::formats::YUVSource) -> Option<RgbImage> {
    let (w, h) = src.dimensions();
    let (sy, su, sv) = src.strides();
    let (yp, up, vp) = (src.y(), src.u(), src.v());
    if w == 0 || h == 0 {
        return None;
    }
    let (cw, ch) = (w.div_ceil(2), h.div_ceil(2));
    if yp.len() < sy * (h - 1) + w || up.len() < su * (ch - 1) + cw || vp.len() < sv * (ch - 1) + cw
    {
        return None;
    }
    let mut out = vec![0u8; w * h * 3];
    // Row by row, two pixels per chroma sample: the chroma terms are computed once per pair,
    // the luma term and the clamping looked up in tables (the same values as the arithmetic).
    let pixel = |px: &mut [u8], y: u8, (r, g, b): (i32, i32, i32)| {
        let yy = LUMA_TERM[usize::from(y)];
        let clamp = |t: i32| CLAMP[((t >> 16) + CLAMP_OFFSET) as usize & (CLAMP.len() - 1)];
        px[0] = clamp(yy + r);
        px[1] = clamp(yy + g);
        px[2] = clamp(yy + b);
    };
    let chroma = |u: u8, v: u8| {
        let (u, v) = (i32::from(u) - 128, i32::from(v) - 128);
        (104_597 * v, -25_675 * u - 53_279 * v, 132_201 * u)
    };
    for (y, row) in out.chunks_exact_mut(3 * w).enumerate() {
        let yr = &yp[y * sy..y * sy + w];
        let ur = &up[(y / 2) * su..(y / 2) * su + cw];
        let vr = &vp[(y / 2) * sv..(y / 2) * sv + cw];
        let mut pairs = row.chunks_exact_mut(6);
        for (((px, ys), &u), &v) in pairs.by_ref().zip(yr.chunks_exact(2)).zip(ur).zip(vr) {
            let c = chroma(u, v);
            pixel(&mut px[..3], ys[0], c);
            pixel(&mut px[3..], ys[1], c);
        }
        let last = pairs.into_remainder();
        if !last.is_empty() {
            pixel(last, yr[w - 1], chroma(ur[cw - 1], vr[cw - 1]));
        }
    }
    RgbImage::from_raw(u32::try_from(w).ok()?, u32::try_from(h).ok()?, out)
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let (w, h) = (256usize, 2usize);
        let mut p = I420::new(w, h);
        for (i, v) in p.y.iter_mut().enumerate() {
            *v = (i % 256) as u8;
        }
        for u in (0..=255u8).step_by(15).chain([255]) {
            for v in (0..=255u8).step_by(15).chain([255]) {
                p.u.fill(u);
                p.v.fill(v);
                // Neighbouring pairs with other chroma, so a mix-up between pairs shows.
                p.u[1] = 255 - u;
                p.v[2] = 255 - v;
                assert_eq!(
                    yuv_to_rgb(&p).unwrap(),
                    yuv_to_rgb_reference(&p),
                    "u {u} v {v}"
                );
            }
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
        let back = yuv_to_rgb(&yuv).unwrap();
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
