//! Speaker normalisation on generated voices with known answers: a source–filter "voice" whose
//! formants and pitch are all scaled by `k` is heard by the VTLN search as warp `1/k`, CMVN
//! removes a channel's gain, and the causal CMVN of live input settles on the offline one.

use mouthsync::speaker::{self, WarpChoice};
use mouthsync_audio::{mfcc_0_d_a, MfccConfig};

/// Formant frequencies (Hz) of a few vowels (F1, F2, F3) and their bandwidths.
const VOWELS: [[f64; 3]; 6] = [
    [730.0, 1090.0, 2440.0],
    [270.0, 2290.0, 3010.0],
    [300.0, 870.0, 2240.0],
    [530.0, 1840.0, 2480.0],
    [570.0, 840.0, 2410.0],
    [660.0, 1720.0, 2410.0],
];
const BANDWIDTHS: [f64; 3] = [80.0, 100.0, 140.0];

/// `secs` of a voice with every formant, bandwidth and the pitch scaled by `k`: vowels of
/// 250 ms in a fixed pseudo-random order, a glottal pulse train through three resonators.
fn voice(k: f64, secs: f64, seed: u64) -> Vec<f32> {
    let fs = 16_000.0;
    let n = (secs * fs) as usize;
    let seg = (0.25 * fs) as usize;
    let mut out = Vec::with_capacity(n);
    let mut state = [[0.0f64; 2]; 3];
    let mut phase = 0.0f64;
    let mut rng = seed;
    let mut vowel = 0usize;
    for i in 0..n {
        if i % seg == 0 {
            rng = rng
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            vowel = (rng >> 33) as usize % VOWELS.len();
        }
        // Pitch 120 Hz with a slow vibrato, scaled by k.
        let f0 = k * (120.0 + 10.0 * (i as f64 / fs * 3.0).sin());
        phase += f0 / fs;
        let mut x = if phase >= 1.0 {
            phase -= 1.0;
            1.0
        } else {
            0.0
        };
        for (j, st) in state.iter_mut().enumerate() {
            let f = k * VOWELS[vowel][j];
            let b = k * BANDWIDTHS[j];
            let r = (-std::f64::consts::PI * b / fs).exp();
            let c = 2.0 * r * (2.0 * std::f64::consts::PI * f / fs).cos();
            let y = (1.0 - r) * x + c * st[0] - r * r * st[1];
            st[1] = st[0];
            st[0] = y;
            x = y;
        }
        out.push(x as f32);
    }
    let peak = out.iter().fold(0.0f32, |m, v| m.max(v.abs())).max(1e-9);
    out.iter().map(|v| 0.5 * v / peak).collect()
}

fn reference_norm() -> speaker::SpeakerNorm {
    let utts: Vec<Vec<f32>> = (0..6)
        .map(|s| {
            mfcc_0_d_a(&voice(1.0, 5.0, 100 + s), &MfccConfig::default())
                .expect("mfcc")
                .data
        })
        .collect();
    let raw: Vec<&[f32]> = utts.iter().map(|u| u.as_slice()).collect();
    speaker::train(&raw, true, true, 16).expect("train")
}

#[test]
fn the_warp_search_undoes_a_scaled_vocal_tract() {
    let norm = reference_norm();
    let warp_of = |k: f64| {
        let x = voice(k, 4.0, 7);
        let (a, gain) = norm.estimate_warp(&x).expect("search").expect("vtln");
        (a, gain)
    };
    let (a1, g1) = warp_of(1.0);
    assert!((a1 - 1.0).abs() <= 0.03, "reference voice: warp {a1}");
    assert!((0.0..0.5).contains(&g1), "gain {g1}");
    for k in [1.25, 1.12, 0.88] {
        let (a, gain) = warp_of(k);
        assert!(
            (a - 1.0 / k).abs() <= 0.05,
            "formants x{k}: warp {a}, expected {:.3}",
            1.0 / k
        );
        assert!(gain > 0.0, "formants x{k}: no gain ({gain})");
    }
}

#[test]
fn features_report_their_adaptation_and_cmvn_removes_a_gain() {
    let norm = reference_norm();
    let x = voice(1.2, 3.0, 11);
    let louder: Vec<f32> = x.iter().map(|v| v * 1.8).collect();
    let (a, ad) = norm.features(&x, WarpChoice::Auto).expect("features");
    let (b, bd) = norm.features(&louder, WarpChoice::Auto).expect("features");
    assert!(
        ad.estimated && ad.cmvn && (ad.warp - 1.0 / 1.2).abs() <= 0.05,
        "{ad:?}"
    );
    assert_eq!(ad.warp, bd.warp, "a gain changed the warp");
    // A gain is a constant offset of C0 (and nothing else): CMVN removes it.
    let worst = a
        .data
        .iter()
        .zip(&b.data)
        .fold(0.0f32, |m, (p, q)| m.max((p - q).abs()));
    assert!(worst < 1e-3, "gain left {worst} after CMVN");
    let (_, off) = norm.features(&x, WarpChoice::Off).expect("off");
    assert_eq!((off.warp, off.estimated), (1.0, false));
    let (_, fixed) = norm.features(&x, WarpChoice::Fixed(0.9)).expect("fixed");
    assert_eq!((fixed.warp, fixed.estimated), (0.9, false));
    // Without VTLN in the model, auto is no warp.
    let cmvn_only = speaker::SpeakerNorm {
        vtln: None,
        ..norm.clone()
    };
    let (_, c) = cmvn_only.features(&x, WarpChoice::Auto).expect("cmvn only");
    assert_eq!(c.warp, 1.0);
    // Input shorter than one analysis window is an error, not a panic, whatever the choice.
    for choice in [WarpChoice::Auto, WarpChoice::Off, WarpChoice::Fixed(0.9)] {
        assert!(norm.features(&x[..300], choice).is_err());
        assert!(norm.features(&[], choice).is_err());
    }
    assert_eq!(norm.estimate_warp(&x[..300]).unwrap(), None);
}

#[test]
fn the_running_cmvn_settles_on_the_offline_normalisation() {
    let norm = reference_norm();
    let x = voice(1.0, 12.0, 5);
    let (offline, _) = norm.features(&x, WarpChoice::Off).expect("offline");
    let mut raw = mfcc_0_d_a(&x, &MfccConfig::default()).expect("raw");
    let mut running = norm.running_cmvn().expect("running").expect("cmvn");
    running.normalise_all(&mut raw);
    // After the first few seconds the two agree closely (stationary input).
    let n = offline.n_frames();
    let mut se = 0.0f64;
    let mut count = 0.0;
    for t in n / 2..n {
        for (p, q) in offline.row(t).iter().zip(raw.row(t)) {
            se += f64::from(p - q).powi(2);
            count += 1.0;
        }
    }
    let rmse = (se / count).sqrt();
    assert!(
        rmse < 0.25,
        "running vs offline CMVN: rms difference {rmse}"
    );
}
