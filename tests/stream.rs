//! `mouthsync stream` recognises what it is given on stdin, and its latency is what it says.

mod common;

use mouthsync::lipsync::shapes::{ShapeRules, ShapeSet};
use mouthsync::lipsync::stream::{LipStream, StreamConfig};
use mouthsync::lipsync::LipSync;
use std::path::Path;

/// Runs `stream` with `input` on stdin: (success, stdout lines, stderr).
fn stream(input: &[u8], extra: &[&str]) -> (bool, Vec<String>, String) {
    common::run_stream(input, extra)
}

fn repo(p: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

#[test]
fn compressed_and_container_input_is_refused_by_name() {
    let video = common::grid().join("video/bbas3a.mp4");
    let cases = [
        (repo("examples/bbas3a.flac"), "FLAC"),
        (repo("tests/data/tone3s.mp3"), "MP3"),
        (repo("tests/data/tone3s.ogg"), "Ogg"),
        (video, "MP4/M4A"),
    ];
    for (file, name) in cases {
        let bytes = std::fs::read(&file).unwrap();
        let (ok, lines, err) = stream(&bytes, &[]);
        assert!(!ok, "{}: accepted", file.display());
        assert!(
            lines.is_empty(),
            "{}: printed {} lines",
            file.display(),
            lines.len()
        );
        assert!(
            err.contains(name) && err.contains("WAV") && err.contains("ffmpeg"),
            "{}: {err}",
            file.display()
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// A WAV file's bytes: `code` 1 (integer PCM) or 3 (float), samples already encoded.
fn wav(code: u16, bits: u16, rate: u32, data: &[u8]) -> Vec<u8> {
    let block = bits / 8;
    let mut v = b"RIFF".to_vec();
    v.extend((36 + data.len() as u32).to_le_bytes());
    v.extend(b"WAVEfmt ");
    v.extend(16u32.to_le_bytes());
    v.extend(code.to_le_bytes());
    v.extend(1u16.to_le_bytes());
    v.extend(rate.to_le_bytes());
    v.extend((rate * u32::from(block)).to_le_bytes());
    v.extend(block.to_le_bytes());
    v.extend(bits.to_le_bytes());
    v.extend(b"data");
    v.extend((data.len() as u32).to_le_bytes());
    v.extend(data);
    v
}

#[test]
fn wav_of_24_bit_and_float_gives_the_16_bit_frames() {
    // GRID's 16-bit samples, written exactly as 24-bit integers and as 32-bit floats: the
    // stream must read the same numbers, so print the same frames.
    let a = mouthsync_audio::load_16k(&repo("examples/bbas3a.flac")).unwrap();
    let ints: Vec<i16> = a
        .samples
        .iter()
        .map(|&s| (s * 32_768.0).round().clamp(-32_768.0, 32_767.0) as i16)
        .collect();
    let b16: Vec<u8> = ints.iter().flat_map(|s| s.to_le_bytes()).collect();
    let b24: Vec<u8> = ints
        .iter()
        .flat_map(|&s| {
            let x = (i32::from(s) << 8).to_le_bytes();
            [x[0], x[1], x[2]]
        })
        .collect();
    let f32s: Vec<u8> = ints
        .iter()
        .flat_map(|&s| (f32::from(s) / 32_768.0).to_le_bytes())
        .collect();
    let (ok, base, err) = stream(&wav(1, 16, 16_000, &b16), &[]);
    assert!(ok, "{err}");
    assert!(err.contains("WAV 16-bit 16000 Hz"), "{err}");
    assert!(base.len() > 250, "{} frames", base.len());
    for (bytes, what) in [
        (wav(1, 24, 16_000, &b24), "24-bit"),
        (wav(3, 32, 16_000, &f32s), "32-bit float"),
    ] {
        let (ok, lines, err) = stream(&bytes, &[]);
        assert!(ok, "{what}: {err}");
        assert!(err.contains(&format!("WAV {what} 16000 Hz")), "{err}");
        same_frames(&lines, &base, what);
    }
    // A trailing chunk after the declared data is not read as samples.
    let mut tail = wav(1, 16, 16_000, &b16);
    tail.extend(b"LIST\x04\0\0\0abcd");
    let (ok, lines, err) = stream(&tail, &[]);
    assert!(ok, "{err}");
    same_frames(&lines, &base, "16-bit with a trailing chunk");
}

/// The same frames up to where the pipe happened to split the input: the live warp search
/// runs at the first packet past each 5 s mark, so packet boundaries move numbers slightly.
fn same_frames(lines: &[String], base: &[String], what: &str) {
    assert_eq!(lines.len(), base.len(), "{what}: frame count");
    let (mut worst, mut same_shape) = (0.0f64, 0usize);
    for (a, b) in lines.iter().zip(base) {
        let (a, b): (serde_json::Value, serde_json::Value) = (
            serde_json::from_str(a).unwrap(),
            serde_json::from_str(b).unwrap(),
        );
        assert_eq!(a["time"], b["time"]);
        let d = (a["opening"].as_f64().unwrap() - b["opening"].as_f64().unwrap()).abs();
        worst = worst.max(d);
        same_shape += usize::from(a["shape"] == b["shape"]);
    }
    eprintln!(
        "{what}: opening differs by at most {worst:.4}, {same_shape} of {} shapes the same",
        base.len()
    );
    assert!(worst <= 0.01, "{what}: opening differs by {worst}");
    assert!(
        same_shape * 100 >= base.len() * 98,
        "{what}: {same_shape} of {} shapes",
        base.len()
    );
}

/// The announced latency in `stream`'s first stderr line.
fn announced_ms(err: &str) -> f64 {
    let at = err
        .find("latency ")
        .unwrap_or_else(|| panic!("no latency announced: {err}"));
    err[at + 8..]
        .split(" ms")
        .next()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no latency number: {err}"))
}

#[test]
fn announced_latency_is_the_measured_one() {
    let a = mouthsync_audio::load_16k(&repo("examples/bbas3a.flac")).unwrap();
    let silence = mouthsync_audio::pcm16(&vec![0.0; 4000]);
    let ls = LipSync::bundled().unwrap();
    for ms in [80.0, 120.0, 200.0, 333.0] {
        let arg = ms.to_string();
        let (ok, _, err) = stream(&silence, &["--latency-ms", &arg]);
        assert!(ok, "{err}");
        let announced = announced_ms(&err);
        assert!(announced <= ms, "asked {ms}, announced {announced}");
        // Measured: audio arriving one sample at a time, frame i (at i × 10 ms) comes out
        // when the audio up to i × 10 ms + latency has arrived — exactly, for the frame that
        // waits longest.
        let cfg = StreamConfig::for_latency_ms(ms).unwrap();
        let mut lip = LipStream::new(&ls, cfg, ShapeRules::default(), ShapeSet::default()).unwrap();
        let (mut lo, mut hi, mut n) = (f64::MAX, 0.0f64, 0usize);
        for (k, s) in a.samples.iter().enumerate() {
            for f in lip.push(&[*s]).unwrap() {
                let delay = (k + 1) as f64 / 16.0 - 10.0 * f.index as f64;
                lo = lo.min(delay);
                hi = hi.max(delay);
                n += 1;
            }
        }
        eprintln!(
            "--latency-ms {ms}: announced {announced} ms, measured {lo}..{hi} ms over {n} frames"
        );
        assert!(n > 200);
        assert_eq!(hi, announced, "--latency-ms {ms}: {cfg:?}");
        // The other frames of a hop come out with its first.
        assert_eq!(hi - lo, 10.0 * (cfg.hop - 1) as f64, "{cfg:?}");
    }
    let (ok, _, err) = stream(&silence, &["--latency-ms", "79"]);
    assert!(!ok && err.contains("80 to 2000"), "{err}");
}
