//! Where the dialog aligner's phone boundaries miss the hand labels of a TIMIT-layout directory:
//! the signed error of each hand-labelled boundary to the nearest aligned one (a histogram), and
//! the phone pairs that miss most. A development measurement behind `bench-timit --dialog`'s
//! "boundaries within 20 ms" column.
//!
//! ```sh
//! cargo run --release --example boundary_errors -- ../shared/corpus/timit-dev [SPEAKER_PREFIX...]
//! ```

use anyhow::{bail, Context, Result};
use mouthsync::lipsync::recognise;
use mouthsync::lipsync::transcript::frame_states;
use mouthsync::timit_bench::{self as bench, BOUNDARY_TOLERANCE};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((dir, prefixes)) = args.split_first() else {
        bail!("usage: boundary_errors TIMIT_DIR [SPEAKER_PREFIX...]");
    };
    let lexicon = mouthsync::lexicon::Lexicon::bundled()?;
    let sentences: Vec<_> = bench::find_sentences(Path::new(dir))?
        .into_iter()
        .filter(|s| prefixes.is_empty() || prefixes.iter().any(|p| s.speaker.starts_with(p)))
        .filter(|s| s.text.is_some())
        .collect();
    // (signed error s, phone before, phone after) of every hand-labelled boundary.
    let errors: Vec<Vec<(f64, String, String)>> = sentences
        .par_iter()
        .map(|s| -> Result<Vec<(f64, String, String)>> {
            let audio = mouthsync_audio::load_16k(&s.audio)
                .with_context(|| s.audio.display().to_string())?;
            let text = s.text.as_deref().unwrap_or_default();
            let a = recognise::align_text(&audio.samples, text, &lexicon)?;
            let n = mouthsync_sphinx::frontend::n_frames(audio.samples.len());
            let states = frame_states(&a.spans, n)?;
            let track: Vec<u8> = states.iter().map(|&(p, _)| p as u8).collect();
            let ours = bench::track_boundaries(&track);
            let folded = bench::fold_phones(&s.phones);
            Ok(folded
                .windows(2)
                .map(|w| {
                    let t = w[1].0;
                    let e = ours
                        .iter()
                        .map(|&x| x - t)
                        .min_by(|a, b| a.abs().total_cmp(&b.abs()))
                        .unwrap_or(f64::INFINITY);
                    (e, w[0].2.to_string(), w[1].2.to_string())
                })
                .collect())
        })
        .collect::<Result<_>>()?;
    let all: Vec<&(f64, String, String)> = errors.iter().flatten().collect();
    let hit = all
        .iter()
        .filter(|e| e.0.abs() <= BOUNDARY_TOLERANCE + 1e-9)
        .count();
    println!(
        "{} sentences, {} boundaries, within 20 ms {:.3}",
        sentences.len(),
        all.len(),
        hit as f64 / all.len() as f64
    );
    let mut hist: BTreeMap<i64, usize> = BTreeMap::new();
    for e in &all {
        let b = (e.0 * 1000.0 / 5.0).round() as i64 * 5;
        *hist.entry(b.clamp(-60, 60)).or_default() += 1;
    }
    for (b, c) in &hist {
        println!("{b:>5} ms {c:>5} {}", "#".repeat(c / 10));
    }
    let mean: f64 = all.iter().map(|e| e.0.clamp(-0.05, 0.05)).sum::<f64>() / all.len() as f64;
    println!(
        "mean signed error (clamped ±50 ms): {:.1} ms",
        mean * 1000.0
    );
    let class = |p: &str| -> &'static str {
        let p = p.to_ascii_lowercase();
        let p = p.as_str();
        match p {
            "sil" => "sil",
            "aa" | "ae" | "ah" | "ao" | "aw" | "ay" | "eh" | "er" | "ey" | "ih" | "iy" | "ow"
            | "oy" | "uh" | "uw" => "V",
            "p" | "b" | "t" | "d" | "k" | "g" => "stop",
            "m" | "n" | "ng" => "nasal",
            "f" | "v" | "th" | "dh" | "s" | "z" | "sh" | "zh" | "hh" => "fric",
            "ch" | "jh" => "affr",
            "l" | "r" | "w" | "y" => "glide",
            _ => "other",
        }
    };
    let mut pairs: BTreeMap<String, (usize, usize, f64)> = BTreeMap::new();
    for e in &all {
        let k = format!("{}>{}", class(&e.1), class(&e.2));
        let v = pairs.entry(k).or_default();
        v.0 += 1;
        if e.0.abs() <= BOUNDARY_TOLERANCE + 1e-9 {
            v.1 += 1;
        }
        v.2 += e.0.clamp(-0.05, 0.05);
    }
    let mut pairs: Vec<_> = pairs.into_iter().collect();
    pairs.sort_by_key(|p| std::cmp::Reverse(p.1 .0 - p.1 .1));
    println!("class pair: boundaries, within, missed, mean signed ms");
    for (k, (n, h, s)) in pairs.iter().take(20) {
        println!(
            "{k:>14} {n:>5} {:.2} {:>4} {:+.1}",
            *h as f64 / *n as f64,
            n - h,
            s / *n as f64 * 1000.0
        );
    }
    Ok(())
}
