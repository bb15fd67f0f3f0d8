//! `mouthsync mouths`: video → a contact sheet of the tracked mouth crops.

use crate::cli::save_png;
use anyhow::{bail, Result};
use clap::Args;
use mouthsync::prepare;
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `mouths`.
#[derive(Args, Debug, Clone)]
pub struct MouthsArgs {
    /// Video (H.264 in MP4) of a face speaking.
    pub video: PathBuf,
    /// Output PNG.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Take every Nth frame.
    #[arg(long, default_value_t = 5)]
    pub every: usize,
}

/// `mouthsync mouths`.
pub fn run(args: &MouthsArgs) -> Result<()> {
    if args.every == 0 {
        bail!("--every must be at least 1");
    }
    let m = prepare::mouth_track(&args.video, &Default::default())?;
    let crops: Vec<image::RgbImage> = (0..m.n_frames()).filter_map(|k| m.crop(k)).collect();
    let sheet = mouthsync_video::contact_sheet(&crops, args.every, 8);
    save_png(&sheet, &args.output)?;
    note!(
        "{} frames tracked; sheet written to {}",
        crops.len(),
        args.output.display()
    );
    Ok(())
}
