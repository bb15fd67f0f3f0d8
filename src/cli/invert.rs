//! `mouthsync invert`: audio → visual parameters by Baum–Welch inversion, as CSV.

use crate::cli::{warn_all, write_frames_csv};
use anyhow::Result;
use clap::Args;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync_files::note;
use std::path::PathBuf;

/// The flags of `invert`.
#[derive(Args, Debug, Clone)]
pub struct InvertArgs {
    /// Speech file (WAV, FLAC, MP3, Ogg Vorbis, AAC in MP4/M4A; any rate, any channels).
    pub audio: PathBuf,
    /// Output CSV: one row per 100 Hz frame, 90 visual parameters.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Model file (default: the bundled AVAM trained on GRID s1).
    #[arg(long)]
    pub model: Option<PathBuf>,
}

/// `mouthsync invert`.
pub fn run(args: &InvertArgs, warp: WarpChoice) -> Result<()> {
    let model = match &args.model {
        Some(p) => ModelFile::load(p)?,
        None => mouthsync::bundled::default_model()?,
    };
    let a16 = mouthsync_audio::load_16k(&args.audio)?;
    warn_all(&a16.warnings);
    let (feats, adapt) = model.analysis.features(&a16.samples, warp)?;
    let v = model.analysis.estimate(&feats)?;
    write_frames_csv(&args.output, &v)?;
    note!(
        "{} frames written to {} (speaker normalisation: {}, warp {:.2})",
        feats.n_frames(),
        args.output.display(),
        model.analysis.speaker_norm.describe(),
        adapt.warp
    );
    Ok(())
}
