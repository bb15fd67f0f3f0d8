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
    let data_len = (samples.len() * 2) as u32;
    let mut bytes = Vec::with_capacity(44 + data_len as usize);
    bytes.extend_from_slice(b"RIFF");
    bytes.extend_from_slice(&(36 + data_len).to_le_bytes());
    bytes.extend_from_slice(b"WAVEfmt ");
    bytes.extend_from_slice(&16u32.to_le_bytes());
    bytes.extend_from_slice(&1u16.to_le_bytes()); // PCM
    bytes.extend_from_slice(&1u16.to_le_bytes()); // mono
    bytes.extend_from_slice(&16_000u32.to_le_bytes());
    bytes.extend_from_slice(&32_000u32.to_le_bytes());
    bytes.extend_from_slice(&2u16.to_le_bytes());
    bytes.extend_from_slice(&16u16.to_le_bytes());
    bytes.extend_from_slice(b"data");
    bytes.extend_from_slice(&data_len.to_le_bytes());
    for s in samples {
        bytes.extend_from_slice(&((s.clamp(-1.0, 1.0) * 32767.0).round() as i16).to_le_bytes());
    }
    std::fs::write(out, bytes).with_context(|| out.clone())?;
    eprintln!("{out}: {:.1} s", (data_len / 2) as f64 / 16_000.0);
    Ok(())
}
