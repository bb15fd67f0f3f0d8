//! `mouthsync build-face`: the face assets (base clip, blink, jaws) from a corpus's videos.

use anyhow::{Context, Result};
use clap::Args;
use mouthsync::{corpus::Corpus, store::FeatureStore};
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `build-face`.
#[derive(Args, Debug, Clone)]
pub struct BuildFaceArgs {
    /// Corpus in the GRID layout whose videos give the face.
    #[arg(long)]
    pub corpus: PathBuf,
    /// Use the training ids of this store (default: every id of the corpus).
    #[arg(long)]
    pub store: Option<PathBuf>,
    /// Face assets file to write.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// `mouthsync build-face`.
pub fn run(args: &BuildFaceArgs) -> Result<()> {
    let opened = Corpus::open(&args.corpus)?;
    let ids = match &args.store {
        Some(s) => FeatureStore::open(s)?.1.train,
        None => opened.ids.clone(),
    };
    let clips = mouthsync::corpus::face_clips(&opened, &ids)?;
    let t0 = std::time::Instant::now();
    let assets = mouthsync_render::assets::build_assets(&clips, &Default::default())
        .context("building face assets")?;
    assets.save(&args.output).context("saving face assets")?;
    note!(
        "face assets ({} bytes) written to {} in {:.1} s",
        assets.byte_size(),
        args.output.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}
