//! Optional cross-checks against SoX, run only when `sox` is on the PATH (it is not required):
//! decoding of MP3/Ogg Vorbis/FLAC/24-bit WAV files that SoX writes, and our 44.1 -> 16 kHz
//! resampling (and the MFCCs computed from it) against SoX's `rate` effect.

mod common;

use std::f64::consts::PI;
use std::path::Path;
use std::process::Command;

use common::grid_flac;
use mouthsync_audio::{decode_file, load_16k, mfcc_0_d_a, MfccConfig};

fn sox(args: &[&str]) -> bool {
    match Command::new("sox").args(args).output() {
        Ok(out) if out.status.success() => true,
        Ok(out) => {
            eprintln!(
                "sox {args:?} failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            false
        }
        Err(_) => false,
    }
}

fn have_sox() -> bool {
    let ok = Command::new("sox")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!("skipping: sox not available");
    }
    ok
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

#[test]
fn decodes_files_written_by_sox() {
    if !have_sox() {
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let wav = dir.path().join("tone.wav");
    let wav_s = wav.to_str().expect("utf8 path");
    assert!(sox(&[
        "-n", "-r", "44100", "-c", "2", wav_s, "synth", "1.0", "sine", "1000", "vol", "0.5"
    ]));
    for (name, extra) in [
        ("tone.flac", &[][..]),
        ("tone24.wav", &["-b", "24"][..]),
        ("tone.ogg", &[][..]),
        ("tone.mp3", &[][..]),
    ] {
        let out = dir.path().join(name);
        let out_s = out.to_str().expect("utf8 path");
        let mut args = vec![wav_s];
        args.extend_from_slice(extra);
        args.push(out_s);
        if !sox(&args) {
            eprintln!("skipping {name}: sox cannot write it here");
            continue;
        }
        let audio = decode_file(&out).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(audio.sample_rate, 44_100, "{name}");
        let dur = audio.duration_secs();
        // MP3 without a gapless (LAME/Xing) tag keeps the encoder delay and padding.
        let tol = if name.ends_with(".mp3") { 0.06 } else { 0.001 };
        assert!((dur - 1.0).abs() <= tol, "{name}: duration {dur}");
        let amp = tone_amplitude(&audio.samples, audio.sample_rate, 1000.0);
        // Lossy encoders may change the level a little (LAME here: -0.4 dB); the reference is
        // what SoX's own decoder makes of the same file.
        let back = dir.path().join(format!("{name}.decoded.wav"));
        assert!(sox(&[
            out_s,
            "-e",
            "floating-point",
            "-b",
            "32",
            back.to_str().expect("utf8")
        ]));
        let reference = decode_file(&back).expect("decode sox's decoding");
        let ref_amp = tone_amplitude(&reference.samples, reference.sample_rate, 1000.0);
        eprintln!(
            "{name}: {} samples, 1 kHz amplitude {amp:.4} (sox's decoder: {ref_amp:.4})",
            audio.samples.len()
        );
        assert!(
            (amp - ref_amp).abs() < 0.005,
            "{name}: amplitude {amp} vs {ref_amp}"
        );
        assert!((amp - 0.5).abs() < 0.05, "{name}: amplitude {amp}");
    }
}

#[test]
fn resampling_and_mfcc_agree_with_sox() {
    if !have_sox() {
        return;
    }
    let Some(src) = grid_flac("bbaf2n") else {
        return;
    };
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("sox16k.wav");
    // Float output: no dither, no clipping; SoX's default `rate` is high quality, linear phase.
    if !sox(&[
        src.to_str().expect("utf8 path"),
        "-e",
        "floating-point",
        "-b",
        "32",
        out.to_str().expect("utf8 path"),
        "rate",
        "16000",
    ]) {
        return;
    }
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
