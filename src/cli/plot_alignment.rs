//! `mouthsync plot-alignment`: an utterance's waveform and spectrogram with its phone
//! boundaries.

use anyhow::{Context, Result};
use clap::Args;
use mouthsync::{corpus::Corpus, store::FeatureStore};
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `plot-alignment`.
#[derive(Args, Debug, Clone)]
pub struct PlotAlignmentArgs {
    /// Feature store made by `prepare`.
    #[arg(long)]
    pub store: PathBuf,
    /// Utterance id (e.g. bbaf2n).
    pub id: String,
    /// Output PNG.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// `mouthsync plot-alignment`.
pub fn run(args: &PlotAlignmentArgs) -> Result<()> {
    let id = &args.id;
    let (store, manifest) = FeatureStore::open(&args.store)?;
    let corpus = Corpus::open(&manifest.corpus)?;
    let files = corpus.files(id);
    let audio = files
        .audio
        .with_context(|| format!("no audio for {id} in {}", corpus.root.display()))?;
    let labels = store.labels(id)?;
    mouthsync::plot::alignment_png(&audio, &labels, id, &args.output)?;
    note!("written {}", args.output.display());
    Ok(())
}
