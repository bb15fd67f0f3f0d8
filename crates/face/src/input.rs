//! The speech file as `animate` reads it: one decoding pass into the 16 kHz samples for the
//! features (spooled) and the energy under every video frame, and the soundtrack handed to the
//! encoder as it asks for it.

use crate::error::Result;

/// What the rendering reads from the soundtrack: its duration (the number of video frames)
/// and the energy of every video frame (the jaw). Small, so the samples need not be kept.
#[derive(Debug, Clone, PartialEq)]
pub struct SoundEnergy {
    /// Duration of the soundtrack, seconds.
    pub duration: f64,
    /// Energy (dB full scale) of the audio under every video frame.
    pub energies: Vec<f32>,
}

impl SoundEnergy {
    /// The energies of `samples` at `sample_rate` for video at `fps`.
    pub fn of(samples: &[f32], sample_rate: u32, fps: f64) -> Self {
        let mut acc = mouthsync_render::FrameEnergies::new(sample_rate, fps);
        acc.push(samples);
        Self::from_sums(acc, sample_rate, fps, 1.0)
    }

    /// The energies summed by `acc` over a soundtrack at `sample_rate`, scaled by `gain`: as
    /// many video frames at `fps` as the soundtrack lasts (at least one).
    fn from_sums(
        acc: mouthsync_render::FrameEnergies,
        sample_rate: u32,
        fps: f64,
        gain: f32,
    ) -> Self {
        let duration = acc.len() as f64 / f64::from(sample_rate.max(1));
        let n_video = ((duration * fps).round() as usize).max(1);
        SoundEnergy {
            duration,
            energies: acc.finish(n_video, gain),
        }
    }
}

/// The speech file as `animate` reads it, in one pass: the 16 kHz samples for the features,
/// spooled to a temporary file ([`mouthsync_audio::SpooledAudio`]), and the energy under every
/// video frame; never the samples at the file's own rate (210 MB for 20 minutes at 44.1
/// kHz). The soundtrack is decoded again as the video is written ([`AnimateInput::soundtrack`]).
#[derive(Debug)]
pub struct AnimateInput {
    /// The speech at 16 kHz, scaled within full scale as it is read.
    pub samples_16k: mouthsync_audio::SpooledAudio,
    /// Duration and the energy under every video frame.
    pub sound: SoundEnergy,
    /// The file's own rate and length.
    pub sample_rate: u32,
    pub n_samples: usize,
    /// The gain that brings the file within full scale (1 when it is).
    pub gain: f32,
    /// What the decoder noticed (a file that ends early, a float file beyond full scale).
    pub warnings: Vec<String>,
    /// The decoded packets at the file's own rate, unscaled, when they are at most
    /// [`HELD_SOUNDTRACK_SAMPLES`]: the soundtrack of a short line then needs no second decode.
    held: Option<Vec<Vec<f32>>>,
}

/// Samples of a soundtrack kept from the first pass (4 MB; 21 s at 48 kHz): a line of dialog is
/// decoded once, a longer file again as its video is written, so memory stays bounded.
pub const HELD_SOUNDTRACK_SAMPLES: usize = 1 << 20;

/// What the first pass makes of the decoded packets beside the 16 kHz samples, and the
/// packets themselves while they fit [`HELD_SOUNDTRACK_SAMPLES`].
struct FirstPass {
    /// Made when the decoder tells the rate.
    energies: mouthsync_render::FrameEnergies,
    fps: f64,
    held: Option<Vec<Vec<f32>>>,
    held_samples: usize,
}

impl mouthsync_audio::MonoSink for FirstPass {
    fn start(
        &mut self,
        rate: u32,
        _declared_frames: Option<u64>,
    ) -> std::result::Result<(), mouthsync_audio::AudioError> {
        self.energies = mouthsync_render::FrameEnergies::new(rate, self.fps);
        Ok(())
    }
    fn push(&mut self, mono: &[f32]) -> std::result::Result<(), mouthsync_audio::AudioError> {
        self.energies.push(mono);
        self.held_samples += mono.len();
        if self.held_samples > HELD_SOUNDTRACK_SAMPLES {
            self.held = None;
        } else if let Some(h) = &mut self.held {
            h.push(mono.to_vec());
        }
        Ok(())
    }
    fn len(&self) -> usize {
        self.held_samples
    }
}

impl AnimateInput {
    /// Reads `path` for video at `fps`.
    ///
    /// # Errors
    /// The decoder's, naming the file.
    pub fn read(path: &std::path::Path, fps: f64) -> Result<Self> {
        let mut pass = FirstPass {
            energies: mouthsync_render::FrameEnergies::new(0, fps),
            fps,
            held: Some(Vec::new()),
            held_samples: 0,
        };
        let (samples_16k, sample_rate) =
            mouthsync_audio::SpooledAudio::decode_with(path, Some(&mut pass))?;
        let gain = samples_16k.gain();
        let n_samples = pass.energies.len();
        let sound = SoundEnergy::from_sums(pass.energies, sample_rate, fps, gain);
        let warnings = samples_16k.warnings.clone();
        Ok(Self {
            samples_16k,
            sound,
            sample_rate,
            n_samples,
            gain,
            warnings,
            held: pass.held,
        })
    }

    /// The soundtrack of `path` (the file this was read from): the packets of the first pass
    /// if it kept them (once; a second call decodes), otherwise decoded again on a thread of
    /// its own as the encoder asks for it, a few packets held at a time. Either way the same
    /// chunks, scaled by the same gain.
    #[must_use]
    pub fn soundtrack(&mut self, path: &std::path::Path) -> mouthsync_render::StreamedSoundtrack {
        if let Some(held) = self.held.take() {
            let gain = self.gain;
            return mouthsync_render::StreamedSoundtrack {
                sample_rate: self.sample_rate,
                n_samples: self.n_samples,
                chunks: Box::new(held.into_iter().map(move |mut c| {
                    // The held packets are this soundtrack's own: scaled where they are.
                    if gain != 1.0 {
                        c.iter_mut().for_each(|x| *x *= gain);
                    }
                    Ok(c)
                })),
            };
        }
        let (tx, rx) = std::sync::mpsc::sync_channel::<std::result::Result<Vec<f32>, String>>(
            SOUNDTRACK_PACKETS,
        );
        let path = path.to_path_buf();
        let gain = self.gain;
        std::thread::spawn(move || {
            let mut sink = ChannelSink {
                tx: tx.clone(),
                gain,
                n: 0,
            };
            if let Err(e) = mouthsync_audio::decode_file_into(&path, &mut sink) {
                // A receiver that has gone needs no message.
                let _ = tx.send(Err(e.to_string()));
            }
        });
        mouthsync_render::StreamedSoundtrack {
            sample_rate: self.sample_rate,
            n_samples: self.n_samples,
            chunks: Box::new(rx.into_iter()),
        }
    }
}

/// Decoded packets in flight between the soundtrack's decoder and the encoder.
const SOUNDTRACK_PACKETS: usize = 32;

/// Sends each decoded packet, scaled, to the encoder.
struct ChannelSink {
    tx: std::sync::mpsc::SyncSender<std::result::Result<Vec<f32>, String>>,
    gain: f32,
    n: usize,
}

impl mouthsync_audio::MonoSink for ChannelSink {
    fn start(
        &mut self,
        _rate: u32,
        _declared_frames: Option<u64>,
    ) -> std::result::Result<(), mouthsync_audio::AudioError> {
        Ok(())
    }
    fn push(&mut self, mono: &[f32]) -> std::result::Result<(), mouthsync_audio::AudioError> {
        self.n += mono.len();
        let chunk = scaled(mono, self.gain);
        self.tx
            .send(Ok(chunk))
            .map_err(|_| mouthsync_audio::AudioError::Resample {
                path: None,
                reason: "the video writer stopped reading the soundtrack".into(),
            })
    }
    fn len(&self) -> usize {
        self.n
    }
}

/// A soundtrack packet brought within full scale by the first pass's gain (one pass: copied
/// and scaled together).
fn scaled(mono: &[f32], gain: f32) -> Vec<f32> {
    if gain == 1.0 {
        mono.to_vec()
    } else {
        mono.iter().map(|&x| x * gain).collect()
    }
}
