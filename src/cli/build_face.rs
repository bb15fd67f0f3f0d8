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
    #[arg(long, conflicts_with = "ids")]
    pub store: Option<PathBuf>,
    /// Use the ids listed in this file, one a line (e.g. the training split).
    #[arg(long)]
    pub ids: Option<PathBuf>,
    /// Whole clips in the base face's video texture.
    #[arg(long, default_value_t = 8)]
    pub snippets: usize,
    /// Face assets file to write.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// `mouthsync build-face`.
pub fn run(args: &BuildFaceArgs) -> Result<()> {
    let opened = Corpus::open(&args.corpus)?;
    let ids = match (&args.store, &args.ids) {
        (Some(s), _) => FeatureStore::open(s)?.1.train,
        (None, Some(f)) => opened.clone().with_ids_file(f)?.ids,
        (None, None) => opened.ids.clone(),
    };
    if args.snippets == 0 {
        anyhow::bail!("--snippets must be at least 1");
    }
    let clips = mouthsync::corpus::face_clips(&opened, &ids)?;
    let t0 = std::time::Instant::now();
    let opts = mouthsync_render::assets::BuildOptions {
        snippets: args.snippets,
        ..Default::default()
    };
    let assets =
        mouthsync_render::assets::build_assets(&clips, &opts).context("building face assets")?;
    assets.save(&args.output).context("saving face assets")?;
    note!(
        "face assets ({} bytes) written to {} in {:.1} s",
        assets.byte_size(),
        args.output.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}
