//! The 4-layer face compositor (paper §IV-D2): base face, eye blink, jaw, mouth, each
//! sewn in with Poisson cloning.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use image::{Rgb32FImage, RgbImage};
use mouthsync_video::MouthBox;
use rayon::prelude::*;

use crate::assets::{
    clone_patch, ellipse_mask, eye_mask, eye_placement, grid_origin, jaw_placement, skin_region,
    FaceAssets, Geometry, Surround,
};
use crate::basestream::{BaseFrames, Frame};
use crate::detail::DetailBank;
use crate::error::RenderError;
use crate::opening::mouth_opening;
use crate::output::FrameSink;
use crate::poisson::{to_f32, Guidance, PoissonCloner};
use crate::texture::{Step, TexturePath, TextureRules};
use crate::warp::{blend, patch_to_source_grid, to_byte};
use crate::yuv::{yuv_to_rgb, I420};

/// Tunables of a [`Compositor`].
#[derive(Clone, Debug, PartialEq)]
pub struct CompositorConfig {
    /// Seed of the blink schedule (deterministic: same seed, same blinks).
    pub seed: u64,
    /// Insert blinks (default true).
    pub blinks: bool,
    /// Paste jaw patches (default true; off leaves the base face's own chin).
    pub jaws: bool,
    /// Shortest and longest interval between blinks, seconds (default 2-4 s, as in the
    /// paper).
    pub blink_interval: (f64, f64),
    /// Guidance field of the Poisson cloning.
    pub guidance: Guidance,
    /// Weight of the waveform energy relative to the mouth opening when choosing the
    /// jaw (default 0.25: the opening decides, the energy breaks ties).
    pub jaw_energy_weight: f32,
    /// Scale of energy differences, dB (default 10).
    pub energy_scale_db: f32,
    /// Weight of the seam when choosing the jaw for a mouth (default 4; 0: the opening and the
    /// energy alone; past 4 the seam chooses jaws that close the re-cropped mouth more than
    /// the mouth pasted, `tests/compositor.rs`). The seam
    /// is how badly the jaw patch continues the mouth image along the part of the mouth
    /// layer's border it covers (RMS, a constant difference removed), relative to the median
    /// over the jaws. Poisson cloning spreads what differs along that border smoothly into
    /// the mouth: a closed chin under an opening mouth shades the whole mouth with the opening,
    /// as the camera never does.
    pub jaw_seam_weight: f32,
    /// Frame rate of the output (`None`: the base clip's). The head's motion and the blinks
    /// keep their real-time speed at any rate: output frame `k` shows the base clip and the
    /// blink at time `k / rate`.
    pub output_fps: Option<f64>,
}

impl Default for CompositorConfig {
    fn default() -> Self {
        Self {
            seed: 0x6d6f_7574_6873_796e,
            blinks: true,
            jaws: true,
            blink_interval: (2.0, 4.0),
            guidance: Guidance::Source,
            jaw_energy_weight: 0.25,
            energy_scale_db: 10.0,
            jaw_seam_weight: 4.0,
            output_fps: None,
        }
    }
}

/// Renders talking-face frames from synthesised mouth crops.
///
/// Built once from [`FaceAssets`] (decodes the base clip and factorises the three
/// Poisson systems); [`Compositor::frame`] is then `&self` and can run on many threads.
pub struct Compositor {
    geometry: Geometry,
    config: CompositorConfig,
    fps: f64,
    base: BaseFrames,
    placements: Vec<(MouthBox, [(f32, f32); 2])>,
    scale: f32,
    mouth: PoissonCloner,
    jaw: PoissonCloner,
    eyes: PoissonCloner,
    /// The surround layer and its region (the face's skin around the mouth), when the face
    /// has one.
    surround: Option<(Surround, PoissonCloner)>,
    /// The first frame of each snippet of the base after the first.
    snippet_starts: Vec<usize>,
    jaws: Vec<(Rgb32FImage, f32, f32)>,
    /// The seam of [`CompositorConfig::jaw_seam_weight`]: mouth-image pixels of the band just
    /// inside the mouth layer's border that a jaw patch covers, and per jaw its colours there.
    seam: Vec<(u32, u32)>,
    jaw_seams: Vec<Vec<[f32; 3]>>,
    opening_scale: f32,
    blink: Vec<Rgb32FImage>,
    /// The walk through the base face's video texture (`None`: played back and forth).
    texture: Option<Mutex<PathCache>>,
}

/// Steps of the texture's walk already taken, a window of them kept: frames are asked for
/// nearly in order (batches in parallel), and the walk is sequential.
struct PathCache {
    /// Base-clip time of `steps[0]`.
    start: usize,
    steps: Vec<Step>,
    /// The walk, at time `start + steps.len()`.
    walker: TexturePath,
    /// The walk at time 0, to start again for an earlier time.
    fresh: TexturePath,
}

/// Steps kept; memory does not grow with the length of the speech.
const PATH_WINDOW: usize = 4096;

impl PathCache {
    fn step(&mut self, t: usize) -> Step {
        if t < self.start {
            self.walker = self.fresh.clone();
            self.start = 0;
            self.steps.clear();
        }
        while self.start + self.steps.len() <= t {
            if self.steps.len() >= PATH_WINDOW {
                self.steps.drain(..PATH_WINDOW / 2);
                self.start += PATH_WINDOW / 2;
            }
            self.steps.push(self.walker.next_step());
        }
        self.steps[t - self.start]
    }
}

/// Seed of the texture's walk, apart from the blinks' stream.
const TEXTURE_SEED: u64 = 0x7465_7874_7572_6573;

impl std::fmt::Debug for Compositor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Compositor")
            .field("base_frames", &self.base.len())
            .field("jaws", &self.jaws.len())
            .field("blink_frames", &self.blink.len())
            .field("mouth", &self.mouth)
            .field("jaw", &self.jaw)
            .field("eyes", &self.eyes)
            .finish_non_exhaustive()
    }
}

/// Which layers went into a frame (for tests and diagnostics).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameInfo {
    /// Base clip frame used.
    pub base_frame: usize,
    /// Blink patch index, if a blink was in progress.
    pub blink: Option<usize>,
    /// The one or two jaws blended, with weights.
    pub jaws: [(usize, f32); 2],
}

/// splitmix64.
fn next_random(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

impl Compositor {
    /// Prepares compositing with `assets`.
    ///
    /// # Errors
    /// [`RenderError::Assets`] for invalid assets, codec errors if the base clip does
    /// not decode, [`RenderError::InvalidConfig`] for a bad blink interval.
    pub fn new(assets: &FaceAssets, config: CompositorConfig) -> Result<Self, RenderError> {
        assets.validate()?;
        let (lo, hi) = config.blink_interval;
        if !(lo.is_finite() && hi.is_finite() && lo > 0.1 && hi >= lo) {
            return Err(RenderError::InvalidConfig(format!(
                "blink interval {lo}..{hi} s"
            )));
        }
        if !(config.jaw_energy_weight.is_finite()
            && config.jaw_energy_weight >= 0.0
            && config.energy_scale_db.is_finite()
            && config.energy_scale_db > 0.0
            && config.jaw_seam_weight.is_finite()
            && config.jaw_seam_weight >= 0.0)
        {
            return Err(RenderError::InvalidConfig("jaw choice weighting".into()));
        }
        if let Some(r) = config.output_fps {
            if !(r.is_finite() && (1.0..=240.0).contains(&r)) {
                return Err(RenderError::InvalidConfig(format!(
                    "output frame rate {r} (1 to 240 frames per second)"
                )));
            }
        }
        let g = assets.geometry;
        let s = assets.base.scale;
        let base = BaseFrames::new(
            &assets.base.access_units,
            (assets.base.width as usize, assets.base.height as usize),
            || assets.decode_base_frames(),
        )?;
        let mouth = PoissonCloner::new(ellipse_mask(g.mouth_radii, s))?;
        let jaw = PoissonCloner::new(ellipse_mask(g.jaw_radii, s))?;
        let eyes = PoissonCloner::new(eye_mask(&g, assets.base.eye_half_distance, s))?;
        let jaws: Vec<(Rgb32FImage, f32, f32)> = assets
            .jaws
            .iter()
            .map(|j| (j.patch.to_f32(), j.opening, j.energy_db.clamp(-70.0, 0.0)))
            .collect();
        let (seam, jaw_cells) = seam_band(&g);
        let jaw_seams = jaws
            .iter()
            .map(|(img, _, _)| {
                jaw_cells
                    .iter()
                    .map(|&(x, y)| img.get_pixel(x, y).0)
                    .collect()
            })
            .collect();
        // Openings are compared relative to the spread of the jaw set.
        let mean = jaws.iter().map(|j| j.1).sum::<f32>() / jaws.len() as f32;
        let var = jaws.iter().map(|j| (j.1 - mean).powi(2)).sum::<f32>() / jaws.len() as f32;
        let compositor = Self {
            geometry: g,
            fps: assets.base.fps,
            placements: assets
                .base
                .frames
                .iter()
                .map(|f| (f.mouth, f.eyes))
                .collect(),
            scale: s,
            base,
            mouth,
            jaw,
            eyes,
            jaws,
            seam,
            jaw_seams,
            opening_scale: var.sqrt().max(0.3),
            blink: if assets.base.blinks_kept {
                Vec::new()
            } else {
                assets.blink.patches.iter().map(|p| p.to_f32()).collect()
            },
            texture: (!assets.base.jumps.is_empty()).then(|| {
                let walk = TexturePath::new(
                    &assets.base.segments,
                    &assets.base.jumps,
                    TextureRules::default(),
                    config.seed ^ TEXTURE_SEED,
                );
                Mutex::new(PathCache {
                    start: 0,
                    steps: Vec::new(),
                    walker: walk.clone(),
                    fresh: walk,
                })
            }),
            config,
            surround: None,
            snippet_starts: assets
                .base
                .segments
                .iter()
                .skip(1)
                .map(|&(start, _)| start as usize)
                .collect(),
        };
        compositor.with_surround(assets.surround.as_ref())
    }

    /// Base frames whose skin bounds the surround's region: spread over the base.
    const SURROUND_VIEWS: usize = 8;

    /// Adds the face's surround layer, its region the skin around the mouth in every one of
    /// a few base frames.
    fn with_surround(mut self, surround: Option<&Surround>) -> Result<Self, RenderError> {
        let Some(sur) = surround else {
            return Ok(self);
        };
        let probe = ellipse_mask(sur.radii, self.scale);
        let (w, h) = (probe.width(), probe.height());
        let n = self.placements.len();
        let mut views = Vec::with_capacity(Self::SURROUND_VIEWS);
        for i in 0..Self::SURROUND_VIEWS.min(n) {
            let f = i * n / Self::SURROUND_VIEWS.min(n);
            let (b, _) = self.placements[f];
            let (x0, y0) = grid_origin(&probe, b.cx, b.cy);
            let pic = self.base_picture(Step::Frame(f))?;
            let rgb = yuv_to_rgb(&pic.planes())
                .ok_or_else(|| RenderError::Assets("base frame of the wrong size".into()))?;
            let (fw, fh) = (i64::from(rgb.width()), i64::from(rgb.height()));
            views.push(
                (0..i64::from(h))
                    .flat_map(|y| (0..i64::from(w)).map(move |x| (x0 + x, y0 + y)))
                    .map(|(x, y)| {
                        (x >= 0 && y >= 0 && x < fw && y < fh)
                            .then(|| rgb.get_pixel(x as u32, y as u32).0)
                    })
                    .collect(),
            );
        }
        let region = skin_region(sur.radii, self.geometry.mouth_radii, self.scale, &views);
        self.surround = Some((sur.clone(), PoissonCloner::new(region)?));
        Ok(self)
    }

    /// The snippet of the base that base frame `f` belongs to.
    fn snippet_of(&self, f: usize) -> usize {
        self.snippet_starts.partition_point(|&start| start <= f)
    }

    /// The base's own mouth under output frame `k`, as the surround layer's coefficients
    /// (the change it adds starts there); `None` without a surround.
    #[must_use]
    pub fn surround_rest(&self, k: usize) -> Option<&[f32]> {
        let f = self.base_step(k).dominant();
        self.surround
            .as_ref()
            .map(|(s, _)| s.rest_of(self.snippet_of(f)))
    }

    /// The eigenlip basis the face's surround layer is driven by
    /// ([`Surround::eigenlips`]) and its coefficients per channel; `None` without one.
    #[must_use]
    pub fn surround_input(&self) -> Option<(u64, usize)> {
        self.surround
            .as_ref()
            .map(|(s, _)| (s.eigenlips, s.per_channel as usize))
    }

    /// Output frame size.
    #[must_use]
    pub fn dimensions(&self) -> (u32, u32) {
        let (w, h) = self.base.size();
        (w as u32, h as u32)
    }

    /// Frame rate of the output (the base clip's unless [`CompositorConfig::output_fps`]).
    #[must_use]
    pub fn fps(&self) -> f64 {
        self.config.output_fps.unwrap_or(self.fps)
    }

    /// Output frame `k`'s time in base-clip frames: `k` itself at the base clip's rate.
    fn base_position(&self, k: usize) -> f64 {
        match self.config.output_fps {
            Some(r) if r != self.fps => k as f64 * self.fps / r,
            _ => k as f64,
        }
    }

    /// Size the mouth images must have.
    #[must_use]
    pub fn mouth_size(&self) -> (u32, u32) {
        self.geometry.mouth_size
    }

    /// Whether the base face is a video texture (else one clip played back and forth).
    #[must_use]
    pub fn has_texture(&self) -> bool {
        self.texture.is_some()
    }

    /// Number of base frames.
    #[must_use]
    pub fn base_len(&self) -> usize {
        self.base.len()
    }

    /// The mouth box of output frame `k` (where the mouth goes, in frame pixels).
    #[must_use]
    pub fn mouth_box(&self, k: usize) -> MouthBox {
        self.placement(self.base_step(k)).0
    }

    /// The eye centres of output frame `k` (frame pixels, the image's left eye first).
    #[must_use]
    pub fn eyes(&self, k: usize) -> [(f32, f32); 2] {
        self.placement(self.base_step(k)).1
    }

    /// The mouth box and eyes of a step: a fade's placements are interpolated like its
    /// pictures.
    fn placement(&self, step: Step) -> (MouthBox, [(f32, f32); 2]) {
        match step {
            Step::Frame(f) => self.placements[f],
            Step::Blend { from, to, weight } => {
                let (a, b) = (self.placements[from], self.placements[to]);
                let l = |x: f32, y: f32| x + weight * (y - x);
                let lp = |p: (f32, f32), q: (f32, f32)| (l(p.0, q.0), l(p.1, q.1));
                (
                    MouthBox {
                        cx: l(a.0.cx, b.0.cx),
                        cy: l(a.0.cy, b.0.cy),
                        scale: l(a.0.scale, b.0.scale),
                        angle: l(a.0.angle, b.0.angle),
                    },
                    [lp(a.1[0], b.1[0]), lp(a.1[1], b.1[1])],
                )
            }
        }
    }

    /// What the base face shows at output frame `k`: with a video texture the step of its
    /// seeded walk at the frame's time; else the clip played forwards, then backwards. At
    /// another output rate, the base-clip frame time nearest.
    #[must_use]
    pub fn base_step(&self, k: usize) -> Step {
        let t = (self.base_position(k) + 0.5).floor() as usize;
        if let Some(cache) = &self.texture {
            let mut c = cache
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner);
            return c.step(t);
        }
        let n = self.base.len();
        if n <= 1 {
            return Step::Frame(0);
        }
        let period = 2 * (n - 1);
        let i = t % period;
        Step::Frame(if i < n { i } else { period - i })
    }

    /// Base frame shown at output frame `k` (the one weighing most during a fade).
    #[must_use]
    pub fn base_index(&self, k: usize) -> usize {
        self.base_step(k).dominant()
    }

    /// The base picture of a step (a fade mixes its two frames).
    fn base_picture(&self, step: Step) -> Result<Frame<'_>, RenderError> {
        Ok(match step {
            Step::Frame(f) => self.base.get(f)?,
            Step::Blend { from, to, weight } => {
                let (a, b) = (self.base.get(from)?, self.base.get(to)?);
                let mix = |p: &[u8], q: &[u8]| -> Vec<u8> {
                    p.iter()
                        .zip(q)
                        .map(|(&x, &y)| {
                            (f32::from(x) + weight * (f32::from(y) - f32::from(x))).round() as u8
                        })
                        .collect()
                };
                Frame::Owned(I420 {
                    width: a.width,
                    height: a.height,
                    y: mix(&a.y, &b.y),
                    u: mix(&a.u, &b.u),
                    v: mix(&a.v, &b.v),
                })
            }
        })
    }

    /// The unmodified base frame of output frame `k`.
    ///
    /// # Errors
    /// Codec errors decoding a video texture's frame.
    pub fn base_frame(&self, k: usize) -> Result<RgbImage, RenderError> {
        let b = self.base_picture(self.base_step(k))?;
        Ok(yuv_to_rgb(&b.planes())
            .unwrap_or_else(|| RgbImage::new(b.width as u32, b.height as u32)))
    }

    /// Blink patch index at output frame `k`, if a blink is in progress.
    ///
    /// Blinks start at `U(0.5, 1) · interval_max` s and then every
    /// `U(interval_min, interval_max)` s (uniform draws from the seeded generator).
    #[must_use]
    pub fn blink_at(&self, k: usize) -> Option<usize> {
        if !self.config.blinks || self.blink.is_empty() {
            return None;
        }
        let (lo, hi) = self.config.blink_interval;
        let mut state = self.config.seed;
        let mut t = hi * (0.5 + 0.5 * next_random(&mut state));
        // In base-clip frames, where the blink patches step.
        let pos = self.base_position(k);
        let now = pos / self.fps;
        let len = self.blink.len();
        loop {
            let start = (t * self.fps).round();
            if start > pos + 1e-9 {
                return None;
            }
            let i = (pos - start + 1e-9).floor() as usize;
            if i < len {
                return Some(i);
            }
            t += lo + (hi - lo) * next_random(&mut state);
            if t > now + hi + 1.0 {
                return None;
            }
        }
    }

    /// The one or two jaws to blend for a mouth opening and waveform energy (dB), with
    /// weights summing to 1.
    #[must_use]
    pub fn choose_jaw(&self, opening: f32, energy_db: f32) -> [(usize, f32); 2] {
        let fit = self.jaw_fit(opening, energy_db);
        self.best_two(&fit)
    }

    /// [`Self::choose_jaw`] for the mouth image `mouth` (`factor` times finer than
    /// [`Self::mouth_size`]), the seam weighed in ([`CompositorConfig::jaw_seam_weight`]).
    fn choose_jaw_for(
        &self,
        mouth: &RgbImage,
        factor: u32,
        opening: f32,
        energy_db: f32,
    ) -> [(usize, f32); 2] {
        let fit = self.jaw_fit(opening, energy_db);
        let w = self.config.jaw_seam_weight;
        if w <= 0.0 || self.seam.is_empty() {
            return self.best_two(&fit);
        }
        // A finer mouth is read at the first pixel of each block.
        let m: Vec<[f32; 3]> = self
            .seam
            .iter()
            .map(|&(x, y)| mouth.get_pixel(x * factor, y * factor).0.map(f32::from))
            .collect();
        let seams: Vec<f32> = self
            .jaw_seams
            .iter()
            .map(|j| seam_mismatch(&m, j))
            .collect();
        let mut sorted = seams.clone();
        sorted.sort_by(f32::total_cmp);
        let scale = sorted[sorted.len() / 2].max(1e-3);
        self.best_two(|i| fit(i) + w * (seams[i] / scale).powi(2))
    }

    /// The cost of jaw `i` for an opening and energy: their squared differences, each on its
    /// scale.
    fn jaw_fit(&self, opening: f32, energy_db: f32) -> impl Fn(usize) -> f32 + '_ {
        let e = if energy_db.is_finite() {
            energy_db.clamp(-70.0, 0.0)
        } else {
            -70.0
        };
        let o = if opening.is_finite() { opening } else { 0.0 };
        move |i| {
            let j = &self.jaws[i];
            let dox = (o - j.1) / self.opening_scale;
            let de = (e - j.2) / self.config.energy_scale_db;
            dox * dox + self.config.jaw_energy_weight * de * de
        }
    }

    /// The two jaws of least `cost`, weighted inversely to it (summing to 1).
    fn best_two(&self, cost: impl Fn(usize) -> f32) -> [(usize, f32); 2] {
        let (mut best, mut second) = ((0usize, f32::INFINITY), (0usize, f32::INFINITY));
        for i in 0..self.jaws.len() {
            let c = cost(i);
            if c < best.1 {
                second = best;
                best = (i, c);
            } else if c < second.1 {
                second = (i, c);
            }
        }
        if !second.1.is_finite() {
            return [(best.0, 1.0), (best.0, 0.0)];
        }
        let total = best.1 + second.1;
        if total <= 1e-9 {
            return [(best.0, 0.5), (second.0, 0.5)];
        }
        [(best.0, second.1 / total), (second.0, best.1 / total)]
    }

    /// How many times finer than [`Self::mouth_size`] a mouth image of `size` is (1, 2, …):
    /// mouths may carry more detail than the crops they were learnt from.
    fn mouth_factor(&self, size: (u32, u32)) -> Result<u32, RenderError> {
        let (w, h) = self.geometry.mouth_size;
        let f = size.0.checked_div(w).unwrap_or(0);
        if f == 0 || size != (w * f, h * f) {
            return Err(RenderError::FrameSize {
                expected: self.geometry.mouth_size,
                got: size,
            });
        }
        Ok(f)
    }

    /// Output frame `k` with `mouth` (a crop-space mouth image of [`Self::mouth_size`], or an
    /// integer multiple of it for a finer one)
    /// pasted in; `opening` ([`mouth_opening`] of the mouth) and `energy_db` (waveform
    /// energy of the frame, see [`crate::frame_energies`]) select the jaw.
    ///
    /// # Errors
    /// [`RenderError::FrameSize`] for a mouth image of the wrong size.
    pub fn frame(
        &self,
        k: usize,
        mouth: &RgbImage,
        opening: f32,
        energy_db: f32,
    ) -> Result<RgbImage, RenderError> {
        self.frame_with_info(k, mouth, opening, energy_db)
            .map(|(img, _)| img)
    }

    /// [`Self::frame`], also telling which layers were used.
    ///
    /// # Errors
    /// As [`Self::frame`].
    pub fn frame_with_info(
        &self,
        k: usize,
        mouth: &RgbImage,
        opening: f32,
        energy_db: f32,
    ) -> Result<(RgbImage, FrameInfo), RenderError> {
        self.composite(k, mouth, opening, energy_db, None)
            .map(|(c, info)| (c.to_rgb(), info))
    }

    /// [`Self::frame_with_info`] as its base frame and the one rectangle the layers change,
    /// with the fine detail of `detail` added last over the mouth: only that rectangle is
    /// made in RGB (see [`Composite`]).
    ///
    /// # Errors
    /// As [`Self::frame`]; [`RenderError::InvalidConfig`] for a detail patch the bank does not
    /// have.
    pub fn composite(
        &self,
        k: usize,
        mouth: &RgbImage,
        opening: f32,
        energy_db: f32,
        detail: Option<FineDetail<'_>>,
    ) -> Result<(Composite<'_>, FrameInfo), RenderError> {
        self.composite_around(k, mouth, None, opening, energy_db, detail)
    }

    /// [`Self::composite`], the face around the mouth moved by the surround layer for the
    /// mouth's first eigenlip coefficients `surround` (per channel as many as
    /// [`Self::surround_input`] says, channel-major); the jaw patches are then not pasted,
    /// the surround moving the chin. Without a surround in the face it is ignored.
    ///
    /// # Errors
    /// As [`Self::composite`]; [`RenderError::InvalidConfig`] for another number of
    /// coefficients.
    pub fn composite_around(
        &self,
        k: usize,
        mouth: &RgbImage,
        surround: Option<&[f32]>,
        opening: f32,
        energy_db: f32,
        detail: Option<FineDetail<'_>>,
    ) -> Result<(Composite<'_>, FrameInfo), RenderError> {
        let (layers, info, step) = self.layers(k, mouth, surround, opening, energy_db, detail)?;
        let base = self.base_picture(step)?;
        let (x0, y0, w, h) = changed_rect(
            self.regions(&layers).iter().flatten(),
            base.width,
            base.height,
        );
        let mut patch = base
            .rect_to_rgb(x0, y0, w, h)
            .unwrap_or_else(|| RgbImage::new(0, 0));
        if !patch.is_empty() {
            self.paint(&mut patch, (x0 as u32, y0 as u32), &layers)?;
        }
        Ok((
            Composite {
                base,
                x0: x0 as u32,
                y0: y0 as u32,
                patch,
            },
            info,
        ))
    }

    /// What goes over base frame `k`: layer 3 the eye blink, layer 2 the jaw (or, for the
    /// mouth's coefficients `surround` and a face with a surround, the surround instead),
    /// layer 1 the synthesised mouth (finer crops on a finer grid over the same box), then the
    /// detail.
    fn layers<'a>(
        &self,
        k: usize,
        mouth: &RgbImage,
        surround: Option<&[f32]>,
        opening: f32,
        energy_db: f32,
        detail: Option<FineDetail<'a>>,
    ) -> Result<(Layers<'a>, FrameInfo, Step), RenderError> {
        let factor = self.mouth_factor(mouth.dimensions())?;
        let step = self.base_step(k);
        let bi = step.dominant();
        let (mbox, eyes) = self.placement(step);
        let blink = self.blink_at(k);
        let jaws = self.choose_jaw_for(mouth, factor, opening, energy_db);
        let surround = match (surround, &self.surround) {
            (Some(coefficients), Some((sur, _))) => {
                Some((sur.change(coefficients, self.snippet_of(bi))?, mbox))
            }
            _ => None,
        };
        let jaw = (self.config.jaws && surround.is_none()).then(|| {
            let img = if jaws[1].1 > 0.0 && jaws[1].0 != jaws[0].0 {
                blend(&self.jaws[jaws[0].0].0, &self.jaws[jaws[1].0].0, jaws[1].1)
            } else {
                self.jaws[jaws[0].0].0.clone()
            };
            (img, jaw_placement(&mbox, &self.geometry))
        });
        let layers = Layers {
            blink: blink.map(|b| (b, eye_placement(&eyes, self.scale, mbox.angle))),
            jaw,
            mouth: (
                to_f32(mouth),
                MouthBox {
                    scale: mbox.scale / factor as f32,
                    ..mbox
                },
            ),
            surround,
            detail: detail.map(|d| (d, mbox)),
        };
        let info = FrameInfo {
            base_frame: bi,
            blink,
            jaws,
        };
        Ok((layers, info, step))
    }

    /// The frame rectangles (left, top, right, bottom; right and bottom exclusive) the layers
    /// may change.
    fn regions(&self, layers: &Layers<'_>) -> [Option<[i64; 4]>; 5] {
        let grid = |cloner: &PoissonCloner, p: &MouthBox| {
            let m = cloner.mask();
            let (x, y) = grid_origin(m, p.cx, p.cy);
            [x, y, x + i64::from(m.width()), y + i64::from(m.height())]
        };
        [
            layers.blink.map(|(_, p)| grid(&self.eyes, &p)),
            layers.jaw.as_ref().map(|(_, p)| grid(&self.jaw, p)),
            match (&layers.surround, &self.surround) {
                (Some((_, p)), Some((_, c))) => Some(grid(c, p)),
                _ => None,
            },
            Some(grid(&self.mouth, &layers.mouth.1)),
            layers.detail.map(|(d, b)| d.bank.region(&b)),
        ]
    }

    /// Pastes the layers into `canvas`, the part of the frame whose top-left corner is at
    /// frame pixel `origin`. The placements move by whole pixels, so every one of them
    /// computes exactly what it would on the whole frame.
    fn paint(
        &self,
        canvas: &mut RgbImage,
        origin: (u32, u32),
        layers: &Layers<'_>,
    ) -> Result<(), RenderError> {
        let (ox, oy) = (origin.0 as f32, origin.1 as f32);
        let shift = |p: &MouthBox| MouthBox {
            cx: p.cx - ox,
            cy: p.cy - oy,
            ..*p
        };
        let guidance = self.config.guidance;
        if let Some((b, p)) = layers.blink {
            paste_layer(canvas, &self.eyes, &self.blink[b], &shift(&p), guidance);
        }
        if let Some((img, p)) = &layers.jaw {
            paste_layer(canvas, &self.jaw, img, &shift(p), guidance);
        }
        if let (Some((change, p)), Some((_, cloner))) = (&layers.surround, &self.surround) {
            add_change(canvas, cloner, change, &shift(p), guidance);
        }
        let (img, p) = &layers.mouth;
        paste_layer(canvas, &self.mouth, img, &shift(p), guidance);
        if let Some((d, b)) = layers.detail {
            d.bank.add(canvas, d.patch, &shift(&b), d.weight)?;
        }
        Ok(())
    }

    /// Renders a whole sequence into `sink`: one frame per mouth image, the openings
    /// measured with [`mouth_opening`] and lightly smoothed over time (1-2-1), the
    /// energies taken from `energies_db` (missing values count as silence). Frames are
    /// composited in parallel in small batches and pushed in order, so memory stays
    /// bounded.
    ///
    /// # Errors
    /// The first compositing or sink error.
    pub fn render(
        &self,
        mouths: &[RgbImage],
        energies_db: &[f32],
        sink: &mut dyn FrameSink,
    ) -> Result<RenderTimings, RenderError> {
        // The opening scales with the crop size; the jaws were measured on unit crops.
        let raw: Vec<f32> = mouths
            .par_iter()
            .map(|m| {
                let f = self.mouth_factor(m.dimensions()).unwrap_or(1);
                mouth_opening(m) / f as f32
            })
            .collect();
        let n = raw.len();
        let openings: Vec<f32> = (0..n)
            .map(|i| {
                let a = raw[i.saturating_sub(1)];
                let c = raw[i];
                let b = raw[(i + 1).min(n - 1)];
                0.25 * a + 0.5 * c + 0.25 * b
            })
            .collect();
        let mut timings = RenderTimings::default();
        let batch = 4 * rayon::current_num_threads().max(1);
        for start in (0..n).step_by(batch) {
            let t0 = Instant::now();
            let end = (start + batch).min(n);
            let frames: Vec<Result<(Composite<'_>, FrameInfo), RenderError>> = (start..end)
                .into_par_iter()
                .map(|k| {
                    let e = energies_db.get(k).copied().unwrap_or(-100.0);
                    self.composite(k, &mouths[k], openings[k], e, None)
                })
                .collect();
            timings.composite += t0.elapsed();
            let t1 = Instant::now();
            for f in frames {
                sink.push_composite(&f?.0)?;
            }
            timings.encode += t1.elapsed();
            timings.frames += (end - start) as u64;
        }
        Ok(timings)
    }
}

/// Where the time of [`Compositor::render`] went.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderTimings {
    /// Frames rendered.
    pub frames: u64,
    /// Wall time compositing (parallel).
    pub composite: Duration,
    /// Wall time pushing into the sink (encoding).
    pub encode: Duration,
}

/// The fine detail to add over a frame's mouth: patch `patch` of `bank` at `weight`.
#[derive(Clone, Copy, Debug)]
pub struct FineDetail<'a> {
    /// The candidates' detail patches.
    pub bank: &'a DetailBank,
    /// Which patch.
    pub patch: usize,
    /// Its weight (1: as the real mouth had it).
    pub weight: f32,
}

/// The layers of one frame, each image with its placement in frame pixels.
struct Layers<'a> {
    blink: Option<(usize, MouthBox)>,
    jaw: Option<(Rgb32FImage, MouthBox)>,
    mouth: (Rgb32FImage, MouthBox),
    /// The surround's change of the face (crop space) and its placement.
    surround: Option<(Rgb32FImage, MouthBox)>,
    /// The detail, placed by the frame's mouth box.
    detail: Option<(FineDetail<'a>, MouthBox)>,
}

/// A composited frame: its base frame, as decoded, with one rectangle (on the chroma grid)
/// replaced by the layers pasted over it. Only that rectangle is made in RGB; a sink makes
/// the whole frame in the form it needs ([`Composite::to_rgb`], [`Composite::write_i420`]).
#[derive(Clone, Debug)]
pub struct Composite<'a> {
    base: Frame<'a>,
    x0: u32,
    y0: u32,
    patch: RgbImage,
}

impl Composite<'_> {
    /// Frame size.
    #[must_use]
    pub fn dimensions(&self) -> (u32, u32) {
        (self.base.width as u32, self.base.height as u32)
    }

    /// The whole frame in RGB.
    #[must_use]
    pub fn to_rgb(&self) -> RgbImage {
        let (w, h) = self.dimensions();
        let mut out = yuv_to_rgb(&self.base.planes()).unwrap_or_else(|| RgbImage::new(w, h));
        image::imageops::replace(
            &mut out,
            &self.patch,
            i64::from(self.x0),
            i64::from(self.y0),
        );
        out
    }

    /// The whole frame in I420, into `out`: the base frame's samples outside the rectangle,
    /// the rectangle's RGB converted as [`I420::fill_from_rgb`] does.
    pub fn write_i420(&self, out: &mut I420) {
        out.clone_from(&self.base);
        out.put_rgb(self.x0 as usize, self.y0 as usize, &self.patch);
    }
}

/// The smallest rectangle on the chroma grid (even corners) holding every region (left,
/// top, right, bottom, right and bottom exclusive) clipped to a `width × height` frame
/// (even): `(x0, y0, w, h)`, empty if nothing is inside.
fn changed_rect<'a>(
    regions: impl Iterator<Item = &'a [i64; 4]>,
    width: usize,
    height: usize,
) -> (usize, usize, usize, usize) {
    let (fw, fh) = (width as i64, height as i64);
    let mut r = [i64::MAX, i64::MAX, i64::MIN, i64::MIN];
    for q in regions {
        let c = [q[0].max(0), q[1].max(0), q[2].min(fw), q[3].min(fh)];
        if c[0] < c[2] && c[1] < c[3] {
            r = [
                r[0].min(c[0]),
                r[1].min(c[1]),
                r[2].max(c[2]),
                r[3].max(c[3]),
            ];
        }
    }
    if r[0] >= r[2] {
        return (0, 0, 0, 0);
    }
    let even_down = |v: i64| (v & !1) as usize;
    let even_up = |v: i64, lim: i64| ((v + 1) & !1).min(lim & !1) as usize;
    let (x0, y0) = (even_down(r[0]), even_down(r[1]));
    let (x1, y1) = (even_up(r[2], fw), even_up(r[3], fh));
    (x0, y0, x1 - x0, y1 - y0)
}

/// Pixel coordinates (column, row).
type Cells = Vec<(u32, u32)>;

/// The seam's band: the pixels of a mouth image in the band `0.8 ≤ r ≤ 1` just inside the
/// mouth layer's elliptical border that the jaw patch also covers, and the same points in jaw
/// patch pixels (both placed on one box at one scale, so a mouth pixel is a jaw pixel).
fn seam_band(g: &Geometry) -> (Cells, Cells) {
    let (mw, mh) = g.mouth_size;
    let (jw, jh) = g.jaw_size;
    let (rx, ry) = g.mouth_radii;
    let (cx, cy) = ((mw as f32 - 1.0) * 0.5, (mh as f32 - 1.0) * 0.5);
    let (mut mouth, mut jaw) = (Vec::new(), Vec::new());
    for y in 0..mh {
        for x in 0..mw {
            let r = ((x as f32 - cx) / rx).hypot((y as f32 - cy) / ry);
            if !(0.8..=1.0).contains(&r) {
                continue;
            }
            let jx = (x as f32 - cx + (jw as f32 - 1.0) * 0.5).round();
            let jy = (y as f32 - cy - g.jaw_offset + (jh as f32 - 1.0) * 0.5).round();
            if jx >= 0.0 && jy >= 0.0 && jx < jw as f32 && jy < jh as f32 {
                mouth.push((x, y));
                jaw.push((jx as u32, jy as u32));
            }
        }
    }
    (mouth, jaw)
}

/// RMS over the seam's pixels and channels of `mouth − jaw`, each channel's mean difference
/// removed (Poisson cloning absorbs a constant difference exactly).
fn seam_mismatch(mouth: &[[f32; 3]], jaw: &[[f32; 3]]) -> f32 {
    let n = mouth.len().min(jaw.len());
    if n == 0 {
        return 0.0;
    }
    let mut total = 0f32;
    for c in 0..3 {
        let d: Vec<f32> = mouth.iter().zip(jaw).map(|(m, j)| m[c] - j[c]).collect();
        let mean = d.iter().sum::<f32>() / n as f32;
        total += d.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / n as f32;
    }
    (total / 3.0).sqrt()
}

/// Adds `change` (crop space, placed by `placement`) to what `out` shows over `cloner`'s
/// region, Poisson-cloned so that it fades to nothing at the region's border: the base's
/// own skin, grain and light stay, moved as the mouth moves them. Where the grid would leave
/// the frame nothing is changed.
fn add_change(
    out: &mut RgbImage,
    cloner: &PoissonCloner,
    change: &Rgb32FImage,
    placement: &MouthBox,
    guidance: Guidance,
) {
    let mask = cloner.mask();
    let (x0, y0) = grid_origin(mask, placement.cx, placement.cy);
    let (w, h) = (mask.width(), mask.height());
    if x0 < 0
        || y0 < 0
        || x0 + i64::from(w) > i64::from(out.width())
        || y0 + i64::from(h) > i64::from(out.height())
    {
        return;
    }
    let mut src = patch_to_source_grid(change, placement, x0, y0, w, h);
    for (y, row) in src.as_mut().chunks_exact_mut(3 * w as usize).enumerate() {
        for (x, px) in row.chunks_exact_mut(3).enumerate() {
            let b = out.get_pixel(x0 as u32 + x as u32, y0 as u32 + y as u32).0;
            for (v, &base) in px.iter_mut().zip(&b) {
                *v += f32::from(base);
            }
        }
    }
    // In bounds and of the mask's size, so the cloning cannot fail.
    let _ = cloner.clone_into(out, x0, y0, &src, guidance);
}

/// Pastes one layer with Poisson cloning; if the region does not fit in the frame (a
/// head at the very edge), falls back to a direct copy of the part inside.
fn paste_layer(
    out: &mut RgbImage,
    cloner: &PoissonCloner,
    patch: &Rgb32FImage,
    placement: &MouthBox,
    guidance: Guidance,
) {
    if clone_patch(out, cloner, patch, placement, guidance).is_ok() {
        return;
    }
    let mask = cloner.mask();
    let (x0, y0) = crate::assets::grid_origin(mask, placement.cx, placement.cy);
    let src = patch_to_source_grid(patch, placement, x0, y0, mask.width(), mask.height());
    let (w, h) = (i64::from(out.width()), i64::from(out.height()));
    for y in 0..i64::from(mask.height()) {
        for x in 0..i64::from(mask.width()) {
            let (fx, fy) = (x0 + x, y0 + y);
            if mask.contains(x, y) && fx >= 0 && fy >= 0 && fx < w && fy < h {
                let p = src.get_pixel(x as u32, y as u32).0;
                out.put_pixel(fx as u32, fy as u32, image::Rgb(p.map(to_byte)));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bundled face's compositor (its base clip and layers), inserting blinks even where
    /// the base keeps its own, so every layer is exercised.
    fn bundled() -> Compositor {
        let bytes = include_bytes!("../../../assets/default/face.bin");
        let mut assets = FaceAssets::from_bytes(bytes).unwrap();
        assets.base.blinks_kept = false;
        Compositor::new(&assets, CompositorConfig::default()).unwrap()
    }

    /// The bundled face's surround layer and its region.
    fn surround_of(c: &Compositor) -> &(Surround, PoissonCloner) {
        c.surround
            .as_ref()
            .expect("the bundled face has a surround")
    }

    /// The surround layer: the base's own mouth changes nothing around the mouth layer; a
    /// mouth of other coefficients changes the face around the mouth within the layer's
    /// region and nothing outside it; the region never covers the background beside the jaw.
    #[test]
    fn the_surround_moves_the_face_around_the_mouth_and_leaves_the_background() {
        let c = bundled();
        let sur = &surround_of(&c).0;
        let k = 5;
        let (mw, mh) = c.mouth_size();
        let mouth = RgbImage::from_pixel(mw, mh, image::Rgb([170, 90, 90]));
        let rest = c.surround_rest(k).unwrap().to_vec();
        let mut open = rest.clone();
        // the first red, green and blue coefficients: the mouth's overall shading and opening
        for ch in 0..3 {
            open[ch * sur.per_channel as usize] += 3.0;
        }
        let at = |coeffs: &[f32]| {
            c.composite_around(k, &mouth, Some(coeffs), 0.5, -20.0, None)
                .unwrap()
                .0
                .to_rgb()
        };
        let (base, still, moved) = (c.base_frame(k).unwrap(), at(&rest), at(&open));
        let (mut around, mut changed, mut outside_changed, mut still_off) = (0, 0, 0, 0u32);
        for ((fx, fy), in_region) in around_the_mouth(&c, k) {
            let p = |img: &RgbImage| img.get_pixel(fx, fy).0;
            if in_region {
                around += 1;
                still_off = still_off.max(max_difference(p(&still), p(&base)));
                changed += usize::from(max_difference(p(&moved), p(&base)) >= 3);
                let q = p(&base);
                // the backdrop is blue-green, well bluer than red; skin in the jaw's
                // shadow is green-grey
                assert!(
                    q[0] >= 60 && i32::from(q[2]) < i32::from(q[0]) + 40,
                    "background {q:?} in the surround at ({fx}, {fy})"
                );
            } else {
                outside_changed += usize::from(p(&moved) != p(&base));
            }
        }
        assert!(around > 1200, "{around} pixels around the mouth");
        assert!(
            still_off <= 1,
            "the base's own mouth changed the face by {still_off}"
        );
        assert!(changed * 2 > around, "{changed} of {around} moved");
        assert_eq!(outside_changed, 0);
        // another number of coefficients is refused
        assert!(c
            .composite_around(k, &mouth, Some(&rest[1..]), 0.5, -20.0, None)
            .is_err());
    }

    /// The frame pixels of the surround's grid at output frame `k` outside the mouth layer
    /// (its ellipse grown by 3 pixels), each with whether it is in the surround's region.
    fn around_the_mouth(c: &Compositor, k: usize) -> Vec<((u32, u32), bool)> {
        let cloner = &surround_of(c).1;
        let b = c.mouth_box(k);
        let region = cloner.mask();
        let (x0, y0) = grid_origin(region, b.cx, b.cy);
        let mouth_r = c.geometry.mouth_radii;
        let mut out = Vec::new();
        for y in 0..region.height() {
            for x in 0..region.width() {
                let (fx, fy) = ((x0 + i64::from(x)) as u32, (y0 + i64::from(y)) as u32);
                let (dx, dy) = (
                    (fx as f32 - b.cx) / (mouth_r.0 * b.scale + 3.0),
                    (fy as f32 - b.cy) / (mouth_r.1 * b.scale + 3.0),
                );
                if dx * dx + dy * dy > 1.0 {
                    out.push(((fx, fy), region.contains(i64::from(x), i64::from(y))));
                }
            }
        }
        out
    }

    /// The largest difference of two pixels over the channels.
    fn max_difference(a: [u8; 3], b: [u8; 3]) -> u32 {
        (0..3)
            .map(|i| u32::from(a[i].abs_diff(b[i])))
            .max()
            .unwrap_or(0)
    }

    /// Over a texture each snippet's own mouth changes nothing around the mouth layer: the
    /// change starts from the mouth of the snippet the frame shows (another snippet's moves
    /// the face).
    #[test]
    fn every_snippet_changes_from_its_own_mouth() {
        let c = bundled();
        let sur = &surround_of(&c).0;
        let segments = FaceAssets::from_bytes(include_bytes!("../../../assets/default/face.bin"))
            .unwrap()
            .base
            .segments;
        assert_eq!(sur.rests(), segments.len());
        let (mw, mh) = c.mouth_size();
        let mouth = RgbImage::from_pixel(mw, mh, image::Rgb([170, 90, 90]));
        let mut seen = std::collections::BTreeSet::new();
        let mut others_moved = 0;
        for k in (0..25 * 120).step_by(13) {
            let Step::Frame(f) = c.base_step(k) else {
                continue;
            };
            let snippet = segments
                .iter()
                .position(|&(a, b)| (a as usize..b as usize).contains(&f))
                .unwrap();
            if !seen.insert(snippet) {
                continue;
            }
            let base = c.base_frame(k).unwrap();
            let shown = |coeffs: &[f32]| {
                c.composite_around(k, &mouth, Some(coeffs), 0.5, -20.0, None)
                    .unwrap()
                    .0
                    .to_rgb()
            };
            let (own, other) = (
                shown(sur.rest_of(snippet)),
                shown(sur.rest_of((snippet + 1) % sur.rests())),
            );
            let pixels = around_the_mouth(&c, k);
            let off = |img: &RgbImage| {
                pixels
                    .iter()
                    .filter(|(_, r)| *r)
                    .map(|&((x, y), _)| {
                        max_difference(img.get_pixel(x, y).0, base.get_pixel(x, y).0)
                    })
                    .max()
                    .unwrap_or(0)
            };
            assert!(
                off(&own) <= 1,
                "snippet {snippet}: its own mouth moved the face by {}",
                off(&own)
            );
            others_moved += usize::from(off(&other) >= 2);
        }
        assert!(seen.len() >= 3, "{} snippets shown", seen.len());
        assert!(
            others_moved * 2 >= seen.len(),
            "{others_moved} of {}",
            seen.len()
        );
    }

    /// A mouth whose border band continues one jaw patch (up to a constant, which Poisson
    /// cloning absorbs) gets that jaw, for most jaws, at an opening and energy in the middle of
    /// the jaw set's;
    /// with the seam's weight 0 the opening and energy decide alone, the same jaw for any mouth.
    #[test]
    fn the_jaw_chosen_continues_the_mouth_along_the_seam() {
        let seamed = bundled();
        let plain = {
            let bytes = include_bytes!("../../../assets/default/face.bin");
            let assets = FaceAssets::from_bytes(bytes).unwrap();
            Compositor::new(
                &assets,
                CompositorConfig {
                    jaw_seam_weight: 0.0,
                    ..CompositorConfig::default()
                },
            )
            .unwrap()
        };
        let (mouth_cells, jaw_cells) = seam_band(&seamed.geometry);
        assert!(mouth_cells.len() > 30, "{}", mouth_cells.len());
        let (mw, mh) = seamed.mouth_size();
        let n = seamed.jaws.len();
        assert!(n >= 3);
        let middle = |f: fn(&(Rgb32FImage, f32, f32)) -> f32| {
            let mut v: Vec<f32> = seamed.jaws.iter().map(f).collect();
            v.sort_by(f32::total_cmp);
            v[v.len() / 2]
        };
        let (opening, energy) = (middle(|j| j.1), middle(|j| j.2));
        let alone = plain.choose_jaw(opening, energy);
        let mut matched = 0;
        for target in 0..n {
            let jaw = &seamed.jaws[target].0;
            let mut mouth = RgbImage::from_pixel(mw, mh, image::Rgb([120, 60, 60]));
            for (&(x, y), &(jx, jy)) in mouth_cells.iter().zip(&jaw_cells) {
                let p = jaw
                    .get_pixel(jx, jy)
                    .0
                    .map(|v| (v + 7.0).clamp(0.0, 255.0) as u8);
                mouth.put_pixel(x, y, image::Rgb(p));
            }
            let by_seam = seamed.choose_jaw_for(&mouth, 1, opening, energy);
            matched += usize::from(by_seam[0].0 == target);
            assert_eq!(plain.choose_jaw_for(&mouth, 1, opening, energy), alone);
        }
        // Jaws far from the middle opening may lose to its neighbours; most must not (without
        // the seam at most one of them could be chosen, the same one for every mouth).
        assert!(
            matched * 2 >= n,
            "{matched} of {n} jaws chosen by their seam"
        );
    }

    /// Painting only the changed rectangle gives what painting the whole frame gives, pixel
    /// for pixel, for frames with and without a blink and with fine detail; the rectangle is
    /// clipped to the frame and on the chroma grid.
    #[test]
    fn the_changed_rectangle_is_the_whole_frame_painted() {
        let comp = bundled();
        let (mw, mh) = comp.mouth_size();
        let mouth = RgbImage::from_fn(mw, mh, |x, y| {
            image::Rgb([
                (40 + 3 * x) as u8,
                (90 + 2 * y) as u8,
                ((x * y) % 200) as u8,
            ])
        });
        let bank = DetailBank {
            width: 24,
            height: 16,
            sigma: 1.5,
            patches: (0..24 * 16 * 2).map(|i| (i % 19) as i8 - 9).collect(),
        };
        let blinking = (0..400).find(|&k| comp.blink_at(k).is_some()).unwrap();
        for (k, opening, detail) in [
            (0, 0.4, None),
            (blinking, 0.9, None),
            (
                7,
                0.2,
                Some(FineDetail {
                    bank: &bank,
                    patch: 1,
                    weight: 0.7,
                }),
            ),
        ] {
            let (c, info) = comp.composite(k, &mouth, opening, -20.0, detail).unwrap();
            let (layers, same, _) = comp
                .layers(k, &mouth, None, opening, -20.0, detail)
                .unwrap();
            assert_eq!(info, same);
            let mut whole = comp.base_frame(k).unwrap();
            comp.paint(&mut whole, (0, 0), &layers).unwrap();
            assert_eq!(c.to_rgb(), whole, "frame {k}");
            assert!(c.patch.width() < whole.width() && c.patch.height() < whole.height());
            assert!(c.x0 % 2 == 0 && c.y0 % 2 == 0);
        }
        assert!(comp.blink_at(blinking).is_some());
        let r = changed_rect([[-5, 3, 9, 8], [350, 280, 400, 300]].iter(), 360, 288);
        assert_eq!(r, (0, 2, 360, 286));
        assert_eq!(
            changed_rect([[-9, -9, -1, -1]].iter(), 360, 288),
            (0, 0, 0, 0)
        );
    }
}
