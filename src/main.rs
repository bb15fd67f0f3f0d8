//! The `mouthsync` command line: one verb per pipeline stage, files between stages.

use anyhow::{bail, Context, Result};
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use mouthsync::{blob, corpus::Corpus, prepare, store::FeatureStore};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

#[derive(Parser)]
#[command(name = "mouthsync", version, about = "Speech-driven talking face with articulatory modelling")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Audio → HTK MFCC_0_D_A at 100 Hz: one frame a row, 39 comma-separated numbers.
    Features {
        /// Speech file (WAV, FLAC, MP3, Ogg Vorbis; any rate, any channels).
        audio: PathBuf,
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Video → a contact sheet of the tracked mouth crops (every 5th frame).
    Mouths {
        video: PathBuf,
        #[arg(short, long)]
        output: PathBuf,
        /// Take every Nth frame.
        #[arg(long, default_value_t = 5)]
        every: usize,
    },
    /// Runs the front-ends and the forced alignment over a corpus in the GRID layout.
    Prepare {
        #[arg(long)]
        corpus: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// Redo every stage, even where its output already exists.
        #[arg(long)]
        force: bool,
        /// Mouth images for the eigenlip PCA.
        #[arg(long, default_value_t = 1500)]
        eigenlip_images: usize,
    },
    /// Writes the store's train and dev utterances as postcard `Vec<AvUtterance>` files
    /// (`train.bin`, `dev.bin`) for experiments outside the CLI.
    #[command(hide = true)]
    ExportAv {
        #[arg(long)]
        store: PathBuf,
        #[arg(long)]
        out: PathBuf,
    },
    /// Draws an utterance's waveform and spectrogram with its phone boundaries (PNG).
    PlotAlignment {
        #[arg(long)]
        store: PathBuf,
        id: String,
        #[arg(short, long)]
        output: PathBuf,
    },
}

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}

fn run() -> Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Features { audio, output } => {
            let feats = prepare::audio_features(&audio)?;
            let mut s = String::with_capacity(feats.data.len() * 10);
            for t in 0..feats.n_frames {
                let row = feats.row(t);
                for (i, v) in row.iter().enumerate() {
                    if i > 0 {
                        s.push(',');
                    }
                    let _ = write!(s, "{v}");
                }
                s.push('\n');
            }
            blob::write_atomic(&output, s.as_bytes())?;
            eprintln!("{} frames written to {}", feats.n_frames, output.display());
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
            eprintln!("{} frames tracked; sheet written to {}", crops.len(), output.display());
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
            eprintln!(
                "prepared {} utterances ({} train, {} dev) in {:.1} s; {} failed",
                m.ids.len(),
                m.train.len(),
                m.dev.len(),
                t0.elapsed().as_secs_f64(),
                m.failed.len()
            );
            for (id, why) in &m.failed {
                eprintln!("  failed {id}: {why}");
            }
            eprintln!(
                "eigenlips: 30 components explain R {:.1}%, G {:.1}%, B {:.1}% of the variance",
                100.0 * m.eigenlip_explained[0],
                100.0 * m.eigenlip_explained[1],
                100.0 * m.eigenlip_explained[2]
            );
        }
        Command::ExportAv { store, out } => {
            let (store, m) = FeatureStore::open(&store)?;
            for (name, ids) in [("train", &m.train), ("dev", &m.dev)] {
                let utts = mouthsync::dataset::load_utterances(&store, ids)?;
                let bytes = postcard::to_stdvec(&utts).context("serialising")?;
                blob::write_atomic(&out.join(format!("{name}.bin")), &bytes)?;
                eprintln!("{name}: {} utterances", utts.len());
            }
        }
        Command::PlotAlignment { store, id, output } => {
            let (store, manifest) = FeatureStore::open(&store)?;
            let corpus = Corpus::open(&manifest.corpus)?;
            let files = corpus.files(&id);
            let audio = files
                .audio
                .with_context(|| format!("no audio for {id} in {}", corpus.root.display()))?;
            let labels = store.labels(&id)?;
            mouthsync::plot::alignment_png(&audio, &labels, &format!("{id}"), &output)?;
            eprintln!("written {}", output.display());
        }
    }
    Ok(())
}

fn save_png(img: &image::RgbImage, path: &Path) -> Result<()> {
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .context("encoding PNG")?;
    blob::write_atomic(path, &bytes)?;
    Ok(())
}

/// An indicatif bar per stage.
struct BarProgress {
    bar: Mutex<Option<ProgressBar>>,
}

impl BarProgress {
    fn new() -> Self {
        BarProgress {
            bar: Mutex::new(None),
        }
    }
    fn finish(&self) {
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
            ProgressStyle::with_template("{msg:>18} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}")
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
            eprintln!("{msg}");
        }
    }
}
