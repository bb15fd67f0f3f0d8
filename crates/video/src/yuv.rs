//! I420 → RGB in integer arithmetic: BT.601, limited "studio" range (the matrix of the SD
//! source material, and the one signalled in the streams the renderer writes), with either of
//! two chroma filters ([`ChromaFilter`]).

use image::RgbImage;

// BT.601 limited range, 16.16 fixed point: R = 1.164(Y-16) + 1.596(V-128), etc.
/// `255/219`, the luma gain, in 16.16 fixed point.
pub const K_Y: i32 = 76_309;
/// `1.402 · 255/224`, Cr's weight in R.
pub const K_RV: i32 = 104_597;
/// `0.344136 · 255/224`, Cb's weight (subtracted) in G.
pub const K_GU: i32 = 25_675;
/// `0.714136 · 255/224`, Cr's weight (subtracted) in G.
pub const K_GV: i32 = 53_279;
/// `1.772 · 255/224`, Cb's weight in B.
pub const K_BU: i32 = 132_201;

/// An I420 picture's planes, borrowed: each starts at the picture's first sample and has rows
/// `*_stride` samples apart; chroma is subsampled 2x2 (`width.div_ceil(2)` samples a row).
#[derive(Clone, Copy, Debug)]
pub struct Planes<'a> {
    /// Luma width.
    pub width: usize,
    /// Luma height.
    pub height: usize,
    /// Luma samples.
    pub y: &'a [u8],
    /// Cb samples.
    pub u: &'a [u8],
    /// Cr samples.
    pub v: &'a [u8],
    /// Distance between luma rows.
    pub y_stride: usize,
    /// Distance between Cb rows.
    pub u_stride: usize,
    /// Distance between Cr rows.
    pub v_stride: usize,
}

impl<'a> Planes<'a> {
    /// The planes of a decoded picture (or of anything OpenH264 can encode).
    #[must_use]
    pub fn of(src: &'a impl openh264::formats::YUVSource) -> Self {
        let (width, height) = src.dimensions();
        let (y_stride, u_stride, v_stride) = src.strides();
        Self {
            width,
            height,
            y: src.y(),
            u: src.u(),
            v: src.v(),
            y_stride,
            u_stride,
            v_stride,
        }
    }

    /// Whether the planes hold a picture of their size: not empty, no row longer than its
    /// stride, and every row inside its plane.
    fn is_whole(&self) -> bool {
        let (w, h) = (self.width, self.height);
        if w == 0 || h == 0 {
            return false;
        }
        let (cw, ch) = (w.div_ceil(2), h.div_ceil(2));
        self.y_stride >= w
            && self.u_stride >= cw
            && self.v_stride >= cw
            && self.y.len() >= self.y_stride * (h - 1) + w
            && self.u.len() >= self.u_stride * (ch - 1) + cw
            && self.v.len() >= self.v_stride * (ch - 1) + cw
    }
}

/// How chroma, sampled once for each 2x2 block of luma, is brought to every pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChromaFilter {
    /// Bilinear, with the H.264 default 4:2:0 siting (co-sited with even luma columns, half-way
    /// between luma rows): no colour fringes at lip edges. The corpus videos are decoded so
    /// for the features every model is trained on.
    Bilinear,
    /// Each chroma sample for its whole 2x2 block: the inverse of the renderer's RGB → I420
    /// (which takes a block's mean), and the faster; what the renderer reads its own
    /// pictures back with.
    Nearest,
}

/// Converts `planes` to RGB with `filter`; `None` if the planes do not hold a whole picture of
/// their size (or it is empty).
#[must_use]
pub fn to_rgb(planes: &Planes<'_>, filter: ChromaFilter) -> Option<RgbImage> {
    match filter {
        ChromaFilter::Bilinear => bilinear_to_rgb(planes),
        ChromaFilter::Nearest => nearest_to_rgb_with(planes, |_, _, _, _| 0),
    }
}

fn bilinear_to_rgb(p: &Planes<'_>) -> Option<RgbImage> {
    if !p.is_whole() {
        return None;
    }
    let (w, h) = (p.width, p.height);
    let (sy, su, sv) = (p.y_stride, p.u_stride, p.v_stride);
    let (yp, up, vp) = (p.y, p.u, p.v);
    let (cw, ch) = (w.div_ceil(2), h.div_ceil(2));
    let width = u32::try_from(w).ok()?;
    let height = u32::try_from(h).ok()?;
    let mut out = vec![0u8; w * h * 3];
    // Vertically interpolated chroma rows, scaled by 4.
    let mut urow = vec![0i32; cw];
    let mut vrow = vec![0i32; cw];
    // Horizontally interpolated chroma of the current row, centred and scaled by 8
    // (one spare element so that pairs can be written without a tail case).
    let mut uu = vec![0i32; 2 * cw];
    let mut vv = vec![0i32; 2 * cw];
    // Planar RGB of the current row; interleaved at the end. Keeping the arithmetic
    // planar and branch-free lets the compiler vectorise it.
    let mut rr = vec![0u8; w];
    let mut gg = vec![0u8; w];
    let mut bb = vec![0u8; w];
    for y in 0..h {
        // Chroma sample j sits at luma row 2j + 0.5, so even rows mix rows j-1 and j with
        // weights 1/4, 3/4; odd rows mix j and j+1 with weights 3/4, 1/4.
        let j = y / 2;
        let (ja, jb, wa, wb) = if y % 2 == 0 {
            (j.saturating_sub(1), j, 1, 3)
        } else {
            (j, (j + 1).min(ch - 1), 3, 1)
        };
        let (ua, ub) = (&up[ja * su..ja * su + cw], &up[jb * su..jb * su + cw]);
        let (va, vb) = (&vp[ja * sv..ja * sv + cw], &vp[jb * sv..jb * sv + cw]);
        for (o, (&a, &b)) in urow.iter_mut().zip(ua.iter().zip(ub)) {
            *o = wa * i32::from(a) + wb * i32::from(b);
        }
        for (o, (&a, &b)) in vrow.iter_mut().zip(va.iter().zip(vb)) {
            *o = wa * i32::from(a) + wb * i32::from(b);
        }
        // Horizontal: chroma sample i is co-sited with luma column 2i.
        for (src, dst) in [(&urow, &mut uu), (&vrow, &mut vv)] {
            for (pair, ab) in dst.chunks_exact_mut(2).zip(src.windows(2)) {
                pair[0] = 2 * ab[0] - 1024;
                pair[1] = ab[0] + ab[1] - 1024;
            }
            // Last chroma column: no right neighbour, replicate.
            let last = src[cw - 1];
            dst[2 * cw - 2] = 2 * last - 1024;
            dst[2 * cw - 1] = 2 * last - 1024;
        }
        let orow = &mut out[y * w * 3..(y + 1) * w * 3];
        convert_row(
            &yp[y * sy..y * sy + w],
            &uu,
            &vv,
            (&mut rr, &mut gg, &mut bb),
            orow,
        );
    }
    RgbImage::from_raw(width, height, out)
}

/// One row of the YUV→RGB matrix. `uu`/`vv` are chroma minus 128, scaled by 8.
/// All slices are re-bound to the row length first so that the loops carry no bounds
/// checks and vectorise.
fn convert_row(
    yrow: &[u8],
    uu: &[i32],
    vv: &[i32],
    planar: (&mut [u8], &mut [u8], &mut [u8]),
    orow: &mut [u8],
) {
    let w = yrow.len().min(uu.len()).min(vv.len()).min(orow.len() / 3);
    let (yrow, uu, vv) = (&yrow[..w], &uu[..w], &vv[..w]);
    let (rr, gg, bb) = planar;
    let w = w.min(rr.len()).min(gg.len()).min(bb.len());
    let (rr, gg, bb) = (&mut rr[..w], &mut gg[..w], &mut bb[..w]);
    for x in 0..w {
        let c = (i32::from(yrow[x]) - 16) * K_Y + (1 << 15);
        let (u, v) = (uu[x], vv[x]);
        rr[x] = ((c + ((K_RV * v) >> 3)) >> 16).clamp(0, 255) as u8;
        gg[x] = ((c - ((K_GU * u + K_GV * v) >> 3)) >> 16).clamp(0, 255) as u8;
        bb[x] = ((c + ((K_BU * u) >> 3)) >> 16).clamp(0, 255) as u8;
    }
    for (px, ((&r, &g), &b)) in orow[..3 * w]
        .chunks_exact_mut(3)
        .zip(rr.iter().zip(gg.iter()).zip(bb.iter()))
    {
        px[0] = r;
        px[1] = g;
        px[2] = b;
    }
}

/// `(Y − 16) · 1.164` in 16.16 fixed point with the rounding half added, per luma value.
const LUMA_TERM: [i32; 256] = {
    let mut t = [0i32; 256];
    let mut y = 0;
    while y < 256 {
        t[y] = (y as i32 - 16) * K_Y + (1 << 15);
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

/// [`to_rgb`] with [`ChromaFilter::Nearest`], each row begun by `prefix`: given the row's luma,
/// Cb and Cr and its packed RGB output, it converts some leading pairs of pixels as this
/// function would (the renderer's AVX2 kernel) and says how many pixels (an even number); the
/// rest of the row is converted here, a pair at a time.
#[must_use]
pub fn nearest_to_rgb_with(
    planes: &Planes<'_>,
    prefix: impl Fn(&[u8], &[u8], &[u8], &mut [u8]) -> usize,
) -> Option<RgbImage> {
    if !planes.is_whole() {
        return None;
    }
    let (w, h) = (planes.width, planes.height);
    let (sy, su, sv) = (planes.y_stride, planes.u_stride, planes.v_stride);
    let (yp, up, vp) = (planes.y, planes.u, planes.v);
    let cw = w.div_ceil(2);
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
        (K_RV * v, -K_GU * u - K_GV * v, K_BU * u)
    };
    for (y, row) in out.chunks_exact_mut(3 * w).enumerate() {
        let yr = &yp[y * sy..y * sy + w];
        let ur = &up[(y / 2) * su..(y / 2) * su + cw];
        let vr = &vp[(y / 2) * sv..(y / 2) * sv + cw];
        let done = prefix(yr, ur, vr, row);
        let mut pairs = row[3 * done..].chunks_exact_mut(6);
        let pair_lumas = yr[done..].chunks_exact(2);
        let pair_chromas = ur[done / 2..].iter().zip(&vr[done / 2..]);
        for ((px, ys), (&u, &v)) in pairs.by_ref().zip(pair_lumas).zip(pair_chromas) {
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

    /// Tightly packed planes of a `w × h` picture.
    fn planes<'a>(w: usize, h: usize, y: &'a [u8], u: &'a [u8], v: &'a [u8]) -> Planes<'a> {
        Planes {
            width: w,
            height: h,
            y,
            u,
            v,
            y_stride: w,
            u_stride: w.div_ceil(2),
            v_stride: w.div_ceil(2),
        }
    }

    #[test]
    fn chroma_is_upsampled_with_h264_siting() {
        // B = 1.164 (Y - 16) + 2.017 (U - 128); with Y = 128 and V = 128 only U matters.
        let blue = |u: f64| (1.164_383 * 112.0 + 2.017_232 * (u - 128.0)).round() as i32;
        // Horizontal: chroma columns 110 | 140 → luma columns 110, 125, 140, 140.
        let p = planes(4, 2, &[128; 8], &[110, 140], &[128, 128]);
        let img = to_rgb(&p, ChromaFilter::Bilinear).unwrap();
        for (x, u) in [(0, 110.0), (1, 125.0), (2, 140.0), (3, 140.0)] {
            let b = i32::from(img.get_pixel(x, 0).0[2]);
            assert!((b - blue(u)).abs() <= 1, "x={x}: {b} vs {}", blue(u));
        }
        // Vertical: chroma rows 110 / 140 sit between luma rows 0-1 and 2-3.
        let p = planes(2, 4, &[128; 8], &[110, 140], &[128, 128]);
        let img = to_rgb(&p, ChromaFilter::Bilinear).unwrap();
        for (y, u) in [(0, 110.0), (1, 117.5), (2, 132.5), (3, 140.0)] {
            let b = i32::from(img.get_pixel(0, y).0[2]);
            assert!((b - blue(u)).abs() <= 1, "y={y}: {b} vs {}", blue(u));
        }
    }

    #[test]
    fn bt601_limited_range_primaries() {
        // Studio-range encodings of black, white, and saturated red/blue.
        let cases = [
            ((16, 128, 128), [0, 0, 0]),
            ((235, 128, 128), [255, 255, 255]),
            ((81, 90, 240), [255, 0, 0]),
            ((41, 240, 110), [0, 0, 255]),
        ];
        for ((yy, uu, vv), want) in cases {
            let (ys, us, vs) = ([yy; 16], [uu; 4], [vv; 4]);
            let p = planes(4, 4, &ys, &us, &vs);
            for filter in [ChromaFilter::Bilinear, ChromaFilter::Nearest] {
                let img = to_rgb(&p, filter).unwrap();
                for px in img.pixels() {
                    for c in 0..3 {
                        assert!(
                            (i32::from(px.0[c]) - want[c]).abs() <= 2,
                            "{filter:?}: {:?} vs {want:?}",
                            px.0
                        );
                    }
                }
            }
        }
    }

    /// Where chroma does not change, there is nothing to interpolate: the two filters are one
    /// matrix and give the same pixels, odd sizes and the clamping at both ends included.
    #[test]
    fn the_filters_agree_on_flat_chroma() {
        let (w, h) = (37usize, 6usize);
        let y: Vec<u8> = (0..w * h).map(|i| (i * 7 % 256) as u8).collect();
        let c = w.div_ceil(2) * h.div_ceil(2);
        for (u, v) in [
            (0u8, 0u8),
            (128, 128),
            (255, 255),
            (0, 255),
            (90, 240),
            (240, 110),
        ] {
            let (us, vs) = (vec![u; c], vec![v; c]);
            let p = planes(w, h, &y, &us, &vs);
            assert_eq!(
                to_rgb(&p, ChromaFilter::Bilinear).unwrap(),
                to_rgb(&p, ChromaFilter::Nearest).unwrap(),
                "u {u} v {v}"
            );
        }
    }

    #[test]
    fn planes_too_short_for_their_size_are_refused() {
        for filter in [ChromaFilter::Bilinear, ChromaFilter::Nearest] {
            assert!(to_rgb(&planes(0, 0, &[], &[], &[]), filter).is_none());
            assert!(to_rgb(&planes(4, 4, &[16; 15], &[128; 4], &[128; 4]), filter).is_none());
            assert!(to_rgb(&planes(4, 4, &[16; 16], &[128; 3], &[128; 4]), filter).is_none());
            let mut p = planes(4, 2, &[16; 8], &[128; 2], &[128; 2]);
            p.u_stride = 1;
            assert!(to_rgb(&p, filter).is_none());
        }
    }
}
