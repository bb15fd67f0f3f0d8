//! Pitch shifting that keeps the duration, as `sox IN OUT pitch CENTS` does: a WSOLA time
//! stretch by the shift's frequency factor, then a resampling by its inverse. Pitch and spectral
//! envelope both move by the factor (a shorter or longer vocal tract, a higher or lower voice);
//! every event stays at its time, so a recording's video stays its exact truth.
//!
//! Used for the perturbed training copies and the voices benchmark.
//!
//! ```
//! use mouthsync_audio::pitch_shift;
//! let tone: Vec<f32> = (0..16_000)
//!     .map(|i| (2.0 * std::f32::consts::PI * 200.0 * i as f32 / 16_000.0).sin() * 0.5)
//!     .collect();
//! let up = pitch_shift(&tone, 16_000, 1200.0).unwrap(); // one octave
//! assert_eq!(up.len(), tone.len());
//! ```

use crate::decode::{check_finite, check_sample_rate};
use crate::error::AudioError;
use crate::resample::resample_samples;

/// Frame of the WSOLA overlap-add, seconds (32 ms at 16 kHz).
const FRAME_SECS: f64 = 0.032;
/// Largest shift of an analysis frame from its nominal place in search of the best joint,
/// as a fraction of the frame.
const TOLERANCE: f64 = 0.25;

/// `samples` at `rate` Hz with pitch and spectrum scaled by `2^(cents/1200)` and the same
/// number of samples.
///
/// # Errors
/// `InvalidConfig` for a shift beyond ±2400 cents or a non-finite one, and the errors of the
/// resampler for unusable rates or samples.
pub fn pitch_shift(samples: &[f32], rate: u32, cents: f64) -> Result<Vec<f32>, AudioError> {
    check_sample_rate(rate)?;
    check_finite(samples)?;
    if !(cents.is_finite() && cents.abs() <= 2400.0) {
        return Err(AudioError::InvalidConfig(format!(
            "pitch shift of {cents} cents: must be within ±2400"
        )));
    }
    if cents == 0.0 || samples.is_empty() {
        return Ok(samples.to_vec());
    }
    let factor = 2f64.powf(cents / 1200.0);
    // The stretched signal is read as if it were sampled at `virtual_rate`; a whole number of
    // hertz keeps the resampler's ratio exact.
    let virtual_rate = (f64::from(rate) * factor).round().max(1.0) as u32;
    let factor = f64::from(virtual_rate) / f64::from(rate);
    let n = samples.len();
    let stretched_len = (n as f64 * factor).round() as usize;
    let mut stretched = wsola(samples, factor, (FRAME_SECS * f64::from(rate)) as usize);
    stretched.resize(stretched_len, 0.0);
    let mut out = resample_samples(&stretched, virtual_rate, rate)?;
    out.resize(n, 0.0);
    Ok(out)
}

/// WSOLA time stretch by `factor` (output about `factor` times as long, pitch unchanged):
/// Hann-windowed frames of `frame` samples overlap-added at half-frame hops, each taken near
/// its nominal input place where it best continues the previous one (cross-correlation).
fn wsola(x: &[f32], factor: f64, frame: usize) -> Vec<f32> {
    let frame = frame.max(16) & !1;
    let hop = frame / 2;
    let tol = (frame as f64 * TOLERANCE) as isize;
    let out_len = (x.len() as f64 * factor).ceil() as usize + frame;
    let mut out = vec![0.0f32; out_len];
    let window: Vec<f32> = (0..frame)
        .map(|i| (0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / frame as f64).cos()) as f32)
        .collect();
    let at = |p: isize| -> f32 {
        if p >= 0 && (p as usize) < x.len() {
            x[p as usize]
        } else {
            0.0
        }
    };
    let mut prev: isize = 0;
    let mut k = 0usize;
    loop {
        let out_pos = k * hop;
        if out_pos + frame > out_len {
            break;
        }
        let nominal = (out_pos as f64 / factor).round() as isize;
        let pos = if k == 0 {
            0
        } else {
            // The natural continuation of the previous frame, compared over the overlap.
            let natural = prev + hop as isize;
            let mut best = (f64::NEG_INFINITY, nominal);
            for d in (-tol..=tol).step_by(2) {
                let cand = nominal + d;
                let mut c = 0.0f64;
                for i in (0..hop).step_by(2) {
                    c += f64::from(at(cand + i as isize)) * f64::from(at(natural + i as isize));
                }
                if c > best.0 {
                    best = (c, cand);
                }
            }
            best.1
        };
        for (i, w) in window.iter().enumerate() {
            out[out_pos + i] += w * at(pos + i as isize);
        }
        prev = pos;
        k += 1;
        if nominal as usize > x.len() + frame {
            break;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frequency of the strongest DFT bin of `x` between 50 and 4000 Hz (1 Hz steps).
    fn peak_hz(x: &[f32], rate: f64) -> f64 {
        let mut best = (0.0, 0.0);
        for f in 50..4000 {
            let w = 2.0 * std::f64::consts::PI * f as f64 / rate;
            let (mut re, mut im) = (0.0, 0.0);
            for (i, &v) in x.iter().enumerate() {
                re += f64::from(v) * (w * i as f64).cos();
                im += f64::from(v) * (w * i as f64).sin();
            }
            let p = re * re + im * im;
            if p > best.0 {
                best = (p, f as f64);
            }
        }
        best.1
    }

    #[test]
    fn a_shift_moves_the_frequency_by_its_factor_and_keeps_the_length_and_timing() {
        let rate = 16_000u32;
        // 0.5 s of silence, then 1 s of a 300 Hz tone, then silence: its onset must stay.
        let mut x = vec![0.0f32; 8000];
        x.extend((0..16_000).map(|i| {
            (0.4 * (2.0 * std::f64::consts::PI * 300.0 * i as f64 / 16_000.0).sin()) as f32
        }));
        x.extend(vec![0.0f32; 8000]);
        for cents in [500.0, -400.0, 700.0] {
            let y = pitch_shift(&x, rate, cents).unwrap();
            assert_eq!(y.len(), x.len());
            let f = peak_hz(&y[10_000..22_000], 16_000.0);
            let want = 300.0 * 2f64.powf(cents / 1200.0);
            assert!((f - want).abs() < 4.0, "{cents} cents: {f} Hz, want {want}");
            // The tone still starts at 0.5 s (within a frame) and the silence stays silent.
            let energy = |a: usize, b: usize| y[a..b].iter().map(|v| v * v).sum::<f32>();
            assert!(energy(0, 7000) < 1e-3, "{cents}: sound before the onset");
            assert!(
                energy(8600, 9000) > 1.0,
                "{cents}: no sound after the onset"
            );
            assert!(
                energy(25_000, 32_000) < 1e-3,
                "{cents}: sound after the end"
            );
        }
        assert_eq!(pitch_shift(&x, rate, 0.0).unwrap(), x);
        assert!(pitch_shift(&x, rate, f64::NAN).is_err());
        assert!(pitch_shift(&x, rate, 5000.0).is_err());
    }
}
