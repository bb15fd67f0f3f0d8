//! Helpers shared by the integration tests: WAV writing, deterministic noise, the shared corpus.
#![allow(dead_code)]

pub use mouthsync_testdata::shared_dir;
use std::path::PathBuf;

/// Little-endian RIFF/WAVE bytes. `format_tag` 1 = integer PCM, 3 = IEEE float.
/// `data` is the already-encoded interleaved sample bytes.
pub fn wav_bytes(format_tag: u16, channels: u16, rate: u32, bits: u16, data: &[u8]) -> Vec<u8> {
    let block_align = channels * (bits / 8);
    let byte_rate = rate * u32::from(block_align);
    let mut out = Vec::new();
    out.extend_from_slice(b"RIFF");
    out.extend_from_slice(&(36 + data.len() as u32).to_le_bytes());
    out.extend_from_slice(b"WAVE");
    out.extend_from_slice(b"fmt ");
    out.extend_from_slice(&16u32.to_le_bytes());
    out.extend_from_slice(&format_tag.to_le_bytes());
    out.extend_from_slice(&channels.to_le_bytes());
    out.extend_from_slice(&rate.to_le_bytes());
    out.extend_from_slice(&byte_rate.to_le_bytes());
    out.extend_from_slice(&block_align.to_le_bytes());
    out.extend_from_slice(&bits.to_le_bytes());
    out.extend_from_slice(b"data");
    out.extend_from_slice(&(data.len() as u32).to_le_bytes());
    out.extend_from_slice(data);
    out
}

/// Integer PCM WAV from signed integer sample values (`bits` = 8, 16, 24 or 32; 8-bit is
/// stored unsigned with offset 128 as the WAV format requires).
pub fn wav_int(bits: u16, channels: u16, rate: u32, interleaved: &[i32]) -> Vec<u8> {
    let mut data = Vec::new();
    for &s in interleaved {
        match bits {
            8 => data.push((s + 128) as u8),
            16 => data.extend_from_slice(&(s as i16).to_le_bytes()),
            24 => data.extend_from_slice(&s.to_le_bytes()[..3]),
            32 => data.extend_from_slice(&s.to_le_bytes()),
            _ => panic!("unsupported bits {bits}"),
        }
    }
    wav_bytes(1, channels, rate, bits, &data)
}

/// 32-bit IEEE float WAV.
pub fn wav_f32(channels: u16, rate: u32, interleaved: &[f32]) -> Vec<u8> {
    let data: Vec<u8> = interleaved.iter().flat_map(|x| x.to_le_bytes()).collect();
    wav_bytes(3, channels, rate, 32, &data)
}

/// 16-bit mono WAV of float samples in [-1, 1] (rounded to 16-bit integers).
pub fn wav_16_from_f32(rate: u32, samples: &[f32]) -> Vec<u8> {
    let ints: Vec<i32> = samples
        .iter()
        .map(|&x| (x * 32768.0).round().clamp(-32768.0, 32767.0) as i32)
        .collect();
    wav_int(16, 1, rate, &ints)
}

/// Deterministic pseudo-random numbers in [-1, 1) (64-bit LCG, top bits).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    pub fn next_usize(&mut self, below: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) as usize) % below.max(1)
    }
}

/// Two sinusoids plus deterministic noise, at `rate`, full scale 1.0.
pub fn test_signal(n: usize, rate: u32) -> Vec<f32> {
    let mut rng = Lcg(12345);
    let r = f64::from(rate);
    (0..n)
        .map(|i| {
            let t = i as f64 / r;
            let x = 0.3 * (2.0 * std::f64::consts::PI * 440.0 * t).sin()
                + 0.2 * (2.0 * std::f64::consts::PI * 2500.0 * t + 0.7).sin()
                + 0.01 * rng.next_f64();
            x as f32
        })
        .collect()
}

/// A GRID audio file of the shared corpus (panics, naming it, when it is absent).
pub fn grid_flac(id: &str) -> PathBuf {
    let p = shared_dir()
        .join("corpus/grid-s1/audio")
        .join(format!("{id}.flac"));
    assert!(p.exists(), "GRID audio {} is missing", p.display());
    p
}
