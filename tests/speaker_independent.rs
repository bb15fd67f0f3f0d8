//! A voice no model here has heard (timit-dev dr3-falk0, outside the speakers the recogniser's
//! weights were chosen on), and words outside GRID's 51: "Will you please confirm government
//! policy regarding waste removal?" has five lip closures (p, m, m, p, m). Without text the
//! recognised phones close at least four of them; with the sentence as dialog its text is
//! used, all five close and most phone boundaries fall within 20 ms of the hand labels; another
//! sentence's text is refused. (The GRID-only models of the last round closed one of five and
//! refused the true text.)

mod common;

use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::{Constraint, LipSync};
use mouthsync::timit_bench::{find_sentences, score_analysis, text_used};

#[test]
fn an_unheard_voice_closes_its_lips_and_its_text_is_used() {
    let dir = common::shared().join("corpus/timit-dev");
    let sentences = find_sentences(&dir).unwrap();
    let s = sentences
        .iter()
        .find(|s| s.speaker == "dr3-falk0" && s.utterance == "sx366")
        .unwrap();
    let other = sentences
        .iter()
        .find(|s| s.speaker == "dr3-falk0" && s.utterance == "sx96")
        .unwrap();
    let ls = LipSync::bundled().unwrap();
    let (rules, set) = (ShapeRules::default(), ShapeSet::default());
    let samples = mouthsync_audio::load_16k(&s.audio).unwrap().samples;

    let plain = ls.analyse(&samples, &Constraint::None).unwrap();
    let score = score_analysis(s, &plain, &plain.cues(&rules, &set), set.rest(), false);
    assert_eq!(score.closures, 5);
    assert!(
        score.closed >= 4,
        "without text {} of 5 closed",
        score.closed
    );

    let text = s.text.clone().unwrap();
    let dialog = ls.analyse(&samples, &Constraint::Dialog(text)).unwrap();
    assert!(text_used(&dialog), "{:?}", dialog.warnings);
    let score = score_analysis(s, &dialog, &dialog.cues(&rules, &set), set.rest(), true);
    assert_eq!(
        score.closed, 5,
        "with the text {} of 5 closed",
        score.closed
    );
    let (n, hit) = score.boundaries.unwrap();
    assert!(
        hit as f64 >= 0.7 * n as f64,
        "{hit} of {n} boundaries within 20 ms"
    );

    let wrong = ls
        .analyse(&samples, &Constraint::Dialog(other.text.clone().unwrap()))
        .unwrap();
    assert!(!text_used(&wrong), "another sentence's text was used");
}

/// The ten sentences of the voice the tests here hear (dr3-falk0).
fn falk0_sentences() -> Vec<mouthsync::timit_bench::Sentence> {
    let dir = common::shared().join("corpus/timit-dev");
    find_sentences(&dir)
        .unwrap()
        .into_iter()
        .filter(|s| s.speaker == "dr3-falk0")
        .collect()
}

/// The same voice's ten sentences without text: with each recognised phone's jaw weighed in,
/// the cues' openness follows the phones' (mean r 0.821, documented in docs/results.md, "A
/// known phone's jaw") far better than on the estimate alone (0.755), which is s1's
/// audio-to-visual map applied to another voice. On s1's own voice the estimate is trusted and
/// the labels carry no jaw.
#[test]
fn an_unheard_voice_opens_as_its_vowels_are_high_or_low() {
    let sentences = falk0_sentences();
    assert_eq!(sentences.len(), 10);
    let ls = LipSync::bundled().unwrap();
    let set = ShapeSet::default();
    let with_jaw = ShapeRules::default();
    let estimate_only = ShapeRules {
        phone_jaw: 0.0,
        ..with_jaw
    };
    let (mut r_jaw, mut r_estimate) = (0.0, 0.0);
    for s in &sentences {
        let samples = mouthsync_audio::load_16k(&s.audio).unwrap().samples;
        let a = ls.analyse(&samples, &Constraint::None).unwrap();
        assert!(a
            .frames
            .iter()
            .any(|f| f.evidence.label.is_some_and(|l| l.jaw.is_some())));
        let r = |rules: &ShapeRules| {
            score_analysis(s, &a, &a.cues(rules, &set), set.rest(), false).r / 10.0
        };
        r_jaw += r(&with_jaw);
        r_estimate += r(&estimate_only);
    }
    assert!(r_jaw >= 0.80, "mean r {r_jaw:.3} with the phones' jaw");
    assert!(
        r_jaw >= r_estimate + 0.04,
        "mean r {r_jaw:.3} with the jaw, {r_estimate:.3} on the estimate alone"
    );

    let own = common::shared().join("corpus/grid-s1");
    let id = "bbaf2n";
    let samples = mouthsync_audio::load_16k(&own.join(format!("audio/{id}.flac")))
        .unwrap()
        .samples;
    let a = ls
        .analyse(
            &samples,
            &Constraint::Dialog("bin blue at f two now".into()),
        )
        .unwrap();
    assert!(a.warnings.is_empty(), "{:?}", a.warnings);
    let labels: Vec<_> = a.frames.iter().filter_map(|f| f.evidence.label).collect();
    assert_eq!(labels.len(), a.frames.len());
    assert!(labels.iter().all(|l| l.jaw.is_none()));
}

/// `stream` on the same voice's ten sentences, each its own stream in 10 ms packets: with the
/// recogniser's live phones it closes the lips and follows the vowels as the offline analysis
/// does, far better than the AVAM's own phone loop (s1's 51 words), which the stream ran on
/// every voice before (docs/results.md, "Live phones on any voice").
#[test]
fn a_stream_of_an_unheard_voice_takes_the_recognisers_phones() {
    use mouthsync::lipsync::shapes::Cue;
    use mouthsync::lipsync::stream::{LipStream, StreamConfig};
    use mouthsync::lipsync::PhoneSource;
    use mouthsync::timit_bench::score_cues;
    let sentences = falk0_sentences();
    let set = ShapeSet::default();
    let cfg = StreamConfig::for_latency_ms(200.0).unwrap();
    let score = |ls: &LipSync| {
        let (mut closed, mut closures, mut open, mut vowels, mut r) = (0, 0, 0, 0, 0.0);
        for s in &sentences {
            let samples = mouthsync_audio::load_16k(&s.audio).unwrap().samples;
            let mut lip = LipStream::new(ls, cfg, ShapeRules::default(), set).unwrap();
            let mut frames = Vec::new();
            for p in samples.chunks(160) {
                frames.extend(lip.push(p).unwrap());
            }
            frames.extend(lip.finish().unwrap());
            let cues: Vec<Cue> = frames
                .chunk_by(|a, b| a.shape == b.shape)
                .map(|run| Cue {
                    start: run[0].time(),
                    end: run[run.len() - 1].time() + 0.01,
                    shape: run[0].shape,
                })
                .collect();
            let sc = score_cues(s, &cues, set.rest());
            (closed, closures) = (closed + sc.closed, closures + sc.closures);
            (open, vowels) = (open + sc.open, vowels + sc.vowels);
            r += sc.r / sentences.len() as f64;
        }
        (closed, closures, open, vowels, r)
    };
    let live = score(&LipSync::bundled().unwrap());
    let mut own_loop = LipSync::bundled().unwrap();
    own_loop.phone_source = PhoneSource::Avam;
    let before = score(&own_loop);
    eprintln!("live phones {live:?}, the AVAM's loop {before:?}");
    let (closed, closures, open, vowels, r) = live;
    assert!(
        closed * 10 >= closures * 8,
        "{closed} of {closures} closures closed"
    );
    assert!(
        open * 10 >= vowels * 8,
        "{open} of {vowels} open vowels open"
    );
    assert!(
        closed >= before.0 + 5,
        "{closed} closed against {}",
        before.0
    );
    assert!(
        r >= before.4 + 0.05,
        "mean r {r:.3} against {:.3}",
        before.4
    );
}
