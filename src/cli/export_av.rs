//! `mouthsync export-av` (hidden): a store's train and dev utterances as checksummed files for
//! the models crate's research examples.

use anyhow::Result;
use clap::Args;
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `export-av`.
#[derive(Args, Debug, Clone)]
pub struct ExportAvArgs {
    #[arg(long)]
    pub store: PathBuf,
    #[arg(long)]
    pub out: PathBuf,
}

/// `mouthsync export-av`.
pub fn run(args: &ExportAvArgs) -> Result<()> {
    let (train, dev) = mouthsync::dataset::export_av(&args.store, &args.out)?;
    note!("train: {train} utterances");
    note!("dev: {dev} utterances");
    Ok(())
}
