//! The pipeline of `animate` as one object: an [`Animator`] owns the model, the mouth
//! synthesiser and the face, built once, and takes each recording from its decoded speech
//! ([`AnimateInput`]) through the estimate of its visual parameters ([`Animator::estimate`])
//! to rendered frames in any [`FrameSink`] ([`Animator::render`]). `animate`, `study make` and
//! the examples all run it; what they add is where the frames go.

use crate::animate::{render_track, AnimateOptions, StageTimes, VisualTrack};
use crate::error::{Error, Result};
use crate::input::{AnimateInput, SoundEnergy};
use crate::model::ModelFile;
use crate::synth::MouthSynth;
use mouthsync_data::VISUAL_DIM;
use mouthsync_lipsync::model::VisualEstimate;
use mouthsync_lipsync::speaker::WarpChoice;
use mouthsync_render::assets::FaceClip;
use mouthsync_render::compositor::Compositor;
use mouthsync_render::{FaceAssets, FrameSink, WriteSummary};
use std::path::Path;

/// The face a run draws: a base clip with mouths pasted by the compositor (the bundled kind,
/// or assets from `build-face`), or a face enrolled from anyone's photo or video.
pub enum Face {
    Composited(Box<Compositor>),
    Enrolled(Box<mouthsync_enrol::Renderer>),
}

impl Face {
    /// The face `path` names, `None` for the bundled one: a face file from `enrol` (told by
    /// its header), an MP4 of a GRID-layout corpus to build face assets from, or face assets.
    pub fn load(path: Option<&Path>, opts: &AnimateOptions) -> Result<Self> {
        opts.check()?;
        let read_err = |p: &Path, e: &dyn std::fmt::Display| {
            Error::invalid(format!("reading face {}: {e}", p.display()))
        };
        let assets = match path {
            None => FaceAssets::from_bytes(crate::bundled::DEFAULT_FACE)
                .map_err(|e| Error::invalid(format!("bundled face assets: {e}")))?,
            Some(p) if p.is_file() && is_enrolled_face(p)? => {
                let bytes = std::fs::read(p).map_err(|e| Error::io(p, e))?;
                let face = mouthsync_enrol::EnrolledFace::from_bytes(&bytes, p)
                    .map_err(|e| read_err(p, &e))?;
                let map = mouthsync_enrol::LipMap::bundled()
                    .map_err(|e| Error::invalid(format!("the bundled lip map: {e}")))?;
                let renderer =
                    mouthsync_enrol::Renderer::new(&face, map).map_err(|e| read_err(p, &e))?;
                return Ok(Face::Enrolled(Box::new(renderer)));
            }
            Some(p) if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("mp4")) => {
                mouthsync_render::assets::build_assets(
                    &[face_clip_of_video(p)],
                    &Default::default(),
                )
                .map_err(|e| {
                    Error::invalid(format!("building face assets from {}: {e}", p.display()))
                })?
            }
            Some(p) => FaceAssets::load(p)
                .map_err(|e| Error::invalid(format!("reading face assets {}: {e}", p.display())))?,
        };
        Ok(Face::Composited(Box::new(opts.compositor(&assets)?)))
    }

    /// Width and height of the frames it draws.
    pub fn dimensions(&self) -> (u32, u32) {
        match self {
            Face::Composited(c) => c.dimensions(),
            Face::Enrolled(r) => r.dimensions(),
        }
    }
}

/// Whether `path` is a face file of `enrol`, from its header alone.
fn is_enrolled_face(path: &Path) -> Result<bool> {
    use std::io::Read;
    let mut header = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| {
            f.take(mouthsync_files::blob::HEADER as u64)
                .read_to_end(&mut header)
        })
        .map_err(|e| Error::io(path, e))?;
    Ok(mouthsync_enrol::EnrolledFace::is_face_file(&header))
}

/// A face from one video: its speech is the corpus layout's audio file beside it
/// (`DIR/video/ID.mp4` → `DIR/audio/ID.*`) when there is one, else the video's own soundtrack.
pub fn face_clip_of_video(video: &Path) -> FaceClip {
    let id = video
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or_default()
        .to_string();
    let beside = video
        .parent()
        .and_then(Path::parent)
        .and_then(|root| mouthsync_data::corpus::UtteranceFiles::of(root, &id).audio);
    FaceClip {
        audio: beside.unwrap_or_else(|| video.to_path_buf()),
        video: video.to_path_buf(),
        id,
    }
}

/// What every recording of a run shares, built once.
pub struct Animator {
    model: ModelFile,
    synth: MouthSynth,
    face: Face,
    opts: AnimateOptions,
    /// How the input voice's filterbank warp is chosen (VTLN).
    pub warp: WarpChoice,
}

impl Animator {
    /// An animator drawing `face` with `model`'s estimate and mouths.
    ///
    /// # Errors
    /// A frame rate outside 1–120, or a model whose mouths cannot be made.
    pub fn new(model: ModelFile, face: Face, opts: AnimateOptions) -> Result<Self> {
        opts.check()?;
        Ok(Self {
            synth: model.synth()?,
            model,
            face,
            opts,
            warp: WarpChoice::Auto,
        })
    }

    pub fn model(&self) -> &ModelFile {
        &self.model
    }

    pub fn face(&self) -> &Face {
        &self.face
    }

    pub fn options(&self) -> &AnimateOptions {
        &self.opts
    }

    /// The visual parameters of the speech ([`AnalysisModel::estimate_audio`]: held up to a
    /// minute, spooled past it). Fills `times`' features, inversion and warp.
    ///
    /// [`AnalysisModel::estimate_audio`]: mouthsync_lipsync::model::AnalysisModel::estimate_audio
    pub fn estimate(&self, input: &AnimateInput, times: &mut StageTimes) -> Result<VisualEstimate> {
        let (v, adapt, t) = self
            .model
            .analysis
            .estimate_audio(&input.samples_16k, self.warp)?;
        times.features = t.features;
        times.inversion = t.inversion;
        times.warp = Some(adapt.warp);
        Ok(v)
    }

    /// Renders `trajectory` under `sound`'s video frames into `target` (the liveliness
    /// post-filter of the options applied as it is read); `tick` hears frames done of all.
    pub fn render(
        &self,
        trajectory: VisualEstimate,
        sound: &SoundEnergy,
        target: &mut dyn FrameSink,
        times: &mut StageTimes,
        tick: &(dyn Fn(u64, u64) + Sync),
    ) -> Result<WriteSummary> {
        let mut track = match &trajectory {
            VisualEstimate::Spooled(s) => VisualTrack::spooled(s)?,
            VisualEstimate::Held(v) => VisualTrack::held(v, v.len() / VISUAL_DIM)?,
        };
        match &self.face {
            Face::Composited(comp) => render_track(
                track,
                &self.synth,
                comp,
                sound,
                &self.opts,
                target,
                times,
                tick,
            ),
            Face::Enrolled(renderer) => {
                let t = std::time::Instant::now();
                if let Some(strength) = self.opts.liveliness {
                    track.enliven(&self.synth, strength)?;
                }
                let fps = self.opts.fps;
                // Read a batch at a time, as the composited face reads it.
                let mut params = |a: usize, b: usize| {
                    track
                        .video_params(a, b, fps)
                        .map_err(|e| mouthsync_enrol::EnrolError::Params(e.to_string()))
                };
                let summary = renderer
                    .render_with(fps, sound.energies.len(), &mut params, target, tick)
                    .map_err(|e| Error::invalid(format!("render: {e}")))?;
                times.composite = t.elapsed();
                Ok(summary)
            }
        }
    }
}
