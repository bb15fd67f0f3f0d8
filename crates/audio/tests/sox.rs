//! Cross-checks against SoX without needing SoX: decoding of FLAC, Ogg Vorbis and MP3 files
//! that SoX wrote (committed fixtures, `tests/fixtures/README.md` has how they were made and
//! what SoX's own decoder reads in them), of 24-bit WAV written here, and our 44.1 -> 16 kHz
//! resampling (and the MFCCs computed from it) against SoX's `rate` effect on a GRID utterance.

mod common;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use common::{grid_flac, wav_int};
use mouthsync_audio::{decode_file, load_16k, mfcc_0_d_a, MfccConfig};

fn fixture(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name);
    assert!(p.is_file(), "fixture {} is missing", p.display());
    p
}

/// Amplitude of the `freq` component of `x` (least squares on sin/cos), over its middle half.
fn tone_amplitude(x: &[f32], rate: u32, freq: f64) -> f64 {
    let (a, b) = (x.len() / 4, 3 * x.len() / 4);
    let (mut s, mut c) = (0.0, 0.0);
    for (i, &v) in x.iter().enumerate().take(b).skip(a) {
        let ph = 2.0 * PI * freq * i as f64 / f64::from(rate);
        s += f64::from(v) * ph.sin();
        c += f64::from(v) * ph.cos();
    }
    2.0 * (s * s + c * c).sqrt() / (b - a) as f64
}

/// The 1 s, 44.1 kHz stereo, 1 kHz tone of amplitude 0.5 that the fixtures were made from,
/// as 24-bit integer PCM WAV.
fn tone24_wav() -> Vec<u8> {
    let ints: Vec<i32> = (0..44_100)
        .flat_map(|i| {
            let x = 0.5 * (2.0 * PI * 1000.0 * f64::from(i) / 44_100.0).sin();
            let v = (x * 8_388_608.0).round() as i32;
            [v, v]
        })
        .collect();
    wav_int(24, 2, 44_100, &ints)
}

#[test]
fn decodes_files_written_by_sox() {
    let dir = tempfile::tempdir().expect("tempdir");
    let wav24 = dir.path().join("tone24.wav");
    std::fs::write(&wav24, tone24_wav()).expect("write wav");
    // (file, samples per channel SoX's decoder gives, 1 kHz amplitude in SoX's decoding);
    // the 24-bit WAV is exact.
    let cases = [
        (fixture("tone.flac"), 44_100, 0.499_999_95),
        (wav24, 44_100, 0.5),
        (fixture("tone.ogg"), 44_100, 0.502_276_67),
        (fixture("tone.mp3"), 44_928, 0.475_069_06),
    ];
    for (path, sox_len, ref_amp) in cases {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let audio = decode_file(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(audio.sample_rate, 44_100, "{name}");
        let dur = audio.duration_secs();
        // MP3 without a gapless (LAME/Xing) tag keeps the encoder delay and padding.
        let tol = if name.ends_with(".mp3") { 0.06 } else { 0.001 };
        assert!((dur - 1.0).abs() <= tol, "{name}: duration {dur}");
        if !name.ends_with(".mp3") {
            assert_eq!(audio.samples.len(), sox_len, "{name}");
        } else {
            // Decoders may differ in how much of the priming and padding they drop.
            assert!(audio.samples.len().abs_diff(sox_len) <= 2304, "{name}");
        }
        let amp = tone_amplitude(&audio.samples, audio.sample_rate, 1000.0);
        eprintln!(
            "{name}: {} samples, 1 kHz amplitude {amp:.4} (sox's decoder: {ref_amp:.4})",
            audio.samples.len()
        );
        // Lossy encoders may change the level a little (LAME here: -0.4 dB); the reference is
        // what SoX's own decoder makes of the same file.
        assert!(
            (amp - ref_amp).abs() < 0.005,
            "{name}: amplitude {amp} vs {ref_amp}"
        );
        assert!((amp - 0.5).abs() < 0.05, "{name}: amplitude {amp}");
        if name == "tone24.wav" {
            // Written here: the samples are the tone itself, to 24-bit precision.
            let worst = audio
                .samples
                .iter()
                .enumerate()
                .map(|(i, &v)| {
                    let x = 0.5 * (2.0 * PI * 1000.0 * i as f64 / 44_100.0).sin();
                    (f64::from(v) - x).abs()
                })
                .fold(0.0, f64::max);
            assert!(worst < 1e-6, "{name}: a sample is {worst} off the tone");
        }
        if name == "tone.flac" {
            // Lossless (24-bit FLAC): the level is SoX's to the last digits.
            assert!(
                (amp - ref_amp).abs() < 1e-5,
                "{name}: amplitude {amp} vs {ref_amp}"
            );
        }
    }
}

#[test]
fn resampling_and_mfcc_agree_with_sox() {
    let src = grid_flac("bbaf2n");
    // SoX's `rate 16000` of the same file (16-bit, no dither; see tests/fixtures/README.md).
    let out = fixture("bbaf2n_sox16k.flac");
    let theirs = decode_file(Path::new(&out)).expect("decode sox output");
    let ours = load_16k(&src).expect("load_16k");
    assert_eq!(theirs.sample_rate, 16_000);
    let n = ours.samples.len().min(theirs.samples.len());
    assert!(ours.samples.len().abs_diff(theirs.samples.len()) <= 1);
    let m = 400;
    let (mut diff, mut sig) = (0.0f64, 0.0f64);
    for i in m..n - m {
        diff += (f64::from(ours.samples[i]) - f64::from(theirs.samples[i])).powi(2);
        sig += f64::from(ours.samples[i]).powi(2);
    }
    let rel = (diff / sig).sqrt();
    eprintln!("resampled signal vs sox: relative rms difference {rel:.2e}");
    // Both are linear-phase and aligned; they differ only in the transition band near 8 kHz.
    assert!(rel < 0.02, "relative rms difference {rel}");

    let cfg = MfccConfig::default();
    let a = mfcc_0_d_a(&ours.samples[..n], &cfg).expect("mfcc ours");
    let b = mfcc_0_d_a(&theirs.samples[..n], &cfg).expect("mfcc sox");
    assert_eq!(a.n_frames(), b.n_frames());
    for j in [0usize, 1, 5, 11, 12] {
        let (ca, cb) = (a.column(j), b.column(j));
        let mad = ca
            .iter()
            .zip(&cb)
            .map(|(x, y)| f64::from((x - y).abs()))
            .sum::<f64>()
            / ca.len() as f64;
        let spread = {
            let mean = ca.iter().map(|&v| f64::from(v)).sum::<f64>() / ca.len() as f64;
            (ca.iter()
                .map(|&v| (f64::from(v) - mean).powi(2))
                .sum::<f64>()
                / ca.len() as f64)
                .sqrt()
        };
        eprintln!("column {j}: mean |ours - sox| {mad:.4}, std {spread:.3}");
        assert!(mad < 0.1 * spread, "column {j}: {mad} vs spread {spread}");
    }
}
