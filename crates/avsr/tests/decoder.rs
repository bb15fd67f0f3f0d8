//! Grammar decoding: a synthetic recogniser that must decode exactly, and a small real
//! audio-only GRID recogniser on clean audio.

mod common;

use mouthsync_audio::{MfccConfig, MfccExtractor};
use mouthsync_avsr::data::{load_utterances, read_ids, word_spec, LabelSource, Utterance};
use mouthsync_avsr::experiment::{evenly_spaced, grid_lexicon, score_set};
use mouthsync_avsr::lexicon::{phone_id, SIL, SP};
use mouthsync_avsr::model::{
    refine_embedded, train_from_labels, EmbeddedConfig, EmissionTable, LabelledFeatures,
    StreamEmissions, StreamTrainConfig,
};
use mouthsync_avsr::{align, Lexicon, WordDecoder};
use mouthsync_hmm::rng::SplitMix64;
use mouthsync_hmm::UtteranceSpec;

fn ph(n: &str) -> usize {
    phone_id(n).unwrap()
}

/// A synthetic 3-dimensional stream: the state (phone p, state s) emits around
/// (p, s, p + s) · 2 with unit noise; returns features and frame labels of a phone sequence
/// with the given state durations.
fn synth(phones: &[usize], rng: &mut SplitMix64, dur: usize) -> (Vec<f32>, Vec<(u16, u8)>) {
    let mut f = Vec::new();
    let mut st = Vec::new();
    for &p in phones {
        for s in 0..3 {
            let d = dur + rng.range(0, 3);
            for _ in 0..d {
                let e = mouthsync_avsr::model::emitter_of(p, s);
                let c = [(e % 7) as f64, (e / 7) as f64, ((e * 3) % 5) as f64];
                for v in c {
                    f.push((2.0 * v + 0.3 * rng.normal()) as f32);
                }
                st.push((p as u16, s as u8));
            }
        }
    }
    (f, st)
}

#[test]
fn synthetic_grammar_decodes_exactly() {
    let lex = Lexicon::from_entries([
        ("bin", vec![vec![ph("B"), ph("IH"), ph("N")]]),
        ("lay", vec![vec![ph("L"), ph("EY")]]),
        ("blue", vec![vec![ph("B"), ph("L"), ph("UW")]]),
        ("red", vec![vec![ph("R"), ph("EH"), ph("D")]]),
        ("now", vec![vec![ph("N"), ph("AW")]]),
        ("soon", vec![vec![ph("S"), ph("UW"), ph("N")]]),
    ])
    .unwrap();
    let sentence = |ws: &[&str], sp: bool| -> Vec<usize> {
        let mut p = vec![SIL];
        for (i, w) in ws.iter().enumerate() {
            if sp && i == 1 {
                p.push(SP);
            }
            p.extend(lex.pronunciations(w).unwrap()[0].iter());
        }
        p.push(SIL);
        p
    };
    let mut rng = SplitMix64::new(5);
    let mut train = Vec::new();
    for a in ["bin", "lay"] {
        for b in ["blue", "red"] {
            for c in ["now", "soon"] {
                for k in 0..3 {
                    train.push(synth(&sentence(&[a, b, c], k == 1), &mut rng, 3));
                }
            }
        }
    }
    let lab: Vec<LabelledFeatures<'_>> = train
        .iter()
        .map(|(f, s)| LabelledFeatures {
            features: f,
            states: s,
        })
        .collect();
    let cfg = StreamTrainConfig {
        mixtures: 2,
        ..Default::default()
    };
    let stream = train_from_labels(&lab, 3, &cfg).unwrap();
    let slots: Vec<Vec<String>> = vec![
        vec!["bin".into(), "lay".into()],
        vec!["blue".into(), "red".into()],
        vec!["now".into(), "soon".into()],
    ];
    let dec = WordDecoder::build(&stream.hmms, &lex, &slots, Some(SIL), Some(SP)).unwrap();
    assert_eq!(dec.n_word_instances(), 6);
    for (words, sp, sil) in [
        (["lay", "red", "soon"], false, true),
        (["bin", "blue", "now"], true, true),
        (["lay", "blue", "now"], false, false),
    ] {
        let mut phones = sentence(&words, sp);
        if !sil {
            phones.retain(|&p| p != SIL);
        }
        let (f, _) = synth(&phones, &mut rng, 4);
        let table = EmissionTable::compute(&stream.hmms, &f).unwrap();
        let d = dec.decode(&StreamEmissions::audio_only(&table)).unwrap();
        assert_eq!(d.words, words.to_vec(), "sp {sp} sil {sil}");
        assert!(d.log_likelihood.is_finite());
    }
}

#[test]
fn small_clean_audio_only_grid_recogniser() {
    let (corpus, lexp) = (common::corpus_dir(), common::lexicon_path());
    let cmudict = Lexicon::load(&lexp).unwrap();
    // Labels from a uniform segmentation of the align files refined by Baum–Welch (flat start):
    // the same everywhere, no prepared store needed.
    let all_ids = read_ids(&corpus.join("ids.txt")).unwrap();
    let test_ids = evenly_spaced(&all_ids, 8);
    let rest: Vec<String> = all_ids
        .iter()
        .filter(|i| !test_ids.contains(i))
        .cloned()
        .collect();
    let train_ids = evenly_spaced(&rest, 100);
    let base_lex = grid_lexicon(&cmudict, &[]).unwrap();
    let (labels, iterations) = (LabelSource::Uniform(base_lex.clone()), 5);
    let train = load_utterances(&corpus, &train_ids, &labels).unwrap();
    let test = load_utterances(&corpus, &test_ids, &labels).unwrap();
    let train_r: Vec<&Utterance> = train.iter().collect();
    let lex = grid_lexicon(&cmudict, &train_r).unwrap();
    // "a" is the letter name.
    assert_eq!(lex.pronunciations("a").unwrap(), &[vec![ph("EY")]]);
    let ex = MfccExtractor::new(MfccConfig::default()).unwrap();
    let feats: Vec<Vec<f32>> = train
        .iter()
        .map(|u| ex.mfcc_0_d_a(&u.samples).unwrap().data)
        .collect();
    let lab: Vec<LabelledFeatures<'_>> = train
        .iter()
        .zip(&feats)
        .map(|(u, f)| LabelledFeatures {
            features: f,
            states: &u.states,
        })
        .collect();
    let mut stream = train_from_labels(&lab, 39, &StreamTrainConfig::default()).unwrap();
    let specs: Vec<UtteranceSpec> = train
        .iter()
        .map(|u| word_spec(&u.align, &base_lex).unwrap())
        .collect();
    let fr: Vec<&[f32]> = feats.iter().map(|f| f.as_slice()).collect();
    let rep = refine_embedded(
        &mut stream,
        &fr,
        &specs,
        &EmbeddedConfig {
            iterations,
            ..Default::default()
        },
    )
    .unwrap();
    let ll = &rep.log_likelihood_per_frame;
    assert!(ll.windows(2).all(|w| w[1] >= w[0] - 1e-6), "{ll:?}");
    let dec = WordDecoder::grid(&stream.hmms, &lex).unwrap();
    let tables: Vec<EmissionTable> = test
        .iter()
        .map(|u| {
            EmissionTable::compute(&stream.hmms, &ex.mfcc_0_d_a(&u.samples).unwrap().data).unwrap()
        })
        .collect();
    let test_r: Vec<&Utterance> = test.iter().collect();
    let counts = score_set(&dec, &test_r, &tables, None, 0.0).unwrap();
    eprintln!("{}", counts.hresults_line());
    assert_eq!(counts.n, 48);
    // Every hypothesis is a grammatical 6-word sentence.
    for (u, t) in test.iter().zip(&tables) {
        let d = dec.decode(&StreamEmissions::audio_only(t)).unwrap();
        assert_eq!(d.words.len(), 6, "{}: {:?}", u.id, d.words);
        let c = align(&u.words, &d.words);
        eprintln!(
            "{}: ref {:?} hyp {:?} errors {}",
            u.id,
            u.words,
            d.words,
            c.errors()
        );
    }
    let wer = counts.wer().unwrap();
    assert!(wer < 25.0, "WER {wer}");
}
