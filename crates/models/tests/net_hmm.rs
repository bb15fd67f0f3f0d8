//! The HMM systems with the AVAM's visual family (network-mean CLG per emitter) on a synthetic
//! corpus whose lips follow the audio within every state through an even function, which the
//! joint Gaussians of the paper's family cannot carry.

use mouthsync_models::avpm;
use mouthsync_models::avpm::synth::{SynthConfig, SynthSource};
use mouthsync_models::avtm::{self, AvtmConfig};
use mouthsync_models::clg::RegressionConfig;
use mouthsync_models::data::{AvUtterance, AUDIO_DIM, VISUAL_DIM};
use mouthsync_models::invert::{invert, Init, InvertOptions};
use mouthsync_models::net_hmm::{AvpmNet, AvtmNet, JointHmm, NetHmm};
use mouthsync_models::network::{AudioVisualNet, NetworkConfig};
use mouthsync_models::{AvStructure, Invert};

mod common;
use common::{quiet, small_avpm_config};

/// The synthetic corpus with `v_d += |a_{d mod 39}|` added to every frame (and to the
/// clean truth).
fn coupled(src: &SynthSource, n: usize, seed: u64) -> (Vec<AvUtterance>, Vec<Vec<f32>>) {
    let mut c = src.corpus(n, seed);
    for (u, clean) in c.utterances.iter_mut().zip(&mut c.clean_visual) {
        for t in 0..u.n_frames {
            for d in 0..VISUAL_DIM {
                let add = u.audio[t * AUDIO_DIM + d % AUDIO_DIM].abs();
                u.visual[t * VISUAL_DIM + d] += add;
                clean[t * VISUAL_DIM + d] += add;
            }
        }
    }
    (c.utterances, c.clean_visual)
}

/// Mean absolute error of the audio-only estimate (the shipped inversion: zero iterations).
fn audio_only_error<S: AvStructure>(m: &S, test: &[AvUtterance], clean: &[Vec<f32>]) -> f64 {
    let opts = InvertOptions {
        max_iters: 0,
        ..Default::default()
    };
    let mut e = 0.0;
    let mut n = 0usize;
    for (u, c) in test.iter().zip(clean) {
        let inv = m
            .invert_with(&u.audio, u.n_frames, Init::AudioOnly, &opts)
            .unwrap();
        e += inv
            .visual
            .iter()
            .zip(c)
            .map(|(a, b)| (a - b).abs() as f64)
            .sum::<f64>();
        n += c.len();
    }
    e / n as f64
}

#[test]
fn the_network_family_carries_what_joint_gaussians_cannot_and_keeps_em_monotone() {
    let src = SynthSource::new(SynthConfig {
        phones: vec![0, 6, 17, 28],
        context_effect: 0.3,
        ..SynthConfig::default()
    })
    .unwrap();
    let (train, _) = coupled(&src, 160, 41);
    let (test, clean) = coupled(&src, 8, 42);
    let cfg = common::small_network_stream();
    let net = AudioVisualNet::train(&train, cfg.network.as_ref().unwrap(), &quiet).unwrap();
    let paper = avpm::train(&train, &small_avpm_config(), &quiet).unwrap();
    let with_net: AvpmNet = NetHmm::fit(paper.clone(), net.clone(), &cfg, &train).unwrap();
    // Every training frame is labelled with an emitter of the phone loop, and every state of
    // the four phones (and silence) has the frames to own a correction.
    assert!(train
        .iter()
        .all(|u| paper.label_emitters(u).iter().all(Option::is_some)));
    assert_eq!(
        with_net.n_own_corrections(),
        5 * 3,
        "{}",
        with_net.n_own_corrections()
    );
    let (e_paper, e_net) = (
        audio_only_error(&paper, &test, &clean),
        audio_only_error(&with_net, &test, &clean),
    );
    let e_alone = {
        let mut e = 0.0;
        let mut n = 0usize;
        for (u, c) in test.iter().zip(&clean) {
            let p = net.predict(&u.audio, u.n_frames);
            e += p
                .iter()
                .zip(c)
                .map(|(a, &b)| (a - b as f64).abs())
                .sum::<f64>();
            n += c.len();
        }
        e / n as f64
    };
    eprintln!(
        "audio-only MAE: joint Gaussians {e_paper:.4}, network-mean CLG {e_net:.4}, network alone {e_alone:.4}"
    );
    assert!(e_net < 0.7 * e_paper, "{e_net} vs {e_paper}");
    // The per-state corrections refine the shared network's mean, they do not spoil it.
    assert!(
        e_net < 1.02 * e_alone,
        "{e_net} vs the network alone {e_alone}"
    );

    // Eq. 8 with the CLG never lowers the likelihood (exact inference), from either start.
    let exact = InvertOptions {
        max_iters: 6,
        tol: 0.0,
        beam: None,
        smooth: false,
    };
    for u in &test[..2] {
        for init in [Init::GlobalMean, Init::AudioOnly] {
            let inv = with_net
                .invert_with(&u.audio, u.n_frames, init, &exact)
                .unwrap();
            assert!(!inv.reverted && inv.iterations >= 1, "{inv:?}");
            for w in inv.log_likelihoods.windows(2) {
                assert!(
                    w[1] >= w[0] - 1e-9 * w[0].abs(),
                    "{:?}",
                    inv.log_likelihoods
                );
            }
        }
    }

    // The file form gives the same model back.
    let back: AvpmNet = postcard::from_bytes(&postcard::to_allocvec(&with_net).unwrap()).unwrap();
    let u = &test[0];
    assert_eq!(
        invert(&back, &u.audio, u.n_frames, &exact).unwrap(),
        invert(&with_net, &u.audio, u.n_frames, &exact).unwrap()
    );

    // The triphone network takes the same family on its tied states.
    let tc = AvtmConfig {
        avpm: small_avpm_config(),
        min_triphone: 8,
        min_biphone: 8,
        map_tau: 5.0,
        ..AvtmConfig::default()
    };
    let tri = avtm::train_from(&paper, &train, &tc, &quiet).unwrap();
    let labelled = train
        .iter()
        .flat_map(|u| tri.label_emitters(u))
        .filter(Option::is_some)
        .count();
    let frames: usize = train.iter().map(|u| u.n_frames).sum();
    assert!(labelled * 100 >= frames * 99, "{labelled} of {frames}");
    let tri_net: AvtmNet = NetHmm::fit(tri.clone(), net, &cfg, &train).unwrap();
    assert!(
        tri_net.n_own_corrections() > 15,
        "{}",
        tri_net.n_own_corrections()
    );
    let (e_tri, e_tri_net) = (
        audio_only_error(&tri, &test, &clean),
        audio_only_error(&tri_net, &test, &clean),
    );
    eprintln!("AVTM audio-only MAE: joint Gaussians {e_tri:.4}, network-mean CLG {e_tri_net:.4}");
    assert!(e_tri_net < 0.7 * e_tri, "{e_tri_net} vs {e_tri}");
}

/// A network trained with other settings than the stream's is refused, and so is a stream
/// without a network.
#[test]
fn mismatched_settings_are_refused() {
    let src = SynthSource::new(SynthConfig {
        phones: vec![0, 6],
        ..SynthConfig::default()
    })
    .unwrap();
    let (train, _) = coupled(&src, 30, 5);
    let cfg = common::small_network_stream();
    let net = AudioVisualNet::train(&train, cfg.network.as_ref().unwrap(), &quiet).unwrap();
    let paper = avpm::train(&train, &small_avpm_config(), &quiet).unwrap();
    let other = RegressionConfig {
        network: Some(NetworkConfig {
            members: 1,
            ..cfg.network.clone().unwrap()
        }),
        ..cfg.clone()
    };
    assert!(NetHmm::fit(paper.clone(), net.clone(), &other, &train).is_err());
    let linear = RegressionConfig {
        network: None,
        ..cfg
    };
    assert!(NetHmm::fit(paper, net, &linear, &train).is_err());
}
