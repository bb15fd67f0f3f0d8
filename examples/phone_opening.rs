//! How open s1's real mouth is during each phone, measured on GRID s1's *training* utterances
//! (never the dev split, nor the validation tenth `eval-cues --transcripts` checks the shape
//! decision on): the evidence that s1's real mouth is far flatter across phones than a vowel
//! chart, so the phones' jaw (`mouthsync_lipsync::shapes::jaw_opening`) is not weighed in on
//! the training voice (docs/results.md, "A known phone's jaw").
//!
//! ```sh
//! cargo run --release --example phone_opening -- ../shared/corpus/grid-s1 3
//! ```
//! (corpus, take every Nth id). Each utterance's words are aligned by the bundled model (its
//! own aligner on its training voice); each 10 ms frame's real opening is that of the video
//! frame its centre falls in, measured on the tracked mouth crop and put on the model's 0–1
//! opening scale; a phone's figure is the mean over its frames.

use mouthsync::corpus::Corpus;
use mouthsync::cue_eval::real_opening;
use mouthsync::lipsync::phones::{phone_name, N_PHONES};
use mouthsync::lipsync::{Constraint, LipSync};
use rayon::prelude::*;
use std::path::PathBuf;

/// The validation tenth of the training utterances (sorted index ≡ 4 mod 10).
fn is_validation(i: usize) -> bool {
    i % 10 == 4
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let corpus = PathBuf::from(args.get(1).map_or("../shared/corpus/grid-s1", |s| s));
    let every: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(3);
    let c = Corpus::open(&corpus)?;
    let mut sorted = c.ids.clone();
    sorted.sort();
    let ids: Vec<String> = sorted
        .iter()
        .enumerate()
        .filter(|&(i, _)| i % 10 != 9 && !is_validation(i))
        .map(|(_, id)| id.clone())
        .step_by(every.max(1))
        .collect();
    let ls = LipSync::bundled()?;
    let tracker = mouthsync::bundled::default_model()?.face.tracker;
    let t0 = std::time::Instant::now();
    let sums: Vec<[(f64, f64); N_PHONES]> = ids
        .par_iter()
        .filter_map(|id| {
            let f = c.files(id);
            let words: Vec<String> = mouthsync::corpus::read_alignment(&f.align)
                .ok()?
                .into_iter()
                .filter(|w| !w.is_silence() && !w.is_short_pause())
                .map(|w| w.word)
                .collect();
            let a = ls
                .analyse_file(f.audio.as_ref()?, &Constraint::Dialog(words.join(" ")))
                .ok()?;
            let (real, fps) = real_opening(&tracker, &f.video).ok()?;
            let mut acc = [(0.0f64, 0.0f64); N_PHONES];
            for (t, fr) in a.frames.iter().enumerate() {
                let k = ((t as f64 + 0.5) / 100.0 * fps) as usize;
                let Some(&px) = real.get(k) else { break };
                let o = &mut acc[usize::from(fr.phone)];
                o.0 += 1.0;
                o.1 += f64::from(ls.openness().scale(px));
            }
            Some(acc)
        })
        .collect();
    eprintln!(
        "{} of {} utterances measured in {:.1} s",
        sums.len(),
        ids.len(),
        t0.elapsed().as_secs_f64()
    );
    let mut total = [(0.0f64, 0.0f64); N_PHONES];
    for s in &sums {
        for (t, x) in total.iter_mut().zip(s) {
            t.0 += x.0;
            t.1 += x.1;
        }
    }
    for (p, (n, s)) in total.iter().enumerate() {
        let mean = if *n > 0.0 { s / n } else { f64::NAN };
        println!("{:>4} {:6} frames  {mean:.3}", phone_name(p), n);
    }
    Ok(())
}
