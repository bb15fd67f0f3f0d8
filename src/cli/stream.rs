//! `mouthsync stream`: live audio on stdin (raw PCM, a WAV stream or NIST SPHERE), one JSON line per 10 ms
//! frame on stdout.

use crate::cli::lipsync::ShapeArgs;
use anyhow::{Context, Result};
use clap::Args;
use mouthsync::lipsync::stream::{LipStream, StreamConfig, StreamFrame, StreamResampler};
use mouthsync::lipsync::tracks;
use mouthsync_audio::{open_live, PcmLayout, SampleFormat};
use mouthsync_files::note;
use std::io::{Read, Write};

/// Bytes read from stdin at a time: 10 ms of 16 kHz 16-bit mono, so a live source's frames
/// come out as soon as they can.
const READ_BYTES: usize = 320;

/// The flags of `stream`.
#[derive(Args, Debug, Clone)]
pub struct StreamArgs {
    #[command(flatten)]
    pub shape: ShapeArgs,
    /// Sample rate of raw PCM input, Hz (a WAV header overrides it).
    #[arg(long, default_value_t = 16000)]
    pub rate: u32,
    /// Interleaved channels of raw PCM input (mixed to mono).
    #[arg(long, default_value_t = 1)]
    pub channels: u16,
    /// Target latency, ms (80 to 2000): the latency used is the largest 55 + 10·k ms within
    /// it, and is announced on stderr (frame i, at i × 10 ms, is out once the audio up to
    /// i × 10 ms + latency has arrived; compute time comes on top).
    #[arg(long, default_value_t = 200.0)]
    pub latency_ms: f64,
}

/// `mouthsync stream`.
pub fn run(args: &StreamArgs) -> Result<()> {
    let StreamArgs {
        shape,
        rate,
        channels,
        latency_ms,
    } = args;
    let (rate, channels, latency_ms) = (*rate, *channels, *latency_ms);
    let (rules, set) = (shape.rules()?, shape.set()?);
    let cfg = StreamConfig::for_latency_ms(latency_ms)?;
    mouthsync_files::stdio::check_stdout()?;
    let ls = shape.lipsync()?;
    let mut input = std::io::stdin().lock();
    let raw = PcmLayout {
        rate,
        channels,
        format: SampleFormat::I16,
    };
    let live = match open_live(&mut input, raw) {
        Err(mouthsync_audio::AudioError::EmptyFile { .. }) => {
            anyhow::bail!("stdin: no audio (the input is empty)")
        }
        other => other?,
    };
    let layout = live.layout;
    let mut resampler = StreamResampler::new(layout.rate)?;
    let mut lip = LipStream::new(&ls, cfg, rules, set)?;
    note!(
        "stream: {} {} {} Hz, {} channel(s); lag {} ms, hop {} ms: latency {:.0} ms + compute \
         (frame i, at i × 10 ms, is out once the audio up to i × 10 ms + {:.0} ms has come in)",
        if live.wav {
            "WAV"
        } else if live.sphere {
            "NIST SPHERE"
        } else {
            "raw PCM"
        },
        layout.format,
        layout.rate,
        layout.channels,
        cfg.lag * 10,
        cfg.hop * 10,
        cfg.latency_ms(),
        cfg.latency_ms()
    );
    let mut out = std::io::stdout().lock();
    let write_frames = |out: &mut std::io::StdoutLock, frames: Vec<StreamFrame>| -> Result<()> {
        for f in frames {
            let v = tracks::frame_json(f.time(), f.shape, &f.frame);
            writeln!(out, "{v}")?;
        }
        out.flush()?;
        Ok(())
    };
    let mut body: Box<dyn Read> = match live.data_len {
        Some(n) => Box::new(input.take(n.saturating_sub(live.pending.len() as u64))),
        None => Box::new(input),
    };
    let mut carry: Vec<u8> = live.pending;
    let mut buf = vec![0u8; READ_BYTES.max(layout.frame_bytes())];
    let mut mono = Vec::new();
    loop {
        let n = match body.read(&mut buf) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e).context("reading stdin"),
        };
        carry.extend_from_slice(&buf[..n]);
        mono.clear();
        let used = layout.mix_to_mono(&carry, &mut mono);
        carry.drain(..used);
        let s16 = resampler.push(&mono);
        let frames = lip.push(&s16)?;
        write_frames(&mut out, frames)?;
    }
    let tail = resampler.finish();
    let mut frames = lip.push(&tail)?;
    frames.extend(lip.finish()?);
    write_frames(&mut out, frames)?;
    Ok(())
}
