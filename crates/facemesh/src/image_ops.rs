//! Affine maps between a network's input tensor and the source image, and the bilinear
//! sampling that fills the tensor.

use image::RgbImage;

/// `(x, y) = (a u + b v + tx, c u + d v + ty)`: tensor pixel (u, v) to source pixel (x, y),
/// pixel centres at integer coordinates on both sides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Affine {
    pub a: f32,
    pub b: f32,
    pub c: f32,
    pub d: f32,
    pub tx: f32,
    pub ty: f32,
}

impl Affine {
    #[cfg(test)]
    pub(crate) fn identity() -> Self {
        Affine {
            a: 1.0,
            b: 0.0,
            c: 0.0,
            d: 1.0,
            tx: 0.0,
            ty: 0.0,
        }
    }

    pub(crate) fn apply(&self, u: f32, v: f32) -> (f32, f32) {
        (
            self.a * u + self.b * v + self.tx,
            self.c * u + self.d * v + self.ty,
        )
    }
}

/// Bilinear RGB at a sub-pixel position; `None` outside the image (more than half a pixel
/// beyond the outer pixel centres).
pub(crate) fn sample_bilinear(img: &RgbImage, x: f32, y: f32) -> Option<[f32; 3]> {
    let (w, h) = img.dimensions();
    if !(x >= -0.5 && y >= -0.5 && x <= w as f32 - 0.5 && y <= h as f32 - 0.5) {
        return None;
    }
    Some(sample_clamped(img, x, y))
}

/// Bilinear RGB with the border pixels repeated outside the image (the frame must not be
/// empty).
pub(crate) fn sample_clamped(img: &RgbImage, x: f32, y: f32) -> [f32; 3] {
    let (w, h) = img.dimensions();
    let xm = (w - 1) as f32;
    let ym = (h - 1) as f32;
    let (x, y) = (
        if x.is_finite() { x.clamp(0.0, xm) } else { 0.0 },
        if y.is_finite() { y.clamp(0.0, ym) } else { 0.0 },
    );
    let (x0, y0) = (x.floor() as u32, y.floor() as u32);
    let (x1, y1) = ((x0 + 1).min(w - 1), (y0 + 1).min(h - 1));
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let p = |xx: u32, yy: u32| img.get_pixel(xx, yy).0;
    let (p00, p10, p01, p11) = (p(x0, y0), p(x1, y0), p(x0, y1), p(x1, y1));
    let mut out = [0f32; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let top = f32::from(p00[k]) * (1.0 - fx) + f32::from(p10[k]) * fx;
        let bot = f32::from(p01[k]) * (1.0 - fx) + f32::from(p11[k]) * fx;
        *o = top * (1.0 - fy) + bot * fy;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bilinear_between_pixels_and_none_outside() {
        let img = RgbImage::from_fn(4, 3, |x, y| image::Rgb([(10 * x) as u8, (10 * y) as u8, 0]));
        let p = sample_bilinear(&img, 1.5, 0.25).unwrap();
        assert!((p[0] - 15.0).abs() < 1e-4 && (p[1] - 2.5).abs() < 1e-4);
        assert!(sample_bilinear(&img, -0.6, 1.0).is_none());
        assert!(sample_bilinear(&img, 1.0, f32::NAN).is_none());
        assert_eq!(sample_clamped(&img, 10.0, -3.0), [30.0, 0.0, 0.0]);
    }
}
