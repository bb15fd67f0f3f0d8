//! Speed check of the forced-aligner training at GRID scale on synthetic
//! data: 900 utterances, ~300 frames, 39 dims, 41 phones, sil + 6 words + sil.
//!
//! `cargo run --release -p mouthsync-hmm --example bench_align [n_utts]`
use mouthsync_hmm::synth::{SynthConfig, SynthCorpus};
use mouthsync_hmm::{train_aligner, AlignUtterance, AlignerConfig};
use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(900);
    let mut corpus = SynthCorpus::new(SynthConfig {
        n_phones: 41,
        dim: 39,
        lexicon_size: 51,
        phones_per_word: (2, 5),
        words_per_utterance: (6, 6),
        phone_frames: (4, 16),
        silence_frames: (20, 45),
        alternative_fraction: 0.1,
        mean_spread: 0.6,
        drift: 0.5,
        seed: 1,
        ..Default::default()
    });
    let t0 = Instant::now();
    let synth = corpus.utterances(n);
    let utts: Vec<AlignUtterance> = synth.iter().map(|u| u.utterance.clone()).collect();
    let frames: usize = utts.iter().map(|u| u.n_frames()).sum();
    println!(
        "generated {n} utterances, {frames} frames ({:.0}/utt) in {:.1}s; {} threads",
        frames as f64 / n as f64,
        t0.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
    let t1 = Instant::now();
    let cb = |p: &mouthsync_hmm::Progress| {
        println!(
            "[{:>6.1}s] step {:>2}/{} mix {} it {} ll/frame {:?} failed {}",
            t1.elapsed().as_secs_f64(),
            p.step,
            p.total_steps,
            p.mixtures,
            p.iteration,
            p.log_likelihood_per_frame,
            p.failed_utterances
        )
    };
    let aligner = train_aligner(&utts, 41, &AlignerConfig::default(), &cb).unwrap();
    let train_s = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let (mut w2, mut w1, mut tot) = (0usize, 0usize, 0usize);
    for u in &synth {
        let a = aligner.align_detailed(&u.utterance).unwrap();
        for (p, q) in a.phones.iter().zip(&u.phones).skip(1) {
            let d = p.start.abs_diff(q.start);
            tot += 1;
            w2 += usize::from(d <= 2);
            w1 += usize::from(d <= 1);
        }
    }
    println!(
        "training {train_s:.1}s, alignment of all {n} utterances {:.2}s; boundaries within 2: {:.2}%, within 1: {:.2}%; relaxed {}, unseen {:?}",
        t2.elapsed().as_secs_f64(),
        100.0 * w2 as f64 / tot as f64,
        100.0 * w1 as f64 / tot as f64,
        aligner.report.relaxed_segments,
        aligner.report.unseen_phones
    );
}
