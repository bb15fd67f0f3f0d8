//! Latency and throughput of `mouthsync stream` (the library's `LipStream`), measured on a
//! recording fed in 10 ms packets as a live source would deliver them.
//!
//! Each packet "arrives" at its real time; the analyser runs when it is free. A frame's latency
//! is the time from its start (frame `i` at `i` × 10 ms) on the audio's clock to its output, as
//! `stream` announces it: the nominal latency plus the compute. Throughput is
//! audio seconds processed per compute second (one core).
//!
//! ```sh
//! cargo run --release --example stream_latency -- examples/bbas3a.flac 200 [MODEL]
//! ```
//! (the bundled AVAM unless a model file is given).

use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::stream::{LipStream, StreamConfig};
use mouthsync::lipsync::LipSync;
use std::time::Instant;

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).map_or("examples/bbas3a.flac", |s| s);
    let latency_ms: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let audio = mouthsync_audio::load_16k(std::path::Path::new(path))?;
    let ls = match args.get(3) {
        Some(m) => {
            LipSync::new(mouthsync::model::ModelFile::load(std::path::Path::new(m))?.analysis)?
        }
        None => LipSync::bundled()?,
    };
    let cfg = StreamConfig::for_latency_ms(latency_ms)?;
    let mut s = LipStream::new(&ls, cfg, ShapeRules::default(), ShapeSet::default())?;
    let mut clock = 0.0f64; // seconds, the analyser's virtual wall clock
    let mut compute = 0.0f64;
    let mut lat: Vec<f64> = Vec::new();
    for (k, packet) in audio.samples.chunks(160).enumerate() {
        let arrival = (k + 1) as f64 * 0.01;
        clock = clock.max(arrival);
        let t0 = Instant::now();
        let frames = s.push(packet)?;
        let dt = t0.elapsed().as_secs_f64();
        compute += dt;
        clock += dt;
        for f in frames {
            lat.push(clock - f.index as f64 * 0.01);
        }
    }
    let t0 = Instant::now();
    let _ = s.finish()?;
    compute += t0.elapsed().as_secs_f64();
    lat.sort_by(f64::total_cmp);
    let n = lat.len().max(1);
    let dur = audio.samples.len() as f64 / 16_000.0;
    println!(
        "{path}: {:.1} s of audio, lag {} + hop {} frames (nominal {:.0} ms)",
        dur,
        cfg.lag,
        cfg.hop,
        cfg.latency_ms()
    );
    println!(
        "latency: median {:.0} ms, 95th percentile {:.0} ms, max {:.0} ms over {} frames",
        lat[n / 2] * 1000.0,
        lat[(n * 95 / 100).min(n - 1)] * 1000.0,
        lat[n - 1] * 1000.0,
        lat.len()
    );
    println!(
        "throughput: {:.1}x real time on one core ({:.2} ms compute per 10 ms frame)",
        dur / compute,
        compute / (dur * 100.0) * 1000.0
    );
    Ok(())
}
