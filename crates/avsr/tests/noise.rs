//! Babble construction and mixing at a target SNR.

mod common;

use mouthsync_avsr::noise::{add_noise_at_snr, babble_from_sources, power, snr_db, BabblePool};
use mouthsync_avsr::AvsrError;
use mouthsync_hmm::rng::SplitMix64;
use std::sync::Arc;

fn speechlike(seed: u64, n: usize) -> Vec<f32> {
    // Bursts of a noisy harmonic signal separated by silence (like GRID: quiet edges).
    let mut r = SplitMix64::new(seed);
    (0..n)
        .map(|i| {
            let t = i as f32 / 16000.0;
            let env = if i > n / 4 && i < 3 * n / 4 {
                1.0
            } else {
                0.01
            };
            env * (0.3 * (2.0 * std::f32::consts::PI * 180.0 * t).sin() + 0.1 * r.normal() as f32)
        })
        .collect()
}

#[test]
fn mixture_has_the_target_snr_within_a_tenth_of_a_db() {
    let speech = speechlike(1, 48_000);
    let sources: Vec<Arc<Vec<f32>>> = (0..40)
        .map(|k| Arc::new(speechlike(100 + k, 30_000 + 997 * k as usize)))
        .collect();
    let ids: Vec<String> = (0..40).map(|k| format!("u{k}")).collect();
    let pool = BabblePool::new(ids, sources, 32, 7).unwrap();
    for snr in [30.0, 28.0, 25.0, 23.0, 20.0, 15.0, 10.0, 0.0, -5.0] {
        let mix = pool.corrupt("target", &speech, snr).unwrap();
        assert_eq!(mix.len(), speech.len());
        let noise: Vec<f32> = mix.iter().zip(&speech).map(|(m, s)| m - s).collect();
        let measured = snr_db(&speech, &noise).unwrap();
        assert!(
            (measured - snr).abs() < 0.1,
            "target {snr}, measured {measured}"
        );
    }
}

#[test]
fn babble_leaves_out_the_target_and_is_deterministic() {
    let ids: Vec<String> = (0..40).map(|k| format!("u{k}")).collect();
    let sources: Vec<Arc<Vec<f32>>> = (0..40).map(|k| Arc::new(speechlike(k, 20_000))).collect();
    let pool = BabblePool::new(ids.clone(), sources, 32, 11).unwrap();
    for id in &ids {
        let chosen = pool.source_ids(id);
        assert_eq!(chosen.len(), 32);
        assert!(!chosen.contains(&id.as_str()), "{id} in its own babble");
        let mut uniq = chosen.clone();
        uniq.sort();
        uniq.dedup();
        assert_eq!(uniq.len(), 32, "sources repeat");
    }
    let a = pool.babble("u3", 50_000).unwrap();
    let b = pool.babble("u3", 50_000).unwrap();
    assert_eq!(a, b);
    let c = pool.babble("u4", 50_000).unwrap();
    assert_ne!(a, c);
    // 32 unit-RMS, roughly independent talkers: power near 32 (certainly well above 1).
    let p = power(&a);
    assert!(p > 8.0 && p < 128.0, "babble power {p}");
    // Looping: longer than every source, and no long run of zeros.
    assert!(a.windows(4000).all(|w| w.iter().any(|&v| v != 0.0)));
}

#[test]
fn each_source_is_level_normalised() {
    let loud: Vec<f32> = (0..1000)
        .map(|i| if i % 2 == 0 { 10.0 } else { -10.0 })
        .collect();
    let quiet: Vec<f32> = (0..1000)
        .map(|i| if i % 2 == 0 { 0.1 } else { -0.1 })
        .collect();
    let a = babble_from_sources(&[&loud], &[0], 1000).unwrap();
    let b = babble_from_sources(&[&quiet], &[0], 1000).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-5);
    }
    assert!((power(&a) - 1.0).abs() < 1e-6);
    // Circular read from the offset, looped past the end.
    let ramp: Vec<f32> = vec![1.0, 2.0, 3.0];
    let r = babble_from_sources(&[&ramp], &[2], 5).unwrap();
    let g = 1.0 / ((1.0f32 + 4.0 + 9.0) / 3.0).sqrt();
    let expect = [3.0, 1.0, 2.0, 3.0, 1.0].map(|v| v * g);
    for (x, y) in r.iter().zip(&expect) {
        assert!((x - y).abs() < 1e-6, "{r:?}");
    }
}

#[test]
fn bad_mixing_input_is_a_typed_error() {
    let s = speechlike(3, 1000);
    let n = speechlike(4, 1000);
    assert!(matches!(
        add_noise_at_snr(&vec![0.0; 1000], &n, 10.0),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(matches!(
        add_noise_at_snr(&s, &vec![0.0; 1000], 10.0),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(matches!(
        add_noise_at_snr(&s, &n[..500], 10.0),
        Err(AvsrError::Mismatch { .. })
    ));
    assert!(matches!(
        add_noise_at_snr(&s, &n, f64::NAN),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(matches!(
        snr_db(&s, &n[..10]),
        Err(AvsrError::Mismatch { .. })
    ));
    assert!(babble_from_sources(&[&[0.0f32; 10][..]], &[0], 10).is_err());
    let ids: Vec<String> = (0..5).map(|k| format!("u{k}")).collect();
    let srcs: Vec<Arc<Vec<f32>>> = (0..5).map(|k| Arc::new(speechlike(k, 100))).collect();
    assert!(matches!(
        BabblePool::new(ids.clone(), srcs.clone(), 5, 0),
        Err(AvsrError::InvalidParameter(_))
    ));
    assert!(matches!(
        BabblePool::new(ids[..4].to_vec(), srcs, 2, 0),
        Err(AvsrError::Mismatch { .. })
    ));
}

#[test]
fn real_grid_babble_at_10_db() {
    let corpus = common::corpus_dir();
    let ids: Vec<String> = std::fs::read_to_string(corpus.join("ids.txt"))
        .unwrap()
        .lines()
        .take(34)
        .map(str::to_string)
        .collect();
    let audio: Vec<Arc<Vec<f32>>> = ids
        .iter()
        .map(|id| {
            let a = mouthsync_audio::load_16k(&corpus.join("audio").join(format!("{id}.flac")))
                .unwrap();
            Arc::new(a.samples)
        })
        .collect();
    let pool = BabblePool::new(ids.clone(), audio.clone(), 32, 1).unwrap();
    let target = &ids[0];
    assert!(!pool.source_ids(target).contains(&target.as_str()));
    let mix = pool.corrupt(target, &audio[0], 10.0).unwrap();
    let noise: Vec<f32> = mix
        .iter()
        .zip(audio[0].iter())
        .map(|(m, s)| m - s)
        .collect();
    let measured = snr_db(&audio[0], &noise).unwrap();
    assert!((measured - 10.0).abs() < 0.1, "measured {measured}");
}
