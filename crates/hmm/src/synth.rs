//! Deterministic synthetic corpora with known segmentations, for tests,
//! benchmarks and the CLI's self-test.
//!
//! Each phone state is a diagonal Gaussian: phone `p` has a base mean, state
//! `s` adds `s ×` a per-phone drift (so the three states of a phone really
//! differ, as formant trajectories do). Words come from a random lexicon,
//! utterances are `sil word … word sil` with random durations; the word
//! spans are given, the phone and state boundaries inside them are the
//! ground truth an aligner must recover. Some lexicon words may have a second
//! pronunciation; each occurrence then realises one of them at random while
//! the segment lists both.

use crate::align::{AlignUtterance, PhoneLabel, StateLabel, WordSegment};
use crate::rng::SplitMix64;

/// Shape of a synthetic corpus.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthConfig {
    /// Number of phones; phone 0 is silence.
    pub n_phones: usize,
    /// Feature dimension.
    pub dim: usize,
    /// States per phone.
    pub n_states: usize,
    /// Number of lexicon words.
    pub lexicon_size: usize,
    /// Phones per word, inclusive range.
    pub phones_per_word: (usize, usize),
    /// Words per utterance, inclusive range.
    pub words_per_utterance: (usize, usize),
    /// Frames per phone, inclusive range (at least `n_states`).
    pub phone_frames: (usize, usize),
    /// Frames of the leading / trailing silence, inclusive range.
    pub silence_frames: (usize, usize),
    /// Fraction of lexicon words with a second pronunciation.
    pub alternative_fraction: f64,
    /// Standard deviation of the phone base means.
    pub mean_spread: f64,
    /// Standard deviation of the per-state drift.
    pub drift: f64,
    /// Observation noise standard deviation (each dimension scaled by a
    /// random factor in `[0.7, 1.3]`).
    pub noise: f64,
    /// Random seed.
    pub seed: u64,
}

impl Default for SynthConfig {
    fn default() -> Self {
        Self {
            n_phones: 5,
            dim: 13,
            n_states: 3,
            lexicon_size: 8,
            phones_per_word: (1, 3),
            words_per_utterance: (3, 5),
            phone_frames: (4, 12),
            silence_frames: (8, 16),
            alternative_fraction: 0.0,
            mean_spread: 2.0,
            drift: 1.0,
            noise: 1.0,
            seed: 1,
        }
    }
}

/// One synthetic utterance with its ground truth.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthUtterance {
    /// Input for the aligner.
    pub utterance: AlignUtterance,
    /// True phone segmentation.
    pub phones: Vec<PhoneLabel>,
    /// True state segmentation.
    pub states: Vec<StateLabel>,
    /// Index of the realised pronunciation of every segment.
    pub pronunciations: Vec<usize>,
}

/// The generating model and lexicon.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthCorpus {
    /// Configuration used.
    pub config: SynthConfig,
    /// `[phone][state]` mean vectors.
    pub means: Vec<Vec<Vec<f64>>>,
    /// `[phone]` standard deviation vectors.
    pub sds: Vec<Vec<f64>>,
    /// Lexicon: pronunciations of each word.
    pub lexicon: Vec<Vec<Vec<usize>>>,
    rng: SplitMix64,
}

fn pick(rng: &mut SplitMix64, (lo, hi): (usize, usize)) -> usize {
    rng.range(lo, hi.max(lo) + 1)
}

impl SynthCorpus {
    /// Draws the phone models and the lexicon.
    pub fn new(config: SynthConfig) -> Self {
        let mut rng = SplitMix64::new(config.seed);
        let (np, ns, dim) = (
            config.n_phones.max(2),
            config.n_states.max(1),
            config.dim.max(1),
        );
        let mut means = Vec::with_capacity(np);
        let mut sds = Vec::with_capacity(np);
        for _ in 0..np {
            let base: Vec<f64> = (0..dim)
                .map(|_| config.mean_spread * rng.normal())
                .collect();
            let drift: Vec<f64> = (0..dim).map(|_| config.drift * rng.normal()).collect();
            means.push(
                (0..ns)
                    .map(|s| {
                        base.iter()
                            .zip(&drift)
                            .map(|(b, d)| b + (s as f64 - (ns as f64 - 1.0) / 2.0) * d)
                            .collect()
                    })
                    .collect(),
            );
            sds.push(
                (0..dim)
                    .map(|_| config.noise * (0.7 + 0.6 * rng.uniform()))
                    .collect(),
            );
        }
        let random_word = |rng: &mut SplitMix64| -> Vec<usize> {
            let n = pick(rng, config.phones_per_word).max(1);
            let mut w: Vec<usize> = Vec::with_capacity(n);
            while w.len() < n {
                let p = rng.range(1, np);
                if w.last() != Some(&p) {
                    w.push(p);
                }
            }
            w
        };
        let mut lexicon = Vec::with_capacity(config.lexicon_size);
        for _ in 0..config.lexicon_size.max(1) {
            let mut prons = vec![random_word(&mut rng)];
            if rng.uniform() < config.alternative_fraction {
                loop {
                    let alt = random_word(&mut rng);
                    if alt != prons[0] {
                        prons.push(alt);
                        break;
                    }
                }
            }
            lexicon.push(prons);
        }
        Self {
            config,
            means,
            sds,
            lexicon,
            rng,
        }
    }

    /// Renders an utterance from `(pronunciations, realised index)` segments.
    pub fn render(&mut self, segments: &[(Vec<Vec<usize>>, usize)]) -> SynthUtterance {
        let cfg = self.config.clone();
        let (ns, dim) = (cfg.n_states.max(1), cfg.dim.max(1));
        let mut features = Vec::new();
        let mut words = Vec::new();
        let mut phones = Vec::new();
        let mut states = Vec::new();
        let mut prons = Vec::new();
        let mut t = 0;
        for (k, (alts, real)) in segments.iter().enumerate() {
            let start = t;
            for &p in &alts[*real] {
                let range = if p == 0 {
                    cfg.silence_frames
                } else {
                    cfg.phone_frames
                };
                let d = pick(&mut self.rng, range).max(ns);
                // Random split of d frames into ns states of >= 1 frame.
                let mut cuts: Vec<usize> = (0..ns - 1).map(|_| self.rng.range(1, d)).collect();
                cuts.sort_unstable();
                cuts.dedup();
                if cuts.len() < ns - 1 {
                    // Fall back to an even split when cuts collide.
                    cuts = (1..ns).map(|i| i * d / ns).collect();
                }
                let bounds: Vec<usize> = std::iter::once(0)
                    .chain(cuts)
                    .chain(std::iter::once(d))
                    .collect();
                phones.push(PhoneLabel {
                    start: t,
                    end: t + d,
                    phone: p,
                    segment: k,
                });
                for s in 0..ns {
                    states.push(StateLabel {
                        start: t + bounds[s],
                        end: t + bounds[s + 1],
                        phone: p,
                        state: s,
                        segment: k,
                    });
                    for _ in bounds[s]..bounds[s + 1] {
                        for i in 0..dim {
                            let v = self.means[p][s][i] + self.sds[p][i] * self.rng.normal();
                            features.push(v as f32);
                        }
                    }
                }
                t += d;
            }
            words.push(WordSegment {
                start,
                end: t,
                pronunciations: alts.clone(),
            });
            prons.push(*real);
        }
        SynthUtterance {
            utterance: AlignUtterance {
                features,
                dim,
                segments: words,
            },
            phones,
            states,
            pronunciations: prons,
        }
    }

    /// Draws a random utterance `sil w1 … wn sil`.
    pub fn utterance(&mut self) -> SynthUtterance {
        let n = pick(&mut self.rng, self.config.words_per_utterance).max(1);
        let mut segs = vec![(vec![vec![0]], 0)];
        for _ in 0..n {
            let w = self.rng.range(0, self.lexicon.len());
            let alts = self.lexicon[w].clone();
            let real = self.rng.range(0, alts.len());
            segs.push((alts, real));
        }
        segs.push((vec![vec![0]], 0));
        self.render(&segs)
    }

    /// `n` random utterances.
    pub fn utterances(&mut self, n: usize) -> Vec<SynthUtterance> {
        (0..n).map(|_| self.utterance()).collect()
    }
}
