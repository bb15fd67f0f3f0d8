//! `mouthsync animate`: the flags checked once into an [`AnimatePlan`] that loads the model and
//! the face and builds the compositor once, then one file or a batch (`--out-dir`) through it.

use crate::cli::batch;
use crate::cli::log::{Console, Level, Log};
use crate::cli::warn_all;
use anyhow::{bail, Context, Result};
use clap::Args;
use image::RgbImage;
use indicatif::{ProgressBar, ProgressStyle};
use mouthsync::animate::{
    render_track, AnimateInput, AnimateOptions, OutputKind, StageTimes, VisualTrack,
};
use mouthsync::bundled::DEFAULT_FACE;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync::synth::MouthSynth;
use mouthsync_files::note;
use mouthsync_render::compositor::Compositor;
use mouthsync_render::{FrameSink, GifWriter, PngSequenceWriter, VideoConfig, VideoWriter};
use std::path::{Path, PathBuf};

/// The flags of `animate`.
#[derive(Args, Debug, Clone)]
pub struct AnimateArgs {
    /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels); with
    /// `--out-dir`, any number of files and directories.
    #[arg(required = true, value_name = "SPEECH")]
    pub speech: Vec<PathBuf>,
    /// Output: .mp4 (video with the speech as its soundtrack), .gif, or a directory
    /// (`frames/`) for PNG frames; the name decides.
    #[arg(short, long, required_unless_present = "out_dir")]
    pub output: Option<PathBuf>,
    /// Batch: write DIR/NAME.mp4 (NAME.gif with `--gif`) for every input, with the model and
    /// face loaded once; inputs whose output is newer are skipped, failures are listed at
    /// the end (exit status 1).
    #[arg(long, value_name = "DIR", conflicts_with = "output")]
    pub out_dir: Option<PathBuf>,
    /// With `--out-dir`: redo outputs that are up to date too.
    #[arg(long, requires = "out_dir")]
    pub force: bool,
    /// Model file (default: the bundled AVAM trained on GRID s1).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Face: a face file from `mouthsync enrol` (anyone's face, from a photo or a video), face
    /// assets from `build-face`, or a GRID-layout video to build them from (default: the
    /// bundled GRID s1 face).
    #[arg(long)]
    pub face: Option<PathBuf>,
    /// Visual parameters (CSV, 90 columns, 100 Hz) instead of inverting the speech.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Write PNG frames into the output directory (the default for a name ending in `/`).
    #[arg(long)]
    pub frames: bool,
    /// Write an animated GIF (the default for a name ending in .gif).
    #[arg(long)]
    pub gif: bool,
    /// Output frame rate (1 to 120); the head's motion and the blinks keep their real-time
    /// speed at any rate.
    #[arg(long, default_value_t = 25.0)]
    pub fps: f64,
    /// Plain PCA expansion, without the fine-detail refinement of eqs. 12–13.
    #[arg(long)]
    pub no_refine: bool,
    /// Weight of the real mouths' fine detail (teeth, lip edges) added at the video's own
    /// resolution, 0 for none (models without it ignore it).
    #[arg(long, default_value_t = 1.0, value_parser = parse_fine_detail)]
    pub fine_detail: f32,
    /// Liveliness post-filter: restore this share (0 to 2, 0 off) of the training
    /// trajectories' variance the estimate lacks (models without the statistics ignore it).
    #[arg(long, default_value_t = 0.0, value_parser = parse_liveliness)]
    pub liveliness: f64,
    /// Put this video (e.g. the speaker's own recording of the same speech) on the left of
    /// every frame: `real | rendered`, for looking at the two together.
    #[arg(long, value_name = "VIDEO")]
    pub beside: Option<PathBuf>,
}

/// `mouthsync animate SPEECH -o OUT` or `mouthsync animate SPEECH… --out-dir DIR`: the options
/// checked and the model, mouths and face loaded once, then every recording.
pub fn run(args: AnimateArgs, warp: WarpChoice) -> Result<()> {
    let opts = AnimateOptions {
        fps: args.fps,
        refine: !args.no_refine,
        fine_detail: (args.fine_detail > 0.0).then_some(args.fine_detail),
        liveliness: (args.liveliness > 0.0).then_some(args.liveliness),
        ..Default::default()
    };
    let plan = AnimatePlan::new(
        args.model.as_deref(),
        args.face.as_deref(),
        args.params,
        args.beside.as_deref(),
        opts,
        warp,
    )?;
    animate_all(
        &plan,
        &args.speech,
        args.output.as_deref(),
        args.out_dir.as_deref(),
        args.force,
        args.gif,
        args.frames,
    )
}

/// The face a run draws: the bundled kind (a base clip with mouths pasted by the compositor), or
/// a face enrolled from anyone's photo or video.
enum Face {
    Composited(Box<Compositor>),
    Enrolled(Box<mouthsync_enrol::Renderer>),
}

impl Face {
    fn dimensions(&self) -> (u32, u32) {
        match self {
            Face::Composited(c) => c.dimensions(),
            Face::Enrolled(r) => r.dimensions(),
        }
    }
}

/// An enrolled face file's renderer, `None` when `path` is not a face file (by its header).
fn enrolled_face(path: &Path) -> Result<Option<mouthsync_enrol::Renderer>> {
    let mut header = Vec::new();
    std::io::Read::read_to_end(
        &mut std::io::Read::take(
            std::fs::File::open(path).with_context(|| format!("reading {}", path.display()))?,
            mouthsync_files::blob::HEADER as u64,
        ),
        &mut header,
    )
    .with_context(|| format!("reading {}", path.display()))?;
    if !mouthsync_enrol::EnrolledFace::is_face_file(&header) {
        return Ok(None);
    }
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let face = mouthsync_enrol::EnrolledFace::from_bytes(&bytes, path)?;
    let map = mouthsync_enrol::LipMap::bundled().context("the bundled lip map")?;
    Ok(Some(mouthsync_enrol::Renderer::new(&face, map)?))
}

/// What every file of one `animate` run shares: built once.
pub struct AnimatePlan {
    model: ModelFile,
    synth: MouthSynth,
    face: Face,
    opts: AnimateOptions,
    warp: WarpChoice,
    /// Visual parameters given instead of the speech's (one recording only).
    params: Option<PathBuf>,
    /// Frames of a real video to put on the left (one recording only).
    beside: Option<Vec<RgbImage>>,
}

impl AnimatePlan {
    /// Checks the options and loads what they name.
    pub fn new(
        model: Option<&Path>,
        face: Option<&Path>,
        params: Option<PathBuf>,
        beside: Option<&Path>,
        opts: AnimateOptions,
        warp: WarpChoice,
    ) -> Result<Self> {
        let fps = opts.fps;
        if !(fps.is_finite() && (1.0..=120.0).contains(&fps)) {
            bail!("--fps must be 1 to 120 (frames per second), not {fps}");
        }
        let model = match model {
            Some(p) => ModelFile::load(p)?,
            None => mouthsync::bundled::default_model()?,
        };
        let enrolled = match face {
            Some(p) if p.is_file() => enrolled_face(p)?,
            _ => None,
        };
        let face = match face {
            _ if enrolled.is_some() => None,
            Some(p) if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("mp4")) => {
                let clip = mouthsync::corpus::face_clip_of_video(p);
                Some(
                    mouthsync_render::assets::build_assets(&[clip], &Default::default())
                        .with_context(|| format!("building face assets from {}", p.display()))?,
                )
            }
            Some(p) => Some(
                mouthsync_render::FaceAssets::load(p)
                    .with_context(|| format!("reading face assets {}", p.display()))?,
            ),
            None => Some(
                mouthsync_render::FaceAssets::from_bytes(DEFAULT_FACE)
                    .context("bundled face assets")?,
            ),
        };
        let beside = match beside {
            Some(p) => {
                let frames = mouthsync_video::decode_mp4(p)
                    .with_context(|| format!("reading {}", p.display()))?
                    .frames;
                if frames.is_empty() {
                    bail!("{}: the video has no frames", p.display());
                }
                Some(frames)
            }
            None => None,
        };
        Ok(Self {
            synth: model.synth()?,
            face: match (enrolled, face) {
                (Some(r), _) => Face::Enrolled(Box::new(r)),
                (None, Some(assets)) => Face::Composited(Box::new(opts.compositor(&assets)?)),
                (None, None) => bail!("no face to draw"),
            },
            model,
            opts,
            warp,
            params,
            beside,
        })
    }

    /// Renders `speech` into `output` as `kind`; `quiet` leaves out the progress bar and the
    /// per-file notes (a batch has its own).
    pub fn animate(
        &self,
        speech: &Path,
        output: &Path,
        kind: OutputKind,
        quiet: bool,
    ) -> Result<()> {
        let fps = self.opts.fps;
        let t_all = std::time::Instant::now();
        let mut times = StageTimes::default();
        let t0 = std::time::Instant::now();
        let mut input = AnimateInput::read(speech, fps)?;
        warn_all(&input.warnings);
        times.decode = t0.elapsed();
        // Parameters held, or spooled for a recording too long to hold.
        let (held, spooled) = match &self.params {
            Some(p) => (
                mouthsync_data::visual_csv::read_visual_csv(p)?.into_vec(),
                None,
            ),
            None => {
                let t1 = std::time::Instant::now();
                let spool = &input.samples_16k;
                let n100 = mouthsync_audio::MfccConfig::default().num_frames(spool.len());
                if n100 <= mouthsync::lipsync::LONG_INPUT_FRAMES {
                    let samples = spool.read(0, spool.len())?;
                    let (feats, adapt) = self.model.analysis.features(&samples, self.warp)?;
                    drop(samples);
                    times.features = t1.elapsed();
                    times.warp = Some(adapt.warp);
                    let t2 = std::time::Instant::now();
                    let v = self.model.analysis.estimate(&feats)?.into_vec();
                    times.inversion = t2.elapsed();
                    (v, None)
                } else {
                    let feats = self
                        .model
                        .analysis
                        .speaker_norm
                        .span_features(spool, self.warp)?;
                    times.features = t1.elapsed();
                    times.warp = Some(feats.adaptation.warp);
                    let t2 = std::time::Instant::now();
                    let v = self.model.analysis.estimate_spooled(&feats)?;
                    times.inversion = t2.elapsed();
                    (Vec::new(), Some(v))
                }
            }
        };
        let (w, h) = self.face.dimensions();
        let size = match &self.beside {
            Some(r) => (
                mouthsync_render::beside::SideBySide::joined_width(&r[0], w, h),
                h,
            ),
            None => (w, h),
        };
        let mut sink: Box<dyn FrameSink> = match kind {
            OutputKind::Frames => Box::new(PngSequenceWriter::create(output, fps)?),
            OutputKind::Gif => Box::new(GifWriter::create(output, fps, None)?),
            OutputKind::Mp4 => {
                let cfg = VideoConfig {
                    fps,
                    ..Default::default()
                };
                Box::new(VideoWriter::create_streamed(
                    output,
                    size.0,
                    size.1,
                    &cfg,
                    input.soundtrack(speech),
                )?)
            }
        };
        let sound = input.sound;
        let bar = if quiet {
            ProgressBar::hidden()
        } else {
            ProgressBar::new(1)
        };
        bar.set_style(
            ProgressStyle::with_template(
                "{msg:>10} [{bar:40}] {pos}/{len} frames {elapsed_precise}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        bar.set_message("rendering");
        let mut beside_sink;
        let target: &mut dyn FrameSink = match &self.beside {
            Some(r) => {
                beside_sink = mouthsync_render::beside::SideBySide::new(sink.as_mut(), r.clone())?;
                &mut beside_sink
            }
            None => sink.as_mut(),
        };
        let tick = |done, total| {
            bar.set_length(total);
            bar.set_position(done);
        };
        let summary = match &self.face {
            Face::Composited(comp) => {
                let track = match &spooled {
                    Some(s) => VisualTrack::spooled(s)?,
                    None => VisualTrack::held(&held, held.len() / mouthsync_data::VISUAL_DIM)?,
                };
                render_track(
                    track,
                    &self.synth,
                    comp,
                    &sound,
                    &self.opts,
                    target,
                    &mut times,
                    &tick,
                )?
            }
            Face::Enrolled(renderer) => {
                let t = std::time::Instant::now();
                // The enrolled face's renderer reads the whole trajectory.
                let mut v100 = match &spooled {
                    Some(s) => s.read(0, s.len())?,
                    None => held,
                };
                let n100 = v100.len() / mouthsync_data::VISUAL_DIM;
                if let Some(strength) = self.opts.liveliness {
                    self.synth.enliven(&mut v100, strength)?;
                }
                let summary =
                    renderer.render(&v100, n100, fps, sound.energies.len(), target, &tick)?;
                times.composite = t.elapsed();
                summary
            }
        };
        bar.finish_and_clear();
        if quiet {
            return Ok(());
        }
        let total = t_all.elapsed().as_secs_f64();
        note!(
            "{}: {} frames, {:.2} s of video for {:.2} s of speech, made in {:.2} s ({:.1}x real time)",
            summary.path.display(),
            summary.frames,
            summary.duration_secs,
            sound.duration,
            total,
            sound.duration / total.max(1e-9)
        );
        match &self.face {
            Face::Composited(_) => note!(
                "stages: decode {:.3} s, features {:.3} s, inversion {:.3} s, mouths {:.3} s, compositing {:.3} s, encoding {:.3} s",
                times.decode.as_secs_f64(),
                times.features.as_secs_f64(),
                times.inversion.as_secs_f64(),
                times.mouths.as_secs_f64(),
                times.composite.as_secs_f64(),
                times.encode.as_secs_f64()
            ),
            Face::Enrolled(_) => note!(
                "stages: decode {:.3} s, features {:.3} s, inversion {:.3} s, the enrolled face and encoding {:.3} s",
                times.decode.as_secs_f64(),
                times.features.as_secs_f64(),
                times.inversion.as_secs_f64(),
                times.composite.as_secs_f64()
            ),
        }
        if let Some(w) = times.warp {
            note!(
                "speaker normalisation: {}, warp {w:.2}",
                self.model.analysis.speaker_norm.describe()
            );
        }
        Ok(())
    }
}

/// Every recording of the run, to `output` (one recording) or into `out_dir`.
fn animate_all(
    plan: &AnimatePlan,
    speech: &[PathBuf],
    output: Option<&Path>,
    out_dir: Option<&Path>,
    force: bool,
    gif: bool,
    frames: bool,
) -> Result<()> {
    match (output, out_dir) {
        (Some(o), None) if speech.len() == 1 => {
            let kind = OutputKind::for_output(o, gif, frames)?;
            plan.animate(&speech[0], o, kind, false)
        }
        (Some(_), None) => bail!(
            "{} speech files given: several need --out-dir DIR (one output each)",
            speech.len()
        ),
        (None, Some(dir)) => {
            if plan.params.is_some() || plan.beside.is_some() {
                bail!("--params and --beside describe one recording: give them with a single file, not with --out-dir");
            }
            if frames {
                bail!(
                    "--frames writes a directory per recording: give a single file, not --out-dir"
                );
            }
            let (kind, ext) = if gif {
                (OutputKind::Gif, "gif")
            } else {
                (OutputKind::Mp4, "mp4")
            };
            let jobs = batch::plan(speech, dir, ext, false)?;
            let log = Log::new(Console::Nice, Level::Error);
            crate::cli::lipsync::run_batch(&jobs, force, &log, &|job| {
                plan.animate(&job.input, &job.output, kind, true)
                    .with_context(|| job.input.display().to_string())
            })
        }
        (None, None) => bail!("animate: give -o FILE, or --out-dir DIR for many files"),
        (Some(_), Some(_)) => bail!("-o and --out-dir exclude each other"),
    }
}

fn parse_fine_detail(s: &str) -> std::result::Result<f32, String> {
    match s.parse::<f32>() {
        Ok(w) if w.is_finite() && (0.0..=2.0).contains(&w) => Ok(w),
        _ => Err(format!("'{s}' is not a weight from 0 to 2")),
    }
}

fn parse_liveliness(s: &str) -> std::result::Result<f64, String> {
    match s.parse::<f64>() {
        Ok(w) if w.is_finite() && (0.0..=2.0).contains(&w) => Ok(w),
        _ => Err(format!("'{s}' is not a strength from 0 to 2")),
    }
}
