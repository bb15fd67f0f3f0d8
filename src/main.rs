//! The `mouthsync` command line: one verb per pipeline stage, files between stages.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use mouthsync::model::ModelFile;
use mouthsync::{blob, corpus::Corpus, prepare, store::FeatureStore};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use mouthsync_files::note;

mod cli;
mod cli_animate;
mod cli_avsr;
mod cli_eval;
mod cli_lipsync;
mod cli_stream;
mod cli_study;
mod cli_train;

#[derive(Parser)]
#[command(
    name = "mouthsync",
    version,
    about = "Speech-driven talking face with articulatory modelling"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Vocal tract length normalisation of the input voice: `auto` chooses the filterbank warp
    /// by maximum likelihood under the model's audio stream (when the model has VTLN), `off`
    /// uses none, a number (e.g. 0.9) forces that factor. CMVN is part of the model and always
    /// applied when the model was trained with it.
    #[arg(long, global = true, default_value = "auto", value_parser = parse_warp)]
    warp: mouthsync::speaker::WarpChoice,
    /// Say on stderr how the input was processed (speaker normalisation, warp factor).
    #[arg(long, global = true)]
    verbose: bool,
}

fn parse_warp(s: &str) -> std::result::Result<mouthsync::speaker::WarpChoice, String> {
    s.parse()
}

#[derive(Subcommand)]
enum Command {
    /// Speech in, a talking-face video out (MP4 with the speech as AAC; or GIF, or PNG frames).
    Animate {
        /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels); with
        /// `--out-dir`, any number of files and directories.
        #[arg(required = true, value_name = "SPEECH")]
        speech: Vec<PathBuf>,
        /// Output: .mp4 (video with the speech as its soundtrack), .gif, or a directory
        /// (`frames/`) for PNG frames; the name decides.
        #[arg(short, long, required_unless_present = "out_dir")]
        output: Option<PathBuf>,
        /// Batch: write DIR/NAME.mp4 (NAME.gif with `--gif`) for every input, with the model and
        /// face loaded once; inputs whose output is newer are skipped, failures are listed at
        /// the end (exit status 1).
        #[arg(long, value_name = "DIR", conflicts_with = "output")]
        out_dir: Option<PathBuf>,
        /// With `--out-dir`: redo outputs that are up to date too.
        #[arg(long, requires = "out_dir")]
        force: bool,
        /// Model file (default: the bundled AVAM trained on GRID s1).
        #[arg(long)]
        model: Option<PathBuf>,
        /// Face assets (default: the bundled GRID s1 face), or a video to build them from.
        #[arg(long)]
        face: Option<PathBuf>,
        /// Visual parameters (CSV, 90 columns, 100 Hz) instead of inverting the speech.
        #[arg(long)]
        params: Option<PathBuf>,
        /// Write PNG frames into the output directory (the default for a name ending in `/`).
        #[arg(long)]
        frames: bool,
        /// Write an animated GIF (the default for a name ending in .gif).
        #[arg(long)]
        gif: bool,
        /// Output frame rate (1 to 120); the head's motion and the blinks keep their real-time
        /// speed at any rate.
        #[arg(long, default_value_t = 25.0)]
        fps: f64,
        /// Plain PCA expansion, without the fine-detail refinement of eqs. 12–13.
        #[arg(long)]
        no_refine: bool,
        /// Weight of the real mouths' fine detail (teeth, lip edges) added at the video's own
        /// resolution, 0 for none (models without it ignore it).
        #[arg(long, default_value_t = 1.0, value_parser = parse_fine_detail)]
        fine_detail: f32,
        /// Liveliness post-filter: restore this share (0 to 2, 0 off) of the training
        /// trajectories' variance the estimate lacks (models without the statistics ignore it).
        #[arg(long, default_value_t = 0.0, value_parser = parse_liveliness)]
        liveliness: f64,
        /// Put this video (e.g. the speaker's own recording of the same speech) on the left of
        /// every frame: `real | rendered`, for looking at the two together.
        #[arg(long, value_name = "VIDEO")]
        beside: Option<PathBuf>,
    },
    /// Audio → HTK MFCC_0_D_A at 100 Hz: one frame a row, 39 comma-separated numbers.
    #[command(display_order = 8)]
    Features {
        /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels).
        audio: PathBuf,
        /// Output CSV: one row per 10 ms frame, 39 columns.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Video → a contact sheet of the tracked mouth crops (every 5th frame).
    #[command(display_order = 8)]
    Mouths {
        /// Video (H.264 in MP4) of a face speaking.
        video: PathBuf,
        /// Output PNG.
        #[arg(short, long)]
        output: PathBuf,
        /// Take every Nth frame.
        #[arg(long, default_value_t = 5)]
        every: usize,
    },
    /// Runs the front-ends and the forced alignment over a corpus in the GRID layout.
    #[command(display_order = 8)]
    Prepare {
        /// Corpus in the GRID layout (audio/, video/, align/, ids.txt).
        #[arg(long)]
        corpus: PathBuf,
        /// Feature store directory to write (resumable: finished stages are kept).
        #[arg(long)]
        out: PathBuf,
        /// Redo every stage, even where its output already exists.
        #[arg(long)]
        force: bool,
        /// Mouth images for the eigenlip PCA.
        #[arg(long, default_value_t = 1500)]
        eigenlip_images: usize,
    },
    /// Speech → mouth cues in Rhubarb Lip Sync's formats (TSV, JSON, XML, Moho DAT), shapes
    /// A–H and X from the AVAM's articulators and estimated mouth opening.
    ///
    /// Accepts all of Rhubarb's options too (`--exportFormat`, `--extendedShapes`, `-d`/
    /// `--dialogFile`, `--datFrameRate`, `--datUsePrestonBlair`, `-q`, `--machineReadable`,
    /// `-r`, `--logFile`, `--logLevel`, `--consoleLevel`, `--threads`, `--version`), and the
    /// binary started as `rhubarb` (a symlink or copy so named) is this verb, so tools that
    /// call Rhubarb can call mouthsync instead.
    Cues {
        #[command(flatten)]
        args: cli_lipsync::CueArgs,
    },
    /// Speech → per-frame tracks for rigs and avatars: ARKit blendshapes, Meta visemes, opening.
    ///
    /// Per 10 ms frame: the posterior of every articulator value, the mouth opening, loudness,
    /// the cue shape, ARKit blendshape weights (by ARKit's own names) and Meta's 15 viseme
    /// weights. JSON or CSV by the output's extension or `--format`; the metadata states the
    /// units.
    Tracks {
        /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels); with
        /// `--out-dir`, any number of files and directories.
        #[arg(required = true, value_name = "SPEECH")]
        speech: Vec<PathBuf>,
        /// Output file (.json or .csv; `-` is stdout, JSON unless `--format csv`).
        #[arg(short, long, required_unless_present = "out_dir")]
        output: Option<PathBuf>,
        #[command(flatten)]
        many: cli_lipsync::BatchArgs,
        /// Output format (default: from the extension; JSON with `--out-dir`).
        #[arg(short, long, value_enum)]
        format: Option<cli_lipsync::TrackFormat>,
        #[command(flatten)]
        shape: cli_lipsync::ShapeArgs,
        #[command(flatten)]
        known: cli_lipsync::ConstraintArgs,
    },
    /// Live: raw PCM or a WAV stream on stdin → one JSON line per 10 ms frame, fixed latency.
    ///
    /// Raw input is 16-bit little-endian PCM at `--rate` with `--channels`; a WAV stream (8,
    /// 16, 24 or 32-bit integer, 32 or 64-bit float) is recognised by its header. Compressed
    /// input (FLAC, MP3, Ogg, MP4/M4A, …) is refused: decode it first, e.g. `ffmpeg -i IN -f
    /// wav - | mouthsync stream`. Each line is a `tracks` frame.
    Stream {
        #[command(flatten)]
        shape: cli_lipsync::ShapeArgs,
        /// Sample rate of raw PCM input, Hz (a WAV header overrides it).
        #[arg(long, default_value_t = 16000)]
        rate: u32,
        /// Interleaved channels of raw PCM input (mixed to mono).
        #[arg(long, default_value_t = 1)]
        channels: u16,
        /// Target latency, ms (80 to 2000): the latency used is the largest 55 + 10·k ms within
        /// it, and is announced on stderr (frame i, at i × 10 ms, is out once the audio up to
        /// i × 10 ms + latency has arrived; compute time comes on top).
        #[arg(long, default_value_t = 200.0)]
        latency_ms: f64,
    },
    /// Scores cues against the real mouths of a GRID-layout corpus.
    ///
    /// The correlation of the cues' openness with the video's mouth opening, against
    /// loudness-only references.
    EvalCues {
        /// Corpus in the GRID layout (audio/, video/, align/).
        #[arg(long)]
        corpus: PathBuf,
        /// Utterance ids, one a line (default: the corpus's dev split).
        #[arg(long)]
        ids: Option<PathBuf>,
        #[command(flatten)]
        shape: cli_lipsync::ShapeArgs,
        /// Per-utterance table (TSV) to write.
        #[arg(long)]
        table: Option<PathBuf>,
        /// Give each utterance's words (from its .align file) as dialog text.
        #[arg(long)]
        transcripts: bool,
    },
    /// Writes the store's train and dev utterances as checksummed `Vec<AvUtterance>` files
    /// (`train.bin`, `dev.bin`) for the models crate's research examples.
    #[command(hide = true)]
    ExportAv {
        #[arg(long)]
        store: PathBuf,
        #[arg(long)]
        out: PathBuf,
    },
    /// Trains the forced aligner of dialog text (`--dialog`) on a feature store.
    ///
    /// On the store's training split, with CMVN-normalised features unless `--no-cmvn`.
    TrainAligner {
        /// Feature store made by `prepare`.
        #[arg(long)]
        store: PathBuf,
        /// Aligner file to write.
        #[arg(short, long)]
        output: PathBuf,
        /// Train on the raw features, without per-utterance CMVN.
        #[arg(long)]
        no_cmvn: bool,
    },
    /// Trains one system (or a baseline) on a prepared feature store's training split.
    Train(cli_train::TrainArgs),
    /// Audio → visual parameters by Baum–Welch inversion: one row per 100 Hz frame, 90 columns
    /// (eigenlip units).
    Invert {
        /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels).
        audio: PathBuf,
        /// Output CSV: one row per 100 Hz frame, 90 visual parameters.
        #[arg(short, long)]
        output: PathBuf,
        /// Model file (default: the bundled AVAM trained on GRID s1).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Objective evaluation (PNME, RMSE, correlation) of models on a corpus in the GRID layout.
    Eval(cli_eval::EvalArgs),
    /// Builds face assets (base clip, blink, jaws) from a corpus's training videos.
    BuildFace {
        /// Corpus in the GRID layout whose videos give the face.
        #[arg(long)]
        corpus: PathBuf,
        /// Use the training ids of this store (default: every id of the corpus).
        #[arg(long)]
        store: Option<PathBuf>,
        /// Face assets file to write.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Audio-visual speech recognition under babble noise (the paper's Table II).
    Avsr(cli_avsr::AvsrArgs),
    /// The viewer study (§IV-D, Table III, Fig. 9): `study make`, `study serve`, `study report`,
    /// `study observe`.
    Study {
        #[command(subcommand)]
        command: cli_study::StudyCommand,
    },
    /// Draws an utterance's waveform and spectrogram with its phone boundaries (PNG).
    PlotAlignment {
        /// Feature store made by `prepare`.
        #[arg(long)]
        store: PathBuf,
        /// Utterance id (e.g. bbaf2n).
        id: String,
        /// Output PNG.
        #[arg(short, long)]
        output: PathBuf,
    },
}

fn main() {
    // Without it an interrupted run would leave its temporary outputs behind.
    if let Err(e) = mouthsync_files::install_interrupt_cleanup() {
        note!("warning: {e}");
    }
    let args = match cli::rhubarb::entry(std::env::args_os().collect()) {
        cli::rhubarb::Entry::Version => {
            let _ = print_stdout(&cli::rhubarb::version_text());
            return;
        }
        cli::rhubarb::Entry::Run(args) => args,
    };
    let cli = match Cli::try_parse_from(&args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                std::process::exit(0);
            }
            // Usage errors exit with 1, as Rhubarb's do.
            if cli::rhubarb::machine_readable(&args) {
                let log = cli::log::Log::new(cli::log::Console::Machine, cli::log::Level::Fatal);
                let said = e.render().to_string();
                let first = said.lines().next().unwrap_or_default();
                log.failure(&format!(
                    "Invalid command line. {}",
                    first.trim_start_matches("error: ")
                ));
            } else {
                let _ = e.print();
            }
            std::process::exit(1);
        }
    };
    if let Err(e) = run(cli) {
        if e.is::<cli::Reported>() {
            std::process::exit(1);
        }
        if broken_pipe(&e) {
            // The reader of our stdout went away (`| head`): it wanted no more, so no
            // message; the status is the one a process killed by SIGPIPE would have.
            std::process::exit(141);
        }
        note!("error: {}", error_text(&e));
        std::process::exit(1);
    }
}

/// The error and its causes joined by ": ", each said once: library errors name their cause
/// in their own text (`…: No such file or directory (os error 2)`) and also give it as their
/// source, so a cause already said is left out, and so is a cause's leading "PATH: " when the
/// text before it ends with that PATH.
fn error_text(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let c = cause.to_string();
        if text.is_empty() {
            text = c;
            continue;
        }
        if text.contains(&c) {
            continue;
        }
        let mut rest = c.as_str();
        for (at, _) in c.match_indices(": ") {
            if text.ends_with(&c[..at]) {
                rest = &c[at + 2..];
            }
        }
        if !text.contains(rest) {
            text.push_str(": ");
            text.push_str(rest);
        }
    }
    text
}

/// Whether the error is a write to a pipe whose reader has closed it.
fn broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
            || c.downcast_ref::<mouthsync_files::FilesError>()
                .is_some_and(mouthsync_files::FilesError::is_broken_pipe)
    })
}

/// Says each warning on stderr.
pub(crate) fn warn_all(warnings: &[String]) {
    for w in warnings {
        note!("warning: {w}");
    }
}

/// Writes text to stdout, failing if stdout is closed (rather than losing it).
pub(crate) fn print_stdout(text: &str) -> Result<()> {
    mouthsync_files::write_output(Path::new("-"), text.as_bytes())?;
    Ok(())
}

fn run(mut cli: Cli) -> Result<()> {
    if let Command::Cues {
        args: cli_lipsync::CueArgs { shape, .. },
    }
    | Command::Tracks { shape, .. }
    | Command::Stream { shape, .. }
    | Command::EvalCues { shape, .. } = &mut cli.command
    {
        shape.warp = cli.warp;
        shape.verbose = cli.verbose;
    }
    match cli.command {
        Command::Cues { args } => cli_lipsync::cues(&args)?,
        Command::Tracks {
            speech,
            output,
            many,
            format,
            shape,
            known,
        } => cli_lipsync::tracks_cmd(&speech, output.as_deref(), format, &many, &shape, &known)?,
        Command::Stream {
            shape,
            rate,
            channels,
            latency_ms,
        } => cli_stream::stream(&shape, rate, channels, latency_ms)?,
        Command::EvalCues {
            corpus,
            ids,
            shape,
            table,
            transcripts,
        } => cli_lipsync::eval_cues(
            &corpus,
            ids.as_deref(),
            &shape,
            table.as_deref(),
            transcripts,
        )?,
        Command::Study { command } => cli_study::run(command, cli.warp)?,
        Command::Features { audio, output } => {
            let (feats, warnings) = prepare::audio_features_warning(&audio)?;
            warn_all(&warnings);
            write_csv(&output, &feats.data, feats.dim)?;
            note!("{} frames written to {}", feats.n_frames, output.display());
        }
        Command::Mouths {
            video,
            output,
            every,
        } => {
            if every == 0 {
                bail!("--every must be at least 1");
            }
            let m = prepare::mouth_track(&video, &Default::default())?;
            let crops: Vec<image::RgbImage> = (0..m.n_frames()).filter_map(|k| m.crop(k)).collect();
            let sheet = mouthsync_video::contact_sheet(&crops, every, 8);
            save_png(&sheet, &output)?;
            note!(
                "{} frames tracked; sheet written to {}",
                crops.len(),
                output.display()
            );
        }
        Command::Prepare {
            corpus,
            out,
            force,
            eigenlip_images,
        } => {
            let corpus = Corpus::open(&corpus)?;
            let cfg = prepare::PrepareConfig {
                force,
                eigenlip_images,
                ..Default::default()
            };
            let bar = BarProgress::new();
            let t0 = std::time::Instant::now();
            let m = prepare::prepare(&corpus, &out, &cfg, &bar)?;
            bar.finish();
            note!(
                "prepared {} utterances ({} train, {} dev) in {:.1} s; {} failed",
                m.ids.len(),
                m.train.len(),
                m.dev.len(),
                t0.elapsed().as_secs_f64(),
                m.failed.len()
            );
            for (id, why) in &m.failed {
                note!("  failed {id}: {why}");
            }
            note!(
                "eigenlips: 30 components explain R {:.1}%, G {:.1}%, B {:.1}% of the variance",
                100.0 * m.eigenlip_explained[0],
                100.0 * m.eigenlip_explained[1],
                100.0 * m.eigenlip_explained[2]
            );
        }
        Command::TrainAligner {
            store,
            output,
            no_cmvn,
        } => {
            let t0 = std::time::Instant::now();
            let a = mouthsync::aligner::DialogAligner::train(&store, !no_cmvn)?;
            a.save(&output)?;
            note!(
                "aligner trained in {:.1} s → {}",
                t0.elapsed().as_secs_f64(),
                output.display()
            );
        }
        Command::Train(args) => cli_train::run(args)?,
        Command::Invert {
            model,
            audio,
            output,
        } => {
            let model = match &model {
                Some(p) => ModelFile::load(p)?,
                None => mouthsync::bundled::default_model()?,
            };
            let a16 = mouthsync_audio::load_16k(&audio)?;
            warn_all(&a16.warnings);
            let samples = a16.samples;
            let (feats, adapt) = model.features(&samples, cli.warp)?;
            let v = model.estimate(&feats.data, feats.n_frames())?;
            write_csv(&output, &v, 90)?;
            note!(
                "{} frames written to {} (speaker normalisation: {}, warp {:.2})",
                feats.n_frames(),
                output.display(),
                model.speaker_norm.describe(),
                adapt.warp
            );
        }
        Command::Eval(args) => cli_eval::run(args, cli.warp)?,
        Command::Animate {
            speech,
            output,
            out_dir,
            force,
            model,
            face,
            params,
            frames,
            gif,
            fps,
            no_refine,
            fine_detail,
            liveliness,
            beside,
        } => {
            let opts = mouthsync::animate::AnimateOptions {
                fps,
                refine: !no_refine,
                fine_detail: (fine_detail > 0.0).then_some(fine_detail),
                liveliness: (liveliness > 0.0).then_some(liveliness),
                ..Default::default()
            };
            let plan = cli_animate::AnimatePlan::new(
                model.as_deref(),
                face.as_deref(),
                params,
                beside.as_deref(),
                opts,
                cli.warp,
            )?;
            cli_animate::animate_cmd(
                &plan,
                &speech,
                output.as_deref(),
                out_dir.as_deref(),
                force,
                gif,
                frames,
            )?
        }
        Command::BuildFace {
            corpus,
            store,
            output,
        } => {
            let opened = Corpus::open(&corpus)?;
            let ids = match store {
                Some(s) => FeatureStore::open(&s)?.1.train,
                None => opened.ids.clone(),
            };
            let clips = mouthsync::corpus::face_clips(&opened, &ids)?;
            let t0 = std::time::Instant::now();
            let assets = mouthsync_render::assets::build_assets(&clips, &Default::default())
                .context("building face assets")?;
            assets.save(&output).context("saving face assets")?;
            note!(
                "face assets ({} bytes) written to {} in {:.1} s",
                assets.byte_size(),
                output.display(),
                t0.elapsed().as_secs_f64()
            );
        }
        Command::Avsr(args) => cli_avsr::run(args, cli.warp)?,
        Command::ExportAv { store, out } => {
            let (train, dev) = mouthsync::dataset::export_av(&store, &out)?;
            note!("train: {train} utterances");
            note!("dev: {dev} utterances");
        }
        Command::PlotAlignment { store, id, output } => {
            let (store, manifest) = FeatureStore::open(&store)?;
            let corpus = Corpus::open(&manifest.corpus)?;
            let files = corpus.files(&id);
            let audio = files
                .audio
                .with_context(|| format!("no audio for {id} in {}", corpus.root.display()))?;
            let labels = store.labels(&id)?;
            mouthsync::plot::alignment_png(&audio, &labels, &id, &output)?;
            note!("written {}", output.display());
        }
    }
    Ok(())
}

/// Visual parameters from a CSV ([`mouthsync_data::visual_csv`]) and their frame count.
pub(crate) fn read_params_csv(path: &Path) -> Result<(Vec<f32>, usize)> {
    let v = mouthsync_data::visual_csv::read_visual_csv(path)?;
    let n = v.len() / mouthsync_data::VISUAL_DIM;
    Ok((v, n))
}

/// Writes `values` as CSV rows of `cols`, row by row (the text of 20 minutes of visual
/// parameters would be 120 MB).
pub(crate) fn write_csv(path: &Path, values: &[f32], cols: usize) -> Result<()> {
    blob::write_streamed(path, |w| {
        let mut s = String::new();
        for row in values.chunks(cols.max(1)) {
            s.clear();
            for (i, v) in row.iter().enumerate() {
                if i > 0 {
                    s.push(',');
                }
                let _ = write!(s, "{v}");
            }
            s.push('\n');
            w.write_all(s.as_bytes())?;
        }
        Ok(())
    })?;
    Ok(())
}

fn save_png(img: &image::RgbImage, path: &Path) -> Result<()> {
    let mut bytes = Vec::new();
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .context("encoding PNG")?;
    blob::write_atomic(path, &bytes)?;
    Ok(())
}

/// An indicatif bar per stage.
pub(crate) struct BarProgress {
    bar: Mutex<Option<ProgressBar>>,
}

impl BarProgress {
    pub(crate) fn new() -> Self {
        BarProgress {
            bar: Mutex::new(None),
        }
    }
    pub(crate) fn finish(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|p| p.into_inner()).take() {
            b.finish();
        }
    }
}

impl prepare::Progress for BarProgress {
    fn stage(&self, name: &str, total: usize) {
        let mut g = self.bar.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(b) = g.take() {
            b.finish();
        }
        let b = ProgressBar::new(total as u64);
        b.set_style(
            ProgressStyle::with_template(
                "{msg:>18} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
        b.set_message(name.to_string());
        *g = Some(b);
    }
    fn tick(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|p| p.into_inner()).as_ref() {
            b.inc(1);
        }
    }
    fn message(&self, msg: &str) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|p| p.into_inner()).as_ref() {
            b.println(msg);
        } else {
            note!("{msg}");
        }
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
