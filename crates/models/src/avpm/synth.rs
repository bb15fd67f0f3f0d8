//! Deterministic synthetic audio-visual corpora with known ground truth, for tests and
//! self-checks of training and inversion.
//!
//! Every (phone, state) has an audio mean and a visual mean (Gaussian, fixed by the model seed).
//! The visual mean of a frame may also depend on the phone's neighbours: `context_effect ×`
//! (an offset vector of the left neighbour + one of the right neighbour), while the audio never
//! does — so only a model that infers the context from the neighbouring audio (the AVTM's
//! network) can recover it. Utterances are `sil p₁ … pₙ sil` with random phones (no immediate
//! repetition) and random state durations; frames are mean + Gaussian noise.

use crate::data::{AvUtterance, AUDIO_DIM, N_PHONES, SIL, STATES_PER_PHONE, VISUAL_DIM};
use crate::error::{ModelError, Result};
use mouthsync_hmm::rng::SplitMix64;

/// Shape of a synthetic corpus.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthConfig {
    /// Phone ids used between the silences (`sil` is added at both ends).
    pub phones: Vec<usize>,
    /// Phones per utterance between the silences, inclusive range.
    pub phones_per_utterance: (usize, usize),
    /// Frames per state, inclusive range (≥ 1).
    pub state_frames: (usize, usize),
    /// Standard deviation of the audio means.
    pub audio_spread: f64,
    /// Audio noise standard deviation.
    pub audio_noise: f64,
    /// Standard deviation of the visual means.
    pub visual_spread: f64,
    /// Visual noise standard deviation.
    pub visual_noise: f64,
    /// Scale of the context-dependent visual offsets (0: the visual depends on the state only).
    pub context_effect: f64,
    /// Seed of the means (the "speaker").
    pub seed: u64,
}

impl Default for SynthConfig {
    fn default() -> Self {
        Self {
            phones: vec![0, 6, 17, 28, 33],
            phones_per_utterance: (4, 8),
            state_frames: (2, 5),
            audio_spread: 1.0,
            audio_noise: 0.7,
            visual_spread: 1.0,
            visual_noise: 0.5,
            context_effect: 0.0,
            seed: 7,
        }
    }
}

/// The generative model of a synthetic corpus.
#[derive(Clone, Debug)]
pub struct SynthSource {
    cfg: SynthConfig,
    audio_mean: Vec<Vec<f64>>,
    visual_mean: Vec<Vec<f64>>,
    left_offset: Vec<Vec<f64>>,
    right_offset: Vec<Vec<f64>>,
}

/// A generated corpus with its noise-free visual means per frame.
#[derive(Clone, Debug)]
pub struct SynthCorpus {
    /// The utterances (labels are the true states).
    pub utterances: Vec<AvUtterance>,
    /// Per utterance, row-major `T × 90` noise-free visual means.
    pub clean_visual: Vec<Vec<f32>>,
}

fn gauss(rng: &mut SplitMix64, n: usize, sd: f64) -> Vec<f64> {
    (0..n).map(|_| sd * rng.normal()).collect()
}

impl SynthSource {
    /// Draws the means. Errors on an empty or out-of-range phone list or bad ranges.
    pub fn new(cfg: SynthConfig) -> Result<Self> {
        if cfg.phones.is_empty() || cfg.phones.iter().any(|&p| p >= N_PHONES || p == SIL) {
            return Err(ModelError::Invalid(
                "synthetic phones must be non-empty, < 41 and not sil".into(),
            ));
        }
        if cfg.state_frames.0 == 0
            || cfg.state_frames.0 > cfg.state_frames.1
            || cfg.phones_per_utterance.0 > cfg.phones_per_utterance.1
        {
            return Err(ModelError::Invalid("synthetic ranges".into()));
        }
        let mut rng = SplitMix64::new(cfg.seed);
        let n = N_PHONES * STATES_PER_PHONE;
        let audio_mean = (0..n)
            .map(|_| gauss(&mut rng, AUDIO_DIM, cfg.audio_spread))
            .collect();
        let visual_mean = (0..n)
            .map(|_| gauss(&mut rng, VISUAL_DIM, cfg.visual_spread))
            .collect();
        let left_offset = (0..N_PHONES)
            .map(|_| gauss(&mut rng, VISUAL_DIM, 1.0))
            .collect();
        let right_offset = (0..N_PHONES)
            .map(|_| gauss(&mut rng, VISUAL_DIM, 1.0))
            .collect();
        Ok(Self {
            cfg,
            audio_mean,
            visual_mean,
            left_offset,
            right_offset,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &SynthConfig {
        &self.cfg
    }

    /// Noise-free visual mean of `(phone, state)` between neighbours `left`, `right`.
    pub fn visual_mean(&self, left: usize, phone: usize, state: usize, right: usize) -> Vec<f64> {
        let base = &self.visual_mean[phone * STATES_PER_PHONE + state];
        if self.cfg.context_effect == 0.0 || phone == SIL {
            return base.clone();
        }
        let c = self.cfg.context_effect;
        (0..VISUAL_DIM)
            .map(|d| base[d] + c * (self.left_offset[left][d] + self.right_offset[right][d]))
            .collect()
    }

    /// Noise-free audio mean of `(phone, state)`.
    pub fn audio_mean(&self, phone: usize, state: usize) -> &[f64] {
        &self.audio_mean[phone * STATES_PER_PHONE + state]
    }

    /// `n` utterances drawn with `seed` (the means are those of the source).
    pub fn corpus(&self, n: usize, seed: u64) -> SynthCorpus {
        let cfg = &self.cfg;
        let mut rng = SplitMix64::new(seed ^ 0x5EED_0FAB);
        let mut utterances = Vec::with_capacity(n);
        let mut clean_visual = Vec::with_capacity(n);
        for k in 0..n {
            let np = rng.range(cfg.phones_per_utterance.0, cfg.phones_per_utterance.1 + 1);
            let mut seq = vec![SIL];
            for _ in 0..np {
                loop {
                    let p = cfg.phones[rng.range(0, cfg.phones.len())];
                    if cfg.phones.len() == 1 || Some(&p) != seq.last() {
                        seq.push(p);
                        break;
                    }
                }
            }
            seq.push(SIL);
            let mut audio = Vec::new();
            let mut visual = Vec::new();
            let mut clean = Vec::new();
            let mut states = Vec::new();
            for (i, &p) in seq.iter().enumerate() {
                let l = if i > 0 { seq[i - 1] } else { SIL };
                let r = seq.get(i + 1).copied().unwrap_or(SIL);
                for s in 0..STATES_PER_PHONE {
                    let dur = rng.range(cfg.state_frames.0, cfg.state_frames.1 + 1);
                    let am = self.audio_mean(p, s);
                    let vm = self.visual_mean(l, p, s, r);
                    for _ in 0..dur {
                        for &m in am {
                            audio.push((m + cfg.audio_noise * rng.normal()) as f32);
                        }
                        for &m in &vm {
                            visual.push((m + cfg.visual_noise * rng.normal()) as f32);
                            clean.push(m as f32);
                        }
                        states.push((p as u16, s as u8));
                    }
                }
            }
            utterances.push(AvUtterance {
                id: format!("synth{k:04}"),
                n_frames: states.len(),
                audio,
                visual,
                states,
            });
            clean_visual.push(clean);
        }
        SynthCorpus {
            utterances,
            clean_visual,
        }
    }
}
