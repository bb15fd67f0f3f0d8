//! `mouthsync animate`: the flags checked once into an [`AnimatePlan`] that loads the model and
//! the face into an [`Animator`] once, then one file or a batch (`--out-dir`) through it.

use crate::cli::batch;
use crate::cli::log::{Console, Level, Log};
use crate::cli::warn_all;
use anyhow::{bail, Context, Result};
use clap::Args;
use image::RgbImage;
use indicatif::{ProgressBar, ProgressStyle};
use mouthsync::animate::{AnimateOptions, OutputKind, StageTimes};
use mouthsync::animator::{Animator, Face};
use mouthsync::input::AnimateInput;
use mouthsync::lipsync::model::VisualEstimate;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync_files::note;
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
    /// Keep the camera's frame-to-frame grain in the still parts of the picture (the
    /// backdrop, the face around the mouth), as a recording has it: the MP4 encoder codes
    /// every block instead of copying the ones it finds still. About twice the bytes and half
    /// the speed.
    #[arg(long)]
    pub camera_grain: bool,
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
    )?
    .keep_camera_grain(args.camera_grain);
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

/// What every file of one `animate` run shares: the [`Animator`], built once, and what
/// describes one recording only.
pub struct AnimatePlan {
    animator: Animator,
    /// Visual parameters given instead of the speech's (one recording only).
    params: Option<PathBuf>,
    /// Frames of a real video to put on the left (one recording only).
    beside: Option<Vec<RgbImage>>,
    /// [`AnimateArgs::camera_grain`].
    camera_grain: bool,
}

impl AnimatePlan {
    /// The plan, its MP4s keeping the camera's grain or not ([`AnimateArgs::camera_grain`]).
    #[must_use]
    pub fn keep_camera_grain(mut self, on: bool) -> Self {
        self.camera_grain = on;
        self
    }

    /// Checks the options and loads what they name.
    pub fn new(
        model: Option<&Path>,
        face: Option<&Path>,
        params: Option<PathBuf>,
        beside: Option<&Path>,
        opts: AnimateOptions,
        warp: WarpChoice,
    ) -> Result<Self> {
        let model = match model {
            Some(p) => ModelFile::load(p)?,
            None => mouthsync::bundled::default_model()?,
        };
        let face = Face::load(face, &opts)?;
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
        let mut animator = Animator::new(model, face, opts)?;
        animator.warp = warp;
        Ok(Self {
            animator,
            params,
            beside,
            camera_grain: false,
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
        let fps = self.animator.options().fps;
        let t_all = std::time::Instant::now();
        let mut times = StageTimes::default();
        let t0 = std::time::Instant::now();
        let mut input = AnimateInput::read(speech, fps)?;
        warn_all(&input.warnings);
        times.decode = t0.elapsed();
        let trajectory = match &self.params {
            Some(p) => {
                VisualEstimate::Held(mouthsync_data::visual_csv::read_visual_csv(p)?.into_vec())
            }
            None => self.animator.estimate(&input, &mut times)?,
        };
        let (w, h) = self.animator.face().dimensions();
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
                let cfg = VideoConfig::with_camera_grain(fps, self.camera_grain);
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
        let summary = self
            .animator
            .render(trajectory, &sound, target, &mut times, &tick)?;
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
        match self.animator.face() {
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
                self.animator.model().analysis.speaker_norm.describe()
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

pub(super) fn parse_liveliness(s: &str) -> std::result::Result<f64, String> {
    match s.parse::<f64>() {
        Ok(w) if w.is_finite() && (0.0..=2.0).contains(&w) => Ok(w),
        _ => Err(format!("'{s}' is not a strength from 0 to 2")),
    }
}
