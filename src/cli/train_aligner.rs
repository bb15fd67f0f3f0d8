//! `mouthsync train-aligner`: the forced aligner of dialog text, trained on a feature store.

use anyhow::Result;
use clap::Args;
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `train-aligner`.
#[derive(Args, Debug, Clone)]
pub struct TrainAlignerArgs {
    /// Feature store made by `prepare`.
    #[arg(long)]
    pub store: PathBuf,
    /// Aligner file to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Train on the raw features, without per-utterance CMVN.
    #[arg(long)]
    pub no_cmvn: bool,
}

/// `mouthsync train-aligner`.
pub fn run(args: &TrainAlignerArgs) -> Result<()> {
    let t0 = std::time::Instant::now();
    let a = mouthsync::prepare::train_dialog_aligner(&args.store, !args.no_cmvn)?;
    a.save(&args.output)?;
    note!(
        "aligner trained in {:.1} s → {}",
        t0.elapsed().as_secs_f64(),
        args.output.display()
    );
    Ok(())
}
