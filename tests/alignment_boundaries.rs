//! The dialog aligner's phone boundaries on a voice none of its settings were chosen on
//! (timit-dev dr3-falk0, 10 sentences, 329 hand-labelled boundaries): at least 81 % within
//! 20 ms of the hand labels (272 now; the Viterbi path without its pause and consonant edges
//! refined put 264 there, and 260 with its analysis windows starting on their frames), and no
//! lean to either side: the mean signed error of the nearest aligned boundary stays within
//! 2.5 ms of zero (it was 4.6 ms early on dr1–dr2 before the windows were centred on their
//! frames).

mod common;

use mouthsync::lipsync::recognise;
use mouthsync::lipsync::transcript::frame_states;
use mouthsync::timit_bench::{self as bench, BOUNDARY_TOLERANCE};

#[test]
fn aligned_boundaries_fall_on_the_hand_labels() {
    let dir = common::shared().join("corpus/timit-dev");
    let lexicon = mouthsync::lexicon::Lexicon::bundled().unwrap();
    let sentences: Vec<_> = bench::find_sentences(&dir)
        .unwrap()
        .into_iter()
        .filter(|s| s.speaker == "dr3-falk0")
        .collect();
    assert_eq!(sentences.len(), 10);
    let mut errors = Vec::new();
    for s in &sentences {
        let audio = mouthsync_audio::load_16k(&s.audio).unwrap();
        let a =
            recognise::align_text(&audio.samples, s.text.as_deref().unwrap(), &lexicon).unwrap();
        assert!(
            a.fit >= recognise::TEXT_FIT_FLOOR,
            "{}: fit {}",
            s.utterance,
            a.fit
        );
        let n = mouthsync_sphinx::frontend::n_frames(audio.samples.len());
        let track: Vec<u8> = frame_states(&a.spans, n)
            .unwrap()
            .iter()
            .map(|&(p, _)| p as u8)
            .collect();
        let ours = bench::track_boundaries(&track);
        for t in bench::reference_boundaries(&s.phones) {
            let e = ours
                .iter()
                .map(|&x| x - t)
                .min_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap();
            errors.push(e);
        }
    }
    let within = errors
        .iter()
        .filter(|e| e.abs() <= BOUNDARY_TOLERANCE + 1e-9)
        .count();
    assert_eq!(errors.len(), 329);
    assert!(
        within as f64 >= 0.81 * errors.len() as f64,
        "{within} of {} boundaries within 20 ms",
        errors.len()
    );
    let mean = errors.iter().map(|e| e.clamp(-0.05, 0.05)).sum::<f64>() / errors.len() as f64;
    assert!(
        mean.abs() < 0.0025,
        "mean signed error {:.1} ms",
        mean * 1000.0
    );
}
