//! Finding the assets in the training videos: every clip is analysed (tracked, its eye
//! brightness and mouth opening measured per frame), then the base clip, the blink and the
//! jaw set are chosen among them.

use std::path::PathBuf;

use image::RgbImage;
use mouthsync_video::{crop, decode_mp4, FaceLayout, MouthBox, MouthTrack, MouthTracker};
use rayon::prelude::*;

use super::geometry::{clone_patch, ellipse_mask, eye_placement, jaw_placement};
use super::{BaseClip, BaseFrame, Blink, FaceAssets, Geometry, Jaw, Patch, ASSETS_VERSION};
use crate::error::RenderError;
use crate::h264::{H264Encoder, H264Settings};
use crate::opening::{frame_energies, mouth_opening};
use crate::poisson::{to_f32, Guidance, PoissonCloner};
use crate::texture::{choose_jumps, feature_distance, TextureRules, BLEND_FRAMES};

/// One recording of the face: its video and the speech that goes with it (which may be the
/// video file itself, when it has a soundtrack).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceClip {
    /// A name for messages and the assets' provenance (the corpus id).
    pub id: String,
    /// The MP4 video.
    pub video: PathBuf,
    /// The audio (any format the decoder reads).
    pub audio: PathBuf,
}

/// Frames between the IDR pictures of a video texture's stored stream (at most): a jump of the
/// walk decodes from the one before its target, at most this many frames.
pub const TEXTURE_IDR_PERIOD: u32 = 25;

/// Tunables of [`build_assets`].
#[derive(Clone, Debug, PartialEq)]
pub struct BuildOptions {
    /// How many of the given clips to analyse (spread evenly over the list; default 120).
    pub max_clips: usize,
    /// Number of jaw patches (default 24; the paper used 28).
    pub jaws: usize,
    /// Layer geometry.
    pub geometry: Geometry,
    /// Quality of the stored base clip.
    pub base_h264: H264Settings,
    /// Whole clips in the base face's video texture (default 8: 24 s of the speaker).
    pub snippets: usize,
    /// Rules of its transitions.
    pub texture: TextureRules,
}

impl Default for BuildOptions {
    fn default() -> Self {
        Self {
            max_clips: 120,
            jaws: 24,
            geometry: Geometry::default(),
            base_h264: H264Settings {
                bitrate: 2_500_000,
                qp_min: 10,
                qp_max: 20,
                intra_period: 0,
                // The stored base keeps its grain, for clips that keep it
                // (`animate --camera-grain`).
                background_detection: false,
            },
            snippets: 8,
            texture: TextureRules::default(),
        }
    }
}

/// Finds the base clip, the blink and the jaw set automatically among `clips` (at most
/// [`BuildOptions::max_clips`] of them, evenly spaced). Clips that fail to read or track are
/// skipped.
///
/// # Errors
/// [`RenderError::BuildAssets`] if no clip is usable as base or no jaw frames are
/// found; codec errors while encoding the base clip.
pub fn build_assets(clips: &[FaceClip], opts: &BuildOptions) -> Result<FaceAssets, RenderError> {
    if clips.is_empty() || opts.max_clips == 0 {
        return Err(RenderError::BuildAssets("no clips given".into()));
    }
    let step = clips.len().div_ceil(opts.max_clips).max(1);
    let chosen: Vec<&FaceClip> = clips.iter().step_by(step).take(opts.max_clips).collect();
    let g = opts.geometry;
    let analysed: Vec<Result<(&FaceClip, ClipInfo), RenderError>> = chosen
        .par_iter()
        .map(|clip| analyse_clip(clip, &g).map(|info| (*clip, info)))
        .collect();
    let mut first_error = None;
    let mut infos = Vec::new();
    for a in analysed {
        match a {
            Ok(i) => infos.push(i),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    if infos.is_empty() {
        return Err(RenderError::BuildAssets(format!(
            "none of the {} clips could be read and tracked{}",
            chosen.len(),
            first_error.map_or(String::new(), |e| format!(" (first: {e})"))
        )));
    }
    let (sources, clips): (Vec<&FaceClip>, Vec<ClipInfo>) = infos.into_iter().unzip();
    // Clips with an unusual colour balance are not used for the base or the blink.
    let colour = |c: &ClipInfo| {
        let mut m = [0f64; 3];
        let mut n = 0f64;
        for img in &c.jaw_patches {
            for p in img.pixels() {
                for (acc, &v) in m.iter_mut().zip(&p.0) {
                    *acc += f64::from(v);
                }
                n += 1.0;
            }
        }
        m.map(|v| (v / n.max(1.0)) as f32)
    };
    let colours: Vec<[f32; 3]> = clips.iter().map(colour).collect();
    let med: Vec<f32> = (0..3)
        .map(|k| median(&colours.iter().map(|m| m[k]).collect::<Vec<_>>()))
        .collect();
    let typical: Vec<&ClipInfo> = clips
        .iter()
        .zip(&colours)
        .filter(|(_, m)| (0..3).all(|k| (m[k] - med[k]).abs() <= 10.0))
        .map(|(c, _)| c)
        .collect();
    // The usual-looking clips first; any typical one if none of them is usable.
    let base_clip = best_base(&usual_looking(&typical))
        .or_else(|| best_base(&typical))
        .ok_or_else(|| RenderError::BuildAssets("no clip is usable as base face".into()))?;
    let base = make_texture(&sources, &clips, base_clip, &typical, opts)?;
    let blink = choose_blink(&typical);
    // The jaws must blend into the chins of every snippet of the texture.
    let chins: Vec<RgbImage> = clips
        .iter()
        .filter(|c| base.segment_ids.contains(&c.id))
        .flat_map(|c| c.jaw_patches.iter().cloned())
        .collect();
    let jaws = choose_jaws(&typical, &mean_patch(&chins), &g, opts.jaws);
    if jaws.is_empty() {
        return Err(RenderError::BuildAssets(
            "no steady frames for jaw patches".into(),
        ));
    }
    let assets = FaceAssets {
        version: ASSETS_VERSION,
        geometry: g,
        base,
        blink,
        jaws,
        surround: None,
    };
    assets.validate()?;
    Ok(assets)
}

/// Eye-region brightness above which (relative to the clip's median) the eyes count as
/// closing, grey levels.
const EYES_CLOSING: f32 = 2.0;
/// Below this the eyes count as fully open.
const EYES_OPEN: f32 = 0.8;

/// What one training clip offers.
struct ClipInfo {
    id: String,
    fps: f64,
    size: (u32, u32),
    scale: f32,
    eye_half: f32,
    boxes: Vec<MouthBox>,
    layouts: Vec<FaceLayout>,
    opening: Vec<f32>,
    energy: Vec<f32>,
    /// Eye-region brightness minus the clip's median.
    eye_z: Vec<f32>,
    jaw_patches: Vec<RgbImage>,
    eye_patches: Vec<RgbImage>,
    /// How far the light on the mouth drifts over the clip: per channel the linear trend of
    /// the mouth crop's mean level from the first frame to the last, 8-bit levels, the
    /// largest of the three.
    light_drift: f32,
}

/// The largest over R, G, B of the least-squares linear trend of the crops' mean level over
/// the clip (slope × length), 8-bit levels: the camera's white balance or the light moving,
/// which a base played for any length of speech would repeat.
fn light_drift(crops: &[RgbImage]) -> f32 {
    let n = crops.len();
    if n < 2 {
        return 0.0;
    }
    let levels: Vec<[f64; 3]> = crops
        .iter()
        .map(|c| {
            let mut sum = [0f64; 3];
            for p in c.pixels() {
                for (s, &v) in sum.iter_mut().zip(&p.0) {
                    *s += f64::from(v);
                }
            }
            sum.map(|v| v / f64::from((c.width() * c.height()).max(1)))
        })
        .collect();
    let tm = (n as f64 - 1.0) / 2.0;
    let sxx: f64 = (0..n).map(|t| (t as f64 - tm).powi(2)).sum();
    (0..3)
        .map(|c| {
            let mean = levels.iter().map(|l| l[c]).sum::<f64>() / n as f64;
            let sxy: f64 = levels
                .iter()
                .enumerate()
                .map(|(t, l)| (t as f64 - tm) * (l[c] - mean))
                .sum();
            (sxy / sxx * n as f64).abs() as f32
        })
        .fold(0.0, f32::max)
}

fn read_clip(clip: &FaceClip) -> Result<(mouthsync_video::Video, MouthTrack), RenderError> {
    let video = decode_mp4(&clip.video)?;
    let track = MouthTracker::default().track(&video.frames)?;
    Ok((video, track))
}

fn analyse_clip(clip: &FaceClip, g: &Geometry) -> Result<ClipInfo, RenderError> {
    let (video, track) = read_clip(clip)?;
    let n = video.frames.len();
    let audio = mouthsync_audio::decode_file(&clip.audio)?;
    let energy = frame_energies(&audio.samples, audio.sample_rate, video.fps, n);
    let s = track.scale;
    let eye_half = median(
        &track
            .layouts
            .iter()
            .map(|l| 0.5 * (l.eyes[1].0 - l.eyes[0].0) / s)
            .collect::<Vec<_>>(),
    );
    let eye_mask = eye_weight_mask(g, eye_half);
    let mut jaw_patches = Vec::with_capacity(n);
    let mut eye_patches = Vec::with_capacity(n);
    let mut eye_lum = Vec::with_capacity(n);
    for (k, frame) in video.frames.iter().enumerate() {
        let b = &track.boxes[k];
        jaw_patches.push(crop(
            frame,
            &jaw_placement(b, g),
            g.jaw_size.0,
            g.jaw_size.1,
        ));
        let e = crop(
            frame,
            &eye_placement(&track.layouts[k].eyes, s, b.angle),
            g.eye_size.0,
            g.eye_size.1,
        );
        eye_lum.push(mean_lum_in(&e, &eye_mask));
        eye_patches.push(e);
    }
    let med = median(&eye_lum);
    Ok(ClipInfo {
        id: clip.id.clone(),
        fps: video.fps,
        size: (video.width, video.height),
        scale: s,
        eye_half,
        opening: track.crops.iter().map(mouth_opening).collect(),
        light_drift: light_drift(&track.crops),
        boxes: track.boxes,
        layouts: track.layouts,
        energy,
        eye_z: eye_lum.iter().map(|v| v - med).collect(),
        jaw_patches,
        eye_patches,
    })
}

/// Semi-axes (crop pixels) of the region around each eye whose brightness tells open
/// from closed: the lids and the iris, not the surrounding skin.
const EYE_MEASURE_RADII: (f32, f32) = (11.0, 6.0);

/// The measuring region of the two eyes in an eye-patch-sized crop-space grid.
fn eye_weight_mask(g: &Geometry, eye_half: f32) -> Vec<bool> {
    let (w, h) = g.eye_size;
    let (cx, cy) = ((w as f32 - 1.0) * 0.5, (h as f32 - 1.0) * 0.5);
    let (rx, ry) = EYE_MEASURE_RADII;
    let mut m = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let dx = ((x as f32 - cx).abs() - eye_half) / rx;
            let dy = (y as f32 - cy) / ry;
            m.push(dx * dx + dy * dy <= 1.0);
        }
    }
    m
}

fn mean_lum_in(img: &RgbImage, mask: &[bool]) -> f32 {
    let (mut s, mut n) = (0f64, 0f64);
    for (px, &m) in img.pixels().zip(mask) {
        if m {
            s += f64::from(px.0[0]) + f64::from(px.0[1]) + f64::from(px.0[2]);
            n += 3.0;
        }
    }
    if n > 0.0 {
        (s / n) as f32
    } else {
        0.0
    }
}

fn median(v: &[f32]) -> f32 {
    if v.is_empty() {
        return 0.0;
    }
    let mut s = v.to_vec();
    s.sort_by(f32::total_cmp);
    s[s.len() / 2]
}

/// A blink found in a clip: frames `onset..=offset`, with its quality score.
#[derive(Clone, Copy, Debug)]
struct BlinkEvent {
    onset: usize,
    offset: usize,
    score: f32,
}

/// Blinks in an eye-brightness signal: a peak ≥ 8 grey levels that rises from a steady
/// open-eye baseline within 4 frames and falls back within 8.
fn find_blinks(z: &[f32]) -> Vec<BlinkEvent> {
    let n = z.len();
    let mut out = Vec::new();
    for p in 1..n.saturating_sub(1) {
        if z[p] < 8.0 || z[p] < z[p - 1] || z[p] < z[p + 1] {
            continue;
        }
        let Some(onset) = (p.saturating_sub(4)..p).rev().find(|&t| z[t] <= 1.5) else {
            continue;
        };
        let Some(offset) = (p + 1..(p + 9).min(n)).find(|&t| z[t] <= 2.0) else {
            continue;
        };
        if onset < 3 || offset + 2 >= n {
            continue;
        }
        let before = z[onset - 3..onset].iter().fold(0f32, |m, v| m.max(v.abs()));
        let after = z[offset..offset + 2]
            .iter()
            .fold(0f32, |m, v| m.max(v.abs()));
        if before > 2.0 {
            continue;
        }
        let score = z[p] - 2.0 * before - after - 0.5 * (offset - p) as f32;
        out.push(BlinkEvent {
            onset,
            offset,
            score,
        });
    }
    out
}

/// The share of clips (one in this many) whose chin and mouth look most like the speaker's
/// usual that the base face is chosen among.
const USUAL_LOOK_SHARE: usize = 4;

/// The clips whose mean chin-and-mouth region (the jaw patches' per-pixel mean) is nearest,
/// in RMS grey levels, the per-pixel median of all the clips' means: the nearest
/// [`USUAL_LOOK_SHARE`]th, at least one, nearest first. The rendered mouth is cloned into the
/// base face's surroundings and takes on their light and colour, so a base filmed in an
/// unusual session (the light, the camera's white balance, where the speaker sat) makes every
/// rendered mouth look like that session rather than like the speaker as usually filmed.
fn usual_looking<'a>(clips: &[&'a ClipInfo]) -> Vec<&'a ClipInfo> {
    let looks: Vec<Vec<f32>> = clips.iter().map(|c| mean_patch(&c.jaw_patches)).collect();
    let len = looks.iter().map(Vec::len).max().unwrap_or(0);
    let usual: Vec<f32> = (0..len)
        .map(|i| {
            median(
                &looks
                    .iter()
                    .filter_map(|l| l.get(i).copied())
                    .collect::<Vec<_>>(),
            )
        })
        .collect();
    let apart = |l: &[f32]| {
        if l.len() != len || len == 0 {
            return f32::INFINITY;
        }
        let ss: f32 = l.iter().zip(&usual).map(|(a, b)| (a - b) * (a - b)).sum();
        (ss / len as f32).sqrt()
    };
    let mut order: Vec<(f32, &ClipInfo)> = looks
        .iter()
        .zip(clips)
        .map(|(l, &c)| (apart(l), c))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.id.cmp(&b.1.id)));
    let keep = clips.len().div_ceil(USUAL_LOOK_SHARE).max(1);
    order.into_iter().take(keep).map(|(_, c)| c).collect()
}

/// The clip of `among` of least [`base_cost`], if any is usable.
fn best_base<'a>(among: &[&'a ClipInfo]) -> Option<&'a ClipInfo> {
    among
        .iter()
        .copied()
        .filter_map(|c| base_cost(c).map(|cost| (c, cost)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(c, _)| c)
}

/// Cost per 8-bit level of [`ClipInfo::light_drift`]: a base whose light drifts by a few
/// levels (the recordings' median is a quarter of one) shades every render with that drift,
/// forwards and back, as no recording is.
const LIGHT_DRIFT_WEIGHT: f32 = 1.0;

/// How well a clip suits as base face (lower is better); `None` if unusable.
fn base_cost(c: &ClipInfo) -> Option<f32> {
    let n = c.layouts.len();
    if n < 25 || c.layouts.iter().any(|l| !l.tracked) {
        return None;
    }
    let off: Vec<(f32, f32)> = c.layouts.iter().map(|l| l.head_offset).collect();
    let dist = |a: (f32, f32), b: (f32, f32)| (a.0 - b.0).hypot(a.1 - b.1);
    let mean = (
        off.iter().map(|o| o.0).sum::<f32>() / n as f32,
        off.iter().map(|o| o.1).sum::<f32>() / n as f32,
    );
    let amplitude = off.iter().map(|&o| dist(o, mean)).fold(0f32, f32::max);
    let jerk = (1..n - 1)
        .map(|t| {
            let d = (
                off[t + 1].0 - 2.0 * off[t].0 + off[t - 1].0,
                off[t + 1].1 - 2.0 * off[t].1 + off[t - 1].1,
            );
            d.0.hypot(d.1)
        })
        .sum::<f32>()
        / (n - 2) as f32;
    let end_speed = dist(off[1], off[0]) + dist(off[n - 1], off[n - 2]);
    let amp_penalty = if amplitude < 0.5 {
        0.5 - amplitude
    } else if amplitude > 4.0 {
        amplitude - 4.0
    } else {
        0.0
    };
    let repairs = c.eye_z.iter().filter(|&&z| z > EYES_CLOSING).count() as f32;
    let opening = c.opening.iter().sum::<f32>() / n as f32;
    // A clip needs open-eye frames to repair the others from.
    if c.eye_z.iter().filter(|&&z| z <= EYES_OPEN).count() < n / 4 {
        return None;
    }
    Some(
        0.05 * repairs
            + 0.5 * opening
            + 4.0 * jerk
            + 3.0 * end_speed
            + 2.0 * amp_penalty
            + LIGHT_DRIFT_WEIGHT * c.light_drift,
    )
}

/// How much smaller than the frame the distance images are.
const DISTANCE_DOWNSCALE: usize = 4;

/// The base face's video texture: the best base clip and up to `snippets − 1` more spread
/// over the other usable clips, their frames re-read, the distances between all frames
/// outside the mouth and chin measured, the jumps chosen, all H.264-encoded as one stream.
fn make_texture(
    sources: &[&FaceClip],
    clips: &[ClipInfo],
    first: &ClipInfo,
    typical: &[&ClipInfo],
    opts: &BuildOptions,
) -> Result<BaseClip, RenderError> {
    let usable: Vec<&ClipInfo> = typical
        .iter()
        .copied()
        .filter(|c| {
            c.id != first.id
                && c.size == first.size
                && (c.fps - first.fps).abs() < 1e-6
                && c.layouts.len() >= 2 * (opts.texture.min_run + BLEND_FRAMES)
                && c.layouts.iter().all(|l| l.tracked)
        })
        .collect();
    // The speaker sat a little differently in each recording (the head up to 20 px apart
    // between clips, ~1 px within one): only clips where the head is where the first clip
    // has it can be joined, so the nearest in mean placement are taken.
    let where_ = |c: &ClipInfo| {
        let n = c.boxes.len().max(1) as f32;
        let m = c
            .boxes
            .iter()
            .fold((0f32, 0f32), |a, b| (a.0 + b.cx, a.1 + b.cy));
        let e = c.layouts.iter().fold((0f32, 0f32), |a, l| {
            (
                a.0 + 0.5 * (l.eyes[0].0 + l.eyes[1].0),
                a.1 + 0.5 * (l.eyes[0].1 + l.eyes[1].1),
            )
        });
        [m.0 / n, m.1 / n, e.0 / n, e.1 / n]
    };
    let home = where_(first);
    let apart = |c: &ClipInfo| {
        let w = where_(c);
        (w[0] - home[0]).hypot(w[1] - home[1]) + (w[2] - home[2]).hypot(w[3] - home[3])
    };
    let mut usable = usable;
    usable.sort_by(|a, b| apart(a).total_cmp(&apart(b)).then(a.id.cmp(&b.id)));
    let source_of = |c: &ClipInfo| {
        clips
            .iter()
            .position(|x| x.id == c.id)
            .map(|i| sources[i])
            .ok_or_else(|| RenderError::BuildAssets(format!("clip {}'s files went missing", c.id)))
    };
    // A pool of the nearest, then among them the snippets that join best: each added one
    // the closest (mean of its two best links, frame to frame) to those already chosen.
    let pool: Vec<&ClipInfo> = std::iter::once(first)
        .chain(
            usable
                .iter()
                .copied()
                .take(POOL_PER_SNIPPET * opts.snippets.saturating_sub(1)),
        )
        .collect();
    let covered = covered_blocks(
        pool.iter().flat_map(|c| c.boxes.iter()),
        first.size,
        &opts.geometry,
    );
    let sampled: Vec<Vec<Vec<f32>>> = pool
        .par_iter()
        .map(|c| {
            let (video, _) = read_clip(source_of(c)?)?;
            Ok(video
                .frames
                .iter()
                .step_by(POOL_FRAME_STEP)
                .map(|f| block_luma(f, &covered))
                .collect())
        })
        .collect::<Result<_, RenderError>>()?;
    let m = pool.len();
    let link: Vec<f32> = (0..m * m)
        .into_par_iter()
        .map(|ab| {
            let (a, b) = (ab / m, ab % m);
            if a == b {
                return 0.0;
            }
            sampled[a]
                .iter()
                .flat_map(|x| sampled[b].iter().map(move |y| feature_distance(x, y)))
                .fold(f32::INFINITY, f32::min)
        })
        .collect();
    // Start from the most central clip (least sum of its three best links): one that many
    // others join.
    let central = (0..m)
        .min_by(|&a, &b| {
            let s = |c: usize| {
                let mut l: Vec<f32> = (0..m)
                    .filter(|&o| o != c)
                    .map(|o| link[c * m + o].min(link[o * m + c]))
                    .collect();
                l.sort_by(f32::total_cmp);
                l.iter().take(3).sum::<f32>()
            };
            s(a).total_cmp(&s(b)).then(a.cmp(&b))
        })
        .unwrap_or(0);
    let mut picked = vec![central];
    while picked.len() < opts.snippets.min(m) {
        let score = |c: usize| {
            let mut l: Vec<f32> = picked
                .iter()
                .map(|&p| link[c * m + p].min(link[p * m + c]))
                .collect();
            l.sort_by(f32::total_cmp);
            l.iter().take(2).sum::<f32>() / l.len().min(2) as f32
        };
        let Some(next) = (0..m)
            .filter(|c| !picked.contains(c))
            .min_by(|&a, &b| score(a).total_cmp(&score(b)).then(a.cmp(&b)))
        else {
            break;
        };
        picked.push(next);
    }
    let chosen: Vec<&ClipInfo> = picked.iter().map(|&i| pool[i]).collect();
    let mut frames: Vec<RgbImage> = Vec::new();
    let mut placements = Vec::new();
    let mut segments = Vec::new();
    let mut ids = Vec::new();
    for c in &chosen {
        let (video, _) = read_clip(source_of(c)?)?;
        if video.frames.len() != c.boxes.len() {
            return Err(RenderError::BuildAssets(format!(
                "clip {} decodes to {} frames, {} tracked",
                c.id,
                video.frames.len(),
                c.boxes.len()
            )));
        }
        let start = frames.len() as u32;
        let mut clip_frames = video.frames;
        at_rest(&mut clip_frames, c, &opts.geometry)?;
        frames.extend(clip_frames);
        segments.push((start, frames.len() as u32));
        ids.push(c.id.clone());
        placements.extend(c.boxes.iter().zip(&c.layouts).map(|(b, l)| BaseFrame {
            mouth: *b,
            eyes: l.eyes,
        }));
    }
    let features: Vec<Vec<f32>> = frames.par_iter().map(|f| block_luma(f, &covered)).collect();
    let n = frames.len();
    // Frames whose head is further apart than this are never joined, however alike they look.
    let centre = |p: &BaseFrame| {
        (
            0.5 * (p.eyes[0].0 + p.eyes[1].0),
            0.5 * (p.eyes[0].1 + p.eyes[1].1),
        )
    };
    let shift = |a: &BaseFrame, b: &BaseFrame| {
        let (ea, eb) = (centre(a), centre(b));
        (a.mouth.cx - b.mouth.cx)
            .hypot(a.mouth.cy - b.mouth.cy)
            .max((ea.0 - eb.0).hypot(ea.1 - eb.1))
    };
    let dist: Vec<f32> = (0..n)
        .into_par_iter()
        .flat_map_iter(|i| {
            let (f, p) = (&features, &placements);
            (0..n).map(move |j| {
                if shift(&p[i], &p[j]) > MAX_JUMP_SHIFT {
                    f32::INFINITY
                } else {
                    feature_distance(&f[i], &f[j])
                }
            })
        })
        .collect();
    // Snippets the walk could not go round through are left out (it would never reach them,
    // or never leave them), and the jumps chosen again without them.
    let mut keep: Vec<usize> = (0..segments.len()).collect();
    let (segments, jumps, frame_map) = loop {
        let mut segs = Vec::new();
        let mut map = Vec::new();
        for &k in &keep {
            let (s, e) = segments[k];
            let start = map.len() as u32;
            map.extend(s as usize..e as usize);
            segs.push((start, map.len() as u32));
        }
        let m = map.len();
        let sub: Vec<f32> = (0..m * m)
            .map(|ij| dist[map[ij / m] * n + map[ij % m]])
            .collect();
        let jumps = choose_jumps(&sub, m, &segs, &opts.texture);
        // The snippets the walk can go round: the largest set each reachable from every other.
        let seg_of = |f: u32| segs.iter().position(|&(s, e)| f >= s && f < e);
        let reach = |a: usize| {
            let mut seen = vec![false; segs.len()];
            let mut todo = vec![a];
            seen[a] = true;
            while let Some(x) = todo.pop() {
                let (s, e) = segs[x];
                for j in jumps.iter().filter(|j| j.from >= s && j.from < e) {
                    if let Some(y) = seg_of(j.to) {
                        if !seen[y] {
                            seen[y] = true;
                            todo.push(y);
                        }
                    }
                }
            }
            seen
        };
        let reaches: Vec<Vec<bool>> = (0..segs.len()).map(reach).collect();
        let round = |a: usize| {
            (0..segs.len())
                .filter(|&b| reaches[a][b] && reaches[b][a])
                .count()
        };
        let hub = (0..segs.len())
            .max_by_key(|&a| (round(a), usize::MAX - a))
            .unwrap_or(0);
        let joined: Vec<bool> = (0..segs.len())
            .map(|a| reaches[hub][a] && reaches[a][hub] && !jumps.is_empty())
            .collect();
        if keep.len() <= 1 || joined.iter().all(|&j| j) {
            break (segs, jumps, map);
        }
        keep = keep
            .iter()
            .zip(&joined)
            .filter(|(_, &j)| j)
            .map(|(&k, _)| k)
            .collect();
        if keep.is_empty() {
            keep = vec![0];
        }
    };
    let frames: Vec<RgbImage> = {
        let mut all: Vec<Option<RgbImage>> = frames.into_iter().map(Some).collect();
        frame_map.iter().filter_map(|&f| all[f].take()).collect()
    };
    let placements: Vec<BaseFrame> = frame_map.iter().map(|&f| placements[f]).collect();
    let ids: Vec<String> = keep.iter().map(|&k| ids[k].clone()).collect();
    let n = frames.len();
    let (w, h) = first.size;
    // A texture is decoded as its walk reaches each frame, from the IDR picture before it.
    let settings = if n > crate::basestream::DECODE_WHOLE_UP_TO
        && !(1..=TEXTURE_IDR_PERIOD).contains(&opts.base_h264.intra_period)
    {
        H264Settings {
            intra_period: TEXTURE_IDR_PERIOD,
            ..opts.base_h264
        }
    } else {
        opts.base_h264
    };
    let mut enc = H264Encoder::new(w, h, first.fps, &settings)?;
    let mut units = Vec::with_capacity(n);
    // The walk lands on these frames: an IDR picture there spares the decoder a restart
    // from the one before (up to a period of frames decoded for each jump).
    let landings: std::collections::BTreeSet<usize> = jumps.iter().map(|j| j.to as usize).collect();
    for (k, f) in frames.iter().enumerate() {
        if landings.contains(&k) {
            enc.force_idr();
        }
        let e = enc.encode(f)?;
        if e.data.is_empty() {
            return Err(RenderError::VideoCodec(
                "base frame skipped by the encoder".into(),
            ));
        }
        units.push(e.data);
    }
    Ok(BaseClip {
        id: ids[0].clone(),
        width: w,
        height: h,
        fps: first.fps,
        scale: first.scale,
        eye_half_distance: first.eye_half,
        access_units: units,
        frames: placements,
        repaired: Vec::new(),
        segments,
        segment_ids: ids,
        jumps,
        blinks_kept: true,
    })
}

/// The region of a base frame held at rest, crop pixels: an ellipse of these semi-axes,
/// centred [`REST_OFFSET`] below the mouth box's centre, holding the mouth layer's region and
/// the jaw layer's with a margin (their borders must lie on still skin, not on the lips or
/// the moving chin), its top under the nostrils.
const REST_RADII: (f32, f32) = (38.0, 30.0);
/// How far below the mouth box's centre the rest region's centre is, crop pixels.
const REST_OFFSET: f32 = 9.0;

/// The frame of `c` whose mouth is most at rest: the least open among its quietest quarter
/// (GRID clips begin and end in silence with the lips closed).
fn rest_frame(c: &ClipInfo) -> usize {
    let n = c.opening.len();
    let mut quiet: Vec<usize> = (0..n).collect();
    quiet.sort_by(|&a, &b| {
        let e = |i: usize| c.energy.get(i).copied().unwrap_or(f32::INFINITY);
        e(a).total_cmp(&e(b)).then(a.cmp(&b))
    });
    quiet.truncate(n.div_ceil(4).max(1));
    quiet
        .into_iter()
        .min_by(|&a, &b| c.opening[a].total_cmp(&c.opening[b]).then(a.cmp(&b)))
        .unwrap_or(0)
}

/// Holds the mouth and chin of every frame of clip `c` at rest: the region of [`REST_RADII`],
/// taken from the clip's [`rest_frame`] and Poisson-cloned over each
/// frame at that frame's own placement. The base's surroundings of the mouth are what the
/// rendered mouth and jaw are cloned into; left as recorded they move with the base clip's
/// own speech, which has nothing to do with the speech being rendered (the same motion in
/// every render, and an open mouth around a closed one at rest). The head, the cheeks'
/// outline and the light still move as recorded: the region's border is each frame's own.
fn at_rest(frames: &mut [RgbImage], c: &ClipInfo, g: &Geometry) -> Result<(), RenderError> {
    if frames.is_empty() {
        return Ok(());
    }
    let rest = rest_frame(c);
    let (rx, ry) = REST_RADII;
    let size = ((2.0 * rx).ceil() as u32 + 4, (2.0 * ry).ceil() as u32 + 4);
    let (mw, mh) = g.mouth_size;
    let place = |b: &MouthBox| {
        let (cx, cy) = b.crop_to_source(
            (mw as f32 - 1.0) * 0.5,
            (mh as f32 - 1.0) * 0.5 + REST_OFFSET,
            mw,
            mh,
        );
        MouthBox { cx, cy, ..*b }
    };
    let patch = to_f32(&crop(&frames[rest], &place(&c.boxes[rest]), size.0, size.1));
    let cloner = PoissonCloner::new(ellipse_mask(REST_RADII, c.scale))?;
    frames
        .par_iter_mut()
        .zip(&c.boxes)
        .enumerate()
        .filter(|(k, _)| *k != rest)
        .try_for_each(|(_, (f, b))| clone_patch(f, &cloner, &patch, &place(b), Guidance::Source))
}

/// Largest move of the mouth box or the eyes' midpoint across a jump, pixels: about twice the
/// largest step between consecutive recorded frames (0.4–1.1 px in the s1 clips measured).
const MAX_JUMP_SHIFT: f32 = 2.0;

/// Candidate clips looked at per snippet wanted.
const POOL_PER_SNIPPET: usize = 4;
/// Every how many frames the candidates are compared when choosing the snippets.
const POOL_FRAME_STEP: usize = 3;

/// Which blocks of a frame the distances leave out.
struct Covered {
    blocks: (usize, usize),
    covered: Vec<bool>,
}

/// The blocks of [`DISTANCE_DOWNSCALE`]² pixels any of these mouth boxes' mouth or chin layer
/// may cover (the synthesised mouth and the jaw go there, so how they looked in the snippet
/// does not matter), on a frame of `size`.
fn covered_blocks<'a>(
    boxes: impl Iterator<Item = &'a MouthBox>,
    size: (u32, u32),
    g: &Geometry,
) -> Covered {
    let k = DISTANCE_DOWNSCALE;
    let (bw, bh) = (size.0 as usize / k, size.1 as usize / k);
    let mut covered = vec![false; bw * bh];
    for m in boxes {
        let half_w = 0.5 * g.mouth_size.0.max(g.jaw_size.0) as f32 * m.scale;
        let top = m.cy - 0.5 * g.mouth_size.1 as f32 * m.scale;
        let bottom = m.cy + (g.jaw_offset + 0.5 * g.jaw_size.1 as f32) * m.scale;
        let x0 = ((m.cx - half_w) / k as f32).floor().max(0.0) as usize;
        let x1 = (((m.cx + half_w) / k as f32).ceil().max(0.0) as usize).min(bw);
        let y0 = (top / k as f32).floor().max(0.0) as usize;
        let y1 = ((bottom / k as f32).ceil().max(0.0) as usize).min(bh);
        for y in y0..y1 {
            for x in x0..x1 {
                covered[y * bw + x] = true;
            }
        }
    }
    Covered {
        blocks: (bw, bh),
        covered,
    }
}

/// A frame's luma averaged over blocks of [`DISTANCE_DOWNSCALE`]², the covered ones left out.
fn block_luma(f: &RgbImage, c: &Covered) -> Vec<f32> {
    let k = DISTANCE_DOWNSCALE;
    let (bw, bh) = c.blocks;
    let mut out = Vec::with_capacity(bw * bh);
    if (f.width() as usize) < bw * k || (f.height() as usize) < bh * k {
        return out;
    }
    for by in 0..bh {
        for bx in 0..bw {
            if c.covered[by * bw + bx] {
                continue;
            }
            let mut s = 0f32;
            for y in by * k..(by + 1) * k {
                for x in bx * k..(bx + 1) * k {
                    let p = f.get_pixel(x as u32, y as u32).0;
                    s +=
                        0.299 * f32::from(p[0]) + 0.587 * f32::from(p[1]) + 0.114 * f32::from(p[2]);
                }
            }
            out.push(s / (k * k) as f32);
        }
    }
    out
}

fn choose_blink(clips: &[&ClipInfo]) -> Blink {
    let best = clips
        .iter()
        .copied()
        .flat_map(|c| {
            find_blinks(&c.eye_z)
                .into_iter()
                .filter(|e| (e.onset..=e.offset).all(|t| c.layouts[t].tracked))
                .map(move |e| (c, e))
        })
        .max_by(|a, b| a.1.score.total_cmp(&b.1.score));
    match best {
        Some((c, e)) => Blink {
            id: c.id.clone(),
            first_frame: e.onset,
            patches: (e.onset..=e.offset)
                .map(|t| Patch::from_image(&c.eye_patches[t]))
                .collect(),
        },
        None => Blink {
            id: String::new(),
            first_frame: 0,
            patches: Vec::new(),
        },
    }
}

/// Per-pixel mean of the base's own jaw patches: what a jaw must blend into.
fn mean_patch(patches: &[RgbImage]) -> Vec<f32> {
    let Some(first) = patches.first() else {
        return Vec::new();
    };
    let mut acc = vec![0f32; first.as_raw().len()];
    for p in patches {
        for (a, &v) in acc.iter_mut().zip(p.as_raw()) {
            *a += f32::from(v);
        }
    }
    let n = patches.len() as f32;
    acc.iter_mut().for_each(|a| *a /= n);
    acc
}

/// Indices (into the interleaved RGB buffer, red channel) of the pixels in the band
/// `0.8 ≤ r ≤ 1` just inside the jaw region's ellipse, in patch coordinates.
fn jaw_ring(g: &Geometry) -> Vec<usize> {
    let (w, h) = g.jaw_size;
    let (cx, cy) = ((w as f32 - 1.0) * 0.5, (h as f32 - 1.0) * 0.5);
    let (rx, ry) = g.jaw_radii;
    let mut out = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let r = ((x as f32 - cx) / rx).hypot((y as f32 - cy) / ry);
            if (0.8..=1.0).contains(&r) {
                out.push(3 * (y * w + x) as usize);
            }
        }
    }
    out
}

/// How badly a jaw patch blends into the base: the RMS, along the border band of the
/// region, of its difference to the base's mean chin after removing the mean
/// difference. (Poisson cloning absorbs a constant offset exactly; what varies along
/// the border spreads into the region as a smooth smear.)
fn boundary_mismatch(patch: &RgbImage, reference: &[f32], ring: &[usize]) -> f32 {
    if ring.is_empty() || reference.len() != patch.as_raw().len() {
        return 0.0;
    }
    let raw = patch.as_raw();
    let mut total = 0f32;
    for c in 0..3 {
        let d: Vec<f32> = ring
            .iter()
            .map(|&i| f32::from(raw[i + c]) - reference[i + c])
            .collect();
        let m = d.iter().sum::<f32>() / d.len() as f32;
        total += d.iter().map(|v| (v - m) * (v - m)).sum::<f32>() / d.len() as f32;
    }
    (total / 3.0).sqrt()
}

fn choose_jaws(clips: &[&ClipInfo], reference: &[f32], g: &Geometry, count: usize) -> Vec<Jaw> {
    let ring = jaw_ring(g);
    // Candidates: tracked frames of a steady head (no motion blur, no interpolation).
    struct Cand {
        clip: usize,
        frame: usize,
        opening: f32,
        motion: f32,
        mismatch: f32,
    }
    let mut cands: Vec<Cand> = Vec::new();
    for (ci, c) in clips.iter().enumerate() {
        let n = c.layouts.len();
        for t in 1..n.saturating_sub(1) {
            let l = &c.layouts;
            if !(l[t - 1].tracked && l[t].tracked && l[t + 1].tracked) || l[t].lips.is_none() {
                continue;
            }
            let d = |a: (f32, f32), b: (f32, f32)| (a.0 - b.0).hypot(a.1 - b.1);
            let motion = d(l[t].head_offset, l[t - 1].head_offset)
                .max(d(l[t].head_offset, l[t + 1].head_offset));
            if motion < 0.8 {
                cands.push(Cand {
                    clip: ci,
                    frame: t,
                    opening: c.opening[t],
                    motion,
                    mismatch: boundary_mismatch(&c.jaw_patches[t], reference, &ring),
                });
            }
        }
    }
    if cands.is_empty() || count == 0 {
        return Vec::new();
    }
    let mut openings: Vec<f32> = cands.iter().map(|c| c.opening).collect();
    openings.sort_by(f32::total_cmp);
    let q = |f: f32| openings[((openings.len() - 1) as f32 * f) as usize];
    let (lo, hi) = (q(0.02), q(0.995));
    let step = ((hi - lo) / count.max(2) as f32).max(0.05);
    let mut used = vec![false; cands.len()];
    let mut jaws = Vec::with_capacity(count);
    for i in 0..count {
        let target = if count == 1 {
            0.5 * (lo + hi)
        } else {
            lo + (hi - lo) * i as f32 / (count - 1) as f32
        };
        // Near the target opening (within about one step), the best-blending frame.
        let cost = |c: &Cand| {
            let off = (c.opening - target).abs() / step;
            off * off + c.mismatch / 2.0 + 0.2 * c.motion
        };
        let best = (0..cands.len())
            .filter(|&k| !used[k])
            .min_by(|&a, &b| cost(&cands[a]).total_cmp(&cost(&cands[b])));
        let Some(k) = best else { break };
        used[k] = true;
        let c = &cands[k];
        let clip = clips[c.clip];
        jaws.push(Jaw {
            patch: Patch::from_image(&clip.jaw_patches[c.frame]),
            opening: c.opening,
            energy_db: clip.energy[c.frame].max(-100.0),
            id: clip.id.clone(),
            frame: c.frame,
        });
    }
    jaws.sort_by(|a, b| a.opening.total_cmp(&b.opening));
    jaws
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blink_detector_finds_a_clean_peak_only() {
        let mut z = vec![0.0f32; 40];
        // A clean blink at 10..=15.
        z[11] = 6.0;
        z[12] = 14.0;
        z[13] = 9.0;
        z[14] = 4.0;
        // A noisy rise without baseline before it (eyes already narrowed).
        for v in &mut z[24..30] {
            *v = 5.0;
        }
        z[30] = 12.0;
        z[31] = 1.0;
        let found = find_blinks(&z);
        assert_eq!(found.len(), 1, "{found:?}");
        assert_eq!((found[0].onset, found[0].offset), (10, 15));
    }

    /// A clip of `n` frames with mouth boxes `boxes`, openings and energies as given, and jaw
    /// patches of one grey level.
    fn clip(id: &str, boxes: Vec<MouthBox>, opening: Vec<f32>, energy: Vec<f32>) -> ClipInfo {
        let g = Geometry::default();
        let n = boxes.len();
        ClipInfo {
            id: id.into(),
            fps: 25.0,
            size: (200, 200),
            scale: 1.0,
            eye_half: 18.0,
            boxes,
            layouts: Vec::new(),
            opening,
            energy,
            eye_z: vec![0.0; n],
            jaw_patches: vec![RgbImage::from_pixel(
                g.jaw_size.0,
                g.jaw_size.1,
                image::Rgb([128, 128, 128]),
            )],
            eye_patches: Vec::new(),
            light_drift: 0.0,
        }
    }

    /// The light's drift is the linear trend of the crops' level over the clip, in the
    /// channel that drifts most; a level that only flickers about its mean does not drift.
    #[test]
    fn the_light_drift_is_the_trend_of_the_level() {
        let frames = |level: &dyn Fn(usize) -> [u8; 3]| -> Vec<RgbImage> {
            (0..50)
                .map(|t| RgbImage::from_pixel(8, 6, image::Rgb(level(t))))
                .collect()
        };
        // blue rising by 4 levels over the clip (0.08 a frame × 50 frames), red steady
        let rising = frames(&|t| [150, 120, 80 + (t as f32 * 0.08).round() as u8]);
        assert!(
            (light_drift(&rising) - 4.0).abs() < 0.3,
            "{}",
            light_drift(&rising)
        );
        let flicker = frames(&|t| [150, 120 + 3 * (t % 2) as u8, 80]);
        assert!(light_drift(&flicker) < 0.2, "{}", light_drift(&flicker));
        assert_eq!(light_drift(&rising[..1]), 0.0);
    }

    fn boxes_at(centres: &[(f32, f32)]) -> Vec<MouthBox> {
        centres
            .iter()
            .map(|&(cx, cy)| MouthBox {
                cx,
                cy,
                scale: 1.0,
                angle: 0.0,
            })
            .collect()
    }

    #[test]
    fn the_rest_frame_is_the_least_open_of_the_quiet_ones() {
        // Frame 1 is the least open but loud (a closure inside speech); of the quietest
        // quarter (frames 5 and 6) frame 6 is the less open.
        let opening = vec![3.0, 0.1, 2.0, 2.5, 3.0, 2.0, 1.5, 2.8];
        let energy = vec![-20.0, -15.0, -18.0, -22.0, -25.0, -60.0, -55.0, -30.0];
        let c = clip("a", boxes_at(&[(100.0, 90.0); 8]), opening, energy);
        assert_eq!(rest_frame(&c), 6);
    }

    #[test]
    fn a_base_held_at_rest_shows_the_rest_mouth_lit_and_placed_as_each_frame() {
        // Skin of level `light` (a gentle slope across the frame) with a dark mouth of height
        // `open` at the box centre; the head moves right by a pixel a frame, the light rises.
        let frame = |cx: f32, cy: f32, light: f32, open: f32| {
            RgbImage::from_fn(200, 200, |x, y| {
                let (dx, dy) = (x as f32 - cx, y as f32 - cy);
                let v = if dx.abs() < 20.0 && dy.abs() < open {
                    40.0
                } else {
                    light + 0.1 * x as f32
                };
                image::Rgb([v as u8; 3])
            })
        };
        let centres: Vec<(f32, f32)> = (0..6).map(|k| (90.0 + k as f32, 90.0)).collect();
        let opens = [8.0, 6.0, 3.0, 7.0, 9.0, 5.0];
        let lights = [140.0, 142.0, 144.0, 146.0, 148.0, 150.0];
        let mut frames: Vec<RgbImage> = (0..6)
            .map(|k| frame(centres[k].0, centres[k].1, lights[k], opens[k]))
            .collect();
        let original = frames.clone();
        let mut energy = vec![-20.0; 6];
        energy[2] = -60.0;
        let c = clip("a", boxes_at(&centres), opens.to_vec(), energy);
        assert_eq!(rest_frame(&c), 2);
        at_rest(&mut frames, &c, &Geometry::default()).unwrap();
        for (k, f) in frames.iter().enumerate() {
            let (cx, cy) = (centres[k].0 as u32, centres[k].1 as u32);
            let skin = |x: u32| lights[k] + 0.1 * x as f32;
            let at = |x: u32, y: u32| f32::from(f.get_pixel(x, y).0[0]);
            // The rest mouth (5 px high) at this frame's place: its middle dark, the skin 4 px
            // above and below it this frame's light (the region's border is the frame's);
            // every other frame's own mouth is dark there.
            assert!(at(cx, cy) < 60.0, "frame {k}: {}", at(cx, cy));
            for y in [cy - 4, cy + 4] {
                assert!(
                    (at(cx, y) - skin(cx)).abs() < 3.0,
                    "frame {k} y {y}: {}",
                    at(cx, y)
                );
            }
            // Far from the mouth, the frame as recorded.
            for (x, y) in [(5, 5), (190, 190), (cx, cy - 45)] {
                assert_eq!(f.get_pixel(x, y), original[k].get_pixel(x, y), "frame {k}");
            }
        }
        assert_eq!(frames[2], original[2]);
    }

    #[test]
    fn the_base_is_chosen_among_the_usual_looking_clips() {
        // Eight clips, two filmed in unusual light: the nearest quarter (two clips) of the
        // per-pixel median look are the two nearest grey 128, nearest first.
        let g = Geometry::default();
        let levels = [126u8, 131, 160, 128, 124, 170, 134, 129];
        let clips: Vec<ClipInfo> = levels
            .iter()
            .enumerate()
            .map(|(i, &v)| {
                let mut c = clip(
                    &format!("c{i}"),
                    boxes_at(&[(100.0, 90.0)]),
                    vec![1.0],
                    vec![-60.0],
                );
                c.jaw_patches = vec![RgbImage::from_pixel(
                    g.jaw_size.0,
                    g.jaw_size.1,
                    image::Rgb([v; 3]),
                )];
                c
            })
            .collect();
        let refs: Vec<&ClipInfo> = clips.iter().collect();
        let ids: Vec<&str> = usual_looking(&refs).iter().map(|c| c.id.as_str()).collect();
        // The median of the eight levels is 131 (the upper middle one).
        assert_eq!(ids, ["c1", "c7"]);
    }
}
