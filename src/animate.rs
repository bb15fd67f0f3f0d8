//! `mouthsync animate`: speech in, a talking-face video out (paper §IV-D).
//!
//! audio → MFCC → inversion (the model's system, AVAM by default) → visual parameters at 100 Hz →
//! 25 fps (linear interpolation) → mouth images (PCA expansion + eqs. 12–13 refinement) → the face
//! compositor (base clip, blink, jaw, mouth, Poisson cloning) → MP4 / GIF / PNG frames.
//! Frames are made and written in batches, so memory stays bounded for input of any length.

use crate::error::{Error, Result};
use crate::synth::MouthSynth;
use mouthsync_data::VISUAL_DIM;
use mouthsync_render::compositor::{Composite, Compositor, CompositorConfig, FineDetail};
use mouthsync_render::{FaceAssets, FrameSink, RenderError, WriteSummary};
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
            return Err(Error::Invalid(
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
                return Err(Error::Invalid(format!(
                    "{shown}: animate writes .mp4 (video with sound), .gif, or PNG frames into \
                     a directory; .{other} is none of them: rename the output"
                )))
            }
        };
        match (gif, frames, by_name) {
            (true, _, Some(OutputKind::Gif) | None) => Ok(OutputKind::Gif),
            (true, _, Some(_)) => Err(Error::Invalid(format!(
                "--gif writes a GIF but {shown} is not named .gif: name it .gif (or drop --gif)"
            ))),
            (_, true, Some(OutputKind::Frames) | None) => Ok(OutputKind::Frames),
            (_, true, Some(_)) => Err(Error::Invalid(format!(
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

/// The two 100 Hz frames video frame `k` lies between, and how far it is from the first.
fn video_frame_at(n100: usize, k: usize, fps: f64) -> (usize, usize, f32) {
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
            return Err(Error::Invalid(format!(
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
            return Err(Error::Invalid(format!(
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

    /// The parameters of video frames `start..end` at `fps`.
    fn video_params(&self, start: usize, end: usize, fps: f64) -> Result<Vec<Vec<f32>>> {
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
    /// The compositor of `face` with these options: built once (it decodes the base clip and
    /// factorises the Poisson systems) and shared by every render.
    pub fn compositor(&self, face: &FaceAssets) -> Result<Compositor> {
        let config = CompositorConfig {
            output_fps: Some(self.fps),
            ..self.compositor.clone()
        };
        Compositor::new(face, config).map_err(|e| Error::Invalid(format!("face assets: {e}")))
    }
}

/// What the rendering reads from the soundtrack: its duration (the number of video frames)
/// and the energy of every video frame (the jaw). Small, so the samples need not be kept.
#[derive(Debug, Clone, PartialEq)]
pub struct SoundEnergy {
    /// Duration of the soundtrack, seconds.
    pub duration: f64,
    /// Energy (dB full scale) of the audio under every video frame.
    pub energies: Vec<f32>,
}

impl SoundEnergy {
    /// The energies of `samples` at `sample_rate` for video at `fps`.
    pub fn of(samples: &[f32], sample_rate: u32, fps: f64) -> Self {
        let mut acc = mouthsync_render::FrameEnergies::new(sample_rate, fps);
        acc.push(samples);
        Self::from_sums(acc, sample_rate, fps, 1.0)
    }

    /// The energies summed by `acc` over a soundtrack at `sample_rate`, scaled by `gain`: as
    /// many video frames at `fps` as the soundtrack lasts (at least one).
    fn from_sums(
        acc: mouthsync_render::FrameEnergies,
        sample_rate: u32,
        fps: f64,
        gain: f32,
    ) -> Self {
        let duration = acc.len() as f64 / f64::from(sample_rate.max(1));
        let n_video = ((duration * fps).round() as usize).max(1);
        SoundEnergy {
            duration,
            energies: acc.finish(n_video, gain),
        }
    }
}

/// The speech file as `animate` reads it, in one pass: the 16 kHz samples for the features,
/// spooled to a temporary file ([`mouthsync_audio::SpooledAudio`]), and the energy under every
/// video frame; never the samples at the file's own rate (210 MB for 20 minutes at 44.1
/// kHz). The soundtrack is decoded again as the video is written ([`AnimateInput::soundtrack`]).
#[derive(Debug)]
pub struct AnimateInput {
    /// The speech at 16 kHz, scaled within full scale as it is read.
    pub samples_16k: mouthsync_audio::SpooledAudio,
    /// Duration and the energy under every video frame.
    pub sound: SoundEnergy,
    /// The file's own rate and length.
    pub sample_rate: u32,
    pub n_samples: usize,
    /// The gain that brings the file within full scale (1 when it is).
    pub gain: f32,
    /// What the decoder noticed (a file that ends early, a float file beyond full scale).
    pub warnings: Vec<String>,
    /// The decoded packets at the file's own rate, unscaled, when they are at most
    /// [`HELD_SOUNDTRACK_SAMPLES`]: the soundtrack of a short line then needs no second decode.
    held: Option<Vec<Vec<f32>>>,
}

/// Samples of a soundtrack kept from the first pass (4 MB; 21 s at 48 kHz): a line of dialog is
/// decoded once, a longer file again as its video is written, so memory stays bounded.
pub const HELD_SOUNDTRACK_SAMPLES: usize = 1 << 20;

/// What the first pass makes of the decoded packets beside the 16 kHz samples, and the
/// packets themselves while they fit [`HELD_SOUNDTRACK_SAMPLES`].
struct FirstPass {
    /// Made when the decoder tells the rate.
    energies: mouthsync_render::FrameEnergies,
    fps: f64,
    held: Option<Vec<Vec<f32>>>,
    held_samples: usize,
}

impl mouthsync_audio::MonoSink for FirstPass {
    fn start(
        &mut self,
        rate: u32,
        _declared_frames: Option<u64>,
    ) -> std::result::Result<(), mouthsync_audio::AudioError> {
        self.energies = mouthsync_render::FrameEnergies::new(rate, self.fps);
        Ok(())
    }
    fn push(&mut self, mono: &[f32]) -> std::result::Result<(), mouthsync_audio::AudioError> {
        self.energies.push(mono);
        self.held_samples += mono.len();
        if self.held_samples > HELD_SOUNDTRACK_SAMPLES {
            self.held = None;
        } else if let Some(h) = &mut self.held {
            h.push(mono.to_vec());
        }
        Ok(())
    }
    fn len(&self) -> usize {
        self.held_samples
    }
}

impl AnimateInput {
    /// Reads `path` for video at `fps`.
    ///
    /// # Errors
    /// The decoder's, naming the file.
    pub fn read(path: &std::path::Path, fps: f64) -> Result<Self> {
        let mut pass = FirstPass {
            energies: mouthsync_render::FrameEnergies::new(0, fps),
            fps,
            held: Some(Vec::new()),
            held_samples: 0,
        };
        let (samples_16k, sample_rate) =
            mouthsync_audio::SpooledAudio::decode_with(path, Some(&mut pass))?;
        let gain = samples_16k.gain();
        let n_samples = pass.energies.len();
        let sound = SoundEnergy::from_sums(pass.energies, sample_rate, fps, gain);
        let warnings = samples_16k.warnings.clone();
        Ok(Self {
            samples_16k,
            sound,
            sample_rate,
            n_samples,
            gain,
            warnings,
            held: pass.held,
        })
    }

    /// The soundtrack of `path` (the file this was read from): the packets of the first pass
    /// if it kept them (once; a second call decodes), otherwise decoded again on a thread of
    /// its own as the encoder asks for it, a few packets held at a time. Either way the same
    /// chunks, scaled by the same gain.
    #[must_use]
    pub fn soundtrack(&mut self, path: &std::path::Path) -> mouthsync_render::StreamedSoundtrack {
        if let Some(held) = self.held.take() {
            let gain = self.gain;
            return mouthsync_render::StreamedSoundtrack {
                sample_rate: self.sample_rate,
                n_samples: self.n_samples,
                chunks: Box::new(held.into_iter().map(move |mut c| {
                    // The held packets are this soundtrack's own: scaled where they are.
                    if gain != 1.0 {
                        c.iter_mut().for_each(|x| *x *= gain);
                    }
                    Ok(c)
                })),
            };
        }
        let (tx, rx) = std::sync::mpsc::sync_channel::<std::result::Result<Vec<f32>, String>>(
            SOUNDTRACK_PACKETS,
        );
        let path = path.to_path_buf();
        let gain = self.gain;
        std::thread::spawn(move || {
            let mut sink = ChannelSink {
                tx: tx.clone(),
                gain,
                n: 0,
            };
            if let Err(e) = mouthsync_audio::decode_file_into(&path, &mut sink) {
                // A receiver that has gone needs no message.
                let _ = tx.send(Err(e.to_string()));
            }
        });
        mouthsync_render::StreamedSoundtrack {
            sample_rate: self.sample_rate,
            n_samples: self.n_samples,
            chunks: Box::new(rx.into_iter()),
        }
    }
}

/// Decoded packets in flight between the soundtrack's decoder and the encoder.
const SOUNDTRACK_PACKETS: usize = 32;

/// Sends each decoded packet, scaled, to the encoder.
struct ChannelSink {
    tx: std::sync::mpsc::SyncSender<std::result::Result<Vec<f32>, String>>,
    gain: f32,
    n: usize,
}

impl mouthsync_audio::MonoSink for ChannelSink {
    fn start(
        &mut self,
        _rate: u32,
        _declared_frames: Option<u64>,
    ) -> std::result::Result<(), mouthsync_audio::AudioError> {
        Ok(())
    }
    fn push(&mut self, mono: &[f32]) -> std::result::Result<(), mouthsync_audio::AudioError> {
        self.n += mono.len();
        let chunk = scaled(mono, self.gain);
        self.tx
            .send(Ok(chunk))
            .map_err(|_| mouthsync_audio::AudioError::Resample {
                path: None,
                reason: "the video writer stopped reading the soundtrack".into(),
            })
    }
    fn len(&self) -> usize {
        self.n
    }
}

/// A soundtrack packet brought within full scale by the first pass's gain (one pass: copied
/// and scaled together).
fn scaled(mono: &[f32], gain: f32) -> Vec<f32> {
    if gain == 1.0 {
        mono.to_vec()
    } else {
        mono.iter().map(|&x| x * gain).collect()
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
        track.lively = synth.enlivening(track.n100, &|a, b| track.raw(a, b), strength)?;
    }
    let render_err = |e: RenderError| Error::Invalid(format!("render: {e}"));
    let energies = &sound.energies;
    let n_video = energies.len();
    if n_video == 0 {
        return Err(Error::Invalid("animate: no video frames".into()));
    }
    let (mw, mh) = comp.mouth_size();
    let (bw, bh) = (synth.basis().width, synth.basis().height);
    if (mw, mh) != (bw, bh) {
        return Err(Error::Invalid(format!(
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
    let detail_bank = synth.fine_detail();
    let mut detail_choice: Option<usize> = None;
    // Encoding runs on a thread of its own, a batch behind the mouths and compositing (which
    // use the pool): on two cores the encoder, the largest stage, no longer waits for them.
    // The channel holds no batch, so at most two are alive: one being encoded, one made. The
    // output is finished only once every batch has come (`None`): after a failed batch the
    // sink is left unfinished and its temporary file is removed with it.
    let (to_encoder, batches) = std::sync::mpsc::sync_channel::<Option<Vec<Composite<'_>>>>(0);
    std::thread::scope(|scope| -> Result<WriteSummary> {
        let encoder = scope.spawn(
            move || -> std::result::Result<Option<(WriteSummary, Duration)>, RenderError> {
                let mut busy = Duration::ZERO;
                for batch in batches {
                    let t = Instant::now();
                    let Some(frames) = batch else {
                        let summary = sink.finish()?;
                        return Ok(Some((summary, busy + t.elapsed())));
                    };
                    for f in &frames {
                        sink.push_composite(f)?;
                    }
                    busy += t.elapsed();
                }
                Ok(None)
            },
        );
        let made = (|| -> Result<()> {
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
                        let (f, _) = comp
                            .composite(k0 + k, &mouths[i], opening, energies[k], fine)
                            .map_err(render_err)?;
                        Ok(f)
                    })
                    .collect::<Result<_>>()?;
                prev_opening = raw.get(end - start - 1).copied();
                times.composite += t1.elapsed();
                if to_encoder.send(Some(frames)).is_err() {
                    // The encoder stopped on an error, which its join returns.
                    return Ok(());
                }
                tick(end as u64, n_video as u64);
            }
            // A send error here too means the encoder's own error, returned by its join.
            let _ = to_encoder.send(None);
            Ok(())
        })();
        drop(to_encoder);
        let encoded = encoder
            .join()
            .map_err(|_| Error::Invalid("render: the encoder thread panicked".into()))?;
        made?;
        match encoded.map_err(render_err)? {
            Some((summary, busy)) => {
                times.encode += busy;
                Ok(summary)
            }
            None => Err(Error::Invalid(
                "render: the encoder stopped before the last frame".into(),
            )),
        }
    })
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
