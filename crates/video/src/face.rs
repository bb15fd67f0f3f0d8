//! Per-frame coarse face analysis: skin segmentation, eyes, lips.
//!
//! GRID is recorded against a saturated blue/cyan backdrop under fixed lighting, so a
//! fixed chroma rule separates skin (R > G > B, R well above B) from the backdrop
//! (G, B far above R) and the denim shirt (B ≥ R). Cells darker than 0.62 of the
//! bright skin are removed from the skin mask, which keeps brown hair (skin-like chroma
//! under the warmer light of one recording session) out of the face and turns the eyes
//! into *holes*. The face is the largest remaining blob; the eyes are the pair of holes
//! side by side in its upper part whose predicted mouth position (1.0-1.6 eye distances
//! below) is lip-coloured, and which has no similar pair just below it (that would make
//! it the eyebrows). The lips are found with a pseudo-hue `R / (R + G)`, markedly higher
//! on lips (≈0.65) than on the surrounding skin (≈0.57) and independent of brightness,
//! plus the dark mouth opening.
//!
//! Everything here is a *per-frame measurement* that may fail or be noisy (blinks,
//! compression damage, the eye holes' centroids wander by a few pixels);
//! [`crate::track`] combines them robustly over a clip.

use image::RgbImage;
use serde::{Deserialize, Serialize};

/// Axis-aligned rectangle in source-pixel coordinates (pixel centres at integers).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x0: f32,
    /// Top edge.
    pub y0: f32,
    /// Right edge.
    pub x1: f32,
    /// Bottom edge.
    pub y1: f32,
}

impl Rect {
    /// Width `x1 - x0`.
    #[must_use]
    pub fn width(&self) -> f32 {
        self.x1 - self.x0
    }
    /// Height `y1 - y0`.
    #[must_use]
    pub fn height(&self) -> f32 {
        self.y1 - self.y0
    }
    /// Centre point.
    #[must_use]
    pub fn center(&self) -> (f32, f32) {
        (0.5 * (self.x0 + self.x1), 0.5 * (self.y0 + self.y1))
    }
    /// The rectangle moved by `(dx, dy)`.
    #[must_use]
    pub fn translated(&self, dx: f32, dy: f32) -> Self {
        Self {
            x0: self.x0 + dx,
            y0: self.y0 + dy,
            x1: self.x1 + dx,
            y1: self.y1 + dy,
        }
    }
}

/// Skin rule on an RGB triple (see the module docs).
#[inline]
pub(crate) fn is_skin(r: i32, g: i32, b: i32) -> bool {
    r >= 80 && r - g >= 12 && r - b >= 30 && g >= b - 5
}

/// Pseudo-hue `R / (R + G)`: ≈0.58 on this speaker's skin, ≈0.65-0.75 on the lips.
#[inline]
pub(crate) fn pseudo_hue(r: f32, g: f32) -> f32 {
    r / (r + g + 1.0)
}

/// Down-sampling factor of the skin mask.
const SUB: usize = 2;

/// A boolean grid with 4-connected component labelling.
struct Grid {
    w: usize,
    h: usize,
    on: Vec<bool>,
}

/// Statistics of one connected component.
#[derive(Clone, Copy, Debug)]
struct Component {
    area: usize,
    sx: f64,
    sy: f64,
    x0: usize,
    y0: usize,
    x1: usize,
    y1: usize,
}

impl Component {
    fn centroid(&self) -> (f64, f64) {
        (self.sx / self.area as f64, self.sy / self.area as f64)
    }
}

impl Grid {
    /// [`Grid::label`]'s labels with the largest component (the last of the largest) and its
    /// label; `None` if no cell is on.
    fn largest_component(&self) -> Option<(Vec<u32>, u32, Component)> {
        let (labels, comps) = self.label();
        let (id, c) = comps
            .iter()
            .enumerate()
            .max_by_key(|(_, c)| c.area)
            .map(|(i, c)| (i as u32, *c))?;
        Some((labels, id, c))
    }

    /// Labels the `on` cells; returns per-cell label (u32::MAX = off) and components.
    fn label(&self) -> (Vec<u32>, Vec<Component>) {
        let mut labels = vec![u32::MAX; self.w * self.h];
        let mut comps = Vec::new();
        let mut stack = Vec::new();
        for start in 0..self.on.len() {
            if !self.on[start] || labels[start] != u32::MAX {
                continue;
            }
            let id = comps.len() as u32;
            let mut c = Component {
                area: 0,
                sx: 0.0,
                sy: 0.0,
                x0: usize::MAX,
                y0: usize::MAX,
                x1: 0,
                y1: 0,
            };
            labels[start] = id;
            stack.push(start);
            while let Some(i) = stack.pop() {
                let (x, y) = (i % self.w, i / self.w);
                c.area += 1;
                c.sx += x as f64;
                c.sy += y as f64;
                c.x0 = c.x0.min(x);
                c.y0 = c.y0.min(y);
                c.x1 = c.x1.max(x);
                c.y1 = c.y1.max(y);
                let mut visit = |j: usize| {
                    if self.on[j] && labels[j] == u32::MAX {
                        labels[j] = id;
                        stack.push(j);
                    }
                };
                if x > 0 {
                    visit(i - 1);
                }
                if x + 1 < self.w {
                    visit(i + 1);
                }
                if y > 0 {
                    visit(i - self.w);
                }
                if y + 1 < self.h {
                    visit(i + self.w);
                }
            }
            comps.push(c);
        }
        (labels, comps)
    }
}

/// What one frame tells about the face. Coordinates are source pixels.
#[derive(Clone, Copy, Debug)]
pub struct FaceDetection {
    /// Eye centres (left in the image first), if a plausible pair was found.
    pub eyes: Option<[(f32, f32); 2]>,
    /// Horizontal extent of the skin blob at eye height (or at the blob's widest
    /// upper row when the eyes were not found).
    pub span: (f32, f32),
    /// Top of the skin blob (forehead below the hair).
    pub top: f32,
}

/// Finds the face blob and the eyes in one frame; `None` if there is no sizeable skin
/// blob (garbage frame, no person).
pub fn detect_face(img: &RgbImage) -> Option<FaceDetection> {
    let (fw, fh) = (img.width() as usize, img.height() as usize);
    let (w, h) = (fw / SUB, fh / SUB);
    if w < 8 || h < 8 {
        return None;
    }
    let raw = img.as_raw();
    let mut skin = Grid {
        w,
        h,
        on: vec![false; w * h],
    };
    let mut lum = vec![0u16; w * h];
    for y in 0..h {
        for x in 0..w {
            let (mut r, mut g, mut b) = (0i32, 0i32, 0i32);
            for dy in 0..SUB {
                let row = (y * SUB + dy) * fw;
                for dx in 0..SUB {
                    let k = 3 * (row + x * SUB + dx);
                    r += i32::from(raw[k]);
                    g += i32::from(raw[k + 1]);
                    b += i32::from(raw[k + 2]);
                }
            }
            let n = (SUB * SUB) as i32;
            skin.on[y * w + x] = is_skin(r / n, g / n, b / n);
            lum[y * w + x] = ((r + g + b) / (3 * n)) as u16;
        }
    }
    let (labels, blob_id, blob) = skin.largest_component()?;
    if blob.area < w * h / 100 {
        return None;
    }
    // Dark cells count as "not face" even when their chroma is skin-like (eyes under
    // warm light, brown hair): the eyes must become holes and the hair must not be
    // taken for forehead. The threshold is relative to the bright (upper-quartile)
    // skin, so it does not drop when much hair has been included.
    let mut blob_lum: Vec<f32> = (0..w * h)
        .filter(|&i| labels[i] == blob_id)
        .map(|i| f32::from(lum[i]))
        .collect();
    let dark = 0.62 * quantile(&mut blob_lum, 0.75);
    let bright = Grid {
        w,
        h,
        on: (0..w * h)
            .map(|i| labels[i] == blob_id && f32::from(lum[i]) >= dark)
            .collect(),
    };
    let (flabels, face_id, face) = bright.largest_component()?;
    if face.area < w * h / 150 {
        return None;
    }
    let in_blob: Vec<bool> = flabels.iter().map(|&l| l == face_id).collect();
    let in_face = &in_blob;
    let blob = face;

    // Row spans of the blob.
    let mut spans: Vec<Option<(usize, usize)>> = vec![None; h];
    for (y, span) in spans.iter_mut().enumerate() {
        let row = &in_blob[y * w..(y + 1) * w];
        let first = row.iter().position(|&b| b);
        let last = row.iter().rposition(|&b| b);
        if let (Some(a), Some(b)) = (first, last) {
            *span = Some((a, b));
        }
    }
    let widths: Vec<usize> = spans.iter().flatten().map(|&(a, b)| b - a + 1).collect();
    let max_w = widths.iter().copied().max().unwrap_or(0);
    if max_w < 4 {
        return None;
    }
    let top = spans
        .iter()
        .position(|s| s.is_some_and(|(a, b)| b - a + 1 >= max_w * 4 / 10))
        .unwrap_or(blob.y0);
    // Typical face width: median span over the rows from `top` down one max-width.
    let mut face_rows: Vec<usize> = (top..(top + max_w).min(h))
        .filter_map(|y| spans[y].map(|(a, b)| b - a + 1))
        .collect();
    face_rows.sort_unstable();
    let face_w = face_rows.get(face_rows.len() / 2).copied().unwrap_or(max_w) as f64;

    // Holes: non-blob cells not connected to the image border.
    let mut outside = vec![false; w * h];
    let mut stack: Vec<usize> = Vec::new();
    for x in 0..w {
        stack.push(x);
        stack.push((h - 1) * w + x);
    }
    for y in 0..h {
        stack.push(y * w);
        stack.push(y * w + w - 1);
    }
    while let Some(i) = stack.pop() {
        if in_face[i] || outside[i] {
            continue;
        }
        outside[i] = true;
        let (x, y) = (i % w, i / w);
        if x > 0 {
            stack.push(i - 1);
        }
        if x + 1 < w {
            stack.push(i + 1);
        }
        if y > 0 {
            stack.push(i - w);
        }
        if y + 1 < h {
            stack.push(i + w);
        }
    }
    let holes = Grid {
        w,
        h,
        on: (0..w * h).map(|i| !in_face[i] && !outside[i]).collect(),
    };
    let (_, hole_comps) = holes.label();

    // Eye candidates: small holes in the upper part of the face.
    let y_lo = top as f64;
    let y_hi = top as f64 + 1.3 * face_w;
    let max_area = (face_w * face_w * 0.03).max(4.0) as usize;
    let cands: Vec<Component> = hole_comps
        .into_iter()
        .filter(|c| c.area >= 2 && c.area <= max_area)
        .filter(|c| {
            let (_, cy) = c.centroid();
            cy >= y_lo && cy <= y_hi
        })
        .collect();
    let scale = SUB as f32;
    let to_src = |(x, y): (f64, f64)| {
        (
            (x as f32 + 0.5) * scale - 0.5,
            (y as f32 + 0.5) * scale - 0.5,
        )
    };
    // Plausible pairs: (score, mid, d, i, j).
    type Pair = (f64, (f64, f64), f64, usize, usize);
    let mut pairs: Vec<Pair> = Vec::new();
    for i in 0..cands.len() {
        for j in 0..cands.len() {
            let (a, b) = (cands[i].centroid(), cands[j].centroid());
            if a.0 >= b.0 {
                continue;
            }
            let d = b.0 - a.0;
            let my = 0.5 * (a.1 + b.1);
            let Some((sa, sb)) = spans[(my as usize).min(h - 1)] else {
                continue;
            };
            let row_w = (sb - sa + 1) as f64;
            if d < 0.3 * row_w || d > 0.7 * row_w || (a.1 - b.1).abs() > 0.2 * d {
                continue;
            }
            let centre = 0.5 * (sa + sb) as f64;
            let asym = ((0.5 * (a.0 + b.0) - centre) / d).abs();
            if asym > 0.25 {
                continue;
            }
            // Verification: eyes have the lips about 1.1-1.5 eye distances below them;
            // most other dark pairs do not.
            let (sxa, sya) = to_src(a);
            let (sxb, syb) = to_src(b);
            let lips = lipness(img, (0.5 * (sxa + sxb), 0.5 * (sya + syb)), sxb - sxa);
            if lips < 0.06 {
                continue;
            }
            let level = 1.0 - (a.1 - b.1).abs() / d;
            let score = f64::from(lips) * (1.0 - asym) * level;
            pairs.push((score, (0.5 * (a.0 + b.0), my), d, i, j));
        }
    }
    // Eyebrows: a pair with another plausible pair of similar width just below it.
    let is_brow = |p: &Pair| {
        pairs.iter().any(|q| {
            let dy = q.1 .1 - p.1 .1;
            dy > 0.12 * p.2
                && dy < 0.7 * p.2
                && (q.1 .0 - p.1 .0).abs() < 0.25 * p.2
                && (q.2 - p.2).abs() < 0.3 * p.2
        })
    };
    let best = pairs
        .iter()
        .filter(|p| !is_brow(p))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|p| (p.0, p.3, p.4));
    let eyes = best.map(|(_, i, j)| [to_src(cands[i].centroid()), to_src(cands[j].centroid())]);
    let span_row = match eyes {
        Some([a, b]) => ((0.5 * (a.1 + b.1) + 0.5) / scale) as usize,
        None => top + (0.45 * face_w) as usize,
    }
    .min(h - 1);
    // Average the span over a few rows around eye height: less quantised, and less
    // sensitive to a stray hair lock.
    let (mut sa, mut sb, mut k) = (0f32, 0f32, 0f32);
    for &(a, b) in spans[span_row.saturating_sub(2)..(span_row + 3).min(h)]
        .iter()
        .flatten()
    {
        {
            sa += a as f32;
            sb += b as f32;
            k += 1.0;
        }
    }
    let (sa, sb) = if k > 0.0 {
        (sa / k, sb / k)
    } else {
        (blob.x0 as f32, blob.x1 as f32)
    };
    Some(FaceDetection {
        eyes,
        span: (sa * scale, (sb + 1.0) * scale - 1.0),
        top: top as f32 * scale,
    })
}

/// Fraction of lip-coloured pixels where the mouth should be for eyes centred at `mid`,
/// `d` apart: pseudo-hue clearly above that of the nose region between them.
fn lipness(img: &RgbImage, mid: (f32, f32), d: f32) -> f32 {
    let (iw, ih) = (img.width() as i64, img.height() as i64);
    let window = |x0: f32, x1: f32, y0: f32, y1: f32| {
        let xa = (x0.round() as i64).clamp(0, iw);
        let xb = (x1.round() as i64).clamp(0, iw);
        let ya = (y0.round() as i64).clamp(0, ih);
        let yb = (y1.round() as i64).clamp(0, ih);
        let mut v = Vec::new();
        for y in ya..yb {
            for x in xa..xb {
                let p = img.get_pixel(x as u32, y as u32).0;
                v.push(pseudo_hue(f32::from(p[0]), f32::from(p[1])));
            }
        }
        v
    };
    let (mx, my) = mid;
    let mut nose = window(mx - 0.4 * d, mx + 0.4 * d, my + 0.3 * d, my + 0.7 * d);
    let mouth = window(mx - 0.4 * d, mx + 0.4 * d, my + 1.0 * d, my + 1.6 * d);
    if nose.is_empty() || mouth.is_empty() {
        return 0.0;
    }
    let skin = median(&mut nose);
    mouth.iter().filter(|&&v| v > skin + 0.04).count() as f32 / mouth.len() as f32
}

/// Lip region measured in one frame (source pixels).
#[derive(Clone, Copy, Debug)]
pub struct LipMeasure {
    /// Robust bounding box of lip-coloured and dark (mouth opening) pixels.
    pub rect: Rect,
    /// Height of the lip line at the mouth corners (mean y of the mask in its outer
    /// columns); moves much less with the jaw than the box centre does.
    pub corner_y: f32,
    /// Horizontal centre between the corners.
    pub cx: f32,
}

/// Finds the lips inside `window` (source pixels): pixels whose pseudo-hue is clearly
/// above the window's typical skin value, or which are much darker than the skin (the
/// open mouth), grouped into the connected region nearest the window's centre line.
pub fn detect_lips(img: &RgbImage, window: Rect) -> Option<LipMeasure> {
    let (iw, ih) = (img.width() as i64, img.height() as i64);
    let x0 = (window.x0.floor() as i64).clamp(0, iw);
    let y0 = (window.y0.floor() as i64).clamp(0, ih);
    let x1 = (window.x1.ceil() as i64).clamp(0, iw);
    let y1 = (window.y1.ceil() as i64).clamp(0, ih);
    if x1 - x0 < 8 || y1 - y0 < 6 {
        return None;
    }
    let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
    let raw = img.as_raw();
    let mut ph = vec![0f32; w * h];
    let mut lum = vec![0f32; w * h];
    let mut skin_ph = Vec::with_capacity(w * h);
    let mut skin_lum = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let k = 3 * ((y0 as usize + y) * iw as usize + x0 as usize + x);
            let (r, g, b) = (raw[k], raw[k + 1], raw[k + 2]);
            let i = y * w + x;
            ph[i] = pseudo_hue(f32::from(r), f32::from(g));
            lum[i] = (f32::from(r) + f32::from(g) + f32::from(b)) / 3.0;
            if is_skin(i32::from(r), i32::from(g), i32::from(b)) {
                skin_ph.push(ph[i]);
                skin_lum.push(lum[i]);
            }
        }
    }
    if skin_ph.len() < w * h / 4 {
        return None;
    }
    let med_ph = median(&mut skin_ph);
    let mut dev: Vec<f32> = skin_ph.iter().map(|v| (v - med_ph).abs()).collect();
    let mad = median(&mut dev);
    let med_lum = median(&mut skin_lum);
    // Hysteresis: lip pixels are those clearly redder than the skin, grown into the
    // connected, slightly-redder ones (the lip colour fades towards the corners).
    let sigma = 1.4826 * mad;
    let strong = med_ph + (3.0 * sigma).max(0.035);
    let weak = med_ph + (1.5 * sigma).max(0.018);
    let dark = 0.45 * med_lum;
    let seed: Vec<bool> = (0..w * h)
        .map(|i| ph[i] > strong || lum[i] < dark)
        .collect();
    let grid = Grid {
        w,
        h,
        on: (0..w * h).map(|i| ph[i] > weak || lum[i] < dark).collect(),
    };
    let (labels, comps) = grid.label();
    // Per component: seed pixels, and clearly red ones (a component of only dark
    // pixels is a nostril or a shadow, not a lip).
    let mut seeds = vec![0usize; comps.len()];
    let mut red = vec![0usize; comps.len()];
    for (i, &l) in labels.iter().enumerate() {
        if l != u32::MAX && seed[i] {
            seeds[l as usize] += 1;
            if ph[i] > strong {
                red[l as usize] += 1;
            }
        }
    }
    // Main component: many seed pixels, close to the vertical centre line of the window.
    let cxw = w as f64 / 2.0;
    let main = comps
        .iter()
        .enumerate()
        .filter(|(i, _)| red[*i] >= 6)
        .max_by(|a, b| {
            let score = |(i, c): &(usize, &Component)| {
                let (cx, _) = c.centroid();
                let off = (cx - cxw).abs() / (w as f64 / 2.0);
                seeds[*i] as f64 * (1.0 - off).max(0.0)
            };
            score(a).total_cmp(&score(b))
        })
        .map(|(i, c)| (i, *c))?;
    let (mi, mc) = main;
    // Join the pieces of a mouth opened over the teeth: components that overlap the
    // main one horizontally and lie just above or below it.
    let mw = (mc.x1 - mc.x0 + 1) as f64;
    let keep: Vec<bool> = comps
        .iter()
        .enumerate()
        .map(|(i, c)| {
            if i == mi {
                return true;
            }
            let ov = (mc.x1.min(c.x1) as f64 - mc.x0.max(c.x0) as f64 + 1.0).max(0.0);
            let gap = if c.y0 > mc.y1 {
                c.y0 - mc.y1
            } else {
                mc.y0.saturating_sub(c.y1)
            } as f64;
            red[i] >= 6 && ov >= 0.5 * (c.x1 - c.x0 + 1) as f64 && gap <= 0.25 * mw
        })
        .collect();
    // Vertical extent from the clearly-lip (seed) pixels; horizontal extent from all
    // lip pixels in those rows, so that the faint corners count but a reddish chin
    // does not.
    let mut sx = Vec::new();
    let mut sy = Vec::new();
    for (i, &l) in labels.iter().enumerate() {
        if l != u32::MAX && keep[l as usize] && seed[i] {
            sx.push((i % w) as f32);
            sy.push((i / w) as f32);
        }
    }
    if sx.len() < 10 {
        return None;
    }
    let (ty, by) = (quantile(&mut sy, 0.01), quantile(&mut sy, 0.99));
    let (slx, srx) = (quantile(&mut sx, 0.01), quantile(&mut sx, 0.99));
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for (i, &l) in labels.iter().enumerate() {
        let y = (i / w) as f32;
        if l != u32::MAX && keep[l as usize] && y >= ty && y <= by {
            xs.push((i % w) as f32);
            ys.push(y);
        }
    }
    let mut ax = xs.clone();
    let grow = 0.25 * (srx - slx);
    let lx = quantile(&mut ax, 0.02).max(slx - grow);
    let rx = quantile(&mut ax, 0.98).min(srx + grow);
    let band = (0.12 * (rx - lx)).max(1.0);
    let (mut s, mut n) = (0f32, 0f32);
    for (&x, &y) in xs.iter().zip(&ys) {
        if x <= lx + band || x >= rx - band {
            s += y;
            n += 1.0;
        }
    }
    let corner = if n > 0.0 { s / n } else { 0.5 * (ty + by) };
    let (ox, oy) = (x0 as f32, y0 as f32);
    Some(LipMeasure {
        rect: Rect {
            x0: lx + ox,
            y0: ty + oy,
            x1: rx + ox,
            y1: by + oy,
        },
        corner_y: corner + oy,
        cx: 0.5 * (lx + rx) + ox,
    })
}

/// Median (the upper one for even lengths); reorders `v`. 0 for an empty slice.
pub(crate) fn median(v: &mut [f32]) -> f32 {
    quantile(v, 0.5)
}

/// The `q`-quantile by selection; reorders `v`. 0 for an empty slice.
pub(crate) fn quantile(v: &mut [f32], q: f32) -> f32 {
    if v.is_empty() {
        return 0.0;
    }
    let k = ((v.len() - 1) as f32 * q.clamp(0.0, 1.0)).round() as usize;
    *v.select_nth_unstable_by(k, f32::total_cmp).1
}
