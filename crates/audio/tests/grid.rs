//! A real GRID utterance through the whole front end: decode, resample, MFCC_0_D_A.
//! Fails, saying so, when the shared corpus is not beside the repository.

mod common;

use common::{grid_flac, shared_dir};
use mouthsync_audio::{
    decode_file, load_16k, mfcc_0_d_a_audio, resampled_len, MfccConfig, C0_COLUMN,
};
use mouthsync_data::AUDIO_DIM;

/// (start, end, word) in seconds from a GRID `.align` file (units of 1/25000 s).
fn read_align(id: &str) -> Vec<(f64, f64, String)> {
    let dir = shared_dir();
    let text = std::fs::read_to_string(dir.join(format!("corpus/grid-s1/align/{id}.align")))
        .expect("read align");
    text.lines()
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            let s: f64 = it.next()?.parse().ok()?;
            let e: f64 = it.next()?.parse().ok()?;
            Some((s / 25_000.0, e / 25_000.0, it.next()?.to_string()))
        })
        .collect()
}

fn mean(x: &[f32]) -> f64 {
    x.iter().map(|&v| f64::from(v)).sum::<f64>() / x.len() as f64
}

#[test]
fn grid_utterance_through_the_front_end() {
    let id = "bbaf2n";
    let path = grid_flac(id);
    let native = decode_file(&path).expect("decode");
    assert_eq!(native.sample_rate, 44_100);
    let audio = load_16k(&path).expect("load_16k");
    assert_eq!(audio.sample_rate, 16_000);
    let n16 = audio.samples.len();
    assert_eq!(n16, resampled_len(native.samples.len(), 44_100, 16_000));

    let feats = mfcc_0_d_a_audio(&audio, &MfccConfig::default()).expect("mfcc");
    assert_eq!(feats.dim, AUDIO_DIM);
    assert_eq!(feats.n_frames(), (n16 - 400) / 160 + 1);
    assert!(
        (295..=300).contains(&feats.n_frames()),
        "{}",
        feats.n_frames()
    );
    assert!(feats.data.iter().all(|v| v.is_finite()));

    // Frame t is centred at (t*160 + 200) / 16000 s.
    let centre = |t: usize| (t * 160 + 200) as f64 / 16_000.0;
    let align = read_align(id);
    let (sil_start, sil_end, ref w) = align[0];
    assert_eq!(w, "sil");
    let speech_start = sil_end;
    let speech_end = align
        .iter()
        .rev()
        .find(|(_, _, w)| w != "sil")
        .map(|&(_, e, _)| e)
        .expect("words");
    let c0 = feats.column(C0_COLUMN);
    let sil: Vec<f32> = (0..c0.len())
        .filter(|&t| centre(t) > sil_start + 0.05 && centre(t) < sil_end - 0.05)
        .map(|t| c0[t])
        .collect();
    let speech: Vec<f32> = (0..c0.len())
        .filter(|&t| centre(t) > speech_start + 0.05 && centre(t) < speech_end - 0.05)
        .map(|t| c0[t])
        .collect();
    assert!(
        sil.len() > 50 && speech.len() > 80,
        "{} {}",
        sil.len(),
        speech.len()
    );
    let (ms, mp) = (mean(&sil), mean(&speech));
    eprintln!(
        "{id}: {} frames, mean C0 silence {ms:.1}, speech {mp:.1}",
        feats.n_frames()
    );
    assert!(mp > ms + 10.0, "C0 speech {mp} not above silence {ms}");
    // The loudest frame is in the speech, not in the leading silence.
    let loudest = (0..c0.len())
        .max_by(|&a, &b| c0[a].total_cmp(&c0[b]))
        .expect("frames");
    assert!(
        centre(loudest) > speech_start && centre(loudest) < speech_end,
        "loudest frame at {} s",
        centre(loudest)
    );
}
