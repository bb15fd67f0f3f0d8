//! `mouthsync features`: audio → HTK MFCC_0_D_A at 100 Hz as CSV.

use crate::cli::output::write_csv_blocks;
use crate::cli::{warn_all, write_csv};
use anyhow::Result;
use clap::Args;
use mouthsync::lipsync::LONG_INPUT_FRAMES;
use mouthsync::speaker::{SpeakerNorm, WarpChoice};
use mouthsync_audio::{MfccConfig, SpooledAudio};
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

/// `mouthsync features`: the file decoded to a spool; past a minute the features are made
/// and written a span at a time (the same values: `SpeakerNorm::span_features` without
/// normalisation), so memory does not grow with the length.
pub fn run(args: &FeaturesArgs) -> Result<()> {
    let audio = SpooledAudio::decode(&args.audio)?;
    warn_all(&audio.warnings);
    let n_frames = MfccConfig::default().num_frames(audio.len());
    if n_frames <= LONG_INPUT_FRAMES {
        let samples = audio.read(0, audio.len())?;
        let feats = mouthsync_audio::mfcc_0_d_a(&samples, &Default::default())?;
        write_csv(&args.output, &feats.data, feats.dim)?;
    } else {
        let feats = SpeakerNorm::none().span_features(&audio, WarpChoice::Off)?;
        write_csv_blocks(
            &args.output,
            mouthsync_data::AUDIO_DIM,
            feats.n_frames(),
            |a, b| {
                feats
                    .span(a, b)
                    .map(|f| f.data)
                    .map_err(std::io::Error::other)
            },
        )?;
    }
    note!("{n_frames} frames written to {}", args.output.display());
    Ok(())
}
