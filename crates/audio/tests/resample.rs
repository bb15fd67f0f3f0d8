//! Resampling: frequency, amplitude, phase (no delay), length, anti-aliasing, errors.

mod common;

use std::f64::consts::PI;

use mouthsync_audio::{resample, resample_samples, resampled_len, Audio, AudioError};

fn sine(n: usize, rate: u32, freq: f64, amp: f64, phase: f64) -> Vec<f32> {
    (0..n)
        .map(|i| (amp * (2.0 * PI * freq * i as f64 / f64::from(rate) + phase).sin()) as f32)
        .collect()
}

fn rms(x: &[f32]) -> f64 {
    (x.iter().map(|&v| f64::from(v).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
}

/// Max |out - ideal| over the interior (away from the clip edges, where the band-limited
/// resampler sees the implicit zeros outside the clip).
fn max_interior_error(out: &[f32], ideal: &[f32], margin: usize) -> f64 {
    out[margin..out.len() - margin]
        .iter()
        .zip(&ideal[margin..])
        .map(|(&a, &b)| (f64::from(a) - f64::from(b)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn sine_44k1_to_16k_keeps_frequency_amplitude_phase_and_length() {
    let n = 3 * 44_100;
    let input = Audio::new(sine(n, 44_100, 1000.0, 0.5, 0.3), 44_100);
    let out = resample(&input, 16_000).expect("resample");
    assert_eq!(out.sample_rate, 16_000);
    assert_eq!(out.samples.len(), 48_000);
    // The output must be the same continuous sine sampled at 16 kHz: right frequency, right
    // amplitude and no delay (a delay of even one sample would give an error of ~0.19).
    let ideal = sine(48_000, 16_000, 1000.0, 0.5, 0.3);
    let err = max_interior_error(&out.samples, &ideal, 200);
    assert!(err < 1e-4, "max interior error {err}");
    assert!((rms(&out.samples[200..47_800]) - 0.5 / 2f64.sqrt()).abs() < 1e-3);
}

#[test]
fn other_rate_pairs_are_aligned() {
    for (from, to, f) in [
        (8_000u32, 16_000u32, 700.0),
        (48_000, 16_000, 3000.0),
        (22_050, 16_000, 1234.0),
        (16_000, 44_100, 5000.0),
        (16_000, 8_000, 1000.0),
        (11_025, 16_000, 2000.0),
    ] {
        let n = from as usize; // 1 s
        let out = resample_samples(&sine(n, from, f, 0.7, 1.1), from, to).expect("resample");
        assert_eq!(out.len(), to as usize, "{from}->{to} length");
        let ideal = sine(to as usize, to, f, 0.7, 1.1);
        let err = max_interior_error(&out, &ideal, to as usize / 40);
        assert!(err < 1e-3, "{from}->{to}: max interior error {err}");
    }
}

#[test]
fn content_above_target_nyquist_is_removed() {
    // 10 kHz at 44.1 kHz would alias to 6 kHz at 16 kHz without a proper low-pass filter.
    let out = resample_samples(&sine(44_100, 44_100, 10_000.0, 0.8, 0.0), 44_100, 16_000)
        .expect("resample");
    let level = rms(&out[400..out.len() - 400]);
    assert!(level < 1e-3, "aliased 10 kHz tone left at rms {level}");
    // While 6.5 kHz (in band) survives with its amplitude.
    let out = resample_samples(&sine(44_100, 44_100, 6_500.0, 0.8, 0.0), 44_100, 16_000)
        .expect("resample");
    let level = rms(&out[400..out.len() - 400]);
    assert!(
        (level - 0.8 / 2f64.sqrt()).abs() < 0.01,
        "6.5 kHz rms {level}"
    );
}

#[test]
fn lengths_follow_rounding_rule() {
    for n in [
        0usize, 1, 2, 3, 10, 99, 441, 442, 1000, 4410, 12_345, 44_101,
    ] {
        let want = ((n as f64) * 16_000.0 / 44_100.0).round() as usize;
        assert_eq!(resampled_len(n, 44_100, 16_000), want, "n = {n}");
        let x: Vec<f32> = (0..n).map(|i| (i as f32 * 0.1).sin()).collect();
        let y = resample_samples(&x, 44_100, 16_000).expect("resample");
        assert_eq!(y.len(), want, "resampled length for n = {n}");
    }
    assert_eq!(resampled_len(3, 2, 1), 2); // 1.5 rounds up
    assert_eq!(resampled_len(5, 4, 1), 1); // 1.25 rounds down
}

#[test]
fn equal_rates_are_identity() {
    let x = common::test_signal(1234, 16_000);
    let a = Audio::new(x.clone(), 16_000);
    assert_eq!(resample(&a, 16_000).expect("identity").samples, x);
}

#[test]
fn bad_rates_and_samples_are_errors() {
    let x = vec![0.0f32; 100];
    for (from, to) in [
        (0u32, 16_000u32),
        (16_000, 0),
        (3_999, 16_000),
        (16_000, 100),
        (u32::MAX, 16_000),
    ] {
        let e = resample_samples(&x, from, to).expect_err("bad rate");
        assert!(
            matches!(e, AudioError::UnsupportedSampleRate { .. }),
            "{from}->{to}: {e:?}"
        );
    }
    let mut y = x.clone();
    y[5] = f32::NAN;
    let e = resample_samples(&y, 44_100, 16_000).expect_err("nan");
    assert!(matches!(e, AudioError::NonFinite { index: 5, .. }), "{e:?}");
}

/// Pushed in pieces of any size (shorter and longer than its FFT block), the chunked
/// resampler gives exactly what resampling the whole signal gives, for every length class.
#[test]
fn chunked_resampling_equals_whole_resampling() {
    let mut rng = common::Lcg(7);
    for (from, to) in [
        (44_100u32, 16_000u32),
        (48_000, 16_000),
        (8_000, 16_000),
        (16_000, 16_000),
    ] {
        for n in [1usize, 399, 4410, 44_100 + 17] {
            let x = common::test_signal(n, from);
            let whole = resample_samples(&x, from, to).unwrap();
            let mut r = mouthsync_audio::ChunkedResampler::new(from, to).unwrap();
            let mut out = Vec::new();
            let mut at = 0;
            while at < n {
                let k = (1 + rng.next_usize(3000)).min(n - at);
                r.push(&x[at..at + k], &mut out).unwrap();
                at += k;
            }
            r.finish(&mut out).unwrap();
            assert_eq!(out, whole, "{from} -> {to} Hz, {n} samples");
            assert_eq!(out.len(), resampled_len(n, from, to));
        }
    }
}

/// Decoding a file straight to 16 kHz gives the samples of decoding it at its own rate and
/// resampling, stereo and beyond-full-scale float included (the warning too).
#[test]
fn decoding_to_16k_equals_decoding_then_resampling() {
    let n = 44_100 * 2 + 5;
    let left = common::test_signal(n, 44_100);
    let interleaved: Vec<i32> = left
        .iter()
        .enumerate()
        .flat_map(|(i, &l)| {
            let r = if i % 3 == 0 { -l } else { 0.5 * l };
            [(l * 20_000.0) as i32, (r * 20_000.0) as i32]
        })
        .collect();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let int_path = dir.join("stereo.wav");
    std::fs::write(&int_path, common::wav_int(16, 2, 44_100, &interleaved)).unwrap();
    let loud: Vec<f32> = left.iter().map(|&x| 8.0 * x).collect();
    let float_path = dir.join("loud.wav");
    std::fs::write(&float_path, common::wav_f32(1, 48_000, &loud)).unwrap();
    for p in [&int_path, &float_path] {
        let direct = mouthsync_audio::load_16k(p).unwrap();
        let two_step = resample(&mouthsync_audio::decode_file(p).unwrap(), 16_000).unwrap();
        assert_eq!(direct.sample_rate, 16_000);
        assert_eq!(direct.samples.len(), two_step.samples.len());
        assert_eq!(direct.warnings, two_step.warnings, "{}", p.display());
        let worst = direct
            .samples
            .iter()
            .zip(&two_step.samples)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        // Equal for integer PCM; scaling after rather than before resampling rounds differently.
        let allowed = if p == &int_path { 0.0 } else { 1e-6 };
        assert!(worst <= allowed, "{}: {worst}", p.display());
    }
}
