//! Where the time of the shipped AVAM's audio-only analysis goes, stage by stage, on one
//! recording (a development tool for the speed benchmark; run it pinned to one core):
//!
//! ```sh
//! cargo build --release --example profile_inversion
//! taskset -c 0 target/release/examples/profile_inversion /tmp/long60.wav
//! ```

use mouthsync::lipsync::LipSync;
use mouthsync::model::{chunk_spans, System};
use mouthsync_models::AvStructure;
use std::time::Instant;

fn main() -> anyhow::Result<()> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "examples/bbas3a.flac".into());
    let t0 = Instant::now();
    let model = mouthsync::bundled::default_model()?;
    let read = t0.elapsed().as_secs_f64();
    let t = Instant::now();
    std::hint::black_box(model.face.fit_opening()?);
    let head = t.elapsed().as_secs_f64();
    let t = Instant::now();
    std::hint::black_box(model.face.candidates.images());
    let images = t.elapsed().as_secs_f64();
    let ls = LipSync::new(model.analysis)?;
    let load = t0.elapsed().as_secs_f64() - head - images;
    let System::Avam(avam) = &ls.model().system else {
        anyhow::bail!("the bundled model is not an AVAM")
    };
    let audio = mouthsync_audio::load_16k(std::path::Path::new(&path))?;
    let t = Instant::now();
    let (feats, _) = ls
        .model()
        .features(&audio.samples, mouthsync::speaker::WarpChoice::Auto)?;
    let features = t.elapsed().as_secs_f64();
    let n = feats.n_frames();
    let net = avam.visual_regression().and_then(|r| r.network());
    let (mut network, mut cache, mut analysis) = (0.0, 0.0, 0.0);
    for (a, b) in chunk_spans(n) {
        let x = feats.span(a, b);
        if let Some(net) = net {
            let t = Instant::now();
            std::hint::black_box(net.predict(x, b - a));
            network += t.elapsed().as_secs_f64();
        }
        let t = Instant::now();
        std::hint::black_box(avam.audio_cache(x, b - a));
        cache += t.elapsed().as_secs_f64();
        let t = Instant::now();
        std::hint::black_box(avam.audio_only_analysis(x, ls.model().invert.beam)?);
        analysis += t.elapsed().as_secs_f64();
    }
    println!(
        "{path}: {n} frames; {} states, {} arcs, {} emitters, beam {:?}",
        avam.graph().n_states(),
        avam.graph().n_arcs(),
        avam.n_emitters(),
        ls.model().invert.beam
    );
    let bank = avam.audio_bank();
    let comps: usize = (0..bank.n_sets())
        .filter_map(|s| bank.set(s))
        .map(|g| g.n_components())
        .sum();
    println!("audio bank: {} sets, {comps} components", bank.n_sets());
    println!(
        "load {load:.3} s (reading the model {read:.3} s; the opening read-out {head:.3} s, \
         of which copying the candidates {images:.3} s), features {features:.3} s"
    );
    println!(
        "network {network:.3} s, audio cache (incl. network) {cache:.3} s, \
         analysis (cache + forward-backward + estimate) {analysis:.3} s"
    );
    Ok(())
}
