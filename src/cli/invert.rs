//! `mouthsync invert`: audio → visual parameters by Baum–Welch inversion, as CSV.

use crate::cli::output::write_csv_blocks;
use crate::cli::warn_all;
use anyhow::Result;
use clap::Args;
use mouthsync::model::ModelFile;
use mouthsync::speaker::WarpChoice;
use mouthsync_data::VISUAL_DIM;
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
    // Decoded to a temporary file, and past a minute estimated and written a chunk at a time.
    let audio = mouthsync_audio::SpooledAudio::decode(&args.audio)?;
    warn_all(&audio.warnings);
    let (v, adapt, _) = model.analysis.estimate_audio(&audio, warp)?;
    let n = v.n_frames();
    write_csv_blocks(&args.output, VISUAL_DIM, n, |a, b| {
        v.rows(a, b).map_err(std::io::Error::other)
    })?;
    note!(
        "{} frames written to {} (speaker normalisation: {}, warp {:.2})",
        n,
        args.output.display(),
        model.analysis.speaker_norm.describe(),
        adapt.warp
    );
    Ok(())
}
