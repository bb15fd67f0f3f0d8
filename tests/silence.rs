//! Silence rests, and does not change the speech around it (issue 31): the example clip padded
//! with 5 s of digital zeros or of ±1 LSB dither either side keeps its speech's cues (openness
//! r with the unpadded run ≥ 0.95) and shows the rest shape X in the padding, offline and in
//! `stream`; unpadded, its normalisation is the whole utterance's, as the models were trained.

#[path = "common/silence.rs"]
mod silence;

use mouthsync::lipsync::LipSync;
use mouthsync::speaker::{stats_weights, stats_weights_of};
use silence::{example_clip, offline_shapes, padded, score, stream_shapes, Padding};

const PAD_FRAMES: usize = 500;

#[test]
fn padding_leaves_the_offline_cues_of_the_speech_and_rests() {
    let ls = LipSync::bundled().unwrap();
    let clip = example_clip();
    let plain = offline_shapes(&ls, &clip);
    for kind in [Padding::Zeros, Padding::Dither] {
        let s = score(
            &plain,
            &offline_shapes(&ls, &padded(&clip, kind, 5.0)),
            PAD_FRAMES,
        );
        eprintln!("offline, {}: {s:?}", kind.name());
        assert!(s.r >= 0.95, "offline, {}: r {:.3}", kind.name(), s.r);
        assert!(
            s.x_share >= 0.95,
            "offline, {}: X in {:.3} of the padding",
            kind.name(),
            s.x_share
        );
    }
}

#[test]
fn padding_leaves_the_streamed_cues_of_the_speech_and_rests() {
    let ls = LipSync::bundled().unwrap();
    let clip = example_clip();
    let plain = stream_shapes(&ls, &clip);
    for kind in [Padding::Zeros, Padding::Dither] {
        let s = score(
            &plain,
            &stream_shapes(&ls, &padded(&clip, kind, 5.0)),
            PAD_FRAMES,
        );
        eprintln!("stream, {}: {s:?}", kind.name());
        assert!(s.r >= 0.95, "stream, {}: r {:.3}", kind.name(), s.r);
        assert!(
            s.x_share >= 0.95,
            "stream, {}: X in {:.3} of the padding",
            kind.name(),
            s.x_share
        );
    }
}

#[test]
fn unpadded_speech_is_normalised_over_the_whole_utterance() {
    // The example's statistics are all its frames', as the training utterances' were.
    let clip = example_clip();
    let n = (clip.len() - 400) / 160 + 1;
    assert_eq!(stats_weights(&clip, n), None);
    // Padded, the padding does not count.
    let x = padded(&clip, Padding::Dither, 1.0);
    let w = stats_weights(&x, (x.len() - 400) / 160 + 1).expect("weights");
    assert!(w[..90].iter().all(|&w| w == 0.0) && w[100 + n / 2] == 1.0);
    // No speech at all: the whole input's statistics.
    assert_eq!(stats_weights_of(&[-100.0; 300]), None);
    // Long pauses of room noise count no more than 40 %.
    let mut l = vec![-20.0f32; 150];
    l.extend([-60.0; 850]);
    let w = stats_weights_of(&l).expect("weights");
    let pause: f64 = w[150..].iter().sum();
    assert!((pause / (pause + 150.0) - 0.4).abs() < 1e-9, "{pause}");
}
