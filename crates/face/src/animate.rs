//! `mouthsync animate`: speech in, a talking-face video out (paper §IV-D).
//!
//! audio → MFCC → inversion (the model's system, AVAM by default) → visual parameters at 100 Hz →
//! 25 fps (linear interpolation) → mouth images (PCA expansion + eqs. 12–13 refinement) → the face
//! compositor (base clip, blink, jaw, mouth, Poisson cloning) → MP4 / GIF / PNG frames.
//! Frames are made and written in batches, so memory stays bounded for input of any length.

use crate::eigenlip::PARAMS_PER_CHANNEL;
use crate::error::{Error, Result};
use crate::input::SoundEnergy;
use crate::surround::fingerprint;
use crate::synth::MouthSynth;
use mouthsync_data::VISUAL_DIM;
use mouthsync_enrol::render::video_frame_at;
use mouthsync_render::compositor::{Composite, Compositor, CompositorConfig, FineDetail};
use mouthsync_render::{
    push_behind, FaceAssets, FrameSink, PushBehindError, RenderError, WriteSummary,
};
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// What `animate` writes, as the output's name says.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputKind {
    /// H.264 video with the speech as AAC (`.mp4`, `.m4v`, `.mov`, `-`, or no extension).
    Mp4,
    /// An animated GIF (`.gif`).
    Gif,
    /// PNG frames in a directory (an existing directory, a name ending in `/`, or `--frames`).
    Frames,
}

impl OutputKind {
    /// The kind for `output`, given the `--gif` and `--frames` flags: the extension decides,
    /// and a flag that disagrees with it is refused (it would write a GIF named `.mp4`).
    ///
    /// # Errors
    /// [`Error::Invalid`] saying what to change, for both flags, a flag that disagrees with
    /// the extension, or an extension that is none of the three kinds.
    pub fn for_output(output: &std::path::Path, gif: bool, frames: bool) -> Result<Self> {
        let shown = output.display();
        if gif && frames {
            return Err(Error::invalid(
                "--gif and --frames exclude each other: give one (or neither, and let the \
                 output's name decide)"
                    .into(),
            ));
        }
        let text = output.as_os_str().to_string_lossy();
        let dir_like = text.ends_with('/') || output.is_dir();
        let ext = output
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let by_name = match ext.as_deref() {
            _ if dir_like => Some(OutputKind::Frames),
            Some("mp4" | "m4v" | "mov") => Some(OutputKind::Mp4),
            Some("gif") => Some(OutputKind::Gif),
            None => None,
            Some(other) => {
                return Err(Error::invalid(format!(
                    "{shown}: animate writes .mp4 (video with sound), .gif, or PNG frames into \
                     a directory; .{other} is none of them: rename the output"
                )))
            }
        };
        match (gif, frames, by_name) {
            (true, _, Some(OutputKind::Gif) | None) => Ok(OutputKind::Gif),
            (true, _, Some(_)) => Err(Error::invalid(format!(
                "--gif writes a GIF but {shown} is not named .gif: name it .gif (or drop --gif)"
            ))),
            (_, true, Some(OutputKind::Frames) | None) => Ok(OutputKind::Frames),
            (_, true, Some(_)) => Err(Error::invalid(format!(
                "--frames writes PNG frames into a directory but {shown} is a file name: give a \
                 directory (e.g. frames/) or drop --frames"
            ))),
            (false, false, kind) => Ok(kind.unwrap_or(OutputKind::Mp4)),
        }
    }
}

/// Where the time went.
#[derive(Debug, Default, Clone, Copy)]
pub struct StageTimes {
    pub decode: Duration,
    pub features: Duration,
    pub inversion: Duration,
    pub mouths: Duration,
    pub composite: Duration,
    pub encode: Duration,
    /// The VTLN warp factor the features were made with (`None`: parameters given).
    pub warp: Option<f64>,
}

/// Visual parameters of video frame `k` (at `k / fps` s) from the 100 Hz sequence.
pub fn params_at_video_frame(v100: &[f32], n100: usize, k: usize, fps: f64) -> Vec<f32> {
    params_from_rows(v100, 0, n100, k, fps)
}

/// [`params_at_video_frame`] from `rows`, the 100 Hz frames from frame `first` on.
fn params_from_rows(rows: &[f32], first: usize, n100: usize, k: usize, fps: f64) -> Vec<f32> {
    let (t0, t1, a) = video_frame_at(n100, k, fps);
    let (r0, r1) = ((t0 - first) * VISUAL_DIM, (t1 - first) * VISUAL_DIM);
    (0..VISUAL_DIM)
        .map(|d| (1.0 - a) * rows[r0 + d] + a * rows[r1 + d])
        .collect()
}

/// The 100 Hz visual parameters a video is rendered from: held, or spooled to a temporary
/// file for a recording too long to hold ([`crate::model::ModelFile::estimate_spooled`]);
/// with the liveliness post-filter applied as they are read.
pub struct VisualTrack<'a> {
    rows: TrackRows<'a>,
    n100: usize,
    lively: Option<crate::trajectory::Enlivening>,
}

enum TrackRows<'a> {
    Held(&'a [f32]),
    Spooled(&'a mouthsync_files::spool::F32Spool),
}

impl<'a> VisualTrack<'a> {
    /// Parameters held in memory (row-major `n100 × 90`).
    ///
    /// # Errors
    /// Values that are not `n100` rows.
    pub fn held(v100: &'a [f32], n100: usize) -> Result<Self> {
        if n100 == 0 || v100.len() != n100 * VISUAL_DIM {
            return Err(Error::invalid(format!(
                "animate: {} visual values for {n100} frames of {VISUAL_DIM}",
                v100.len()
            )));
        }
        Ok(VisualTrack {
            rows: TrackRows::Held(v100),
            n100,
            lively: None,
        })
    }

    /// Parameters in a spool of rows of 90.
    ///
    /// # Errors
    /// A spool that is empty or not whole rows.
    pub fn spooled(spool: &'a mouthsync_files::spool::F32Spool) -> Result<Self> {
        let n100 = spool.len() / VISUAL_DIM;
        if n100 == 0 || !spool.len().is_multiple_of(VISUAL_DIM) {
            return Err(Error::invalid(format!(
                "animate: {} visual values are not frames of {VISUAL_DIM}",
                spool.len()
            )));
        }
        Ok(VisualTrack {
            rows: TrackRows::Spooled(spool),
            n100,
            lively: None,
        })
    }

    /// Number of 100 Hz frames.
    pub fn n_frames(&self) -> usize {
        self.n100
    }

    /// Applies `synth`'s liveliness post-filter at `strength` as the frames are read (none
    /// when the model has no trajectory statistics).
    ///
    /// # Errors
    /// The track's read errors.
    pub fn enliven(&mut self, synth: &MouthSynth, strength: f64) -> Result<()> {
        self.lively = synth.enlivening(self.n100, &|a, b| self.raw(a, b), strength)?;
        Ok(())
    }

    /// Frames `a..b` as made (before the post-filter).
    fn raw(&self, a: usize, b: usize) -> Result<Vec<f32>> {
        match &self.rows {
            TrackRows::Held(v) => Ok(v[a * VISUAL_DIM..b * VISUAL_DIM].to_vec()),
            TrackRows::Spooled(s) => Ok(s.read(a * VISUAL_DIM, b * VISUAL_DIM)?),
        }
    }

    /// Frames `a..b`, post-filtered.
    fn rows(&self, a: usize, b: usize) -> Result<Vec<f32>> {
        let mut r = self.raw(a, b)?;
        if let Some(e) = &self.lively {
            e.apply_rows(&mut r);
        }
        Ok(r)
    }

    /// The parameters of video frames `start..end` at `fps`, post-filtered.
    ///
    /// # Errors
    /// A spool that cannot be read.
    pub fn video_params(&self, start: usize, end: usize, fps: f64) -> Result<Vec<Vec<f32>>> {
        let first = video_frame_at(self.n100, start, fps).0;
        let last = video_frame_at(self.n100, end - 1, fps).1;
        let rows = self.rows(first, last + 1)?;
        Ok((start..end)
            .map(|k| params_from_rows(&rows, first, self.n100, k, fps))
            .collect())
    }
}

/// Options of the rendering ([`render_track`], [`render_params`]).
#[derive(Debug, Clone)]
pub struct AnimateOptions {
    /// Output frames per second; the base clip's head motion and the blinks keep their
    /// real-time speed at any rate ([`CompositorConfig::output_fps`]).
    pub fps: f64,
    /// Fine-detail refinement of eqs. 12–13.
    pub refine: bool,
    /// Strength of the liveliness post-filter ([`crate::trajectory`]; `None` off).
    pub liveliness: Option<f64>,
    /// Weight of the candidates' fine detail at the video's resolution, when the model has
    /// it ([`mouthsync_render::detail`]; `None` off).
    pub fine_detail: Option<f32>,
    pub compositor: CompositorConfig,
}

impl Default for AnimateOptions {
    fn default() -> Self {
        AnimateOptions {
            fps: 25.0,
            refine: true,
            liveliness: None,
            fine_detail: Some(1.0),
            compositor: CompositorConfig::default(),
        }
    }
}

/// A frame keeps the previous frame's detail candidate unless another is this many times
/// nearer (squared distance): detail that changes every frame shimmers.
const DETAIL_HYSTERESIS: f32 = 1.5;

/// Frames per batch: bounded memory, and enough work for every core.
const BATCH: usize = 64;

/// Output frames over which a render's start in the base face's walk is spread (ten minutes
/// at 25 fps).
const WALK_STARTS: u64 = 25 * 600;

/// The output frame of the base face's walk (a video texture) a render starts at: a hash of the soundtrack's
/// frame energies, so the same speech renders the same way every time while other speech
/// starts at another moment of the speaker's video (a recording of another sentence is
/// another moment of the speaker, not the same head motion again).
#[must_use]
pub fn walk_start(energies: &[f32]) -> usize {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for e in energies {
        for b in e.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    (mouthsync_hmm::rng::SplitMix64::new(h).next_u64() % WALK_STARTS) as usize
}

impl AnimateOptions {
    /// Checks what the flags set: a frame rate of 1 to 120.
    ///
    /// # Errors
    /// Naming the flag and the range.
    pub fn check(&self) -> Result<()> {
        let fps = self.fps;
        if fps.is_finite() && (1.0..=120.0).contains(&fps) {
            Ok(())
        } else {
            Err(Error::invalid(format!(
                "--fps must be 1 to 120 (frames per second), not {fps}"
            )))
        }
    }

    /// The compositor of `face` with these options: built once (it decodes the base clip and
    /// factorises the Poisson systems) and shared by every render.
    pub fn compositor(&self, face: &FaceAssets) -> Result<Compositor> {
        let config = CompositorConfig {
            output_fps: Some(self.fps),
            ..self.compositor.clone()
        };
        Compositor::new(face, config).map_err(|e| Error::invalid(format!("face assets: {e}")))
    }
}

/// Renders visual parameters (row-major `n100 × 90` at 100 Hz) with the face's compositor (see
/// [`AnimateOptions::compositor`]) into `sink`.
#[allow(clippy::too_many_arguments)]
pub fn render_params(
    v100: &[f32],
    n100: usize,
    synth: &MouthSynth,
    comp: &Compositor,
    samples: &[f32],
    sample_rate: u32,
    opts: &AnimateOptions,
    sink: &mut dyn FrameSink,
    times: &mut StageTimes,
    tick: &(dyn Fn(u64, u64) + Sync),
) -> Result<WriteSummary> {
    let sound = SoundEnergy::of(samples, sample_rate, opts.fps);
    let track = VisualTrack::held(v100, n100)?;
    render_track(track, synth, comp, &sound, opts, sink, times, tick)
}

/// [`render_params`] of a [`VisualTrack`] with the soundtrack's [`SoundEnergy`] instead of its
/// samples: the parameters are read a batch of frames at a time.
#[allow(clippy::too_many_arguments)]
pub fn render_track(
    mut track: VisualTrack<'_>,
    synth: &MouthSynth,
    comp: &Compositor,
    sound: &SoundEnergy,
    opts: &AnimateOptions,
    sink: &mut dyn FrameSink,
    times: &mut StageTimes,
    tick: &(dyn Fn(u64, u64) + Sync),
) -> Result<WriteSummary> {
    if let Some(strength) = opts.liveliness {
        track.enliven(synth, strength)?;
    }
    let render_err = |e: RenderError| Error::invalid(format!("render: {e}"));
    let energies = &sound.energies;
    let n_video = energies.len();
    if n_video == 0 {
        return Err(Error::invalid("animate: no video frames".into()));
    }
    let (mw, mh) = comp.mouth_size();
    let (bw, bh) = (synth.basis().width, synth.basis().height);
    if (mw, mh) != (bw, bh) {
        return Err(Error::invalid(format!(
            "the face assets paste {mw}x{mh} mouths but the model's mouths are {bw}x{bh}"
        )));
    }
    let mut prev_opening: Option<f32> = None;
    // A face of one clip played back and forth starts every render at its first frame.
    let k0 = if comp.has_texture() {
        walk_start(energies)
    } else {
        0
    };
    // The face's surround moves only with the mouths of the eigenlips it was fitted on.
    let surround = comp
        .surround_input()
        .filter(|&(keyed, k)| keyed == fingerprint(synth.basis()) && k <= PARAMS_PER_CHANNEL)
        .map(|(_, k)| k);
    let detail_bank = synth.fine_detail();
    let mut detail_choice: Option<usize> = None;
    // Encoding runs on a thread of its own, a batch behind the mouths and compositing (which
    // use the pool): on two cores the encoder, the largest stage, no longer waits for them.
    let pushed = push_behind(
        sink,
        |sink, f: &Composite<'_>| sink.push_composite(f),
        |batches| -> Result<()> {
            for start in (0..n_video).step_by(BATCH) {
                let end = (start + BATCH).min(n_video);
                // One frame of look-ahead for the 1-2-1 smoothing of the mouth opening.
                let la = (end + 1).min(n_video);
                let t0 = Instant::now();
                let params = track.video_params(start, la, opts.fps)?;
                let mouths: Vec<image::RgbImage> = params
                    .par_iter()
                    .map(|p| synth.mouth(p, opts.refine))
                    .collect::<Result<_>>()?;
                let detail: Vec<Option<usize>> = match (detail_bank, opts.fine_detail) {
                    (Some(_), Some(_)) => params[..end - start]
                        .iter()
                        .map(|p| {
                            let d = synth.candidate_distances(p);
                            let best = (0..d.len()).min_by(|&a, &b| d[a].total_cmp(&d[b]));
                            detail_choice = match (detail_choice, best) {
                                (Some(c), Some(b)) if d[c] <= DETAIL_HYSTERESIS * d[b] => Some(c),
                                (_, b) => b,
                            };
                            detail_choice
                        })
                        .collect(),
                    _ => vec![None; end - start],
                };
                let raw: Vec<f32> = mouths
                    .par_iter()
                    .map(mouthsync_render::opening::mouth_opening)
                    .collect();
                times.mouths += t0.elapsed();
                let t1 = Instant::now();
                let frames: Vec<Composite<'_>> = (start..end)
                    .into_par_iter()
                    .map(|k| {
                        let i = k - start;
                        let before = if i == 0 {
                            prev_opening.unwrap_or(raw[0])
                        } else {
                            raw[i - 1]
                        };
                        let after = raw[(i + 1).min(raw.len() - 1)];
                        let opening = 0.25 * before + 0.5 * raw[i] + 0.25 * after;
                        let fine = match (detail_bank, detail[i], opts.fine_detail) {
                            (Some(bank), Some(patch), Some(weight)) => Some(FineDetail {
                                bank,
                                patch,
                                weight,
                            }),
                            _ => None,
                        };
                        let around: Option<Vec<f32>> = surround.map(|n| {
                            (0..3)
                                .flat_map(|c| {
                                    params[i][c * PARAMS_PER_CHANNEL..][..n].iter().copied()
                                })
                                .collect()
                        });
                        let (f, _) = comp
                            .composite_around(
                                k0 + k,
                                &mouths[i],
                                around.as_deref(),
                                opening,
                                energies[k],
                                fine,
                            )
                            .map_err(render_err)?;
                        Ok(f)
                    })
                    .collect::<Result<_>>()?;
                prev_opening = raw.get(end - start - 1).copied();
                times.composite += t1.elapsed();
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
        Ok((summary, busy)) => {
            times.encode += busy;
            Ok(summary)
        }
        Err(PushBehindError::Panicked) => {
            Err(Error::invalid("render: the encoder thread panicked".into()))
        }
        Err(PushBehindError::Make(e)) => Err(e),
        Err(PushBehindError::Sink(e)) => Err(render_err(e)),
        Err(PushBehindError::Unfinished) => Err(Error::invalid(
            "render: the encoder stopped before the last frame".into(),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_output_name_decides_what_is_written() {
        use std::path::Path;
        let k = |p: &str, gif, frames| OutputKind::for_output(Path::new(p), gif, frames);
        assert_eq!(k("a.mp4", false, false).unwrap(), OutputKind::Mp4);
        assert_eq!(k("a.MOV", false, false).unwrap(), OutputKind::Mp4);
        assert_eq!(k("a", false, false).unwrap(), OutputKind::Mp4);
        assert_eq!(k("-", false, false).unwrap(), OutputKind::Mp4);
        assert_eq!(k("a.gif", false, false).unwrap(), OutputKind::Gif);
        assert_eq!(k("a", true, false).unwrap(), OutputKind::Gif);
        assert_eq!(k("a.gif", true, false).unwrap(), OutputKind::Gif);
        assert_eq!(k("out/", false, false).unwrap(), OutputKind::Frames);
        assert_eq!(k("out", false, true).unwrap(), OutputKind::Frames);
        for (p, gif, frames) in [
            ("a.mp4", true, false),
            ("a.gif", false, true),
            ("a.mp4", false, true),
            ("out/", true, false),
            ("a.avi", false, false),
            ("a", true, true),
        ] {
            assert!(k(p, gif, frames).is_err(), "{p} gif={gif} frames={frames}");
        }
    }
}
