//! Dialog alignment of long audio against the same words aligned one utterance at a time.
//!
//! ```sh
//! cargo run --release --example dialog_long -- --n 100 [--corpus ../shared/corpus/grid-s1]
//! ```
//! Joins the first `n` dev utterances (every 10th sorted id) and their GRID transcripts,
//! aligns the whole with the bundled aligner and lexicon (long audio: the beams of
//! `transcript::LONG_DIALOG_BEAMS`, the Viterbi in bounded spans) and each utterance alone
//! (exact), and reports the share of frames whose phone agrees, and the time of each.

use anyhow::{Context, Result};
use mouthsync::lipsync::transcript::{align_dialog, phone_agreement};
use std::path::PathBuf;

fn main() -> Result<()> {
    let mut corpus = PathBuf::from("../shared/corpus/grid-s1");
    let mut n = 100usize;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--corpus" => corpus = PathBuf::from(args.next().context("--corpus DIR")?),
            "--n" => n = args.next().context("--n N")?.parse()?,
            _ => anyhow::bail!("unknown argument {a}"),
        }
    }
    let mut ids: Vec<String> = std::fs::read_to_string(corpus.join("ids.txt"))?
        .lines()
        .map(|l| l.trim().to_string())
        .filter(|l| !l.is_empty())
        .collect();
    ids.sort();
    let ids: Vec<String> = ids
        .into_iter()
        .enumerate()
        .filter(|(i, _)| i % 10 == 9)
        .map(|(_, id)| id)
        .take(n)
        .collect();
    let aligner = mouthsync::bundled::default_aligner()?;
    let lexicon = mouthsync::lexicon::Lexicon::bundled()?;
    let mut joined: Vec<f32> = Vec::new();
    let mut text = String::new();
    let mut alone: Vec<(usize, Vec<(u16, u8)>)> = Vec::new();
    let t_alone = std::time::Instant::now();
    for id in &ids {
        let s = mouthsync_audio::load_16k(&corpus.join(format!("audio/{id}.flac")))?.samples;
        let words: Vec<String> = std::fs::read_to_string(corpus.join(format!("align/{id}.align")))?
            .lines()
            .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
            .filter(|w| w != "sil" && w != "sp")
            .collect();
        let f = aligner.features(&s, 1.0)?;
        let (states, _) = align_dialog(
            &aligner.aligner,
            &lexicon,
            &words.join(" "),
            &f.data,
            f.n_frames(),
        )?;
        alone.push((joined.len() / 160, states));
        joined.extend_from_slice(&s);
        text.push_str(&words.join(" "));
        text.push(' ');
    }
    let t_alone = t_alone.elapsed();
    let t_whole = std::time::Instant::now();
    let f = aligner.features(&joined, 1.0)?;
    let (whole, _) = align_dialog(&aligner.aligner, &lexicon, &text, &f.data, f.n_frames())?;
    let t_whole = t_whole.elapsed();
    let (share, total) = phone_agreement(&whole, &alone);
    println!(
        "{} utterances, {:.1} s: phone agreement {:.2} % of {total} frames; whole {:.2} s, one at a time {:.2} s",
        ids.len(),
        joined.len() as f64 / 16_000.0,
        100.0 * share,
        t_whole.as_secs_f64(),
        t_alone.as_secs_f64()
    );
    Ok(())
}
