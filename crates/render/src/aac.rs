//! The soundtrack: mono `f32` samples at any rate → AAC-LC access units (ADTS), with
//! Fraunhofer's FDK AAC encoder (built from the source bundled in `fdk-aac-sys`).
//!
//! # Timing
//! An AAC encoder delays its output by a fixed number of samples (priming; 2048 for
//! FDK's AAC-LC). MP4 players that honour edit lists hide it, but the muxer used here
//! writes none, so a decoder would play the speech that much late — audibly out of sync
//! with the lips (46 ms at 44.1 kHz). Instead the first `delay` input samples are
//! dropped before encoding: decoded sample `i` is then input sample `i` for every
//! `i ≥ delay`, and the first `delay` samples (normally silence before the utterance)
//! become the priming silence. The stream is padded with zeros to whole frames, so the
//! track lasts `ceil(n / 1024)` frames: at most one AAC frame (23 ms at 44.1 kHz)
//! longer than the input.

use fdk_aac::enc::{AudioObjectType, BitRate, ChannelMode, Encoder, EncoderParams, Transport};

use crate::error::RenderError;

/// Sample rates AAC-LC (and the FDK encoder) supports.
pub const AAC_SAMPLE_RATES: [u32; 12] = [
    8000, 11025, 12000, 16000, 22050, 24000, 32000, 44100, 48000, 64000, 88200, 96000,
];

/// Samples per AAC-LC frame.
pub const AAC_FRAME: usize = 1024;

/// The rate the encoder runs at for an input at `rate`: the input rate itself when AAC
/// supports it, else the next supported rate above (at most 48 kHz).
#[must_use]
pub fn encoder_rate(rate: u32) -> u32 {
    if AAC_SAMPLE_RATES.contains(&rate) {
        return rate;
    }
    AAC_SAMPLE_RATES
        .iter()
        .copied()
        .find(|&r| r > rate && r <= 48_000)
        .unwrap_or(48_000)
}

/// Default CBR bitrate for mono speech at `rate` Hz.
#[must_use]
pub fn default_bitrate(rate: u32) -> u32 {
    (rate.saturating_mul(2)).clamp(16_000, 96_000)
}

/// Streams the ADTS access units of a whole soundtrack.
pub(crate) struct AacStream {
    encoder: Encoder,
    rate: u32,
    /// Input after resampling, with the priming delay already removed.
    samples: Vec<i16>,
    pos: usize,
    /// Access units to emit in total: `ceil(n_original / 1024)`.
    target_units: u64,
    emitted: u64,
    out: Vec<u8>,
    zeros: Vec<i16>,
    /// Duration of the original input, seconds.
    input_secs: f64,
}

impl std::fmt::Debug for AacStream {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AacStream")
            .field("rate", &self.rate)
            .field("samples", &self.samples.len())
            .field("emitted", &self.emitted)
            .field("target_units", &self.target_units)
            .finish_non_exhaustive()
    }
}

impl AacStream {
    /// Prepares the encoder for `samples` at `rate` Hz (`bitrate` bits/s, default
    /// [`default_bitrate`]).
    ///
    /// # Errors
    /// [`RenderError::InvalidAudio`] for an empty or non-finite input or a rate outside
    /// 4 kHz..=768 kHz; [`RenderError::Audio`] if resampling fails;
    /// [`RenderError::AudioCodec`] if FDK refuses the configuration.
    pub fn new(samples: &[f32], rate: u32, bitrate: Option<u32>) -> Result<Self, RenderError> {
        if samples.is_empty() {
            return Err(RenderError::InvalidAudio("no samples".into()));
        }
        if !(mouthsync_audio::MIN_SAMPLE_RATE..=mouthsync_audio::MAX_SAMPLE_RATE).contains(&rate) {
            return Err(RenderError::InvalidAudio(format!(
                "sample rate {rate} Hz outside {}..={} Hz",
                mouthsync_audio::MIN_SAMPLE_RATE,
                mouthsync_audio::MAX_SAMPLE_RATE
            )));
        }
        if samples.iter().any(|s| !s.is_finite()) {
            return Err(RenderError::InvalidAudio("non-finite samples".into()));
        }
        let enc_rate = encoder_rate(rate);
        let resampled;
        let input: &[f32] = if enc_rate == rate {
            samples
        } else {
            resampled = mouthsync_audio::resample_samples(samples, rate, enc_rate)?;
            &resampled
        };
        let bitrate = bitrate.unwrap_or_else(|| default_bitrate(enc_rate));
        let encoder = Encoder::new(EncoderParams {
            bit_rate: BitRate::Cbr(bitrate),
            sample_rate: enc_rate,
            transport: Transport::Adts,
            channels: ChannelMode::Mono,
            audio_object_type: AudioObjectType::Mpeg4LowComplexity,
        })
        .map_err(|e| RenderError::AudioCodec(format!("cannot configure encoder: {e}")))?;
        let info = encoder
            .info()
            .map_err(|e| RenderError::AudioCodec(format!("encoder info: {e}")))?;
        if info.frameLength as usize != AAC_FRAME {
            return Err(RenderError::AudioCodec(format!(
                "unexpected frame length {}",
                info.frameLength
            )));
        }
        let delay = info.nDelay as usize;
        let n = input.len();
        let pcm: Vec<i16> = input
            .iter()
            .skip(delay.min(n))
            .map(|&s| (s.clamp(-1.0, 1.0) * 32767.0).round() as i16)
            .collect();
        let out_len = (info.maxOutBufBytes as usize).max(8192);
        Ok(Self {
            encoder,
            rate: enc_rate,
            samples: pcm,
            pos: 0,
            // Two units at least: the muxer times the last unit by the gap before it, so a
            // lone unit would make a track of length 0.
            target_units: (n.div_ceil(AAC_FRAME) as u64).max(2),
            emitted: 0,
            out: vec![0u8; out_len],
            zeros: vec![0i16; AAC_FRAME],
            input_secs: samples.len() as f64 / f64::from(rate),
        })
    }

    /// The encoder's sample rate (the track's rate).
    pub fn rate(&self) -> u32 {
        self.rate
    }

    /// Duration of one access unit, seconds.
    pub fn unit_secs(&self) -> f64 {
        AAC_FRAME as f64 / f64::from(self.rate)
    }

    /// Presentation time of the next access unit, seconds.
    pub fn next_pts(&self) -> f64 {
        self.emitted as f64 * self.unit_secs()
    }

    /// Duration of the input, seconds.
    pub fn input_secs(&self) -> f64 {
        self.input_secs
    }

    /// Duration of the whole encoded track, seconds.
    pub fn track_secs(&self) -> f64 {
        self.target_units as f64 * self.unit_secs()
    }

    /// The next ADTS frame, or `None` once the whole track has been emitted.
    ///
    /// # Errors
    /// [`RenderError::AudioCodec`] if FDK fails or stops producing output.
    pub fn next_unit(&mut self) -> Result<Option<&[u8]>, RenderError> {
        if self.emitted >= self.target_units {
            return Ok(None);
        }
        // The encoder consumes one frame of input per call at most and emits its first
        // frame only after its look-ahead has filled: a few calls without output are
        // normal, dozens mean it is stuck.
        for _ in 0..64 {
            let chunk: &[i16] = if self.pos < self.samples.len() {
                &self.samples[self.pos..(self.pos + AAC_FRAME).min(self.samples.len())]
            } else {
                &self.zeros
            };
            let info = self
                .encoder
                .encode(chunk, &mut self.out)
                .map_err(|e| RenderError::AudioCodec(format!("encode: {e}")))?;
            self.pos += info.input_consumed;
            if info.output_size > 0 {
                self.emitted += 1;
                return Ok(Some(&self.out[..info.output_size]));
            }
            if info.input_consumed == 0 {
                return Err(RenderError::AudioCodec(
                    "encoder neither consumed input nor produced output".into(),
                ));
            }
        }
        Err(RenderError::AudioCodec(
            "encoder produced no output for 64 frames".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rates() {
        assert_eq!(encoder_rate(44_100), 44_100);
        assert_eq!(encoder_rate(22_000), 22_050);
        assert_eq!(encoder_rate(50_000), 48_000);
        assert_eq!(encoder_rate(192_000), 48_000);
    }

    #[test]
    fn emits_ceil_n_over_1024_adts_frames() {
        let n: usize = 44_100 + 17;
        let tone: Vec<f32> = (0..n)
            .map(|i| 0.3 * (i as f32 * 440.0 * std::f32::consts::TAU / 44_100.0).sin())
            .collect();
        let mut s = AacStream::new(&tone, 44_100, None).unwrap();
        let mut count = 0;
        while let Some(unit) = s.next_unit().unwrap() {
            assert_eq!(unit[0], 0xFF, "ADTS sync word");
            assert_eq!(unit[1] & 0xF0, 0xF0);
            count += 1;
        }
        assert_eq!(count, n.div_ceil(1024));
        assert!((s.track_secs() - s.input_secs()).abs() < 1024.0 / 44_100.0);
    }

    #[test]
    fn bad_audio_is_an_error() {
        assert!(matches!(
            AacStream::new(&[], 44_100, None),
            Err(RenderError::InvalidAudio(_))
        ));
        assert!(matches!(
            AacStream::new(&[0.0, f32::NAN], 44_100, None),
            Err(RenderError::InvalidAudio(_))
        ));
        assert!(matches!(
            AacStream::new(&[0.0; 100], 100, None),
            Err(RenderError::InvalidAudio(_))
        ));
        // Unusual rates are resampled.
        let s = AacStream::new(&vec![0.0; 22_000], 22_000, None).unwrap();
        assert_eq!(s.rate(), 22_050);
    }
}
