//! MFCC_0_D_A against a by-hand implementation of HTK's formulas, frame counts, regression
//! (deltas), streaming equality, errors and speed.

mod common;

use mouthsync_data::AUDIO_DIM;
use std::f64::consts::PI;

use common::{test_signal, Lcg};
use mouthsync_audio::{
    append_dynamics, deltas, mfcc_0_d_a, mfcc_0_d_a_audio, static_cepstra, Audio, AudioError,
    DeltaStream, Features, MfccConfig, MfccExtractor, MfccStream, C0_COLUMN,
};

/// HTK's MFCC_0 static vector `[c1..c12, c0]` for one 400-sample window at 16 kHz, written out
/// plainly from the HTK Book / HSigP.c formulas: naive DFT, explicit triangular filters.
fn reference_statics(window: &[f32]) -> (Vec<f64>, Vec<f64>) {
    let n = 400;
    let nfft = 512;
    let m = 26;
    let sr = 16_000.0;
    assert_eq!(window.len(), n);

    // 16-bit units.
    let mut s: Vec<f64> = window.iter().map(|&v| f64::from(v) * 32768.0).collect();
    // Pre-emphasis, HTK order (last sample first) and first-sample rule.
    for i in (1..n).rev() {
        s[i] -= 0.97 * s[i - 1];
    }
    s[0] *= 1.0 - 0.97;
    // Hamming.
    for (i, v) in s.iter_mut().enumerate() {
        *v *= 0.54 - 0.46 * (2.0 * PI * i as f64 / (n - 1) as f64).cos();
    }
    // Magnitude of the 512-point DFT (zero padded), bins 0..=256.
    let mag: Vec<f64> = (0..=nfft / 2)
        .map(|k| {
            let (mut re, mut im) = (0.0, 0.0);
            for (t, &v) in s.iter().enumerate() {
                let a = -2.0 * PI * (k * t) as f64 / nfft as f64;
                re += v * a.cos();
                im += v * a.sin();
            }
            (re * re + im * im).sqrt()
        })
        .collect();
    // Triangular mel filters: 28 equally spaced mel points from mel(0) to mel(8000); filter j
    // (1..=26) rises from point j-1 to j and falls to j+1. Bins 1..=255 (no DC, no Nyquist).
    let mel = |f: f64| 1127.0 * (1.0 + f / 700.0).ln();
    let mhi = mel(sr / 2.0);
    let c: Vec<f64> = (0..=m + 1)
        .map(|j| j as f64 * mhi / (m + 1) as f64)
        .collect();
    let mut fbank = vec![0.0; m];
    for (j, fb) in fbank.iter_mut().enumerate() {
        let j = j + 1;
        for (k, &mk_mag) in mag.iter().enumerate().take(nfft / 2).skip(1) {
            let mk = mel(k as f64 * sr / nfft as f64);
            let w = if mk > c[j - 1] && mk <= c[j] {
                (mk - c[j - 1]) / (c[j] - c[j - 1])
            } else if mk > c[j] && mk <= c[j + 1] {
                (c[j + 1] - mk) / (c[j + 1] - c[j])
            } else {
                0.0
            };
            *fb += w * mk_mag;
        }
    }
    let logfb: Vec<f64> = fbank.iter().map(|&x| x.max(1.0).ln()).collect();
    // DCT with sqrt(2/M), lifter 22, then C0.
    let norm = (2.0 / m as f64).sqrt();
    let mut out = Vec::new();
    for i in 1..=12 {
        let mut ci = 0.0;
        for (j, &f) in logfb.iter().enumerate() {
            ci += f * (PI * i as f64 * (j as f64 + 0.5) / m as f64).cos();
        }
        ci *= norm;
        ci *= 1.0 + 11.0 * (PI * i as f64 / 22.0).sin();
        out.push(ci);
    }
    out.push(norm * logfb.iter().sum::<f64>());
    (out, logfb)
}

fn assert_close(got: f64, want: f64, rel: f64, what: &str) {
    let tol = rel * want.abs().max(1.0);
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (tol {tol})"
    );
}

#[test]
fn frames_match_by_hand_htk_computation() {
    let x = test_signal(8000, 16_000);
    let cfg = MfccConfig::default();
    let feats = mfcc_0_d_a(&x, &cfg).expect("mfcc");
    assert_eq!(feats.dim, AUDIO_DIM);
    assert_eq!(feats.n_frames(), (8000 - 400) / 160 + 1);
    let extractor = MfccExtractor::new(cfg).expect("extractor");

    let last = feats.n_frames() - 1;
    for t in [0usize, 1, 7, 23, last] {
        let window = &x[t * 160..t * 160 + 400];
        let (want, want_fb) = reference_statics(window);
        let row = feats.row(t);
        for j in 0..13 {
            assert_close(
                f64::from(row[j]),
                want[j],
                1e-4,
                &format!("frame {t} static {j}"),
            );
        }
        let fb = extractor.log_filterbank(window).expect("fbank");
        for (j, (&g, &w)) in fb.iter().zip(&want_fb).enumerate() {
            assert_close(g, w, 1e-6, &format!("frame {t} log fbank {j}"));
        }
    }
    // The signal has energy everywhere, so none of the checks above is trivially zero.
    assert!(feats.column(C0_COLUMN).iter().all(|&c0| c0 > 50.0));

    // Deltas and accelerations of frame 10 and of the edge frames, from the statics by hand.
    let stat = |t: isize, j: usize| -> f64 {
        let t = t.clamp(0, last as isize) as usize;
        f64::from(feats.row(t)[j])
    };
    let delta = |t: isize, j: usize| -> f64 {
        (1.0 * (stat(t + 1, j) - stat(t - 1, j)) + 2.0 * (stat(t + 2, j) - stat(t - 2, j))) / 10.0
    };
    for t in [0isize, 1, 10, last as isize - 1, last as isize] {
        for j in 0..13 {
            let d = delta(t, j);
            let td = t.clamp(0, last as isize);
            let dd = |u: isize| delta(u.clamp(0, last as isize), j);
            let a = (1.0 * (dd(td + 1) - dd(td - 1)) + 2.0 * (dd(td + 2) - dd(td - 2))) / 10.0;
            let row = feats.row(t as usize);
            assert_close(
                f64::from(row[13 + j]),
                d,
                1e-4,
                &format!("frame {t} delta {j}"),
            );
            assert_close(
                f64::from(row[26 + j]),
                a,
                1e-4,
                &format!("frame {t} accel {j}"),
            );
        }
    }
}

#[test]
fn static_frame_api_agrees_with_batch() {
    let x = test_signal(4000, 16_000);
    let cfg = MfccConfig::default();
    let ex = MfccExtractor::new(cfg.clone()).expect("extractor");
    let stat = static_cepstra(&x, &cfg).expect("statics");
    assert_eq!(stat.dim, 13);
    let f = ex.frame(&x[160 * 5..160 * 5 + 400]).expect("frame");
    assert_eq!(f.as_slice(), stat.row(5));
    let full = ex.mfcc_0_d_a(&x).expect("full");
    for t in 0..stat.n_frames() {
        assert_eq!(&full.row(t)[..13], stat.row(t));
    }
}

#[test]
fn band_limits_at_zero_and_nyquist_equal_the_default() {
    let x = test_signal(3000, 16_000);
    let a = mfcc_0_d_a(&x, &MfccConfig::default()).expect("default");
    let cfg = MfccConfig {
        lo_freq: Some(0.0),
        hi_freq: Some(8000.0),
        ..MfccConfig::default()
    };
    let b = mfcc_0_d_a(&x, &cfg).expect("explicit band");
    assert_eq!(a, b);
    // A narrower band changes the features.
    let cfg = MfccConfig {
        lo_freq: Some(300.0),
        hi_freq: Some(3400.0),
        ..MfccConfig::default()
    };
    let c = mfcc_0_d_a(&x, &cfg).expect("telephone band");
    assert_ne!(a, c);
    assert!(c.data.iter().all(|v| v.is_finite()));
}

#[test]
fn silence_hits_the_log_floor() {
    let feats = mfcc_0_d_a(&vec![0.0; 1600], &MfccConfig::default()).expect("silence");
    assert_eq!(feats.n_frames(), 8);
    // Every channel is floored at 1.0, log(1) = 0, so all cepstra and C0 are 0.
    assert!(feats.data.iter().all(|&v| v == 0.0), "{:?}", feats.row(0));
}

#[test]
fn frame_count_formula_and_too_short_error() {
    let cfg = MfccConfig::default();
    let ex = MfccExtractor::new(cfg.clone()).expect("extractor");
    for n in [
        400usize, 401, 559, 560, 561, 719, 720, 16_000, 47_999, 48_000,
    ] {
        let x = test_signal(n, 16_000);
        let f = ex.static_cepstra(&x).expect("frames");
        assert_eq!(f.n_frames(), (n - 400) / 160 + 1, "n = {n}");
        assert_eq!(cfg.num_frames(n), (n - 400) / 160 + 1);
    }
    assert_eq!(cfg.num_frames(400), 1);
    assert_eq!(cfg.num_frames(559), 1);
    assert_eq!(cfg.num_frames(560), 2);
    assert_eq!(cfg.num_frames(48_000), 298);
    for n in [0usize, 1, 160, 399] {
        let e = ex.mfcc_0_d_a(&vec![0.1; n]).expect_err("too short");
        match e {
            AudioError::TooShort {
                samples, needed, ..
            } => {
                assert_eq!(samples, n);
                assert_eq!(needed, 400);
            }
            other => panic!("n = {n}: {other:?}"),
        }
        assert_eq!(cfg.num_frames(n), 0);
    }
    let e = ex.mfcc_0_d_a(&[0.0; 399]).expect_err("too short");
    assert!(e.to_string().contains("too short"), "{e}");
}

#[test]
fn nan_rate_and_config_errors() {
    let mut x = test_signal(2000, 16_000);
    x[1234] = f32::NAN;
    let e = mfcc_0_d_a(&x, &MfccConfig::default()).expect_err("nan");
    assert!(
        matches!(e, AudioError::NonFinite { index: 1234, .. }),
        "{e:?}"
    );
    x[1234] = f32::NEG_INFINITY;
    assert!(mfcc_0_d_a(&x, &MfccConfig::default()).is_err());

    let audio = Audio::new(test_signal(2000, 44_100), 44_100);
    let e = mfcc_0_d_a_audio(&audio, &MfccConfig::default()).expect_err("wrong rate");
    assert!(
        matches!(e, AudioError::SampleRateMismatch { actual: 44_100, .. }),
        "{e:?}"
    );

    let d = MfccConfig::default();
    let bad = [
        MfccConfig {
            num_ceps: 27,
            ..d.clone()
        },
        MfccConfig {
            num_chans: 1,
            ..d.clone()
        },
        MfccConfig {
            frame_shift: 0,
            ..d.clone()
        },
        MfccConfig {
            frame_shift: 401,
            ..d.clone()
        },
        MfccConfig {
            window_size: 1,
            ..d.clone()
        },
        MfccConfig {
            fft_size: Some(500),
            ..d.clone()
        },
        MfccConfig {
            fft_size: Some(256),
            ..d.clone()
        },
        MfccConfig {
            pre_emph: 1.5,
            ..d.clone()
        },
        MfccConfig {
            pre_emph: f64::NAN,
            ..d.clone()
        },
        MfccConfig {
            hi_freq: Some(9000.0),
            ..d.clone()
        },
        MfccConfig {
            lo_freq: Some(4000.0),
            hi_freq: Some(3000.0),
            ..d.clone()
        },
        MfccConfig {
            delta_window: 0,
            ..d.clone()
        },
        MfccConfig {
            sample_rate: 0,
            ..d.clone()
        },
        MfccConfig {
            input_scale: 0.0,
            ..d.clone()
        },
    ];
    for cfg in bad {
        assert!(MfccExtractor::new(cfg.clone()).is_err(), "accepted {cfg:?}");
    }
}

#[test]
fn delta_of_linear_ramp_is_its_slope_with_replicated_edges() {
    // Column j = a_j + b_j * t.
    let n = 20;
    let slopes = [1.0f32, -0.5, 3.0];
    let mut f = Features::new(3);
    for t in 0..n {
        let row: Vec<f32> = slopes
            .iter()
            .enumerate()
            .map(|(j, &b)| j as f32 * 10.0 + b * t as f32)
            .collect();
        f.push_row(&row).expect("row");
    }
    let d = deltas(&f, 2).expect("deltas");
    assert_eq!(d.n_frames(), n);
    for t in 2..n - 2 {
        for (j, &b) in slopes.iter().enumerate() {
            assert!(
                (d.row(t)[j] - b).abs() < 1e-5,
                "t {t} j {j}: {}",
                d.row(t)[j]
            );
        }
    }
    // Edges with the first/last frame replicated:
    // t=0: (1*(x1-x0) + 2*(x2-x0))/10 = 0.5 b; t=1: (1*(x2-x0) + 2*(x3-x0))/10 = 0.8 b.
    for (j, &b) in slopes.iter().enumerate() {
        assert!((d.row(0)[j] - 0.5 * b).abs() < 1e-5);
        assert!((d.row(1)[j] - 0.8 * b).abs() < 1e-5);
        assert!((d.row(n - 1)[j] - 0.5 * b).abs() < 1e-5);
        assert!((d.row(n - 2)[j] - 0.8 * b).abs() < 1e-5);
    }
    // Window 1: plain central difference / 2.
    let d1 = deltas(&f, 1).expect("deltas w1");
    assert!((d1.row(5)[2] - 3.0).abs() < 1e-5);
    assert!((d1.row(0)[2] - 1.5).abs() < 1e-5);
    // Accelerations of a ramp vanish in the interior.
    let full = append_dynamics(&f, 2, 2).expect("dynamics");
    assert_eq!(full.dim, 9);
    for t in 4..n - 4 {
        for j in 6..9 {
            assert!(full.row(t)[j].abs() < 1e-5, "accel t {t}");
        }
    }
    assert!(
        full.row(0)[6].abs() > 0.01,
        "edge acceleration should be non-zero"
    );
}

#[test]
fn deltas_of_constant_short_and_empty_sequences() {
    let f = Features::from_rows(&[[2.0f32, -1.0]; 7]).expect("rows");
    assert!(deltas(&f, 2).expect("d").data.iter().all(|&v| v == 0.0));
    let one = Features::from_rows(&[[5.0f32, 6.0]]).expect("rows");
    let d = deltas(&one, 2).expect("d");
    assert_eq!(d.data, vec![0.0, 0.0]);
    // Two frames: both deltas are (1 + 2) * (x1 - x0) / 10.
    let two = Features::from_rows(&[[0.0f32], [1.0]]).expect("rows");
    let d = deltas(&two, 2).expect("d");
    assert!((d.row(0)[0] - 0.3).abs() < 1e-6 && (d.row(1)[0] - 0.3).abs() < 1e-6);
    assert!(deltas(&Features::new(4), 2).expect("empty").is_empty());
    assert!(deltas(&f, 0).is_err());
}

#[test]
fn streamed_frames_equal_batch_frames() {
    let x = test_signal(16_000 * 2 + 123, 16_000);
    let cfg = MfccConfig::default();
    let batch_static = static_cepstra(&x, &cfg).expect("batch");
    let batch_full = mfcc_0_d_a(&x, &cfg).expect("batch full");

    for seed in [1u64, 2, 3] {
        let mut rng = Lcg(seed);
        let mut stream = MfccStream::new(cfg.clone()).expect("stream");
        let mut dstream = DeltaStream::for_config(&cfg).expect("delta stream");
        let mut statics = Features::new(13);
        let mut full = Features::new(39);
        let mut pos = 0;
        while pos < x.len() {
            let len = match rng.next_usize(4) {
                0 => 0,
                1 => 1 + rng.next_usize(5),
                2 => rng.next_usize(200),
                _ => rng.next_usize(1500),
            }
            .min(x.len() - pos);
            let new = stream.push(&x[pos..pos + len]).expect("push");
            pos += len;
            statics.extend(&new).expect("extend");
            let done = dstream.push(&new).expect("delta push");
            full.extend(&done).expect("extend full");
            // Frames come out as soon as their window is complete, no later.
            assert_eq!(stream.frames_emitted(), cfg.num_frames(pos));
            // Full frames lag the statics by delta_window + acc_window frames.
            assert_eq!(
                dstream.frames_emitted(),
                stream.frames_emitted().saturating_sub(4)
            );
        }
        full.extend(&dstream.finish()).expect("finish");
        assert_eq!(statics, batch_static, "seed {seed}: statics differ");
        assert_eq!(full, batch_full, "seed {seed}: full frames differ");
    }
}

#[test]
fn stream_rejects_nan_without_losing_state() {
    let x = test_signal(3000, 16_000);
    let cfg = MfccConfig::default();
    let mut s = MfccStream::new(cfg.clone()).expect("stream");
    let mut out = s.push(&x[..1000]).expect("push");
    let mut bad = x[1000..1100].to_vec();
    bad[10] = f32::NAN;
    let e = s.push(&bad).expect_err("nan");
    assert!(
        matches!(e, AudioError::NonFinite { index: 1010, .. }),
        "{e:?}"
    );
    out.extend(&s.push(&x[1000..]).expect("push"))
        .expect("extend");
    assert_eq!(out, static_cepstra(&x, &cfg).expect("batch"));
    // Short utterance through DeltaStream: fewer frames than the look-ahead.
    let mut d = DeltaStream::for_config(&cfg).expect("d");
    let st = static_cepstra(&x[..700], &cfg).expect("statics");
    assert_eq!(st.n_frames(), 2);
    assert!(d.push(&st).expect("push").is_empty());
    let mut f = d.finish();
    assert_eq!(f.n_frames(), 2);
    assert_eq!(f, append_dynamics(&st, 2, 2).expect("dyn"));
    assert!(f.push_row(&[0.0; 3]).is_err());
}

#[test]
fn three_seconds_take_well_under_ten_milliseconds() {
    let x = test_signal(48_000, 16_000);
    let ex = MfccExtractor::new(MfccConfig::default()).expect("extractor");
    let _ = ex.mfcc_0_d_a(&x).expect("warm up");
    let mut times = Vec::new();
    for _ in 0..21 {
        let t0 = std::time::Instant::now();
        let f = ex.mfcc_0_d_a(&x).expect("mfcc");
        times.push(t0.elapsed());
        assert_eq!(f.n_frames(), 298);
    }
    times.sort();
    let median = times[times.len() / 2];
    eprintln!(
        "MFCC_0_D_A of 3 s (298 frames): median {median:?}, min {:?}",
        times[0]
    );
    if !cfg!(debug_assertions) {
        assert!(median.as_secs_f64() < 0.010, "too slow: {median:?}");
    }
}
