//! The silence-padding measure (issue 31): a clip padded with 5 s of digital zeros or of ±1 LSB
//! dither either side, analysed offline (`LipSync::analyse` → cues) and live (`LipStream`);
//! the openness (per 10 ms frame, `Shape::openness`) of the speech part against the unpadded
//! run's, and the share of the rest shape X in the padding.
//!
//! Shared by `tests/silence.rs` and `examples/silence_padding.rs` (`#[path]`).
#![allow(dead_code)]

use mouthsync::lipsync::shapes::{Shape, ShapeRules, ShapeSet};
use mouthsync::lipsync::stream::{LipStream, StreamConfig};
use mouthsync::lipsync::{Constraint, LipSync, FRAME_RATE};

/// What the padding is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Padding {
    /// Digital zeros.
    Zeros,
    /// Independent samples of −1, 0 or +1 LSB (16-bit), uniformly.
    Dither,
}

impl Padding {
    pub fn name(self) -> &'static str {
        match self {
            Padding::Zeros => "zeros",
            Padding::Dither => "dither ±1 LSB",
        }
    }
}

/// `n` samples of padding.
pub fn padding(kind: Padding, n: usize, seed: u64) -> Vec<f32> {
    match kind {
        Padding::Zeros => vec![0.0; n],
        Padding::Dither => {
            let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
            (0..n)
                .map(|_| {
                    s = s
                        .wrapping_mul(6_364_136_223_846_793_005)
                        .wrapping_add(1_442_695_040_888_963_407);
                    ((s >> 33) % 3) as f32 - 1.0
                })
                .map(|v| v / 32_768.0)
                .collect()
        }
    }
}

/// `samples` with `secs` of padding either side.
pub fn padded(samples: &[f32], kind: Padding, secs: f64) -> Vec<f32> {
    let n = (secs * 16_000.0).round() as usize;
    let mut v = padding(kind, n, 1);
    v.extend_from_slice(samples);
    v.extend(padding(kind, n, 2));
    v
}

/// The shape shown in every 10 ms frame of cues covering `duration` seconds.
pub fn frame_shapes(cues: &[mouthsync::lipsync::shapes::Cue], duration: f64) -> Vec<Shape> {
    let n = (duration * FRAME_RATE).floor() as usize;
    let mut out = Vec::with_capacity(n);
    let mut k = 0;
    for t in 0..n {
        let time = (t as f64 + 0.5) / FRAME_RATE;
        while k + 1 < cues.len() && cues[k].end <= time {
            k += 1;
        }
        out.push(cues.get(k).map_or(Shape::X, |c| c.shape));
    }
    out
}

/// The offline shapes (cues of the default rules and shape set) per 10 ms frame.
pub fn offline_shapes(ls: &LipSync, samples: &[f32]) -> Vec<Shape> {
    let a = ls.analyse(samples, &Constraint::None).unwrap();
    let cues = a.cues(&ShapeRules::default(), &ShapeSet::default());
    frame_shapes(&cues, a.duration)
}

/// The stream's shapes per 10 ms frame (10 ms packets, the default latency).
pub fn stream_shapes(ls: &LipSync, samples: &[f32]) -> Vec<Shape> {
    let cfg = StreamConfig::for_latency_ms(200.0).unwrap();
    let mut s = LipStream::new(ls, cfg, ShapeRules::default(), ShapeSet::default()).unwrap();
    let mut out = Vec::new();
    for p in samples.chunks(160) {
        out.extend(s.push(p).unwrap().into_iter().map(|f| f.shape));
    }
    out.extend(s.finish().unwrap().into_iter().map(|f| f.shape));
    out
}

/// Pearson's r of two series (the shorter length); 1 for two identical constant series.
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    if n == 0 {
        return f64::NAN;
    }
    let (a, b) = (&a[..n], &b[..n]);
    let ma = a.iter().sum::<f64>() / n as f64;
    let mb = b.iter().sum::<f64>() / n as f64;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    if saa == 0.0 && sbb == 0.0 && a == b {
        return 1.0;
    }
    sab / (saa * sbb).sqrt()
}

pub fn openness(shapes: &[Shape]) -> Vec<f64> {
    shapes.iter().map(|s| f64::from(s.openness())).collect()
}

/// The padded run against the unpadded one.
#[derive(Clone, Copy, Debug)]
pub struct PadScore {
    /// Openness r of the speech's frames.
    pub r: f64,
    /// Share of the padding's frames shown X.
    pub x_share: f64,
    /// Share of the speech's frames whose shape is the same.
    pub same: f64,
    pub pad_frames: usize,
    pub speech_frames: usize,
}

/// Scores `padded` (shapes of the padded clip, `pad` frames of padding either side) against
/// `plain` (the unpadded clip's).
pub fn score(plain: &[Shape], padded: &[Shape], pad: usize) -> PadScore {
    let n = plain.len().min(padded.len().saturating_sub(pad));
    let speech = &padded[pad..pad + n];
    let r = pearson(&openness(&plain[..n]), &openness(speech));
    let same = plain[..n]
        .iter()
        .zip(speech)
        .filter(|(a, b)| a == b)
        .count() as f64
        / n as f64;
    let pads: Vec<Shape> = padded[..pad]
        .iter()
        .chain(&padded[(pad + n).min(padded.len())..])
        .copied()
        .collect();
    let x = pads.iter().filter(|&&s| s == Shape::X).count() as f64 / pads.len().max(1) as f64;
    PadScore {
        r,
        x_share: x,
        same,
        pad_frames: pads.len(),
        speech_frames: n,
    }
}

/// The example clip at 16 kHz.
pub fn example_clip() -> Vec<f32> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/bbas3a.flac");
    mouthsync_audio::load_16k(&p).unwrap().samples
}
