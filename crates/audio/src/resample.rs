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

use crate::decode::{check_finite, check_sample_rate, Audio};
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
    let mut out = Vec::with_capacity(resampled_len(samples.len(), from, to));
    let mut r = ChunkedResampler::new(from, to)?;
    r.push(samples, &mut out)?;
    r.finish(&mut out)?;
    Ok(out)
}

/// Resampling of a mono stream pushed in pieces of any size, holding only one FFT block: the
/// output is the same, sample for sample, as [`resample_samples`] of the whole signal (which
/// runs through this), so a long file can be resampled as it is decoded.
pub struct ChunkedResampler {
    /// `None` when the rates are equal (samples are passed through).
    fft: Option<Fft<f64>>,
    /// Input frames per FFT block.
    block_in: usize,
    /// Input not yet resampled (less than one block).
    pending: Vec<f64>,
    /// Output of one block.
    block_out: Vec<f64>,
    /// Output frames still to drop: the resampler's startup delay.
    to_trim: usize,
    /// The resampler's delay (output frames).
    delay: usize,
    from: u32,
    to: u32,
    n_in: usize,
    /// Output frames produced by the resampler, trimmed ones included.
    raw_out: usize,
    /// Output frames handed out.
    n_out: usize,
}

impl std::fmt::Debug for ChunkedResampler {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ChunkedResampler")
            .field("from", &self.from)
            .field("to", &self.to)
            .field("n_in", &self.n_in)
            .finish_non_exhaustive()
    }
}

impl ChunkedResampler {
    /// A resampler from `from` Hz to `to` Hz.
    ///
    /// # Errors
    /// [`AudioError::UnsupportedSampleRate`] for a rate outside the supported range,
    /// [`AudioError::Resample`] if rubato refuses the rates.
    pub fn new(from: u32, to: u32) -> Result<Self, AudioError> {
        check_sample_rate(from)?;
        check_sample_rate(to)?;
        let mut r = ChunkedResampler {
            fft: None,
            block_in: 0,
            pending: Vec::new(),
            block_out: Vec::new(),
            to_trim: 0,
            delay: 0,
            from,
            to,
            n_in: 0,
            raw_out: 0,
            n_out: 0,
        };
        if from == to {
            return Ok(r);
        }
        let (from_us, to_us) = (from as usize, to as usize);
        // rubato's FFT block holds `chunks * from/gcd` input and `chunks * to/gcd` output
        // frames. Its anti-aliasing sinc is centred on input frame `block_in/2` and
        // `output_delay()` trims `block_out/2` output frames, both with integer division:
        // unless both block sizes are even the trimmed delay is off by a fraction of a sample
        // (0.18 samples for 44.1 -> 16 kHz, half a sample for 16 -> 44.1 kHz). With even blocks
        // the filter is exactly linear-phase with the delay trimmed, so the output is aligned
        // with the input.
        let g = gcd(from_us, to_us);
        let (min_in, min_out) = (from_us / g, to_us / g);
        let mut chunks = BLOCK_INPUT_FRAMES.div_ceil(min_in).max(1);
        if (min_in % 2 == 1 || min_out % 2 == 1) && chunks % 2 == 1 {
            chunks += 1;
        }
        let fft = Fft::<f64>::new_custom(
            from_us,
            to_us,
            chunks * min_in,
            1,
            1,
            WindowFunction::BlackmanHarris2,
            FixedSync::Input,
        )
        .map_err(|e| resample_error(e.to_string()))?;
        r.block_in = fft.input_frames_next();
        r.block_out = vec![0.0; fft.output_frames_max()];
        r.delay = fft.output_delay();
        r.to_trim = r.delay;
        r.pending = Vec::with_capacity(r.block_in);
        r.fft = Some(fft);
        Ok(r)
    }

    /// Resamples `samples` (the next part of the stream), appending what is ready to `out`.
    ///
    /// # Errors
    /// [`AudioError::NonFinite`] for NaN/inf input, [`AudioError::Resample`] if rubato fails.
    pub fn push(&mut self, samples: &[f32], out: &mut Vec<f32>) -> Result<(), AudioError> {
        check_finite(samples)?;
        self.n_in += samples.len();
        if self.fft.is_none() {
            out.extend_from_slice(samples);
            self.n_out += samples.len();
            return Ok(());
        }
        let mut rest = samples;
        while !rest.is_empty() {
            let take = (self.block_in - self.pending.len()).min(rest.len());
            self.pending
                .extend(rest[..take].iter().map(|&x| f64::from(x)));
            rest = &rest[take..];
            if self.pending.len() == self.block_in {
                self.run_block(out, usize::MAX)?;
            }
        }
        Ok(())
    }

    /// Ends the stream: resamples what is pending and appends the last samples, so that the
    /// whole output has `round(n * to / from)` samples for `n` pushed.
    ///
    /// # Errors
    /// [`AudioError::Resample`] if rubato fails or produces too little.
    pub fn finish(mut self, out: &mut Vec<f32>) -> Result<(), AudioError> {
        let Some(ratio) = self.fft.as_ref().map(|f| f.resample_ratio()) else {
            return Ok(());
        };
        let wanted = resampled_len(self.n_in, self.from, self.to);
        if self.n_in == 0 {
            return Ok(());
        }
        // As rubato's `process_all`: the partial last block, then blocks of zeros until the
        // delayed output covers ceil(n * to / from) frames; of those, round(...) are kept.
        let expected = (ratio * self.n_in as f64).ceil() as usize;
        if !self.pending.is_empty() {
            self.run_block(out, wanted)?;
        }
        while self.raw_out < expected + self.delay {
            self.run_block(out, wanted)?;
        }
        if self.n_out < wanted {
            return Err(resample_error(format!(
                "resampler produced {} samples, expected {wanted}",
                self.n_out
            )));
        }
        Ok(())
    }

    /// Resamples the pending input, zero-padded to a block, keeping at most `limit` output
    /// frames in all.
    fn run_block(&mut self, out: &mut Vec<f32>, limit: usize) -> Result<(), AudioError> {
        let Some(fft) = self.fft.as_mut() else {
            return Ok(());
        };
        self.pending.resize(self.block_in, 0.0);
        let input = InterleavedSlice::new(&self.pending[..], 1, self.block_in)
            .map_err(|e| resample_error(e.to_string()))?;
        let frames_out = self.block_out.len();
        let mut output = InterleavedSlice::new_mut(&mut self.block_out[..], 1, frames_out)
            .map_err(|e| resample_error(e.to_string()))?;
        let (_, produced) = fft
            .process_into_buffer(&input, &mut output, None)
            .map_err(|e| resample_error(e.to_string()))?;
        self.pending.clear();
        self.raw_out += produced;
        let skip = self.to_trim.min(produced);
        self.to_trim -= skip;
        let keep = (produced - skip).min(limit.saturating_sub(self.n_out));
        out.extend(self.block_out[skip..skip + keep].iter().map(|&x| x as f32));
        self.n_out += keep;
        Ok(())
    }
}

fn resample_error(reason: String) -> AudioError {
    AudioError::Resample { path: None, reason }
}

fn gcd(mut a: usize, mut b: usize) -> usize {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// Decode `path`, downmix to mono and resample to 16 kHz as it is decoded: the input expected by
/// [`mfcc_0_d_a`](crate::mfcc_0_d_a). See [`decode_file_at`](crate::decode_file_at).
///
/// # Errors
/// Any error of [`decode_file`](crate::decode_file) or [`resample`], naming `path`.
pub fn load_16k(path: &Path) -> Result<Audio, AudioError> {
    crate::decode::decode_file_at(path, MFCC_SAMPLE_RATE)
}
