//! `mouthsync prepare`: the front-ends and the forced alignment over a GRID-layout corpus, into
//! a feature store.

use crate::cli::BarProgress;
use anyhow::Result;
use clap::Args;
use mouthsync::{corpus::Corpus, prepare};
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `prepare`.
#[derive(Args, Debug, Clone)]
pub struct PrepareArgs {
    /// Corpus in the GRID layout (audio/, video/, align/, ids.txt).
    #[arg(long)]
    pub corpus: PathBuf,
    /// Feature store directory to write (resumable: finished stages are kept).
    #[arg(long)]
    pub out: PathBuf,
    /// Redo every stage, even where its output already exists.
    #[arg(long)]
    pub force: bool,
    /// Mouth images for the eigenlip PCA.
    #[arg(long, default_value_t = 1500)]
    pub eigenlip_images: usize,
}

/// `mouthsync prepare`.
pub fn run(args: &PrepareArgs) -> Result<()> {
    let corpus = Corpus::open(&args.corpus)?;
    let cfg = prepare::PrepareConfig {
        force: args.force,
        eigenlip_images: args.eigenlip_images,
        ..Default::default()
    };
    let bar = BarProgress::new();
    let t0 = std::time::Instant::now();
    let m = prepare::prepare(&corpus, &args.out, &cfg, &bar)?;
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
    Ok(())
}
