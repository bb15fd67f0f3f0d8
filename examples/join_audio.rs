//! Joins audio files into one 16 kHz 16-bit mono WAV (for the speed and streaming benchmarks
//! of docs/results.md, without needing sox on the machine).
//!
//! ```sh
//! cargo run --release --example join_audio -- OUT.wav IN1.flac IN2.flac ...
//! ```

use anyhow::{bail, Context, Result};
use std::path::Path;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((out, inputs)) = args.split_first() else {
        bail!("usage: join_audio OUT.wav IN...");
    };
    let mut samples: Vec<f32> = Vec::new();
    for p in inputs {
        let a = mouthsync_audio::load_16k(Path::new(p)).with_context(|| p.clone())?;
        samples.extend(a.samples);
    }
    let rate = mouthsync_audio::MFCC_SAMPLE_RATE;
    std::fs::write(out, mouthsync_audio::wav16_mono(&samples, rate))
        .with_context(|| out.clone())?;
    eprintln!("{out}: {:.1} s", samples.len() as f64 / f64::from(rate));
    Ok(())
}
