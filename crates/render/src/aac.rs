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
    pcm: PcmQueue,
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
            .field("buffered", &(self.pcm.buf.len() - self.pcm.pos))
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
        check_rate(rate)?;
        if samples.iter().any(|s| !s.is_finite()) {
            return Err(RenderError::InvalidAudio("non-finite samples".into()));
        }
        Self::streamed(
            StreamedSoundtrack {
                sample_rate: rate,
                n_samples: samples.len(),
                chunks: Box::new(std::iter::once(Ok(samples.to_vec()))),
            },
            bitrate,
        )
    }

    /// The same stream, from samples decoded as the encoder asks for them: only about one
    /// chunk is held at a time, whatever the length.
    pub fn streamed(track: StreamedSoundtrack, bitrate: Option<u32>) -> Result<Self, RenderError> {
        let StreamedSoundtrack {
            sample_rate: rate,
            n_samples,
            chunks,
        } = track;
        if n_samples == 0 {
            return Err(RenderError::InvalidAudio("no samples".into()));
        }
        check_rate(rate)?;
        let enc_rate = encoder_rate(rate);
        let resampler = if enc_rate == rate {
            None
        } else {
            Some(mouthsync_audio::ChunkedResampler::new(rate, enc_rate)?)
        };
        let (encoder, delay) = configure(enc_rate, bitrate)?;
        let n = mouthsync_audio::resampled_len(n_samples, rate, enc_rate);
        let pcm = PcmQueue {
            buf: Vec::new(),
            pos: 0,
            source: Some(ChunkSource {
                chunks,
                resampler,
                skip: delay.min(n),
                scratch: Vec::new(),
            }),
        };
        Ok(Self::assemble(
            encoder,
            enc_rate,
            pcm,
            n,
            n_samples as f64 / f64::from(rate),
        ))
    }

    fn assemble(encoder: Encoder, rate: u32, pcm: PcmQueue, n: usize, input_secs: f64) -> Self {
        let out_len = encoder
            .info()
            .map(|i| i.maxOutBufBytes as usize)
            .unwrap_or(0)
            .max(8192);
        Self {
            encoder,
            rate,
            pcm,
            target_units: (n.div_ceil(AAC_FRAME) as u64).max(2),
            emitted: 0,
            out: vec![0u8; out_len],
            zeros: vec![0i16; AAC_FRAME],
            input_secs,
        }
    }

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
            let window = self.pcm.window()?;
            let chunk: &[i16] = if window.is_empty() {
                &self.zeros
            } else {
                window
            };
            let info = self
                .encoder
                .encode(chunk, &mut self.out)
                .map_err(|e| RenderError::AudioCodec(format!("encode: {e}")))?;
            self.pcm.consume(info.input_consumed);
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

/// A soundtrack read piece by piece (e.g. a second decode of the input file as the video is
/// written), so that its samples are never all held.
pub struct StreamedSoundtrack {
    /// Samples per second.
    pub sample_rate: u32,
    /// How many samples the chunks hold in all (known from a first pass over the file): it
    /// fixes the track's length before the first chunk is read.
    pub n_samples: usize,
    /// Mono samples in `[-1, 1]`, in order; an `Err` ends the stream with that message.
    pub chunks: Box<dyn Iterator<Item = Result<Vec<f32>, String>> + Send>,
}

impl std::fmt::Debug for StreamedSoundtrack {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StreamedSoundtrack")
            .field("sample_rate", &self.sample_rate)
            .field("n_samples", &self.n_samples)
            .finish_non_exhaustive()
    }
}

fn check_rate(rate: u32) -> Result<(), RenderError> {
    if (mouthsync_audio::MIN_SAMPLE_RATE..=mouthsync_audio::MAX_SAMPLE_RATE).contains(&rate) {
        Ok(())
    } else {
        Err(RenderError::InvalidAudio(format!(
            "sample rate {rate} Hz outside {}..={} Hz",
            mouthsync_audio::MIN_SAMPLE_RATE,
            mouthsync_audio::MAX_SAMPLE_RATE
        )))
    }
}

/// An AAC-LC encoder at `rate` and its priming delay in samples.
fn configure(rate: u32, bitrate: Option<u32>) -> Result<(Encoder, usize), RenderError> {
    let encoder = Encoder::new(EncoderParams {
        bit_rate: BitRate::Cbr(bitrate.unwrap_or_else(|| default_bitrate(rate))),
        sample_rate: rate,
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
    Ok((encoder, info.nDelay as usize))
}

fn to_i16(s: f32) -> i16 {
    (s.clamp(-1.0, 1.0) * 32767.0).round() as i16
}

/// The encoder's input: 16-bit samples at its rate, refilled from a source of chunks.
struct PcmQueue {
    buf: Vec<i16>,
    pos: usize,
    source: Option<ChunkSource>,
}

struct ChunkSource {
    chunks: Box<dyn Iterator<Item = Result<Vec<f32>, String>> + Send>,
    resampler: Option<mouthsync_audio::ChunkedResampler>,
    /// Input samples still to drop (the encoder's priming delay).
    skip: usize,
    scratch: Vec<f32>,
}

/// Consumed samples kept before the buffer is compacted (and then only once they are at least
/// half of it, so that a track given as one chunk is not moved again and again).
const PCM_COMPACT: usize = 1 << 16;

impl PcmQueue {
    /// The next encoder frame of input: `AAC_FRAME` samples, fewer only at the end.
    fn window(&mut self) -> Result<&[i16], RenderError> {
        while self.buf.len() - self.pos < AAC_FRAME && self.source.is_some() {
            self.refill()?;
        }
        Ok(&self.buf[self.pos..(self.pos + AAC_FRAME).min(self.buf.len())])
    }

    fn consume(&mut self, n: usize) {
        self.pos = (self.pos + n).min(self.buf.len());
        if self.pos >= PCM_COMPACT && 2 * self.pos >= self.buf.len() {
            self.buf.drain(..self.pos);
            self.pos = 0;
        }
    }

    fn refill(&mut self) -> Result<(), RenderError> {
        let Some(mut src) = self.source.take() else {
            return Ok(());
        };
        src.scratch.clear();
        let more = match src.chunks.next() {
            Some(Ok(chunk)) => {
                if chunk.iter().any(|s| !s.is_finite()) {
                    return Err(RenderError::InvalidAudio("non-finite samples".into()));
                }
                match src.resampler.as_mut() {
                    Some(r) => r.push(&chunk, &mut src.scratch)?,
                    None => src.scratch.extend_from_slice(&chunk),
                }
                true
            }
            Some(Err(e)) => return Err(RenderError::InvalidAudio(e)),
            None => {
                if let Some(r) = src.resampler.take() {
                    r.finish(&mut src.scratch)?;
                }
                false
            }
        };
        let skip = src.skip.min(src.scratch.len());
        src.skip -= skip;
        self.buf
            .extend(src.scratch[skip..].iter().map(|&s| to_i16(s)));
        if more {
            self.source = Some(src);
        }
        Ok(())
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

    fn all_units(mut s: AacStream) -> Vec<Vec<u8>> {
        let mut units = Vec::new();
        while let Some(u) = s.next_unit().unwrap() {
            units.push(u.to_vec());
        }
        units
    }

    #[test]
    fn streamed_input_encodes_to_the_same_bytes() {
        for rate in [44_100u32, 22_000] {
            let n = rate as usize * 3 + 333;
            let tone: Vec<f32> = (0..n)
                .map(|i| 0.4 * (i as f32 * 0.031).sin() * (i as f32 * 0.0007).cos())
                .collect();
            let held = all_units(AacStream::new(&tone, rate, None).unwrap());
            // Uneven chunks, smaller and larger than an AAC frame.
            let mut chunks = Vec::new();
            let mut at = 0;
            for k in 0.. {
                let len = [17usize, 1024, 3000, 1, 7777][k % 5];
                if at >= n {
                    break;
                }
                chunks.push(Ok(tone[at..(at + len).min(n)].to_vec()));
                at += len;
            }
            let track = StreamedSoundtrack {
                sample_rate: rate,
                n_samples: n,
                chunks: Box::new(chunks.into_iter()),
            };
            let streamed = all_units(AacStream::streamed(track, None).unwrap());
            assert_eq!(held.len(), streamed.len(), "{rate} Hz");
            assert!(held == streamed, "{rate} Hz: the streamed track differs");
        }
    }

    #[test]
    fn a_failing_stream_fails_the_encoder() {
        let chunks: Vec<Result<Vec<f32>, String>> =
            vec![Ok(vec![0.1; 5000]), Err("disk on fire".into())];
        let track = StreamedSoundtrack {
            sample_rate: 44_100,
            n_samples: 44_100,
            chunks: Box::new(chunks.into_iter()),
        };
        let mut s = AacStream::streamed(track, None).unwrap();
        let err = loop {
            match s.next_unit() {
                Ok(Some(_)) => continue,
                Ok(None) => panic!("the stream's error was lost"),
                Err(e) => break e,
            }
        };
        assert!(err.to_string().contains("disk on fire"), "{err}");
        let empty = StreamedSoundtrack {
            sample_rate: 44_100,
            n_samples: 0,
            chunks: Box::new(std::iter::empty()),
        };
        assert!(matches!(
            AacStream::streamed(empty, None),
            Err(RenderError::InvalidAudio(_))
        ));
    }
}
