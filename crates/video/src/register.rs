//! Sub-pixel image registration (robust Lucas–Kanade) and bilinear resampling.
//!
//! The tracker registers a patch of the reference frame that is rigid with the skull
//! (nose, cheeks below the eyes — not the lips or the jaw) into every other frame. The
//! motion model is a translation plus a brightness offset; it is solved by Gauss–Newton
//! with the template's gradients (the inverse-compositional form, which for a pure
//! translation needs the Hessian only once per iteration of weights), with Huber
//! weights so that a blink, a compression artefact or a damaged macroblock row costs
//! little. A coarse integer search recovers from large jumps.

use image::RgbImage;

/// A single-channel `f32` image (luma, lightly smoothed) for registration.
#[derive(Clone, Debug)]
pub(crate) struct Gray {
    /// Source-frame coordinates of this image's pixel (0, 0).
    pub ox: usize,
    /// Source-frame coordinates of this image's pixel (0, 0).
    pub oy: usize,
    pub w: usize,
    pub h: usize,
    pub data: Vec<f32>,
}

impl Gray {
    /// Luma (BT.601 weights) of `img`, smoothed with a 3x3 binomial kernel. The smoothing
    /// suppresses compression noise and widens the basin of convergence of the
    /// registration without moving edges.
    ///
    /// Only the region `[x0, x1) x [y0, y1)` (clipped to the frame) is converted; its
    /// coordinates stay those of the frame.
    pub fn from_rgb(img: &RgbImage, x0: i64, y0: i64, x1: i64, y1: i64) -> Self {
        let (iw, ih) = (i64::from(img.width()), i64::from(img.height()));
        let (x0, x1) = (x0.clamp(0, iw) as usize, x1.clamp(0, iw) as usize);
        let (y0, y1) = (y0.clamp(0, ih) as usize, y1.clamp(0, ih) as usize);
        let (w, h) = (x1.saturating_sub(x0), y1.saturating_sub(y0));
        let raw = img.as_raw();
        let mut luma = vec![0f32; w * h];
        for y in 0..h {
            let start = 3 * ((y0 + y) * iw as usize + x0);
            let src = &raw[start..start + 3 * w];
            for (l, px) in luma[y * w..(y + 1) * w].iter_mut().zip(src.chunks_exact(3)) {
                *l = 0.299 * f32::from(px[0]) + 0.587 * f32::from(px[1]) + 0.114 * f32::from(px[2]);
            }
        }
        Self::blurred(x0, y0, w, h, &luma)
    }

    fn blurred(ox: usize, oy: usize, w: usize, h: usize, src: &[f32]) -> Self {
        if w < 3 || h < 3 {
            return Self {
                ox,
                oy,
                w,
                h,
                data: src.to_vec(),
            };
        }
        let mut tmp = vec![0f32; w * h];
        for y in 0..h {
            let row = &src[y * w..(y + 1) * w];
            let out = &mut tmp[y * w..(y + 1) * w];
            out[0] = 0.75 * row[0] + 0.25 * row[1];
            out[w - 1] = 0.75 * row[w - 1] + 0.25 * row[w - 2];
            for x in 1..w - 1 {
                out[x] = 0.25 * (row[x - 1] + row[x + 1]) + 0.5 * row[x];
            }
        }
        let mut data = vec![0f32; w * h];
        for y in 0..h {
            let up = y.saturating_sub(1);
            let dn = (y + 1).min(h - 1);
            for x in 0..w {
                data[y * w + x] = 0.25 * (tmp[up * w + x] + tmp[dn * w + x]) + 0.5 * tmp[y * w + x];
            }
        }
        Self { ox, oy, w, h, data }
    }

    /// Bilinear sample at frame coordinates; `None` outside the converted region.
    #[inline]
    pub fn sample(&self, x: f32, y: f32) -> Option<f32> {
        let (x, y) = (x - self.ox as f32, y - self.oy as f32);
        if !(x >= 0.0 && y >= 0.0) {
            return None;
        }
        let (x0, y0) = (x as usize, y as usize);
        if x0 + 1 >= self.w || y0 + 1 >= self.h {
            return None;
        }
        let (fx, fy) = (x - x0 as f32, y - y0 as f32);
        let i = y0 * self.w + x0;
        let d = &self.data;
        let top = d[i] + fx * (d[i + 1] - d[i]);
        let bot = d[i + self.w] + fx * (d[i + self.w + 1] - d[i + self.w]);
        Some(top + fy * (bot - top))
    }
}

/// A reference patch with its gradients.
#[derive(Clone, Debug)]
pub(crate) struct Template {
    /// Pixel positions in the reference frame.
    pts: Vec<(f32, f32)>,
    vals: Vec<f32>,
    gx: Vec<f32>,
    gy: Vec<f32>,
}

/// Result of registering the template into a frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Registration {
    /// Displacement of the frame relative to the reference.
    pub dx: f32,
    /// Displacement of the frame relative to the reference.
    pub dy: f32,
    /// Robust residual: median absolute intensity error after alignment (grey levels).
    pub residual: f32,
    /// Whether Gauss–Newton converged with enough of the template inside the frame.
    pub converged: bool,
}

impl Template {
    /// Cuts the integer-aligned rectangle `[x0, x1) x [y0, y1)` (frame coordinates) out
    /// of `img`. Returns `None` if it is too small after clipping, or textureless.
    pub fn new(img: &Gray, x0: i64, y0: i64, x1: i64, y1: i64) -> Option<Self> {
        let (ox, oy) = (img.ox as i64, img.oy as i64);
        let x0 = (x0 - ox).max(1) as usize;
        let y0 = (y0 - oy).max(1) as usize;
        let x1 = ((x1 - ox).max(0) as usize).min(img.w.saturating_sub(1));
        let y1 = ((y1 - oy).max(0) as usize).min(img.h.saturating_sub(1));
        if x1 < x0 + 8 || y1 < y0 + 6 {
            return None;
        }
        let n = (x1 - x0) * (y1 - y0);
        let mut t = Self {
            pts: Vec::with_capacity(n),
            vals: Vec::with_capacity(n),
            gx: Vec::with_capacity(n),
            gy: Vec::with_capacity(n),
        };
        let d = &img.data;
        for y in y0..y1 {
            for x in x0..x1 {
                let i = y * img.w + x;
                t.pts.push(((x + img.ox) as f32, (y + img.oy) as f32));
                t.vals.push(d[i]);
                t.gx.push(0.5 * (d[i + 1] - d[i - 1]));
                t.gy.push(0.5 * (d[i + img.w] - d[i - img.w]));
            }
        }
        // A textureless patch cannot be registered.
        let energy: f32 = t.gx.iter().chain(&t.gy).map(|g| g * g).sum::<f32>() / n as f32;
        (energy > 0.05).then_some(t)
    }

    /// Robust Gauss–Newton registration starting from displacement `init`.
    pub fn register(&self, img: &Gray, init: (f32, f32)) -> Registration {
        let (mut dx, mut dy) = init;
        let mut bias = 0f32;
        let mut huber = f32::INFINITY;
        let mut resid = Vec::with_capacity(self.vals.len());
        let mut converged = false;
        for iter in 0..40 {
            let (mut h, mut g) = ([[0f64; 3]; 3], [0f64; 3]);
            resid.clear();
            let mut inside = 0usize;
            for (k, &(x, y)) in self.pts.iter().enumerate() {
                let Some(v) = img.sample(x + dx, y + dy) else {
                    continue;
                };
                inside += 1;
                let r = v - self.vals[k] - bias;
                resid.push(r.abs());
                let w = if r.abs() <= huber {
                    1.0
                } else {
                    huber / r.abs()
                };
                let j = [f64::from(self.gx[k]), f64::from(self.gy[k]), -1.0];
                let (w, r) = (f64::from(w), f64::from(r));
                for a in 0..3 {
                    g[a] += w * j[a] * r;
                    for b in a..3 {
                        h[a][b] += w * j[a] * j[b];
                    }
                }
            }
            if inside * 2 < self.pts.len() {
                break;
            }
            h[1][0] = h[0][1];
            h[2][0] = h[0][2];
            h[2][1] = h[1][2];
            let Some(delta) = solve3(h, [-g[0], -g[1], -g[2]]) else {
                break;
            };
            // Limit the step so that a bad linearisation cannot throw us far away.
            let (sx, sy) = (delta[0].clamp(-2.0, 2.0), delta[1].clamp(-2.0, 2.0));
            dx += sx as f32;
            dy += sy as f32;
            bias += delta[2] as f32;
            // Huber threshold from the residual spread (MAD-based sigma); it settles
            // within a few iterations.
            let mid = resid.len() / 2;
            if mid > 0 && iter < 4 {
                let med = *resid.select_nth_unstable_by(mid, f32::total_cmp).1;
                huber = (1.5 * 1.4826 * med).max(2.0);
            }
            if iter > 0 && sx.abs() < 0.003 && sy.abs() < 0.003 {
                converged = true;
                break;
            }
        }
        // Final residual at the solution.
        resid.clear();
        for (k, &(x, y)) in self.pts.iter().enumerate() {
            if let Some(v) = img.sample(x + dx, y + dy) {
                resid.push((v - self.vals[k] - bias).abs());
            }
        }
        let residual = if resid.len() * 2 < self.pts.len() {
            converged = false;
            f32::INFINITY
        } else {
            let mid = resid.len() / 2;
            *resid.select_nth_unstable_by(mid, f32::total_cmp).1
        };
        Registration {
            dx,
            dy,
            residual,
            converged: converged && dx.is_finite() && dy.is_finite(),
        }
    }

    /// Exhaustive integer search of the displacement within `init ± radius`, on every
    /// second template pixel, comparing mean-removed patches (robust to a brightness
    /// change). Used to recover when Gauss–Newton has lost the target.
    pub fn coarse_search(&self, img: &Gray, init: (f32, f32), radius: i32) -> (f32, f32) {
        let (ix, iy) = (init.0.round() as i32, init.1.round() as i32);
        let mut best = (f32::INFINITY, init);
        let idx: Vec<usize> = (0..self.pts.len()).step_by(3).collect();
        let tmean = idx.iter().map(|&k| self.vals[k]).sum::<f32>() / idx.len().max(1) as f32;
        let mut vals = Vec::with_capacity(idx.len());
        for oy in -radius..=radius {
            for ox in -radius..=radius {
                let (dx, dy) = ((ix + ox) as f32, (iy + oy) as f32);
                vals.clear();
                for &k in &idx {
                    let (x, y) = self.pts[k];
                    match img.sample(x + dx, y + dy) {
                        Some(v) => vals.push((v, self.vals[k])),
                        None => break,
                    }
                }
                if vals.len() != idx.len() {
                    continue;
                }
                let mean = vals.iter().map(|v| v.0).sum::<f32>() / vals.len() as f32;
                let cost: f32 = vals
                    .iter()
                    .map(|&(v, t)| ((v - mean) - (t - tmean)).abs())
                    .sum();
                if cost < best.0 {
                    best = (cost, (dx, dy));
                }
            }
        }
        best.1
    }
}

/// Solves the symmetric 3x3 system `h x = g` (Cramer's rule); `None` if singular.
fn solve3(h: [[f64; 3]; 3], g: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(&h);
    let scale = h[0][0].abs() * h[1][1].abs() * h[2][2].abs();
    if !d.is_finite() || d.abs() <= 1e-12 * scale.max(1e-300) {
        return None;
    }
    let mut out = [0f64; 3];
    for (c, o) in out.iter_mut().enumerate() {
        let mut m = h;
        for r in 0..3 {
            m[r][c] = g[r];
        }
        *o = det(&m) / d;
    }
    Some(out)
}

/// Samples an RGB image bilinearly at `(x, y)` (clamped to the border).
#[inline]
pub(crate) fn sample_rgb(img: &RgbImage, x: f32, y: f32) -> [u8; 3] {
    let (w, h) = (img.width() as usize, img.height() as usize);
    let xc = x.clamp(0.0, (w - 1) as f32);
    let yc = y.clamp(0.0, (h - 1) as f32);
    let (x0, y0) = (xc as usize, yc as usize);
    let (x1, y1) = ((x0 + 1).min(w - 1), (y0 + 1).min(h - 1));
    let (fx, fy) = (xc - x0 as f32, yc - y0 as f32);
    let raw = img.as_raw();
    let px = |x: usize, y: usize, c: usize| f32::from(raw[3 * (y * w + x) + c]);
    let mut out = [0u8; 3];
    for (c, o) in out.iter_mut().enumerate() {
        let top = px(x0, y0, c) + fx * (px(x1, y0, c) - px(x0, y0, c));
        let bot = px(x0, y1, c) + fx * (px(x1, y1, c) - px(x0, y1, c));
        *o = (top + fy * (bot - top) + 0.5).clamp(0.0, 255.0) as u8;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pattern(w: usize, h: usize, ox: f32, oy: f32) -> Gray {
        let mut data = vec![0f32; w * h];
        for y in 0..h {
            for x in 0..w {
                let (u, v) = (x as f32 - ox, y as f32 - oy);
                data[y * w + x] = 100.0
                    + 40.0 * (u * 0.21).sin() * (v * 0.17).cos()
                    + 30.0 * ((u + v) * 0.09).sin();
            }
        }
        Gray {
            ox: 0,
            oy: 0,
            w,
            h,
            data,
        }
    }

    #[test]
    fn lucas_kanade_recovers_subpixel_translation() {
        let reference = pattern(120, 100, 0.0, 0.0);
        let t = Template::new(&reference, 30, 30, 90, 70).unwrap();
        for &(sx, sy) in &[(0.3f32, -0.7f32), (2.6, 1.4), (-3.2, 0.25)] {
            let moved = pattern(120, 100, sx, sy);
            let r = t.register(&moved, (0.0, 0.0));
            assert!(r.converged);
            assert!((r.dx - sx).abs() < 0.02, "{} vs {sx}", r.dx);
            assert!((r.dy - sy).abs() < 0.02, "{} vs {sy}", r.dy);
        }
    }

    #[test]
    fn coarse_search_finds_large_shift() {
        let reference = pattern(120, 100, 0.0, 0.0);
        let t = Template::new(&reference, 40, 35, 80, 65).unwrap();
        let moved = pattern(120, 100, 7.0, -6.0);
        let (dx, dy) = t.coarse_search(&moved, (0.0, 0.0), 9);
        assert_eq!((dx, dy), (7.0, -6.0));
    }

    #[test]
    fn solve3_solves() {
        let h = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
        let x = solve3(h, [1.0, 2.0, 3.0]).unwrap();
        for (r, want) in h.iter().zip([1.0, 2.0, 3.0]) {
            let got: f64 = r.iter().zip(&x).map(|(a, b)| a * b).sum();
            assert!((got - want).abs() < 1e-9);
        }
        assert!(solve3([[0.0; 3]; 3], [1.0, 1.0, 1.0]).is_none());
    }
}
