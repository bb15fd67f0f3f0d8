//! Band-limited sample-rate conversion.
//!
//! Uses rubato's synchronous FFT resampler ([`rubato::Fft`]), which filters with a windowed-sinc
//! anti-aliasing filter in the frequency domain, so content above the lower Nyquist frequency is
//! removed rather than folded back (important when going from 44.1 kHz to the 16 kHz of the MFCC
//! front end). The resampler's own latency (half its FFT block) is trimmed off, so sample `i` of
//! the output is the input signal at time `i / target_rate`: output and input are aligned, which
//! keeps feature frames in step with the video and with word alignments.

use std::path::Path;

use rubato::audioadapter_buffers::direct::InterleavedSlice;
use rubato::{Fft, FixedSync, Resampler, WindowFunction};

use crate::decode::{check_finite, check_sample_rate, decode_file, Audio};
use crate::error::AudioError;

/// The sample rate the MFCC front end works at (HTK's 16 kHz speech convention).
pub const MFCC_SAMPLE_RATE: u32 = 16_000;

/// Target number of input frames per FFT block. Long blocks give a sharp anti-aliasing filter
/// (rubato's cutoff approximation is good for 32..2048 points); the latency this brings is
/// compensated anyway.
const BLOCK_INPUT_FRAMES: usize = 1024;

/// Number of output samples for `n` input samples: `round(n * to / from)`.
pub fn resampled_len(n: usize, from: u32, to: u32) -> usize {
    if from == 0 {
        return 0;
    }
    // Exact integer arithmetic: round(n*to/from) = floor((2*n*to + from) / (2*from)).
    let num = 2 * (n as u128) * u128::from(to) + u128::from(from);
    (num / (2 * u128::from(from))) as usize
}

/// Resample mono audio to `target_rate` Hz.
///
/// The output has exactly `round(n * target_rate / sample_rate)` samples and no delay. Equal rates
/// return a copy of the input unchanged.
///
/// # Errors
/// [`AudioError::UnsupportedSampleRate`] when either rate is outside the supported range,
/// [`AudioError::NonFinite`] for NaN/inf input, [`AudioError::Resample`] if rubato fails.
pub fn resample(audio: &Audio, target_rate: u32) -> Result<Audio, AudioError> {
    let samples = resample_samples(&audio.samples, audio.sample_rate, target_rate)?;
    let mut out = Audio::new(samples, target_rate);
    out.warnings.clone_from(&audio.warnings);
    Ok(out)
}

/// Resample raw mono samples from `from` Hz to `to` Hz (see [`resample`]).
pub fn resample_samples(samples: &[f32], from: u32, to: u32) -> Result<Vec<f32>, AudioError> {
    check_sample_rate(from)?;
    check_sample_rate(to)?;
    check_finite(samples)?;
    if from == to {
        return Ok(samples.to_vec());
    }
    let n = samples.len();
    let out_len = resampled_len(n, from, to);
    if n == 0 {
        return Ok(Vec::new());
    }

    let err = |reason: String| AudioError::Resample { path: None, reason };
    let from_us = from as usize;
    let to_us = to as usize;
    // rubato's FFT block holds `chunks * from/gcd` input and `chunks * to/gcd` output frames. Its
    // anti-aliasing sinc is centred on input frame `block_in/2` and `output_delay()` trims
    // `block_out/2` output frames, both with integer division: unless both block sizes are even
    // the trimmed delay is off by a fraction of a sample (0.18 samples for 44.1 -> 16 kHz, half
    // a sample for 16 -> 44.1 kHz). With even blocks the filter is exactly linear-phase with the
    // delay that `process_all` trims, so the output is aligned with the input.
    let g = gcd(from_us, to_us);
    let (min_in, min_out) = (from_us / g, to_us / g);
    let mut chunks = BLOCK_INPUT_FRAMES.div_ceil(min_in).max(1);
    if (min_in % 2 == 1 || min_out % 2 == 1) && chunks % 2 == 1 {
        chunks += 1;
    }
    let mut resampler = Fft::<f64>::new_custom(
        from_us,
        to_us,
        chunks * min_in,
        1,
        1,
        WindowFunction::BlackmanHarris2,
        FixedSync::Input,
    )
    .map_err(|e| err(e.to_string()))?;

    let input: Vec<f64> = samples.iter().map(|&x| f64::from(x)).collect();
    let adapter = InterleavedSlice::new(&input[..], 1, n).map_err(|e| err(e.to_string()))?;
    // `process_all` resamples the whole clip, trims the startup delay and returns
    // ceil(n * to / from) frames; keep round(n * to / from) of them.
    let output = resampler
        .process_all(&adapter, n, None)
        .map_err(|e| err(e.to_string()))?;
    let mut data = output.take_data();
    if data.len() < out_len {
        return Err(err(format!(
            "resampler produced {} samples, expected {out_len}",
            data.len()
        )));
    }
    data.truncate(out_len);
    Ok(data.into_iter().map(|x| x as f32).collect())
}

fn gcd(mut a: usize, mut b: usize) -> usize {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// Decode `path`, downmix to mono and resample to 16 kHz: the input expected by
/// [`mfcc_0_d_a`](crate::mfcc_0_d_a).
///
/// # Errors
/// Any error of [`decode_file`] or [`resample`], naming `path`.
pub fn load_16k(path: &Path) -> Result<Audio, AudioError> {
    let audio = decode_file(path)?;
    resample(&audio, MFCC_SAMPLE_RATE).map_err(|e| e.with_path(path))
}
