//! AVPM training and Baum–Welch inversion on synthetic corpora with known visual means.

use mouthsync_models::avpm::synth::{SynthConfig, SynthSource};
use mouthsync_models::avpm::{self, Avpm, AvpmConfig};
use mouthsync_models::data::{AUDIO_DIM, VISUAL_DIM};
use mouthsync_models::invert::{invert, InvertOptions};
use mouthsync_models::Invert;
use mouthsync_models::{AvStructure, ModelError};

mod common;
use common::{mae, quiet, small_avpm_config};

fn source(context_effect: f64) -> SynthSource {
    SynthSource::new(SynthConfig {
        context_effect,
        ..SynthConfig::default()
    })
    .unwrap()
}

#[test]
fn inversion_recovers_state_visual_means() {
    let src = source(0.0);
    let train = src.corpus(120, 1);
    let test = src.corpus(10, 2);
    let model = avpm::train(&train.utterances, &small_avpm_config(), &quiet).unwrap();
    let opts = InvertOptions::default();
    let mut tot = 0.0;
    let mut base = 0.0;
    let mean = model.visual_global_mean();
    for (u, clean) in test.utterances.iter().zip(&test.clean_visual) {
        let inv = model.invert(&u.audio, u.n_frames, &opts).unwrap();
        assert_eq!(inv.visual.len(), u.n_frames * VISUAL_DIM);
        assert!(inv.iterations >= 1);
        // The likelihood never decreases (exact EM on the observation).
        assert!(!inv.reverted);
        for w in inv.log_likelihoods.windows(2) {
            assert!(
                w[1] >= w[0] - 1e-6 * w[0].abs(),
                "{:?}",
                inv.log_likelihoods
            );
        }
        tot += mae(&inv.visual, clean);
        let m: Vec<f32> = (0..u.n_frames)
            .flat_map(|_| mean.iter().map(|&x| x as f32))
            .collect();
        base += mae(&m, clean);
    }
    let (tot, base) = (tot / 10.0, base / 10.0);
    eprintln!("AVPM synthetic MAE {tot:.4} (global mean {base:.4})");
    // Visual means have sd 1 (MAE of the mean baseline ≈ 0.8); recovered within a few percent.
    assert!(base > 0.6, "baseline {base}");
    assert!(tot < 0.1, "inversion MAE {tot}");
}

#[test]
fn serde_round_trip_gives_identical_inversion() {
    let src = source(0.0);
    let train = src.corpus(60, 3);
    let model = avpm::train(&train.utterances, &small_avpm_config(), &quiet).unwrap();
    let bytes = postcard::to_allocvec(&model).unwrap();
    let back: Avpm = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back.hmm_set(), model.hmm_set());
    let u = &src.corpus(1, 9).utterances[0];
    let opts = InvertOptions::default();
    let a = model.invert(&u.audio, u.n_frames, &opts).unwrap();
    let b = back.invert(&u.audio, u.n_frames, &opts).unwrap();
    assert_eq!(a, b);
}

#[test]
fn training_is_deterministic() {
    let src = source(0.0);
    let train = src.corpus(40, 4);
    let a = avpm::train(&train.utterances, &small_avpm_config(), &quiet).unwrap();
    let b = avpm::train(&train.utterances, &small_avpm_config(), &quiet).unwrap();
    assert_eq!(a.hmm_set(), b.hmm_set());
}

#[test]
fn bad_input_gives_typed_errors() {
    let src = source(0.0);
    let train = src.corpus(30, 5);
    let model = avpm::train(&train.utterances, &small_avpm_config(), &quiet).unwrap();
    let opts = InvertOptions::default();
    let u = &train.utterances[0];
    // Zero frames.
    assert!(matches!(
        invert(&model, &[], 0, &opts),
        Err(ModelError::Invalid(_))
    ));
    // Wrong length.
    assert!(matches!(
        invert(&model, &u.audio[..u.audio.len() - 1], u.n_frames, &opts),
        Err(ModelError::Invalid(_))
    ));
    // NaN / inf audio.
    let mut bad = u.audio.clone();
    bad[AUDIO_DIM * 2 + 3] = f32::NAN;
    assert!(matches!(
        invert(&model, &bad, u.n_frames, &opts),
        Err(ModelError::Invalid(_))
    ));
    bad[AUDIO_DIM * 2 + 3] = f32::INFINITY;
    assert!(invert(&model, &bad, u.n_frames, &opts).is_err());
    // Bad options.
    let o = InvertOptions {
        beam: Some(-1.0),
        ..opts
    };
    assert!(invert(&model, &u.audio, u.n_frames, &o).is_err());
    let o = InvertOptions {
        tol: f64::NAN,
        ..opts
    };
    assert!(invert(&model, &u.audio, u.n_frames, &o).is_err());

    // Bad training data.
    assert!(matches!(
        avpm::train(&[], &small_avpm_config(), &quiet),
        Err(ModelError::NoData(_))
    ));
    let mut t = train.utterances.clone();
    t[3].visual[17] = f32::NAN;
    assert!(matches!(
        avpm::train(&t, &small_avpm_config(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let mut t = train.utterances.clone();
    t[2].audio.pop();
    assert!(matches!(
        avpm::train(&t, &small_avpm_config(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let mut t = train.utterances.clone();
    t[1].states[4] = (77, 0);
    assert!(matches!(
        avpm::train(&t, &small_avpm_config(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let mut t = train.utterances.clone();
    t[0].n_frames = 0;
    t[0].audio.clear();
    t[0].visual.clear();
    t[0].states.clear();
    assert!(matches!(
        avpm::train(&t, &small_avpm_config(), &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let cfg = AvpmConfig {
        n_mix: 0,
        ..small_avpm_config()
    };
    assert!(avpm::train(&train.utterances, &cfg, &quiet).is_err());
    // Corrupt serialised model.
    let bytes = postcard::to_allocvec(&model).unwrap();
    assert!(postcard::from_bytes::<Avpm>(&bytes[..bytes.len() / 2]).is_err());
}

#[test]
fn one_frame_and_short_utterances_do_not_panic() {
    let src = source(0.0);
    let train = src.corpus(30, 6);
    let model = avpm::train(&train.utterances, &small_avpm_config(), &quiet).unwrap();
    let u = &train.utterances[0];
    // 1 and 2 frames: shorter than any 3-state phone: no path, a typed error.
    for n in [1usize, 2] {
        let r = invert(
            &model,
            &u.audio[..n * AUDIO_DIM],
            n,
            &InvertOptions::default(),
        );
        assert!(r.is_err());
    }
    // 3 frames: one phone.
    let r = invert(
        &model,
        &u.audio[..3 * AUDIO_DIM],
        3,
        &InvertOptions::default(),
    )
    .unwrap();
    assert_eq!(r.visual.len(), 3 * VISUAL_DIM);
}
