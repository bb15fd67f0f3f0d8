//! Mouth tracking: a head-stabilised, fixed-scale mouth box per frame, and the crops.
//!
//! # Method
//!
//! 1. **Face geometry** ([`crate::face`]): on every `detect_every`-th frame the bright
//!    skin blob of the face and the eyes (the two dark holes in its upper part whose
//!    predicted mouth position is lip-coloured, eyebrows rejected) are found. Their
//!    per-clip medians give the face width `W` (cheek to cheek at eye height: the
//!    clip's scale; the camera is fixed, so it is constant within a clip) and a
//!    *reference frame*: the most typical one whose mouth is visible where the eyes
//!    predict it (this excludes frames with a damaged lower face).
//! 2. **Head motion** (`register`): a patch of the reference frame that is rigid with the
//!    skull — from just below the eyes to just above the upper lip, cheek to cheek
//!    (nose, nostrils, cheeks; no eyes, which blink, no lips or jaw, which move with
//!    speech) — is registered into every frame with sub-pixel robust Lucas–Kanade
//!    (translation + brightness offset, Huber weights), each frame starting from its
//!    neighbour's solution but always against the same reference, so errors do not
//!    accumulate. Frames that fail (no convergence, a residual above `max_residual` or
//!    spiking above their neighbours', or a jump away from their neighbours: damaged
//!    macroblocks, grey or ghosted frames of the source) are replaced by interpolation
//!    between their good neighbours, and flagged in [`FaceLayout::tracked`]. The motion
//!    is smoothed lightly with a Gaussian (σ = `smooth_sigma` frames; the window shrinks
//!    symmetrically at the ends so that a uniform drift passes unchanged).
//! 3. **Mouth position** ([`crate::face::detect_lips`]): in every frame the lips are
//!    segmented by pseudo-hue `R/(R+G)` (with hysteresis) plus the dark opening, and
//!    measured in *head coordinates* (the head displacement of step 2 subtracted). The
//!    clip medians of their horizontal centre and of the lip line at the corners fix
//!    the mouth's place on the head; a speaking jaw therefore does not move the box, and
//!    bad single measurements do not matter.
//! 4. **Box and crop**: centre = mouth place + head displacement, lowered by
//!    `center_offset` crop heights; scale = `width_face_widths * W / crop_width`
//!    (≈ 1.1 on GRID). The crop is resampled bilinearly at the sub-pixel box.
//!
//! Measured over all 900 GRID s1 clips: consecutive boxes move by < 1 px except where the
//! source itself jumps (damaged clips), and the lips keep ≥ 4 crop pixels of margin.

use image::RgbImage;
use serde::{Deserialize, Serialize};

use crate::error::VideoError;
use crate::face::{detect_face, detect_lips, median, FaceDetection, LipMeasure, Rect};
use crate::register::{sample_rgb, Gray, Template};

/// Placement of a mouth crop in a source frame.
///
/// Crop pixel `(u, v)` of a `W x H` crop is taken from source position
/// `(cx, cy) + scale * R(angle) * (u - (W-1)/2, v - (H-1)/2)`; see
/// [`MouthBox::crop_to_source`] and [`MouthBox::source_to_crop`] to map points (e.g. when
/// pasting a synthesised mouth back into the face).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct MouthBox {
    /// Centre, source pixels (pixel centres at integer coordinates).
    pub cx: f32,
    /// Centre, source pixels.
    pub cy: f32,
    /// Source pixels per crop pixel.
    pub scale: f32,
    /// Rotation of the crop axes, radians (counter-clockwise in image coordinates, i.e.
    /// with y pointing down). The tracker currently always reports 0.
    pub angle: f32,
}

/// The map from source points to a crop's pixels ([`MouthBox::source_to_crop_parts`]).
#[derive(Clone, Copy, Debug)]
pub struct SourceToCrop {
    /// Sine of the box's angle.
    pub sin: f32,
    /// Cosine of the box's angle.
    pub cos: f32,
    cx: f32,
    cy: f32,
    scale: f32,
    /// The crop's centre column, `(crop_w − 1) / 2`.
    pub half_w: f32,
    /// The crop's centre row, `(crop_h − 1) / 2`.
    pub half_h: f32,
}

impl SourceToCrop {
    /// A source column's offset from the box centre in crop units.
    #[must_use]
    pub fn scaled_x(&self, x: f32) -> f32 {
        (x - self.cx) / self.scale
    }

    /// A source row's offset from the box centre in crop units.
    #[must_use]
    pub fn scaled_y(&self, y: f32) -> f32 {
        (y - self.cy) / self.scale
    }

    /// The crop pixel of the source point whose scaled offsets are `(dx, dy)`.
    #[must_use]
    pub fn crop_of(&self, dx: f32, dy: f32) -> (f32, f32) {
        let (s, c) = (self.sin, self.cos);
        (
            c * dx + s * dy + self.half_w,
            -s * dx + c * dy + self.half_h,
        )
    }
}

impl MouthBox {
    /// Source position of crop pixel `(u, v)` of a `crop_w x crop_h` crop.
    #[must_use]
    pub fn crop_to_source(&self, u: f32, v: f32, crop_w: u32, crop_h: u32) -> (f32, f32) {
        let du = u - (crop_w as f32 - 1.0) * 0.5;
        let dv = v - (crop_h as f32 - 1.0) * 0.5;
        let (s, c) = self.angle.sin_cos();
        (
            self.cx + self.scale * (c * du - s * dv),
            self.cy + self.scale * (s * du + c * dv),
        )
    }

    /// Crop position of source point `(x, y)`; the inverse of [`Self::crop_to_source`].
    #[must_use]
    pub fn source_to_crop(&self, x: f32, y: f32, crop_w: u32, crop_h: u32) -> (f32, f32) {
        self.source_to_crop_map(crop_w, crop_h)(x, y)
    }

    /// [`Self::source_to_crop`] as a function of the source point, the rotation's sine and
    /// cosine taken once (for mapping many points: the same values, point for point).
    pub fn source_to_crop_map(&self, crop_w: u32, crop_h: u32) -> impl Fn(f32, f32) -> (f32, f32) {
        let m = self.source_to_crop_parts(crop_w, crop_h);
        move |x, y| m.crop_of(m.scaled_x(x), m.scaled_y(y))
    }

    /// [`Self::source_to_crop`] in its two steps, for grids: a grid's columns and rows are
    /// scaled once each, then every point combines its column's and row's (the same values,
    /// point for point, as [`Self::source_to_crop_map`]).
    #[must_use]
    pub fn source_to_crop_parts(&self, crop_w: u32, crop_h: u32) -> SourceToCrop {
        let (s, c) = self.angle.sin_cos();
        SourceToCrop {
            sin: s,
            cos: c,
            cx: self.cx,
            cy: self.cy,
            scale: self.scale,
            half_w: (crop_w as f32 - 1.0) * 0.5,
            half_h: (crop_h as f32 - 1.0) * 0.5,
        }
    }

    /// The four source-frame corners of a `crop_w x crop_h` crop (outer pixel edges),
    /// clockwise from top-left.
    #[must_use]
    pub fn corners(&self, crop_w: u32, crop_h: u32) -> [(f32, f32); 4] {
        let (w, h) = (crop_w as f32, crop_h as f32);
        [
            self.crop_to_source(-0.5, -0.5, crop_w, crop_h),
            self.crop_to_source(w - 0.5, -0.5, crop_w, crop_h),
            self.crop_to_source(w - 0.5, h - 0.5, crop_w, crop_h),
            self.crop_to_source(-0.5, h - 0.5, crop_w, crop_h),
        ]
    }
}

/// Face geometry of one frame, in source pixels, as needed to paste a mouth back.
///
/// The rigid parts (`face`, `eyes`, `eye_line_y`, `mouth`) are the reference frame's
/// measurements moved with the registered head motion, so they are stable and
/// sub-pixel; `lips` and `chin_y` are this frame's own measurements and follow the jaw.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct FaceLayout {
    /// Face box: cheek to cheek at eye height, hairline to chin (the chin estimated from
    /// the eye–mouth distance).
    pub face: Rect,
    /// Eye centres, the one on the image's left first.
    pub eyes: [(f32, f32); 2],
    /// Height of the eye line (mean of the two eyes' y).
    pub eye_line_y: f32,
    /// The mouth crop box (same as `MouthTrack::boxes`).
    pub mouth: MouthBox,
    /// Head displacement relative to the reference frame (after smoothing).
    pub head_offset: (f32, f32),
    /// Lip bounding box measured in this frame by colour (`None` if not found).
    pub lips: Option<Rect>,
    /// Whether the head registration succeeded in this frame (`false`: the position was
    /// interpolated from neighbouring frames).
    pub tracked: bool,
}

/// Tunables of [`MouthTracker`]. The defaults suit GRID (360x288, head and shoulders,
/// inter-ocular distance ≈ 48 px).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
pub struct MouthTrackerConfig {
    /// Crop width in pixels (default 64).
    pub crop_width: u32,
    /// Crop height in pixels (default 40).
    pub crop_height: u32,
    /// Source width covered by the crop, as a fraction of the face width measured
    /// cheek to cheek at eye height (default 0.74). The closed mouth is about 0.45 face
    /// widths wide, so this leaves room for the corners when spreading plus a margin of
    /// cheek (needed for blending later). The face width is the most stable size
    /// measure available (3 % spread over the corpus, against 6 % for the eye
    /// distance), and is fixed per clip.
    pub width_face_widths: f32,
    /// How far the crop centre sits below the lip line at the mouth corners, as a
    /// fraction of the crop height (default 0.04). The upper lip barely moves while the
    /// lower lip drops when the mouth opens, so the mouth's centre of motion is a little
    /// below the lip line; with 0.04 the widest GRID openings keep a margin at the
    /// bottom similar to the closed mouth's at the top.
    pub center_offset: f32,
    /// Fixed scale (source pixels per crop pixel) overriding the per-clip estimate.
    pub scale: Option<f32>,
    /// Gaussian σ of the temporal smoothing of the head motion, frames (default 0.8;
    /// 0 disables).
    pub smooth_sigma: f32,
    /// Run the face/eye detector on every n-th frame (default 3). Only clip-level
    /// medians are taken from it, so sparse sampling costs no accuracy.
    pub detect_every: usize,
    /// A frame's registration is rejected when its robust residual (median absolute
    /// grey-level error; well-registered GRID frames give 0.5-3) exceeds this
    /// (default 5.0) ...
    pub max_residual: f32,
    /// ... or is above 2.5 and this many times the median residual of its ±3
    /// neighbours (a local spike: a damaged frame; default 2.5) ...
    pub residual_factor: f32,
    /// ... or its head displacement differs from the median of its ±3 neighbours by more
    /// than this many source pixels (default 3.0).
    pub max_deviation: f32,
    /// Radius of the integer search used to recover a lost registration, source pixels
    /// (default 10).
    pub search_radius: u32,
}

impl Default for MouthTrackerConfig {
    fn default() -> Self {
        Self {
            crop_width: 64,
            crop_height: 40,
            width_face_widths: 0.74,
            center_offset: 0.04,
            scale: None,
            smooth_sigma: 0.8,
            detect_every: 3,
            max_residual: 5.0,
            residual_factor: 2.5,
            max_deviation: 3.0,
            search_radius: 10,
        }
    }
}

/// The tracker's output: one box and one crop per input frame.
#[derive(Clone, Debug)]
pub struct MouthTrack {
    /// Mouth box per frame.
    pub boxes: Vec<MouthBox>,
    /// Mouth crops, `crop_width x crop_height`, one per frame.
    pub crops: Vec<RgbImage>,
    /// Face geometry per frame.
    pub layouts: Vec<FaceLayout>,
    /// Index of the frame the head motion is measured against.
    pub reference_frame: usize,
    /// The clip's crop scale (source pixels per crop pixel).
    pub scale: f32,
    /// The clip's median measured inter-ocular distance, source pixels.
    pub eye_distance: f32,
    /// The clip's median face width (cheek to cheek at eye height), source pixels; the
    /// crop scale is proportional to it.
    pub face_width: f32,
}

/// Finds and follows the mouth through a clip; see the [module docs](self) for the method.
#[derive(Clone, Debug, Default)]
pub struct MouthTracker {
    config: MouthTrackerConfig,
}

/// Geometry proportions of a frontal face, in inter-ocular distances from the eye line
/// centre (measured on GRID s1; used for search windows and fallbacks).
const MOUTH_BELOW_EYES: f32 = 1.25;
/// Template (rigid patch) vertical range below the eye line, in eye distances.
const TEMPLATE_TOP: f32 = 0.2;
const TEMPLATE_BOTTOM: f32 = 0.85;
/// Template half-width, in eye distances.
const TEMPLATE_HALF_WIDTH: f32 = 0.8;

impl MouthTracker {
    /// A tracker with the given configuration.
    ///
    /// # Errors
    /// [`VideoError::InvalidConfig`] for a zero crop size, non-positive proportions or
    /// scale, or non-finite values.
    pub fn new(config: MouthTrackerConfig) -> Result<Self, VideoError> {
        let c = &config;
        if c.crop_width == 0 || c.crop_height == 0 {
            return Err(VideoError::ZeroSize {
                width: c.crop_width,
                height: c.crop_height,
            });
        }
        let bad = |what: &str| Err(VideoError::InvalidConfig(what.to_string()));
        if !(c.width_face_widths.is_finite() && c.width_face_widths > 0.0) {
            return bad("width_face_widths must be positive");
        }
        if !c.center_offset.is_finite() || c.center_offset.abs() > 1.0 {
            return bad("center_offset must be in [-1, 1]");
        }
        if c.scale.is_some_and(|s| !(s.is_finite() && s > 0.0)) {
            return bad("scale must be positive");
        }
        if !(c.smooth_sigma.is_finite() && c.smooth_sigma >= 0.0) {
            return bad("smooth_sigma must be >= 0");
        }
        if c.detect_every == 0 {
            return bad("detect_every must be >= 1");
        }
        if !(c.max_residual > 0.0 && c.residual_factor > 0.0 && c.max_deviation > 0.0) {
            return bad("residual and deviation limits must be positive");
        }
        Ok(Self { config })
    }

    /// The configuration.
    #[must_use]
    pub fn config(&self) -> &MouthTrackerConfig {
        &self.config
    }

    /// Tracks the mouth through `frames` (one clip, fixed camera).
    ///
    /// # Errors
    /// [`VideoError::NoFrames`] for an empty slice; [`VideoError::ZeroSize`] if the
    /// frames are empty images or differ in size; [`VideoError::NoFace`] if no frame
    /// contains a face at all. Individual bad frames do not cause an error: they take
    /// their position from their neighbours.
    pub fn track(&self, frames: &[RgbImage]) -> Result<MouthTrack, VideoError> {
        let cfg = &self.config;
        let first = frames.first().ok_or(VideoError::NoFrames)?;
        let (fw, fh) = first.dimensions();
        if fw == 0 || fh == 0 {
            return Err(VideoError::ZeroSize {
                width: fw,
                height: fh,
            });
        }
        if let Some(f) = frames.iter().find(|f| f.dimensions() != (fw, fh)) {
            return Err(VideoError::ZeroSize {
                width: f.width(),
                height: f.height(),
            });
        }
        let n = frames.len();

        // 1. Face geometry from a sparse subset of frames.
        let mut sampled: Vec<usize> = (0..n).step_by(cfg.detect_every).collect();
        if sampled.last() != Some(&(n - 1)) {
            sampled.push(n - 1);
        }
        let dets: Vec<(usize, FaceDetection)> = sampled
            .iter()
            .filter_map(|&i| detect_face(&frames[i]).map(|d| (i, d)))
            .collect();
        let geo = clip_geometry(frames, &dets).ok_or(VideoError::NoFace)?;
        let r = geo.reference;
        let d = geo.unit;
        let (ex, ey) = geo.eye_mid;

        // 2. Head motion by registration of the rigid patch.
        let tx0 = (ex - TEMPLATE_HALF_WIDTH * d).round() as i64;
        let tx1 = (ex + TEMPLATE_HALF_WIDTH * d).round() as i64;
        let ty0 = (ey + TEMPLATE_TOP * d).round() as i64;
        let ty1 = (ey + TEMPLATE_BOTTOM * d).round() as i64;
        let margin = i64::from(cfg.search_radius) + (0.5 * d) as i64 + 4;
        let roi = (tx0 - margin, ty0 - margin, tx1 + margin, ty1 + margin);
        let gray = |i: usize| Gray::from_rgb(&frames[i], roi.0, roi.1, roi.2, roi.3);
        let motion = match Template::new(&gray(r), tx0, ty0, tx1, ty1) {
            Some(template) => self.head_motion(&template, n, r, gray),
            // Degenerate (e.g. a flat synthetic face): no motion measurable.
            None => vec![Some((0.0, 0.0)); n],
        };
        let tracked: Vec<bool> = motion.iter().map(Option::is_some).collect();
        let mut offsets = fill_gaps(&motion);
        offsets = smooth(&offsets, cfg.smooth_sigma);

        // 3. Lips in head coordinates.
        let prior_mouth = (ex, ey + MOUTH_BELOW_EYES * d);
        let mut lips: Vec<Option<LipMeasure>> = Vec::with_capacity(n);
        let (mut mxs, mut mys) = (Vec::new(), Vec::new());
        for (i, frame) in frames.iter().enumerate() {
            let (ox, oy) = offsets[i];
            let m = detect_lips(frame, mouth_window(prior_mouth, d).translated(ox, oy));
            if let Some(m) = m {
                if plausible_lips(&m, d) && tracked[i] {
                    mxs.push(m.cx - ox);
                    mys.push(m.corner_y - oy);
                }
            }
            lips.push(m);
        }
        let mouth_x = if mxs.is_empty() {
            prior_mouth.0
        } else {
            median(&mut mxs)
        };
        let mouth_y = if mys.is_empty() {
            prior_mouth.1
        } else {
            median(&mut mys)
        };

        // 4. Boxes and crops.
        let scale = cfg
            .scale
            .unwrap_or(cfg.width_face_widths * geo.face_width / cfg.crop_width as f32);
        let drop = cfg.center_offset * cfg.crop_height as f32 * scale;
        let face_rect = Rect {
            x0: geo.span.0,
            x1: geo.span.1,
            y0: geo.top,
            y1: ey + 1.85 * d,
        };
        let mut boxes = Vec::with_capacity(n);
        let mut crops = Vec::with_capacity(n);
        let mut layouts = Vec::with_capacity(n);
        for (i, frame) in frames.iter().enumerate() {
            let (ox, oy) = offsets[i];
            let b = MouthBox {
                cx: mouth_x + ox,
                cy: mouth_y + drop + oy,
                scale,
                angle: 0.0,
            };
            crops.push(crop(frame, &b, cfg.crop_width, cfg.crop_height));
            boxes.push(b);
            let [l, rr] = geo.eyes;
            layouts.push(FaceLayout {
                face: face_rect.translated(ox, oy),
                eyes: [(l.0 + ox, l.1 + oy), (rr.0 + ox, rr.1 + oy)],
                eye_line_y: ey + oy,
                mouth: b,
                head_offset: (ox, oy),
                lips: lips[i].map(|m| m.rect),
                tracked: tracked[i],
            });
        }
        Ok(MouthTrack {
            boxes,
            crops,
            layouts,
            reference_frame: r,
            scale,
            eye_distance: geo.eye_distance,
            face_width: geo.face_width,
        })
    }

    /// Registers the template into every frame; `None` for frames judged unreliable.
    fn head_motion(
        &self,
        template: &Template,
        n: usize,
        r: usize,
        gray: impl Fn(usize) -> Gray,
    ) -> Vec<Option<(f32, f32)>> {
        let cfg = &self.config;
        let radius = cfg.search_radius as i32;
        let mut regs = vec![None; n];
        let register = |i: usize, init: (f32, f32)| {
            let img = gray(i);
            let mut best = template.register(&img, init);
            if !best.converged || best.residual > cfg.max_residual {
                let start = template.coarse_search(&img, init, radius);
                let again = template.register(&img, start);
                if again.converged && (!best.converged || again.residual < best.residual) {
                    best = again;
                }
            }
            best
        };
        // Outward from the reference, each frame starting from its neighbour's result.
        for order in [(r..n).collect::<Vec<_>>(), (0..r).rev().collect()] {
            let mut init = (0.0, 0.0);
            for i in order {
                let reg = register(i, init);
                if reg.converged && reg.residual <= cfg.max_residual {
                    init = (reg.dx, reg.dy);
                }
                regs[i] = Some(reg);
            }
        }
        let residual = |i: usize| regs[i].filter(|g| g.converged).map(|g| g.residual);
        let mut out: Vec<Option<(f32, f32)>> = (0..n)
            .map(|i| {
                let g = regs[i]?;
                let res = residual(i)?;
                if res > cfg.max_residual {
                    return None;
                }
                // A residual spike against the neighbours: a locally damaged frame.
                let mut near: Vec<f32> = (i.saturating_sub(3)..(i + 4).min(n))
                    .filter(|&j| j != i)
                    .filter_map(residual)
                    .collect();
                if near.len() >= 2 {
                    let m = median(&mut near);
                    if res > 2.5 && res > cfg.residual_factor * m {
                        return None;
                    }
                }
                Some((g.dx, g.dy))
            })
            .collect();
        // Temporal outliers: far from the median of the neighbours.
        let snapshot = out.clone();
        for i in 0..n {
            let Some((x, y)) = snapshot[i] else { continue };
            let (mut xs, mut ys) = (Vec::new(), Vec::new());
            for p in snapshot[i.saturating_sub(3)..(i + 4).min(n)]
                .iter()
                .flatten()
            {
                xs.push(p.0);
                ys.push(p.1);
            }
            if xs.len() >= 3 {
                let (mx, my) = (median(&mut xs), median(&mut ys));
                if (x - mx).hypot(y - my) > cfg.max_deviation {
                    out[i] = None;
                }
            }
        }
        // The reference itself is the origin by definition.
        out[r] = Some(out[r].unwrap_or((0.0, 0.0)));
        out
    }
}

/// Clip-level face geometry from the per-frame detections.
struct ClipGeometry {
    reference: usize,
    /// Median face width (skin span at eye height), source pixels.
    face_width: f32,
    /// Median measured inter-ocular distance (informative; the eye holes' centroids
    /// are too noisy to set the scale with).
    eye_distance: f32,
    /// Length unit for face proportions: `EYE_UNIT * face_width` (≈ eye distance).
    unit: f32,
    eye_mid: (f32, f32),
    eyes: [(f32, f32); 2],
    span: (f32, f32),
    top: f32,
}

/// Inter-ocular distance as a fraction of the face width at eye height (GRID s1).
const EYE_UNIT: f32 = 0.46;

/// Where to look for the lips given the expected mouth position and unit `u`.
fn mouth_window(mouth: (f32, f32), u: f32) -> Rect {
    Rect {
        x0: mouth.0 - 0.8 * u,
        x1: mouth.0 + 0.8 * u,
        y0: mouth.1 - 0.35 * u,
        y1: mouth.1 + 0.6 * u,
    }
}

/// Whether a lip measurement has a mouth's proportions for unit `u`.
fn plausible_lips(m: &LipMeasure, u: f32) -> bool {
    let (w, h) = (m.rect.width(), m.rect.height());
    w > 0.45 * u && w < 1.4 * u && h > 0.12 * u && h < 0.9 * u
}

fn clip_geometry(frames: &[RgbImage], dets: &[(usize, FaceDetection)]) -> Option<ClipGeometry> {
    type Cand<'a> = (usize, &'a FaceDetection, [(f32, f32); 2]);
    let mid = |e: &[(f32, f32); 2]| (0.5 * (e[0].0 + e[1].0), 0.5 * (e[0].1 + e[1].1));
    let span_w = |d: &FaceDetection| d.span.1 - d.span.0;
    let all_eyes: Vec<Cand> = dets
        .iter()
        .filter_map(|(i, d)| d.eyes.map(|e| (*i, d, e)))
        .collect();
    // Candidates for the reference must also show a mouth of plausible shape where the
    // eyes predict it: this rejects frames whose lower face is damaged.
    let verified: Vec<Cand> = all_eyes
        .iter()
        .filter(|(i, d, e)| {
            let u = EYE_UNIT * span_w(d);
            let (mx, my) = mid(e);
            let window = mouth_window((mx, my + MOUTH_BELOW_EYES * u), u);
            detect_lips(&frames[*i], window).is_some_and(|m| plausible_lips(&m, u))
        })
        .copied()
        .collect();
    let with_eyes = if verified.is_empty() {
        all_eyes
    } else {
        verified
    };
    if with_eyes.is_empty() {
        // No eyes anywhere: fall back to blob proportions of the first detection.
        let (i, d) = dets.first()?;
        let u = EYE_UNIT * span_w(d);
        let cx = 0.5 * (d.span.0 + d.span.1);
        let ey = d.top + 1.15 * u;
        return Some(ClipGeometry {
            reference: *i,
            face_width: span_w(d),
            eye_distance: u,
            unit: u,
            eye_mid: (cx, ey),
            eyes: [(cx - 0.5 * u, ey), (cx + 0.5 * u, ey)],
            span: d.span,
            top: d.top,
        });
    }
    let mut ds: Vec<f32> = with_eyes.iter().map(|(_, _, e)| e[1].0 - e[0].0).collect();
    let mut ws: Vec<f32> = with_eyes.iter().map(|(_, d, _)| span_w(d)).collect();
    let mut mx: Vec<f32> = with_eyes.iter().map(|(_, _, e)| mid(e).0).collect();
    let mut my: Vec<f32> = with_eyes.iter().map(|(_, _, e)| mid(e).1).collect();
    let (md, mw) = (median(&mut ds), median(&mut ws));
    let (mmx, mmy) = (median(&mut mx), median(&mut my));
    // Reference: the most typical frame (eyes and face width closest to the medians).
    let (ri, rd, re) = with_eyes
        .iter()
        .min_by(|a, b| {
            let cost = |c: &Cand| {
                let (x, y) = mid(&c.2);
                (x - mmx).hypot(y - mmy) + (span_w(c.1) - mw).abs()
            };
            cost(a).total_cmp(&cost(b))
        })
        .copied()?;
    Some(ClipGeometry {
        reference: ri,
        face_width: mw,
        eye_distance: md,
        unit: EYE_UNIT * mw,
        eye_mid: mid(&re),
        eyes: re,
        span: rd.span,
        top: rd.top,
    })
}

/// Replaces `None` by linear interpolation between the nearest known values (held
/// constant beyond the first/last known one). All `None` gives zeros.
fn fill_gaps(v: &[Option<(f32, f32)>]) -> Vec<(f32, f32)> {
    let known: Vec<usize> = (0..v.len()).filter(|&i| v[i].is_some()).collect();
    let get = |i: usize| v[i].unwrap_or((0.0, 0.0));
    (0..v.len())
        .map(|i| {
            if let Some(p) = v[i] {
                return p;
            }
            let next = known.partition_point(|&k| k < i);
            match (next.checked_sub(1).map(|k| known[k]), known.get(next)) {
                (Some(a), Some(&b)) => {
                    let t = (i - a) as f32 / (b - a) as f32;
                    let (pa, pb) = (get(a), get(b));
                    (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1))
                }
                (Some(a), None) => get(a),
                (None, Some(&b)) => get(b),
                (None, None) => (0.0, 0.0),
            }
        })
        .collect()
}

/// Gaussian smoothing with a window that shrinks symmetrically near the ends, so that
/// a linear trajectory is reproduced exactly.
fn smooth(v: &[(f32, f32)], sigma: f32) -> Vec<(f32, f32)> {
    if sigma <= 0.0 || v.len() < 3 {
        return v.to_vec();
    }
    let radius = (2.5 * sigma).ceil() as usize;
    let weights: Vec<f32> = (0..=radius)
        .map(|k| (-0.5 * (k as f32 / sigma).powi(2)).exp())
        .collect();
    let n = v.len();
    (0..n)
        .map(|i| {
            let r = radius.min(i).min(n - 1 - i);
            let (mut sx, mut sy, mut sw) = (0f32, 0f32, 0f32);
            for (k, &w) in weights.iter().enumerate().take(r + 1) {
                let idx: &[usize] = if k == 0 {
                    &[i][..]
                } else {
                    &[i - k, i + k][..]
                };
                for &j in idx {
                    sx += w * v[j].0;
                    sy += w * v[j].1;
                    sw += w;
                }
            }
            (sx / sw, sy / sw)
        })
        .collect()
}

/// Resamples the `crop_w x crop_h` crop of `frame` at `b` bilinearly (border pixels are
/// repeated outside the frame).
#[must_use]
pub fn crop(frame: &RgbImage, b: &MouthBox, crop_w: u32, crop_h: u32) -> RgbImage {
    let mut out = RgbImage::new(crop_w, crop_h);
    if frame.width() == 0 || frame.height() == 0 {
        return out;
    }
    let (s, c) = b.angle.sin_cos();
    let (hw, hh) = ((crop_w as f32 - 1.0) * 0.5, (crop_h as f32 - 1.0) * 0.5);
    for (v, row) in out.rows_mut().enumerate() {
        let dv = v as f32 - hh;
        for (u, px) in row.enumerate() {
            let du = u as f32 - hw;
            let x = b.cx + b.scale * (c * du - s * dv);
            let y = b.cy + b.scale * (s * du + c * dv);
            *px = image::Rgb(sample_rgb(frame, x, y));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_gaps_interpolates_and_holds() {
        let v = [None, Some((1.0, 2.0)), None, None, Some((4.0, -1.0)), None];
        let f = fill_gaps(&v);
        assert_eq!(f[0], (1.0, 2.0));
        assert_eq!(f[2], (2.0, 1.0));
        assert_eq!(f[3], (3.0, 0.0));
        assert_eq!(f[5], (4.0, -1.0));
        assert_eq!(fill_gaps(&[None, None]), vec![(0.0, 0.0); 2]);
    }

    #[test]
    fn smoothing_keeps_linear_motion_and_damps_jitter() {
        let lin: Vec<(f32, f32)> = (0..20)
            .map(|i| (0.3 * i as f32, 5.0 - 0.1 * i as f32))
            .collect();
        for (a, b) in smooth(&lin, 1.0).iter().zip(&lin) {
            assert!((a.0 - b.0).abs() < 1e-4 && (a.1 - b.1).abs() < 1e-4);
        }
        let jitter: Vec<(f32, f32)> = (0..20)
            .map(|i| (if i % 2 == 0 { 1.0 } else { -1.0 }, 0.0))
            .collect();
        let s = smooth(&jitter, 0.8);
        assert!(s[5..15].iter().all(|p| p.0.abs() < 0.5));
    }

    #[test]
    fn box_mapping_round_trips() {
        let b = MouthBox {
            cx: 150.3,
            cy: 210.7,
            scale: 1.15,
            angle: 0.05,
        };
        for &(u, v) in &[(0.0, 0.0), (63.0, 39.0), (31.5, 19.5), (10.0, 30.0)] {
            let (x, y) = b.crop_to_source(u, v, 64, 40);
            let (u2, v2) = b.source_to_crop(x, y, 64, 40);
            assert!((u - u2).abs() < 1e-3 && (v - v2).abs() < 1e-3);
        }
        assert_eq!(b.crop_to_source(31.5, 19.5, 64, 40), (150.3, 210.7));
    }

    #[test]
    fn crop_samples_bilinearly_at_subpixel_positions() {
        // A horizontal ramp: value = 2 x. A crop centred at x = 10.25 with scale 1 has
        // its centre column pair straddling 10.25.
        let img = RgbImage::from_fn(40, 20, |x, _| image::Rgb([(2 * x) as u8, 0, 0]));
        let b = MouthBox {
            cx: 10.25,
            cy: 10.0,
            scale: 1.0,
            angle: 0.0,
        };
        let c = crop(&img, &b, 4, 3);
        // Crop column u maps to x = 10.25 + (u - 1.5): 8.75, 9.75, 10.75, 11.75.
        let want = [17.5f32, 19.5, 21.5, 23.5];
        for (u, w) in want.iter().enumerate() {
            let got = f32::from(c.get_pixel(u as u32, 1).0[0]);
            assert!((got - w).abs() <= 0.5, "u={u}: {got} vs {w}");
        }
    }
}
