//! `mouthsync features`: audio → HTK MFCC_0_D_A at 100 Hz as CSV.

use crate::cli::{warn_all, write_csv};
use anyhow::Result;
use clap::Args;
use mouthsync::prepare;
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `features`.
#[derive(Args, Debug, Clone)]
pub struct FeaturesArgs {
    /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels).
    pub audio: PathBuf,
    /// Output CSV: one row per 10 ms frame, 39 columns.
    #[arg(short, long)]
    pub output: PathBuf,
}

/// `mouthsync features`.
pub fn run(args: &FeaturesArgs) -> Result<()> {
    let (feats, warnings) = prepare::audio_features_warning(&args.audio)?;
    warn_all(&warnings);
    write_csv(&args.output, &feats.data, feats.dim)?;
    note!(
        "{} frames written to {}",
        feats.n_frames,
        args.output.display()
    );
    Ok(())
}
