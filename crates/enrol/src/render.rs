//! Rendering an enrolled face: per frame, the lip map's landmark displacements for that frame's
//! visual parameters put on the face (scaled to its width, turned with its roll), the head's pose
//! and blink, then one backward piecewise-affine warp of the base frame over the face mesh's
//! triangles (and a ring of fixed anchors round the face, so the face moves against a still
//! background without a seam), and the mouth's opening (a hole of the mesh) filled with an inner
//! mouth: the person's own from their video, or a generic dark cavity with teeth.

use crate::error::{EnrolError, Result};
use crate::face::{EnrolledFace, InnerMouth, EYE_PAIRS};
use crate::geometry::{edge_distance, inside, HeadFrame, Point, Pose};
use crate::lipmap::LipMap;
use crate::topology::{OVAL, TRIANGLES};
use image::RgbImage;
use mouthsync_facemesh::mouth::INNER_LIP;
use mouthsync_facemesh::N_LANDMARKS;
use mouthsync_render::{push_behind, FrameSink, PushBehindError, WriteSummary};
use rayon::prelude::*;

/// The anchor ring lies this many times further from the face's centre than the oval.
const ANCHOR_SCALE: f32 = 1.25;

/// Frames made at a time (in parallel) before they go to the sink.
const BATCH: usize = 32;

/// Bilinear sample of `img` at `q` (clamped to the frame).
#[must_use]
pub fn bilinear(img: &RgbImage, q: Point) -> [u8; 3] {
    let (w, h) = (img.width() as f32, img.height() as f32);
    let x = q[0].clamp(0.0, w - 1.0);
    let y = q[1].clamp(0.0, h - 1.0);
    let (x0, y0) = (x.floor() as u32, y.floor() as u32);
    let (x1, y1) = (
        (x0 + 1).min(img.width() - 1),
        (y0 + 1).min(img.height() - 1),
    );
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let (a, b, c, d) = (
        img.get_pixel(x0, y0).0,
        img.get_pixel(x1, y0).0,
        img.get_pixel(x0, y1).0,
        img.get_pixel(x1, y1).0,
    );
    let mut out = [0u8; 3];
    for k in 0..3 {
        let top = f32::from(a[k]) + fx * (f32::from(b[k]) - f32::from(a[k]));
        let bot = f32::from(c[k]) + fx * (f32::from(d[k]) - f32::from(c[k]));
        out[k] = (top + fy * (bot - top)).round().clamp(0.0, 255.0) as u8;
    }
    out
}

/// A face ready to render.
#[derive(Debug, Clone)]
pub struct Renderer {
    base: RgbImage,
    /// The landmarks at rest, then the anchors.
    rest: Vec<Point>,
    head: HeadFrame,
    map: LipMap,
    triangles: Vec<[usize; 3]>,
    motion: Vec<Pose>,
    motion_fps: f64,
    inner: Option<InnerMouth>,
    /// Skin brightness relative to a typical face, for the generic inner mouth.
    light: f32,
    /// The base frame's own opening between the inner lips at their widest, pixels.
    rest_open: f32,
}

impl Renderer {
    /// Prepares `face` to be driven through `map`.
    ///
    /// # Errors
    /// [`EnrolError::BadFace`] for a face whose frame does not decode or whose landmarks are
    /// degenerate; [`EnrolError::Params`] for a map of another number of landmarks.
    pub fn new(face: &EnrolledFace, map: LipMap) -> Result<Self> {
        let bad = |reason: &str| EnrolError::BadFace {
            path: face.source.clone().into(),
            reason: reason.into(),
        };
        let base = face.image()?;
        if face.landmarks.len() != N_LANDMARKS {
            return Err(bad("it does not have 468 landmarks"));
        }
        let head = HeadFrame::of(&face.landmarks).ok_or_else(|| bad("degenerate landmarks"))?;
        let mut rest = face.landmarks.clone();
        let n = OVAL.len() as f32;
        let centre = [
            OVAL.iter().map(|&i| rest[i as usize][0]).sum::<f32>() / n,
            OVAL.iter().map(|&i| rest[i as usize][1]).sum::<f32>() / n,
        ];
        for &i in &OVAL {
            let p = rest[i as usize];
            rest.push([
                centre[0] + ANCHOR_SCALE * (p[0] - centre[0]),
                centre[1] + ANCHOR_SCALE * (p[1] - centre[1]),
            ]);
        }
        let mut triangles: Vec<[usize; 3]> = TRIANGLES
            .iter()
            .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
            .collect();
        let k = OVAL.len();
        for (i, &o) in OVAL.iter().enumerate() {
            let j = (i + 1) % k;
            let (oi, oj) = (o as usize, OVAL[j] as usize);
            let (ai, aj) = (N_LANDMARKS + i, N_LANDMARKS + j);
            triangles.push([oi, oj, ai]);
            triangles.push([oj, aj, ai]);
        }
        // The eyes' openings as strips between the lids (the mesh leaves them holes), so that a
        // blink can close them.
        for (eye, corners) in [(&EYE_PAIRS[..7], [33, 133]), (&EYE_PAIRS[7..], [263, 362])] {
            triangles.push([corners[0], eye[0].0, eye[0].1]);
            for w in eye.windows(2) {
                let ((u0, l0), (u1, l1)) = (w[0], w[1]);
                triangles.push([u0, u1, l1]);
                triangles.push([u0, l1, l0]);
            }
            triangles.push([eye[6].0, corners[1], eye[6].1]);
        }
        let light = skin_luminance(&base, &face.landmarks) / 160.0;
        let rest_open = opening_span(&face.landmarks);
        Ok(Renderer {
            base,
            rest,
            head,
            map,
            triangles,
            motion: face.motion.clone(),
            motion_fps: face.fps,
            inner: face.inner_mouth.clone(),
            light: light.clamp(0.35, 1.4),
            rest_open,
        })
    }

    /// Frame size.
    #[must_use]
    pub fn dimensions(&self) -> (u32, u32) {
        self.base.dimensions()
    }

    /// The head's pose in output frame `k` at `fps`: the video's own (played forwards and back),
    /// or for a still a slow small sway and a blink every few seconds.
    #[must_use]
    pub fn pose_at(&self, k: usize, fps: f64) -> Pose {
        let t = k as f64 / fps;
        if !self.motion.is_empty() {
            let n = self.motion.len();
            if n == 1 {
                return self.motion[0];
            }
            let j = ((t * self.motion_fps).round() as usize) % (2 * n - 2);
            return self.motion[if j < n { j } else { 2 * n - 2 - j }];
        }
        let tau = std::f64::consts::TAU;
        let s = |period: f64, phase: f64| (tau * t / period + phase).sin() as f32;
        Pose {
            dx: 0.004 * s(6.1, 0.5),
            dy: 0.003 * s(4.3, 2.0),
            droll: 0.007 * s(5.3, 0.0) + 0.003 * s(2.9, 1.0),
            dscale: 0.0,
            blink: still_blink(t),
        }
    }

    /// The landmarks (then the anchors) of a frame with visual parameters `params` and `pose`.
    ///
    /// # Errors
    /// [`EnrolError::Params`] for parameters the lip map does not take.
    pub fn targets(&self, params: &[f32], pose: &Pose) -> Result<Vec<Point>> {
        let d = self.map.displacement(params)?;
        let mut pts = self.rest.clone();
        for (p, d) in pts.iter_mut().zip(&d) {
            let v = self.head.vector_to_image(*d);
            p[0] += v[0];
            p[1] += v[1];
        }
        let b = pose.blink.clamp(0.0, 1.0);
        for &(u, l) in &EYE_PAIRS {
            let (pu, pl) = (pts[u], pts[l]);
            pts[u] = [pu[0] + b * (pl[0] - pu[0]), pu[1] + b * (pl[1] - pu[1])];
        }
        for p in pts.iter_mut().take(N_LANDMARKS) {
            *p = pose.apply(&self.head, *p);
        }
        Ok(pts)
    }

    /// Output frame `k` at `fps` for visual parameters `params`.
    ///
    /// # Errors
    /// As [`Self::targets`].
    pub fn frame(&self, k: usize, fps: f64, params: &[f32]) -> Result<RgbImage> {
        let pts = self.targets(params, &self.pose_at(k, fps))?;
        let mut out = self.base.clone();
        for t in &self.triangles {
            let src = [self.rest[t[0]], self.rest[t[1]], self.rest[t[2]]];
            let dst = [pts[t[0]], pts[t[1]], pts[t[2]]];
            let moved = src
                .iter()
                .zip(&dst)
                .any(|(a, b)| (a[0] - b[0]).abs() > 1e-3 || (a[1] - b[1]).abs() > 1e-3);
            if moved {
                warp_triangle(&self.base, &mut out, src, dst);
            }
        }
        self.fill_mouth(&mut out, &pts);
        Ok(out)
    }

    /// Paints the opening between the inner lips of `pts`.
    fn fill_mouth(&self, out: &mut RgbImage, pts: &[Point]) {
        let poly: Vec<Point> = INNER_LIP.iter().map(|&i| pts[i]).collect();
        let (cl, cr) = (poly[0], poly[10]);
        let len = (cr[0] - cl[0]).hypot(cr[1] - cl[1]);
        if len < 1.0 {
            return;
        }
        let ex = [(cr[0] - cl[0]) / len, (cr[1] - cl[1]) / len];
        let ey = [-ex[1], ex[0]];
        let mid = [(cl[0] + cr[0]) / 2.0, (cl[1] + cr[1]) / 2.0];
        let uv = |p: Point| {
            let (dx, dy) = (p[0] - mid[0], p[1] - mid[1]);
            [dx * ex[0] + dy * ex[1], dx * ey[0] + dy * ey[1]]
        };
        let upper: Vec<Point> = poly[..=10].iter().map(|&p| uv(p)).collect();
        let mut lower: Vec<Point> = poly[10..].iter().map(|&p| uv(p)).collect();
        lower.push(uv(poly[0]));
        lower.reverse();
        let fw = self.head.width;
        let half = len / 2.0;
        let (w, h) = out.dimensions();
        // The polygon's bounding box on whole pixels, with a margin of two.
        let span = |axis: usize| {
            let (lo, hi) = poly
                .iter()
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[axis]), hi.max(p[axis]))
                });
            (lo.floor() - 2.0, hi.ceil() + 2.0)
        };
        let ((x0, x1), (y0, y1)) = (span(0), span(1));
        let clampx = |v: f32| v.clamp(0.0, w as f32 - 1.0) as u32;
        let clampy = |v: f32| v.clamp(0.0, h as f32 - 1.0) as u32;
        let widest = chain_span(&upper, &lower);
        // The base frame's own opening shows as it is at rest; the inner mouth fades in as the
        // lips part further than that.
        let fade = ((widest - self.rest_open) / 1.5).clamp(0.0, 1.0);
        if fade <= 0.0 {
            return;
        }
        let grow = fade * (widest / 3.0).min(1.0);
        for y in clampy(y0)..=clampy(y1) {
            for x in clampx(x0)..=clampx(x1) {
                let p = [x as f32, y as f32];
                let d = edge_distance(&poly, p);
                let within = inside(&poly, p);
                // A little beyond the inner lips: their rest's dark crease, stretched along
                // the edge of the opening, would otherwise outline it.
                let alpha = fade
                    * if within {
                        1.0
                    } else {
                        (0.5 + grow - d).min(1.0)
                    };
                if alpha <= 0.0 {
                    continue;
                }
                let q = uv(p);
                let (vu, vl) = (chain_at(&upper, q[0]), chain_at(&lower, q[0]));
                let open = (vl - vu).max(1e-3);
                let t = ((q[1] - vu) / open).clamp(0.0, 1.0);
                let s = (q[0] / half).clamp(-1.0, 1.0);
                let c = match &self.inner {
                    Some(m) => sample_inner(m, (s + 1.0) / 2.0, t),
                    None => self.generic_inner(
                        s,
                        (q[1] - vu).max(0.0),
                        (vl - q[1]).max(0.0),
                        open,
                        widest,
                        fw,
                    ),
                };
                let px = out.get_pixel_mut(x, y);
                for (p, &c) in px.0.iter_mut().zip(&c) {
                    let v = f32::from(*p) + alpha * (c - f32::from(*p));
                    *p = v.round().clamp(0.0, 255.0) as u8;
                }
            }
        }
    }

    /// A generic inner mouth at `s` across it (−1 to 1), `below_upper` and `above_lower`
    /// pixels from the lips, the opening `open` here and `widest` at its widest.
    fn generic_inner(
        &self,
        s: f32,
        below_upper: f32,
        above_lower: f32,
        open: f32,
        widest: f32,
        fw: f32,
    ) -> [f32; 3] {
        let l = self.light;
        let side = 1.0 - s.abs().powi(2);
        let mix = |a: [f32; 3], b: [f32; 3], t: f32| {
            [
                a[0] + t * (b[0] - a[0]),
                a[1] + t * (b[1] - a[1]),
                a[2] + t * (b[2] - a[2]),
            ]
        };
        // The cavity: dark red, darkest in the middle of the opening.
        let depth = (below_upper.min(above_lower) / (0.5 * open).max(1e-3)).clamp(0.0, 1.0);
        let dark = l * (1.0 - 0.35 * depth);
        let mut c = [80.0 * dark, 38.0 * dark, 40.0 * dark];
        // The tongue, low in a mouth open wide enough to show it.
        let wide = ((widest - 0.06 * fw) / (0.04 * fw)).clamp(0.0, 1.0);
        if wide > 0.0 {
            let low = ((0.4 * open - above_lower) / (0.2 * open).max(1e-3)).clamp(0.0, 1.0);
            c = mix(c, [128.0 * l, 56.0 * l, 60.0 * l], 0.8 * wide * low * side);
        }
        // The upper teeth under the lip, in its shadow at the top, fading towards the corners
        // and, over a pixel, into the cavity below.
        let teeth_h = (0.032 * fw).min(0.45 * widest);
        let across = 1.0 - ((s.abs() - 0.45) / 0.3).clamp(0.0, 1.0);
        let down = (teeth_h - below_upper).clamp(0.0, 1.0);
        if across * down > 0.0 {
            let shade = (0.72 + 0.28 * (below_upper / (0.4 * teeth_h).max(1e-3)).min(1.0))
                * (0.75 + 0.25 * side);
            c = mix(
                c,
                [182.0 * l * shade, 176.0 * l * shade, 164.0 * l * shade],
                across * down,
            );
        }
        // The lower teeth, only in a wide-open mouth.
        let lower_h = 0.015 * fw;
        if widest > 0.1 * fw && s.abs() < 0.5 && above_lower < lower_h {
            let t = ((lower_h - above_lower) / lower_h).clamp(0.0, 1.0) * (1.0 - 2.0 * s.abs());
            c = mix(c, [150.0 * l, 145.0 * l, 136.0 * l], 0.8 * t);
        }
        c
    }

    /// Renders `n_video` frames at `fps` from visual parameters at 100 Hz (row-major
    /// `n100 × dim`) into `sink`, and finishes it. `tick(done, total)` after every batch.
    ///
    /// # Errors
    /// [`EnrolError::Params`] for parameters of the wrong size; the sink's errors (the output
    /// is then left unfinished, so its temporary file goes with it).
    pub fn render(
        &self,
        v100: &[f32],
        n100: usize,
        fps: f64,
        n_video: usize,
        sink: &mut dyn FrameSink,
        tick: &(dyn Fn(u64, u64) + Sync),
    ) -> Result<WriteSummary> {
        let dim = self.map.dim;
        if n100 == 0 || v100.len() != n100 * dim {
            return Err(EnrolError::Params(format!(
                "{} values for {n100} frames of {dim}",
                v100.len()
            )));
        }
        let mut params = |a: usize, b: usize| -> Result<Vec<Vec<f32>>> {
            Ok((a..b).map(|k| params_at(v100, n100, dim, k, fps)).collect())
        };
        self.render_with(fps, n_video, &mut params, sink, tick)
    }

    /// [`Renderer::render`] with the parameters of video frames `a..b` asked of `params` a
    /// batch at a time, in order: a track of any length is read as it is rendered (from a
    /// spool, say), never held whole.
    ///
    /// # Errors
    /// [`EnrolError::Params`] when `params` gives other than `b − a` frames of the lip map's
    /// dimension; `params`' own errors; the sink's errors (the output is then left
    /// unfinished).
    pub fn render_with(
        &self,
        fps: f64,
        n_video: usize,
        params: &mut dyn FnMut(usize, usize) -> Result<Vec<Vec<f32>>>,
        sink: &mut dyn FrameSink,
        tick: &(dyn Fn(u64, u64) + Sync),
    ) -> Result<WriteSummary> {
        let dim = self.map.dim;
        if n_video == 0 || !(fps.is_finite() && fps > 0.0) {
            return Err(EnrolError::Params(format!(
                "{n_video} video frames at {fps} frames per second"
            )));
        }
        // The encoder runs on a thread of its own, a batch behind the frames (made on the pool).
        let pushed = push_behind(
            sink,
            |sink, f: &RgbImage| sink.push(f),
            |batches| -> Result<()> {
                for start in (0..n_video).step_by(BATCH) {
                    let end = (start + BATCH).min(n_video);
                    let p = params(start, end)?;
                    if p.len() != end - start || p.iter().any(|v| v.len() != dim) {
                        return Err(EnrolError::Params(format!(
                            "{} parameter rows for video frames {start}..{end}, each of {dim} \
                             needed",
                            p.len()
                        )));
                    }
                    let frames: Vec<RgbImage> = (start..end)
                        .into_par_iter()
                        .map(|k| self.frame(k, fps, &p[k - start]))
                        .collect::<Result<_>>()?;
                    if !batches.send(frames) {
                        // The encoder stopped on an error, which push_behind returns.
                        return Ok(());
                    }
                    tick(end as u64, n_video as u64);
                }
                Ok(())
            },
        );
        match pushed {
            Ok((summary, _)) => Ok(summary),
            Err(PushBehindError::Panicked) => {
                Err(EnrolError::Stopped("the encoder thread panicked".into()))
            }
            Err(PushBehindError::Make(e)) => Err(e),
            Err(PushBehindError::Sink(e)) => Err(e.into()),
            Err(PushBehindError::Unfinished) => Err(EnrolError::Stopped(
                "the encoder stopped before the last frame".into(),
            )),
        }
    }
}

/// The two frames of a 100 Hz sequence of `n100` that video frame `k` (at `k / fps` s) lies
/// between, and how far it is from the first (0 past the last).
#[must_use]
pub fn video_frame_at(n100: usize, k: usize, fps: f64) -> (usize, usize, f32) {
    let t = k as f64 * 100.0 / fps;
    let t0 = (t.floor() as usize).min(n100.saturating_sub(1));
    let t1 = (t0 + 1).min(n100.saturating_sub(1));
    let a = if t1 == t0 {
        0.0
    } else {
        (t - t0 as f64) as f32
    };
    (t0, t1, a)
}

/// The parameters of video frame `k` (at `k / fps` s) from the 100 Hz sequence, interpolated.
#[must_use]
pub fn params_at(v100: &[f32], n100: usize, dim: usize, k: usize, fps: f64) -> Vec<f32> {
    let (t0, t1, a) = video_frame_at(n100, k, fps);
    (0..dim)
        .map(|d| (1.0 - a) * v100[t0 * dim + d] + a * v100[t1 * dim + d])
        .collect()
}

/// A still's blinks: one every 2.6–4.8 s (a fixed pseudo-random sequence), each 0.24 s.
fn still_blink(t: f64) -> f32 {
    const LENGTH: f64 = 0.24;
    let mut at = 1.3;
    let mut state: u32 = 0x9e37_79b9;
    while at <= t {
        if t < at + LENGTH {
            return ((t - at) / LENGTH * std::f64::consts::PI).sin() as f32;
        }
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        at += 2.6 + 2.2 * f64::from(state >> 8) / f64::from(1u32 << 24);
    }
    0.0
}

/// The `v` of a chain of `(u, v)` points (ordered by `u`) at `u`, linearly between its points.
fn chain_at(chain: &[Point], u: f32) -> f32 {
    if u <= chain[0][0] {
        return chain[0][1];
    }
    for w in chain.windows(2) {
        if u <= w[1][0] {
            let span = w[1][0] - w[0][0];
            let t = if span > 1e-6 {
                (u - w[0][0]) / span
            } else {
                0.0
            };
            return w[0][1] + t * (w[1][1] - w[0][1]);
        }
    }
    chain[chain.len() - 1][1]
}

/// The widest opening between the inner lips of `pts`, pixels, across the mouth's axis.
fn opening_span(pts: &[Point]) -> f32 {
    let poly: Vec<Point> = INNER_LIP.iter().map(|&i| pts[i]).collect();
    let (cl, cr) = (poly[0], poly[10]);
    let len = (cr[0] - cl[0]).hypot(cr[1] - cl[1]);
    if len < 1.0 {
        return 0.0;
    }
    let ex = [(cr[0] - cl[0]) / len, (cr[1] - cl[1]) / len];
    let uv = |p: Point| {
        let (dx, dy) = (p[0] - cl[0], p[1] - cl[1]);
        [dx * ex[0] + dy * ex[1], -dx * ex[1] + dy * ex[0]]
    };
    let upper: Vec<Point> = poly[..=10].iter().map(|&p| uv(p)).collect();
    let mut lower: Vec<Point> = poly[10..].iter().map(|&p| uv(p)).collect();
    lower.push(uv(poly[0]));
    lower.reverse();
    chain_span(&upper, &lower)
}

/// The opening at its widest: the largest lower-minus-upper over the upper chain's points.
fn chain_span(upper: &[Point], lower: &[Point]) -> f32 {
    upper
        .iter()
        .map(|p| chain_at(lower, p[0]) - p[1])
        .fold(0.0, f32::max)
}

fn sample_inner(m: &InnerMouth, s: f32, t: f32) -> [f32; 3] {
    let x = (s * m.width as f32 - 0.5).clamp(0.0, m.width as f32 - 1.0);
    let y = (t * m.height as f32 - 0.5).clamp(0.0, m.height as f32 - 1.0);
    let (x0, y0) = (x.floor() as usize, y.floor() as usize);
    let (x1, y1) = (
        (x0 + 1).min(m.width as usize - 1),
        (y0 + 1).min(m.height as usize - 1),
    );
    let (fx, fy) = (x - x0 as f32, y - y0 as f32);
    let at = |x: usize, y: usize, k: usize| f32::from(m.rgb[(y * m.width as usize + x) * 3 + k]);
    let mut c = [0f32; 3];
    for (k, v) in c.iter_mut().enumerate() {
        let top = at(x0, y0, k) + fx * (at(x1, y0, k) - at(x0, y0, k));
        let bot = at(x0, y1, k) + fx * (at(x1, y1, k) - at(x0, y1, k));
        *v = top + fy * (bot - top);
    }
    c
}

/// The median luminance of the cheeks (discs round landmarks 50 and 280, a twentieth of the
/// face width across).
fn skin_luminance(img: &RgbImage, p: &[Point]) -> f32 {
    let r = HeadFrame::of(p).map_or(3.0, |h| (h.width / 20.0).max(2.0));
    let mut lum = Vec::new();
    for &i in &[50usize, 280] {
        let c = p[i];
        let (x0, x1) = ((c[0] - r).floor() as i64, (c[0] + r).ceil() as i64);
        let (y0, y1) = ((c[1] - r).floor() as i64, (c[1] + r).ceil() as i64);
        for y in y0..=y1 {
            for x in x0..=x1 {
                if x < 0 || y < 0 || x >= i64::from(img.width()) || y >= i64::from(img.height()) {
                    continue;
                }
                let px = img.get_pixel(x as u32, y as u32).0;
                lum.push((f32::from(px[0]) + f32::from(px[1]) + f32::from(px[2])) / 3.0);
            }
        }
    }
    if lum.is_empty() {
        return 160.0;
    }
    lum.sort_by(f32::total_cmp);
    lum[lum.len() / 2]
}

/// Copies the triangle `src` of `base` onto the triangle `dst` of `out` (every pixel of `dst`
/// sampled at the point of `src` with the same barycentric coordinates: one affine map), row by
/// row over the pixels whose centres lie in `dst` (edges included, so neighbours leave no gap).
fn warp_triangle(base: &RgbImage, out: &mut RgbImage, src: [Point; 3], dst: [Point; 3]) {
    let [a, b, c] = dst;
    let det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if det.abs() < 1e-6 {
        return;
    }
    // Barycentric l1, l2 as affine functions of (x, y), then the source point as one too.
    let l1 = [(c[1] - a[1]) / det, -(c[0] - a[0]) / det];
    let l2 = [-(b[1] - a[1]) / det, (b[0] - a[0]) / det];
    let (e1, e2) = (
        [src[1][0] - src[0][0], src[1][1] - src[0][1]],
        [src[2][0] - src[0][0], src[2][1] - src[0][1]],
    );
    let sx = [e1[0] * l1[0] + e2[0] * l2[0], e1[0] * l1[1] + e2[0] * l2[1]];
    let sy = [e1[1] * l1[0] + e2[1] * l2[0], e1[1] * l1[1] + e2[1] * l2[1]];
    let (w, h) = (out.width() as usize, out.height() as usize);
    let ymin = a[1].min(b[1]).min(c[1]).ceil().max(0.0) as usize;
    let ymax = a[1].max(b[1]).max(c[1]).floor().min(h as f32 - 1.0);
    if ymax < 0.0 {
        return;
    }
    let (bw, bh) = (base.width() as usize, base.height() as usize);
    let (braw, oraw) = (base.as_raw(), &mut **out);
    const EPS: f32 = 1e-3;
    for y in ymin..=ymax as usize {
        let py = y as f32;
        let (mut x0, mut x1) = (f32::INFINITY, f32::NEG_INFINITY);
        for (p, q) in [(a, b), (b, c), (c, a)] {
            let (lo, hi) = if p[1] <= q[1] { (p, q) } else { (q, p) };
            if py < lo[1] - EPS || py > hi[1] + EPS {
                continue;
            }
            if hi[1] - lo[1] < 1e-6 {
                x0 = x0.min(lo[0].min(hi[0]));
                x1 = x1.max(lo[0].max(hi[0]));
            } else {
                let t = ((py - lo[1]) / (hi[1] - lo[1])).clamp(0.0, 1.0);
                let x = lo[0] + t * (hi[0] - lo[0]);
                x0 = x0.min(x);
                x1 = x1.max(x);
            }
        }
        if x0 > x1 {
            continue;
        }
        let xa = (x0 - EPS).ceil().max(0.0) as usize;
        let xb = (x1 + EPS).floor().min(w as f32 - 1.0);
        if xb < 0.0 {
            continue;
        }
        let (dy0, dx0) = (py - a[1], -a[0]);
        for x in xa..=xb as usize {
            let dx = x as f32 + dx0;
            let qx = (src[0][0] + sx[0] * dx + sx[1] * dy0).clamp(0.0, (bw - 1) as f32);
            let qy = (src[0][1] + sy[0] * dx + sy[1] * dy0).clamp(0.0, (bh - 1) as f32);
            let (ix, iy) = (qx as usize, qy as usize);
            let (fx, fy) = (qx - ix as f32, qy - iy as f32);
            let i00 = (iy * bw + ix) * 3;
            let right = if ix + 1 < bw { 3 } else { 0 };
            let down = if iy + 1 < bh { 3 * bw } else { 0 };
            let o = (y * w + x) * 3;
            let px = &braw[i00..=i00 + right + down + 2];
            for k in 0..3 {
                let (p00, p10) = (f32::from(px[k]), f32::from(px[k + right]));
                let (p01, p11) = (f32::from(px[k + down]), f32::from(px[k + right + down]));
                let top = p00 + fx * (p10 - p00);
                let bot = p01 + fx * (p11 - p01);
                oraw[o + k] = (top + fy * (bot - top) + 0.5) as u8;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_warped_onto_itself_is_copied_and_a_shifted_one_moves_its_pixels() {
        let base = RgbImage::from_fn(40, 30, |x, y| {
            image::Rgb([(x * 6) as u8, (y * 8) as u8, 77])
        });
        let tri = [[2.0, 2.0], [30.0, 4.0], [10.0, 25.0]];
        let mut out = RgbImage::new(40, 30);
        warp_triangle(&base, &mut out, tri, tri);
        assert_eq!(out.get_pixel(12, 10), base.get_pixel(12, 10));
        // Outside the triangle nothing is written.
        assert_eq!(out.get_pixel(38, 28).0, [0, 0, 0]);
        // The same triangle drawn 3 px to the right: pixel (15, 10) shows the source's (12, 10).
        let moved = tri.map(|p| [p[0] + 3.0, p[1]]);
        let mut out = RgbImage::new(40, 30);
        warp_triangle(&base, &mut out, tri, moved);
        assert_eq!(out.get_pixel(15, 10), base.get_pixel(12, 10));
    }

    #[test]
    fn a_still_blinks_now_and_then_and_briefly() {
        assert_eq!(still_blink(0.5), 0.0);
        assert!(still_blink(1.3 + 0.12) > 0.99);
        let closed = (0..1000)
            .filter(|&k| still_blink(f64::from(k) * 0.02) > 0.5)
            .count();
        // 20 s: four to eight blinks of about 0.08 s each above half closure.
        assert!(
            (20..=60).contains(&closed),
            "{closed} frames of 20 ms closed"
        );
    }
}
