//! Calibrates when dialog text "does not fit the audio": the alignment fit
//! ([`mouthsync::lipsync::LipSync::dialog_fit`], nats per frame) of GRID s1 *training*
//! utterances (never the dev split) with their own transcript and with another utterance's,
//! with one word of it changed, and with an unrelated sentence; prints the distributions and
//! how many of each a floor keeps or sets aside.
//!
//! ```sh
//! cargo run --release --example dialog_fit -- ../shared/corpus/grid-s1 TRAIN_IDS 10
//! ```
//! (corpus, id list, take every Nth id.)

use mouthsync::corpus::{read_alignment, Corpus};
use mouthsync::lipsync::LipSync;
use rayon::prelude::*;
use std::path::PathBuf;

fn words(c: &Corpus, id: &str) -> anyhow::Result<String> {
    let w = read_alignment(&c.files(id).align)?;
    Ok(w.iter()
        .filter(|w| !w.is_silence() && !w.is_short_pause())
        .map(|w| w.word.as_str())
        .collect::<Vec<_>>()
        .join(" "))
}

fn quantile(v: &[f64], q: f64) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * q).round() as usize]
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let corpus = PathBuf::from(args.get(1).map_or("../shared/corpus/grid-s1", |s| s));
    let ids_file = PathBuf::from(args.get(2).map_or("/work/store/train.txt", |s| s));
    let every: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(10);
    let c = Corpus::open(&corpus)?.with_ids_file(&ids_file)?;
    let ids: Vec<String> = c.ids.iter().step_by(every.max(1)).cloned().collect();
    let ls = LipSync::bundled()?;
    let unrelated = "the quick brown fox jumps over the lazy dog";
    let t0 = std::time::Instant::now();
    // (right, another utterance's, unrelated, one word changed) per utterance.
    let fits: Vec<(f64, f64, f64, f64)> = ids
        .par_iter()
        .enumerate()
        .map(|(i, id)| {
            let audio = c
                .files(id)
                .audio
                .ok_or_else(|| anyhow::anyhow!("{id}: no audio"))?;
            let s = mouthsync_audio::load_16k(&audio)?.samples;
            let other = &ids[(i + ids.len() / 2) % ids.len()];
            let own = words(&c, id)?;
            // The colour (GRID's second word) swapped for another one.
            let mut one: Vec<&str> = own.split(' ').collect();
            if let Some(w) = one.get_mut(1) {
                *w = if *w == "green" { "white" } else { "green" };
            }
            Ok((
                ls.dialog_fit(&s, &own)?,
                ls.dialog_fit(&s, &words(&c, other)?)?,
                ls.dialog_fit(&s, unrelated)?,
                ls.dialog_fit(&s, &one.join(" "))?,
            ))
        })
        .collect::<anyhow::Result<_>>()?;
    let right: Vec<f64> = fits.iter().map(|f| f.0).collect();
    let wrong: Vec<f64> = fits.iter().map(|f| f.1).collect();
    let unrel: Vec<f64> = fits.iter().map(|f| f.2).collect();
    let one: Vec<f64> = fits.iter().map(|f| f.3).collect();
    println!(
        "{} utterances in {:.1} s (alignment fit, nats per frame)",
        ids.len(),
        t0.elapsed().as_secs_f64()
    );
    for (name, v) in [
        ("own transcript", &right),
        ("one word changed", &one),
        ("another utterance's", &wrong),
        ("unrelated sentence", &unrel),
    ] {
        println!(
            "{name:>20}: min {:.2}  5% {:.2}  median {:.2}  95% {:.2}  max {:.2}",
            quantile(v, 0.0),
            quantile(v, 0.05),
            quantile(v, 0.5),
            quantile(v, 0.95),
            quantile(v, 1.0)
        );
    }
    for floor in [-1.0, -1.25, -1.5, -1.75, -2.0, -2.5, -3.0] {
        let kept = right.iter().filter(|&&f| f >= floor).count();
        let caught = wrong.iter().filter(|&&f| f < floor).count();
        let caught_u = unrel.iter().filter(|&&f| f < floor).count();
        let kept_one = one.iter().filter(|&&f| f >= floor).count();
        println!(
            "floor {floor:.1}: own kept {kept}/{n}, one word changed kept {kept_one}/{n}, another's set aside {caught}/{n}, unrelated set aside {caught_u}/{n}",
            n = ids.len()
        );
    }
    Ok(())
}
