//! AVTM: context-dependent models and the context-consistent network, on synthetic data whose
//! visual part depends on the phone's neighbours while the audio does not.

use mouthsync_models::avpm::synth::{SynthConfig, SynthSource};
use mouthsync_models::avpm::{self, AvpmConfig};
use mouthsync_models::avtm::{self, Avtm, AvtmConfig, Context, NodeSet};
use mouthsync_models::data::VISUAL_DIM;
use mouthsync_models::invert::{Init, InvertOptions};
use mouthsync_models::Invert;
use mouthsync_models::ModelError;

mod common;
use common::{mae, quiet, small_avpm_config};

fn cfgs() -> (AvpmConfig, AvtmConfig) {
    let p = small_avpm_config();
    let t = AvtmConfig {
        avpm: p,
        min_triphone: 8,
        min_biphone: 8,
        map_tau: 5.0,
        ..AvtmConfig::default()
    };
    (p, t)
}

#[test]
fn avtm_beats_avpm_when_visual_depends_on_context() {
    let src = SynthSource::new(SynthConfig {
        phones: vec![0, 6, 17, 28],
        context_effect: 0.5,
        ..SynthConfig::default()
    })
    .unwrap();
    let train = src.corpus(300, 11);
    let test = src.corpus(12, 12);
    let (pc, tc) = cfgs();
    let mono = avpm::train(&train.utterances, &pc, &quiet).unwrap();
    let tri = avtm::train_from(&mono, &train.utterances, &tc, &quiet).unwrap();
    let mc = tri.model_counts();
    eprintln!("{mc:?}, {} nodes", tri.n_nodes());
    assert!(mc.triphones > 20, "{mc:?}");
    assert_eq!(mc.monophones, 5); // 4 phones + sil
                                  // The context-dependent models are named HTK-style and resolved by context.
    let aa_b = tri.resolve(6, 0, 17);
    assert!(matches!(tri.contexts()[aa_b], Context::Tri(6, 0, 17)));
    assert_eq!(tri.hmm_set().models()[aa_b].name, "B-AA+IY");
    for init in [Init::GlobalMean, Init::AudioOnly] {
        let opts = InvertOptions::default();
        let (mut ep, mut et) = (0.0, 0.0);
        for (u, clean) in test.utterances.iter().zip(&test.clean_visual) {
            let a = mono.invert_with(&u.audio, u.n_frames, init, &opts).unwrap();
            let b = tri.invert_with(&u.audio, u.n_frames, init, &opts).unwrap();
            assert!(!a.reverted && !b.reverted);
            for w in b.log_likelihoods.windows(2) {
                assert!(w[1] >= w[0] - 1e-6 * w[0].abs(), "{:?}", b.log_likelihoods);
            }
            assert_eq!(b.visual.len(), u.n_frames * VISUAL_DIM);
            ep += mae(&a.visual, clean);
            et += mae(&b.visual, clean);
        }
        let (ep, et) = (ep / 12.0, et / 12.0);
        eprintln!("{init:?}: AVPM MAE {ep:.4}, AVTM MAE {et:.4}");
        match init {
            // From the global mean the sharp context-dependent visual Gaussians make the visual
            // term dominate the first E-step (see `Init`); the AVTM is still better.
            Init::GlobalMean => assert!(et < 0.9 * ep, "AVTM {et} not better than AVPM {ep}"),
            Init::AudioOnly => {
                assert!(et < 0.5 * ep, "AVTM {et} not better than AVPM {ep}");
                assert!(et < 0.12, "AVTM {et}");
            }
        }
    }
}

#[test]
fn avtm_serde_round_trip_and_network_options() {
    let src = SynthSource::new(SynthConfig {
        context_effect: 0.3,
        ..SynthConfig::default()
    })
    .unwrap();
    let train = src.corpus(80, 21);
    let (_, tc) = cfgs();
    let mut m = avtm::train(&train.utterances, &tc, &quiet).unwrap();
    let bytes = postcard::to_allocvec(&m).unwrap();
    let back: Avtm = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back.hmm_set(), m.hmm_set());
    assert_eq!(back.n_nodes(), m.n_nodes());
    let u = &src.corpus(1, 22).utterances[0];
    let opts = InvertOptions::default();
    let a = m.invert(&u.audio, u.n_frames, &opts).unwrap();
    let b = back.invert(&u.audio, u.n_frames, &opts).unwrap();
    assert_eq!(a, b);
    // The consistent node set contains the seen one.
    let seen = m.n_nodes();
    let (_, net) = m.network();
    m.set_network(NodeSet::Consistent, net).unwrap();
    assert!(m.n_nodes() >= seen);
    m.invert(&u.audio, u.n_frames, &opts).unwrap();
    let mut bad = net;
    bad.lm_scale = f64::NAN;
    assert!(m.set_network(NodeSet::Seen, bad).is_err());
    // Truncated bytes.
    assert!(postcard::from_bytes::<Avtm>(&bytes[..bytes.len() - 7]).is_err());
}

#[test]
fn avtm_bad_input() {
    let src = SynthSource::new(SynthConfig::default()).unwrap();
    let train = src.corpus(30, 31);
    let (_, tc) = cfgs();
    assert!(matches!(
        avtm::train(&[], &tc, &quiet),
        Err(ModelError::NoData(_))
    ));
    let mut t = train.utterances.clone();
    t[5].audio[3] = f32::NAN;
    assert!(matches!(
        avtm::train(&t, &tc, &quiet),
        Err(ModelError::BadUtterance { .. })
    ));
    let bad = AvtmConfig {
        map_tau: -1.0,
        ..tc
    };
    assert!(avtm::train(&train.utterances, &bad, &quiet).is_err());
    let m = avtm::train(&train.utterances, &tc, &quiet).unwrap();
    let u = &train.utterances[0];
    let opts = InvertOptions::default();
    assert!(m.invert(&[], 0, &opts).is_err());
    assert!(m.invert(&u.audio, u.n_frames + 1, &opts).is_err());
    let mut a = u.audio.clone();
    a[0] = f32::NEG_INFINITY;
    assert!(m.invert(&a, u.n_frames, &opts).is_err());
    assert!(m
        .invert_with(&a, u.n_frames, Init::AudioOnly, &opts)
        .is_err());
}
