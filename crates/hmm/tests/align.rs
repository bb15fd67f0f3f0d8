use mouthsync_hmm::synth::{SynthConfig, SynthCorpus, SynthUtterance};
use mouthsync_hmm::{
    train_aligner, AlignUtterance, Aligner, AlignerConfig, HmmError, PhoneLabel, Progress,
    WordSegment,
};
use std::sync::Mutex;

fn quick_config() -> AlignerConfig {
    AlignerConfig {
        max_mixtures: 2,
        first_stage_iterations: 4,
        iterations_per_stage: 2,
        ..Default::default()
    }
}

/// Boundary statistics: all internal phone boundaries, and only those inside
/// words (word boundaries are given to the aligner, so those are the real
/// test).
#[derive(Default, Debug)]
struct Acc {
    total: usize,
    within_2: usize,
    within_1: usize,
    inner_total: usize,
    inner_within_2: usize,
    uniform_inner_within_2: usize,
}

fn boundary_accuracy(aligner: &Aligner, utts: &[SynthUtterance]) -> Acc {
    let mut acc = Acc::default();
    for u in utts {
        let a = aligner.align_detailed(&u.utterance).unwrap();
        let t_len = u.utterance.n_frames();
        // Labels are contiguous and cover every frame.
        assert_eq!(a.states.first().unwrap().start, 0);
        assert_eq!(a.states.last().unwrap().end, t_len);
        for w in a.states.windows(2) {
            assert_eq!(w[0].end, w[1].start);
            assert!(w[0].start < w[0].end);
        }
        let seq: Vec<usize> = a.phones.iter().map(|p| p.phone).collect();
        let truth: Vec<usize> = u.phones.iter().map(|p| p.phone).collect();
        assert_eq!(seq, truth, "phone sequence follows the pronunciations");
        for (i, (p, q)) in a.phones.iter().zip(&u.phones).enumerate().skip(1) {
            let d = p.start.abs_diff(q.start);
            acc.total += 1;
            acc.within_2 += usize::from(d <= 2);
            acc.within_1 += usize::from(d <= 1);
            if u.phones[i - 1].segment == q.segment {
                acc.inner_total += 1;
                acc.inner_within_2 += usize::from(d <= 2);
                // Baseline: uniform split of the word into its phones.
                let seg = &u.utterance.segments[q.segment];
                let phones: Vec<_> = u.phones.iter().filter(|x| x.segment == q.segment).collect();
                let k = phones.iter().position(|x| x.start == q.start).unwrap();
                let b = seg.start + k * (seg.end - seg.start) / phones.len();
                acc.uniform_inner_within_2 += usize::from(b.abs_diff(q.start) <= 2);
            }
        }
    }
    acc
}

#[test]
fn recovers_known_phone_boundaries() {
    // 5 phones (0 = silence), 13 dims, 3 drifting states per phone; means
    // only 0.6 sd apart per dimension so a single frame is ambiguous.
    let mut corpus = SynthCorpus::new(SynthConfig {
        n_phones: 5,
        dim: 13,
        lexicon_size: 10,
        phones_per_word: (1, 3),
        words_per_utterance: (3, 6),
        phone_frames: (4, 18),
        mean_spread: 0.6,
        drift: 0.5,
        seed: 2024,
        ..Default::default()
    });
    let train = corpus.utterances(120);
    let test = corpus.utterances(30);
    let inputs: Vec<AlignUtterance> = train.iter().map(|u| u.utterance.clone()).collect();
    let t0 = std::time::Instant::now();
    let aligner = train_aligner(&inputs, 5, &AlignerConfig::default(), &|_| {}).unwrap();
    let secs = t0.elapsed().as_secs_f64();
    assert!(aligner.report.failed_utterances.is_empty());
    assert!(aligner.report.unseen_phones.is_empty());
    assert_eq!(aligner.hmms.emitter(0).unwrap().n_components(), 5);
    let tr = boundary_accuracy(&aligner, &train);
    let te = boundary_accuracy(&aligner, &test);
    let pct = |a: usize, b: usize| 100.0 * a as f64 / b as f64;
    eprintln!(
        "trained in {secs:.2}s; train: {} boundaries, {:.1}% within 2, {:.1}% within 1, \
         word-internal {:.1}% within 2 (uniform split: {:.1}%); held-out: {} boundaries, \
         {:.1}% within 2, {:.1}% within 1, word-internal {:.1}%",
        tr.total,
        pct(tr.within_2, tr.total),
        pct(tr.within_1, tr.total),
        pct(tr.inner_within_2, tr.inner_total),
        pct(tr.uniform_inner_within_2, tr.inner_total),
        te.total,
        pct(te.within_2, te.total),
        pct(te.within_1, te.total),
        pct(te.inner_within_2, te.inner_total),
    );
    for (name, a) in [("train", &tr), ("held-out", &te)] {
        assert!(
            a.inner_total > 100,
            "{name}: enough word-internal boundaries"
        );
        assert!(pct(a.within_2, a.total) > 95.0, "{name}: {a:?}");
        assert!(pct(a.inner_within_2, a.inner_total) > 95.0, "{name}: {a:?}");
        assert!(pct(a.within_1, a.total) > 85.0, "{name}: {a:?}");
        // The test is discriminative: a uniform split inside words fails it.
        assert!(
            pct(a.uniform_inner_within_2, a.inner_total) < 75.0,
            "{name}: {a:?}"
        );
    }
}

#[test]
fn picks_the_right_pronunciation() {
    let mut corpus = SynthCorpus::new(SynthConfig {
        n_phones: 6,
        dim: 13,
        lexicon_size: 8,
        phones_per_word: (2, 3),
        alternative_fraction: 0.5,
        seed: 77,
        ..Default::default()
    });
    assert!(
        corpus.lexicon.iter().any(|w| w.len() == 2),
        "lexicon has alternatives"
    );
    let train = corpus.utterances(100);
    let test = corpus.utterances(30);
    let inputs: Vec<AlignUtterance> = train.iter().map(|u| u.utterance.clone()).collect();
    let aligner = train_aligner(&inputs, 6, &quick_config(), &|_| {}).unwrap();
    // Training-time choices (HVite -a after the first stage).
    let choices = &aligner.report.pronunciation_choices;
    assert_eq!(choices.len(), train.len());
    let (mut right, mut multi) = (0, 0);
    for (c, u) in choices.iter().zip(&train) {
        for (k, seg) in u.utterance.segments.iter().enumerate() {
            if seg.pronunciations.len() > 1 {
                multi += 1;
                right += usize::from(c[k] == u.pronunciations[k]);
            }
        }
    }
    assert!(multi > 50, "enough ambiguous occurrences: {multi}");
    assert!(
        right as f64 / multi as f64 > 0.97,
        "training choices {right}/{multi}"
    );
    // Alignment of held-out utterances chooses the realised pronunciation.
    let (mut right, mut multi) = (0, 0);
    for u in &test {
        let a = aligner.align_detailed(&u.utterance).unwrap();
        for (k, seg) in u.utterance.segments.iter().enumerate() {
            if seg.pronunciations.len() > 1 {
                multi += 1;
                right += usize::from(a.pronunciations[k] == u.pronunciations[k]);
            }
        }
        let seq: Vec<usize> = a.phones.iter().map(|p| p.phone).collect();
        let truth: Vec<usize> = u.phones.iter().map(|p| p.phone).collect();
        if a.pronunciations == u.pronunciations {
            assert_eq!(seq, truth);
        }
    }
    assert!(multi > 10);
    assert_eq!(
        right, multi,
        "held-out pronunciation choices {right}/{multi}"
    );
}

fn tiny_corpus(seed: u64, n: usize) -> Vec<SynthUtterance> {
    SynthCorpus::new(SynthConfig {
        n_phones: 4,
        dim: 5,
        seed,
        ..Default::default()
    })
    .utterances(n)
}

#[test]
fn short_segments_are_relaxed_not_fatal() {
    let mut utts: Vec<AlignUtterance> = tiny_corpus(5, 20)
        .into_iter()
        .map(|u| u.utterance)
        .collect();
    // Squeeze a word boundary so that a 2-phone word gets only 2 frames,
    // and add a zero-length short pause.
    let u = &mut utts[0];
    let seg = &mut u.segments[1];
    seg.pronunciations = vec![vec![1, 2]];
    let new_end = seg.start + 2;
    let old_end = seg.end;
    seg.end = new_end;
    u.segments[2].start = new_end;
    let _ = old_end;
    u.segments.insert(
        3,
        WordSegment {
            start: u.segments[2].end,
            end: u.segments[2].end,
            pronunciations: vec![vec![3]],
        },
    );
    let aligner = train_aligner(&utts, 4, &quick_config(), &|_| {}).unwrap();
    assert!(
        aligner.report.relaxed_segments >= 2,
        "{}",
        aligner.report.relaxed_segments
    );
    let a = aligner.align_detailed(&utts[0]).unwrap();
    assert!(a.relaxed_segments >= 2);
    assert_eq!(a.states.first().unwrap().start, 0);
    assert_eq!(a.states.last().unwrap().end, utts[0].n_frames());
    for w in a.states.windows(2) {
        assert_eq!(w[0].end, w[1].start);
    }
    // Each phone lasts at least 3 frames (3 states, no skips).
    assert!(a.phones.iter().all(|p: &PhoneLabel| p.end - p.start >= 3));
}

#[test]
fn impossible_utterance_is_skipped_in_training_and_an_error_in_alignment() {
    let mut utts: Vec<AlignUtterance> = tiny_corpus(6, 15)
        .into_iter()
        .map(|u| u.utterance)
        .collect();
    // 4 frames for sil + a 3-phone word: fewer than 12 frames needed.
    let dim = utts[0].dim;
    utts.push(AlignUtterance {
        features: utts[0].features[..4 * dim].to_vec(),
        dim,
        segments: vec![
            WordSegment {
                start: 0,
                end: 2,
                pronunciations: vec![vec![0]],
            },
            WordSegment {
                start: 2,
                end: 4,
                pronunciations: vec![vec![1, 2, 3]],
            },
        ],
    });
    let aligner = train_aligner(&utts, 4, &quick_config(), &|_| {}).unwrap();
    assert_eq!(aligner.report.failed_utterances, vec![15]);
    let err = aligner.align(&utts[15]).unwrap_err();
    assert!(err.is_no_path(), "{err:?}");
}

#[test]
fn unseen_phones_and_bad_input() {
    let utts: Vec<AlignUtterance> = tiny_corpus(8, 10)
        .into_iter()
        .map(|u| u.utterance)
        .collect();
    // 7 phones declared, only 0..4 used.
    let aligner = train_aligner(&utts, 7, &quick_config(), &|_| {}).unwrap();
    assert_eq!(aligner.report.unseen_phones, vec![4, 5, 6]);
    assert!(aligner.align(&utts[0]).is_ok());
    // An utterance that uses an unseen phone still aligns (flat-start model).
    let mut u = utts[1].clone();
    u.segments[1].pronunciations = vec![vec![5]];
    let labels = aligner.align(&u).unwrap();
    assert!(labels.iter().any(|l| l.phone == 5));

    let mut nan = utts.clone();
    let d = nan[3].dim;
    nan[3].features[17 * d + 1] = f32::NAN;
    match train_aligner(&nan, 4, &quick_config(), &|_| {}) {
        Err(HmmError::Utterance {
            utterance: 3,
            source,
        }) => {
            assert!(
                matches!(
                    *source,
                    HmmError::NonFinite {
                        frame: 17,
                        index: 1,
                        ..
                    }
                ),
                "{source:?}"
            )
        }
        other => panic!("expected NaN error, got {other:?}"),
    }
    assert!(matches!(
        aligner.align(&nan[3]),
        Err(HmmError::NonFinite { frame: 17, .. })
    ));

    let mut bad = utts.clone();
    bad[2].segments[1].pronunciations = vec![vec![9]];
    assert!(train_aligner(&bad, 4, &quick_config(), &|_| {}).is_err());
    let mut bad = utts.clone();
    bad[2].segments[1].end = 100_000;
    assert!(train_aligner(&bad, 4, &quick_config(), &|_| {}).is_err());
    let mut bad = utts.clone();
    bad[2].dim += 1;
    assert!(train_aligner(&bad, 4, &quick_config(), &|_| {}).is_err());
    assert!(train_aligner(&[], 4, &quick_config(), &|_| {}).is_err());
    assert!(train_aligner(&utts, 0, &quick_config(), &|_| {}).is_err());
}

#[test]
fn progress_is_reported_and_training_is_deterministic() {
    let utts: Vec<AlignUtterance> = tiny_corpus(9, 12)
        .into_iter()
        .map(|u| u.utterance)
        .collect();
    let seen: Mutex<Vec<Progress>> = Mutex::new(Vec::new());
    let cb = |p: &Progress| seen.lock().unwrap().push(p.clone());
    let a = train_aligner(&utts, 4, &quick_config(), &cb).unwrap();
    let seen = seen.into_inner().unwrap();
    assert_eq!(seen.len(), seen.last().unwrap().total_steps);
    assert!(seen.windows(2).all(|w| w[1].step == w[0].step + 1));
    assert_eq!(seen, a.report.history);
    // A different thread count gives bitwise the same models.
    let b = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| train_aligner(&utts, 4, &quick_config(), &|_| {}).unwrap());
    assert_eq!(a.hmms, b.hmms);
    // Serialisation round trip.
    let bytes = postcard::to_allocvec(&a).unwrap();
    let back: Aligner = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back, a);
    assert_eq!(back.align(&utts[0]).unwrap(), a.align(&utts[0]).unwrap());
}
